"""What lighting costs in bits (issue 27 item 9; docs/models.md "A lit
scene"): the p-s landscape of one scene unlit and shaded (the light kit,
VTK's material), against a converged reference, each fitted with the
octave form, and the bits a lit scene needs to reach the unlit scene's SNR.

    scripts/bench_lighting.sh [OUT] [--size N] [--data NAME] [--tf NAME]
                              [--p-range A:B] [--s-range A:B] [--figure PNG]

Per scene it runs `precision-dvr landscape --kind ps --reference converged`
(with --shade --light-kit for the lit one), the octave form's fit to the
whole landscape (ReplayInstanceFit --form octave --whole: the form's
floor) and the instance fit the advisor makes (`precision-dvr fit --fit
instance`, ~10 images; its mean |model - landscape| over the landscape via
`precision-dvr predict`), then prints per s: the rise's slope in dB/bit,
the plateau (VI) and the ridge (IV) of both, and the smallest p that
reaches 20, 30 and 40 dB. --figure writes the side-by-side figure of
docs/models.md. Renders go to the default cache: a re-run costs nothing.
"""
import argparse
import csv
import json
import math
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CLI = os.path.join(HERE, "bin", "precision-dvr")
REPLAY = os.path.join(os.environ.get("PRECISIONDVR_BUILD", os.path.join(HERE, "build")), "bin", "ReplayInstanceFit")
SCENES = (("unlit", []), ("lit", ["--shade", "--light-kit"]))
TARGETS = (20.0, 30.0, 40.0)


def run(cmd):
    print("$ " + " ".join(cmd), flush=True)
    done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if done.returncode != 0:
        sys.exit("failed (%d): %s\n%s" % (done.returncode, " ".join(cmd), done.stdout))
    return done.stdout


def read_landscape(path):
    """{s: [(p, snr)]} of a landscape CSV, p ascending."""
    by_s = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            snr = float(row["SNR_dB"]) if row["SNR_dB"] not in ("", "nan") else float("nan")
            by_s.setdefault(float(row["s"]), []).append((int(float(row["p"])), snr))
    return {s: sorted(v) for s, v in by_s.items()}


def smallest_p(curve, target):
    """The smallest p whose SNR reaches target and stays at or above it for every larger p, or None."""
    best = None
    for p, snr in reversed(curve):
        if not (snr >= target):
            break
        best = p
    return best


def mean_abs(prediction_csv, landscape):
    """mean |predicted - landscape| over the landscape's finite points."""
    errors = []
    with open(prediction_csv) as f:
        for row in csv.DictReader(f):
            s, p = float(row["s"]), int(float(row["p"]))
            measured = dict(landscape.get(s, [])).get(p)
            if measured is not None and math.isfinite(measured):
                errors.append(abs(float(row["predicted_snr_db"]) - measured))
    return sum(errors) / len(errors) if errors else float("nan")


