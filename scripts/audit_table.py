#!/usr/bin/env python3
"""The validation table of docs/audit.md from the audit.json files under a
folder (scripts/validate_audit.sh): per renderer and scene the real and the
simulated SNR against the exact reference, their difference, the pixels the
simulation gets exactly, and the attribution (gain of each stage made exact
in turn); shaded audits (validate_audit.sh --shade) in tables of their own,
one per renderer and lights.

  python3 scripts/audit_table.py FOLDER"""
import json
import math
import os
import sys


def load(folder):
    out = []
    for root, _, files in os.walk(folder):
        if "audit.json" in files:
            with open(os.path.join(root, "audit.json")) as f:
                out.append(json.load(f))
    return sorted(out, key=lambda r: (group(r), r["scene"]["data"], r["scene"]["tf"]))


def group(r):
    """The table an audit belongs to: its renderer, and its lights when lit."""
    lighting = r.get("lighting") or {}
    return r["renderer"] + (", lit by the %s" % lighting["lights"] if lighting.get("shade") else "")


def num(v):
    return float(v) if not isinstance(v, str) else (math.inf if v == "inf" else float("nan"))


def main(folder):
    records = load(folder)
    if not records:
        print("no audit.json under %s" % folder, file=sys.stderr)
        return 2
    for renderer in sorted({group(r) for r in records}):
        rows = [r for r in records if group(r) == renderer]
        stages = [s["stage"] for s in rows[0]["attribution"]]
        print("\n### %s\n" % renderer)
        print("| scene | real | simulated | difference | identical pixels | "
              + " | ".join(stages) + " | all exact |")
        print("|---|---|---|---|---|" + "---|" * (len(stages) + 1))
        worst = 0.0
        for r in rows:
            d = num(r["difference_db"])
            worst = max(worst, abs(d))
            gains = " | ".join("%+.2f" % num(s["gain_db"]) for s in r["attribution"])
            print("| %s %s | %.2f dB | %.2f dB | %+.2f dB | %.2f%% | %s | %.1f dB |" % (
                r["scene"]["data"], r["scene"]["tf"], num(r["real_snr_db"]), num(r["simulated_snr_db"]), d,
                100 * r["pixels_identical"], gains, num(r["attribution"][-1]["snr_db"])))
        print("\n%d scenes; largest |difference| %.2f dB (target 1.0 dB)" % (len(rows), worst))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "audit-validation"))
