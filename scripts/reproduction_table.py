"""Prints the reproduction table (markdown) from the landscapes that
scripts/reproduce.sh wrote: our features beside the paper's."""
import json
import math
import os
import sys

out = sys.argv[1]


def load(name):
    path = os.path.join(out, name, "features.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def num(v, fmt="%.2f"):
    return fmt % v if isinstance(v, (int, float)) and math.isfinite(v) else "-"


def fit(f, key, fmt):
    g = f.get(key) if f else None
    if not g or not g.get("valid"):
        return "-"
    return fmt % tuple(g["coefficients"]) + " (rms %.2f)" % g["residual_db"]


def starts(f):
    cols = f["columns"] if f else []
    flat = [c["flat_end_p"] for c in cols]
    return "..".join(num(v, "%g") for v in (flat[0], flat[-1])) if flat and None not in (flat[0], flat[-1]) else "-"


print("| scenario | landscape | II / V slope dB/bit (std) | flat 0 dB region ends at p (first..last column) "
      "| III: k1 q + m1 | ridge I: k q + m | VI: k3 s^2 + k4 s + m3 | ridge IV | k2(sl): k_k2 sl + k_m2 "
      "| m2(sl): m_k2 sl + m_m2 |")
print("|---|---|---|---|---|---|---|---|---|---|")
for name in sorted(os.listdir(out)):
    f = load(name)
    if f is None:
        continue
    scenario, kind = name.rsplit("-", 2)[0], "-".join(name.rsplit("-", 2)[1:])
    print("| %s | %s | %s (%s) | %s | %s | %s | %s | %s | %s | %s |" % (
        scenario, kind, num(f.get("mean_rise_slope_db_per_bit")), num(f.get("rise_slope_std")), starts(f),
        fit(f, "III", "%.2f q %+.2f"), fit(f, "ridge_I", "%.2f q %+.1f"), fit(f, "VI", "%.3f s^2 %+.2f s %+.1f"),
        fit(f, "ridge_IV", "%.3f s^2 %+.2f s %+.1f"), fit(f, "k2_of_sl", "%.2e sl %+.2f"),
        fit(f, "m2_of_sl", "%.2e sl %+.1f")))
print("| paper (Sec. 4, Table 3) | | 5-7 (II); V varies with s*l | shifts to higher p with lower opacity or higher s "
      "| k1 = 6.34 +- 0.59, m1 = -1.53 | k about 1, m 5-15 | k3 = -0.106, k4 = 3.50, m3 = 34.0 | non-linear "
      "| k_k2 = 6.96e-4, k_m2 = 4.92 | m_k2 = -1.13e-2, m_m2 = -19.8 |")