def figure(results, args, path):
    from precisiondvr import render as R
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.6))
    vmax = max(max(snr for curve in r["landscape"].values() for _, snr in curve if math.isfinite(snr))
               for r in results.values())
    for ax, name in zip(axes[:2], ("unlit", "lit")):
        land = results[name]["landscape"]
        rates = sorted(land)
        ps = [p for p, _ in land[rates[0]]]
        grid = np.array([[snr for _, snr in land[s]] for s in rates])
        mesh = ax.pcolormesh(ps, rates, grid, shading="nearest", vmin=0, vmax=vmax, cmap="viridis")
        ax.contour(ps, rates, grid, levels=np.arange(10, vmax, 10), colors="white", linewidths=0.6)
        ridges = [(c["ridge_p"], c["s"]) for c in results[name]["features"]["columns"] if c.get("ridge_p")]
        if ridges:
            ax.plot([r[0] for r in ridges], [r[1] for r in ridges], "r.-", lw=1, label="ridge IV (measured)")
            ax.legend(loc="lower right", fontsize=8)
        ax.set_xlabel("precision p (bits)")
        ax.set_ylabel("samples per voxel s")
        ax.set_title("%s, %s TF, %s" % (args.data, args.tf, "shaded (light kit)" if name == "lit" else "unlit"))
        fig.colorbar(mesh, ax=ax, label="SNR (dB)")
    ax = axes[2]
    for s, style in ((1.0, ":"), (4.0, "--"), (16.0, "-")):
        for name, colour in (("unlit", "tab:blue"), ("lit", "tab:orange")):
            curve = results[name]["landscape"].get(s)
            if curve:
                ax.plot([p for p, _ in curve], [v for _, v in curve], style, color=colour,
                        label="%s, s = %g" % (name, s))
    ax.set_xlabel("precision p (bits)")
    ax.set_ylabel("SNR (dB) against the converged reference")
    ax.set_title("SNR against p")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    R.write_figure(fig, path)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", nargs="?", default="bench-lighting")
    ap.add_argument("--size", type=int, default=64)
    ap.add_argument("--data", default="marschner-lobb")
    ap.add_argument("--tf", default="transparent")
    ap.add_argument("--p-range", default="2:32")
    ap.add_argument("--s-range", default="1:16")
    ap.add_argument("--figure", default=None, help="write the side-by-side figure here (PNG)")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    results = {}
    for name, options in SCENES:
        folder = os.path.join(args.out, name)
        scene = ["--data", args.data, "--tf", args.tf, "--size", str(args.size)] + options
        run([CLI, "landscape", "--kind", "ps", "--reference", "converged", "--p-range", args.p_range,
             "--s-range", args.s_range, "--quiet", "--overwrite", "--out", folder] + scene)
        with open(os.path.join(folder, "features.json")) as f:
            features = json.load(f)
        landscape = read_landscape(os.path.join(folder, "landscape.csv"))
        l = features["ray_length"]
        whole = run([REPLAY, "ps", os.path.join(folder, "landscape.csv"), "%g" % l, "--form", "octave", "--whole"])
        floor = float(re.search(r"mean \|model - landscape\| ([0-9.]+) dB", whole).group(1))
        octave = re.search(r"octave: c0 ([-0-9.]+) m2 ([-0-9.]+) k2 ([-0-9.]+) k5 ([-0-9.]+)", whole)
        vi = re.search(r"k3 ([-0-9.]+) k4 ([-0-9.]+) m3 ([-0-9.]+)", whole)
        model = os.path.join(folder, "model.json")
        fit = run([CLI, "fit", "--fit", "instance", "--overwrite", "--out", model] + scene)
        images = int(re.search(r"(\d+) images", fit).group(1))
        prediction = os.path.join(folder, "prediction.csv")
        run([CLI, "predict", "--model", model, "--kind", "ps", "--p-range", args.p_range, "--s-range",
             args.s_range, "--out", prediction])
        results[name] = {"features": features, "landscape": landscape, "floor": floor, "images": images,
                         "instance": mean_abs(prediction, landscape),
                         "octave": [float(x) for x in octave.groups()], "vi": [float(x) for x in vi.groups()]}

    print("\n%s, %s TF, %dx%d, p-s against the converged reference (p = 100, s = 100)" % (
        args.data, args.tf, args.size, args.size))
    print("| | unlit | lit (light kit) |")
    print("|---|---|---|")
    u, lt = results["unlit"], results["lit"]
    print("| mean rise slope (feature V) | %.2f dB/bit (std %.2f) | %.2f dB/bit (std %.2f) |" % (
        u["features"]["mean_rise_slope_db_per_bit"], u["features"]["rise_slope_std"],
        lt["features"]["mean_rise_slope_db_per_bit"], lt["features"]["rise_slope_std"]))
    print("| octave form on the whole landscape (floor) | %.2f dB | %.2f dB |" % (u["floor"], lt["floor"]))
    print("| octave instance fit (%d / %d images), mean abs over the landscape | %.2f dB | %.2f dB |" % (
        u["images"], lt["images"], u["instance"], lt["instance"]))
    print("| octave c0, m2, k2, k5 (whole-landscape fit) | %s | %s |" % (
        ", ".join("%.3g" % v for v in u["octave"]), ", ".join("%.3g" % v for v in lt["octave"])))
    print("| VI: k3, k4, m3 (dB, sigma = log2 s) | %s | %s |" % (
        ", ".join("%.3g" % v for v in u["vi"]), ", ".join("%.3g" % v for v in lt["vi"])))
    print("\n| s | rise slope unlit / lit (dB/bit) | plateau unlit / lit (dB) | ridge p unlit / lit | "
          + " | ".join("p for %.0f dB unlit / lit" % t for t in TARGETS) + " |")
    print("|---|---|---|---|" + "---|" * len(TARGETS))
    cols = {name: {c["s"]: c for c in r["features"]["columns"]} for name, r in results.items()}

    def fmt(v, spec):
        return "-" if v is None else spec % v

    extra = {t: [] for t in TARGETS}
    for s in sorted(u["landscape"]):
        cu, cl = cols["unlit"].get(s, {}), cols["lit"].get(s, {})
        slope = lambda c: c["rise"]["coefficients"][0] if c.get("rise", {}).get("valid") else None
        needed = []
        for t in TARGETS:
            pu, pl = smallest_p(u["landscape"][s], t), smallest_p(lt["landscape"][s], t)
            needed.append("%s / %s" % (fmt(pu, "%d"), fmt(pl, "%d")))
            if pu is not None and pl is not None:
                extra[t].append(pl - pu)
        print("| %g | %s / %s | %s / %s | %s / %s | %s |" % (
            s, fmt(slope(cu), "%.2f"), fmt(slope(cl), "%.2f"), fmt(cu.get("plateau_db"), "%.1f"),
            fmt(cl.get("plateau_db"), "%.1f"), fmt(cu.get("ridge_p"), "%.1f"), fmt(cl.get("ridge_p"), "%.1f"),
            " | ".join(needed)))
    for t in TARGETS:
        if extra[t]:
            print("lighting costs %+.1f bits on average (range %+d..%+d over %d rates) to reach %.0f dB" % (
                sum(extra[t]) / len(extra[t]), min(extra[t]), max(extra[t]), len(extra[t]), t))
        else:
            print("%.0f dB: reached by neither landscape at a common s" % t)
    if args.figure:
        figure(results, args, args.figure)
        print("wrote %s" % args.figure)


if __name__ == "__main__":
    main()
