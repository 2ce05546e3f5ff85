"""Benchmark of full error landscapes, printed as a table; not a test.

The Marschner-Lobb 40^3 p-s landscape (p 2..40, s 1..20: 780 images,
250x250) and p-q landscape (p 2..40, q 2..24, the float data's resolution;
s = 2), each run cold (an empty render cache) and warm (the same cache),
with the images rendered and the wall time on this machine's cores.

Baselines measured in the same run: the MPFR back-end's time for one image
at p = 24 per s (every s of the p-s sweep, or the fixed s of the p-q sweep),
times the number of precisions: what the same landscape costs when every
point goes through MPFR. The paper's figure (2-3 minutes per 250x250 image
of a 256^3 volume on 2010 hardware) is quoted for scale, not measured.

  scripts/bench_landscape.sh [--kinds ps pq] [--size 250] [--p-max 40] [--s-max 20]
                             [--skip-baseline] [--json FILE]
"""
import argparse
import csv
import json
import os
import shutil
import tempfile
import time

from precisiondvr import cli
from precisiondvr import landscape as L
from precisiondvr import render as R

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--kinds", nargs="+", default=["ps", "pq"], choices=["ps", "pq"])
ap.add_argument("--size", type=int, default=250)
ap.add_argument("--p-max", type=int, default=40)
ap.add_argument("--s-max", type=int, default=20)
ap.add_argument("--q-max", type=int, default=40)
ap.add_argument("--data", default="marschner-lobb")
ap.add_argument("--tf", default="transparent")
ap.add_argument("--skip-baseline", action="store_true")
ap.add_argument("--json")
ap.add_argument("--keep", help="keep the landscapes' outputs in this folder")
args = ap.parse_args()

work = tempfile.mkdtemp(prefix="pdvr-bench-landscape-")
rows = []
try:
    for kind in args.kinds:
        cache = os.path.join(work, "cache-" + kind)
        common = ["landscape", "--kind", kind, "--data", args.data, "--tf", args.tf, "--size", str(args.size),
                  "--p-range", "2:%d" % args.p_max, "--s-range", "1:%d" % args.s_max,
                  "--q-range", "2:%d" % args.q_max, "--cache", cache, "--quiet", "--overwrite"]
        figures = {}
        for phase in ("cold", "warm"):
            out = os.path.join(args.keep or work, "%s-%s" % (kind, phase))
            t0 = time.time()
            rc = cli.main(common + ["--out", out])
            wall = time.time() - t0
            if rc != 0:
                raise SystemExit("landscape %s %s failed" % (kind, phase))
            with open(os.path.join(out, "landscape.json")) as f:
                rec = json.load(f)
            # The points' own render times (the CSV's render_seconds); the rest
            # of the wall time is the references and the bookkeeping.
            with open(os.path.join(out, "landscape.csv")) as f:
                table = list(csv.DictReader(f))
            points_s = sum(float(r["render_seconds"]) for r in table if int(float(r["from_cache"])) == 0)
            figures[phase] = {"wall_s": wall, "images_rendered": rec["images_rendered"],
                              "cache_hits": rec["cache_hits"], "points": rec["points"], "points_s": points_s}
        baseline = None
        if not args.skip_baseline:
            # One MPFR image at p = 24 per s value used, same scene and size.
            image = cli.datasets.load(args.data)
            opacity, colour = cli.TF.build(cli.TF.load(args.tf), image.GetPointData().GetScalars().GetRange(0))
            camera = R.default_camera(image)
            rates = list(range(1, args.s_max + 1)) if kind == "ps" else [2.0]
            per_s = 0.0
            for s in rates:
                _, sec, _ = R.render(image, opacity, colour, camera, [args.size, args.size],
                                     {"Precision": 24, "SamplesPerVoxel": float(s), "Backend": 1})
                per_s += sec
            columns = len(rates) if kind == "ps" else figures["cold"]["points"] // (args.p_max - 1)
            baseline = per_s * (args.p_max - 1) * (1 if kind == "ps" else columns)
        rows.append({"kind": kind, **{"%s_%s" % (ph, k): v for ph in figures for k, v in figures[ph].items()},
                     "mpfr_every_point_s": baseline})
finally:
    shutil.rmtree(work, ignore_errors=True)

print()
for r in rows:
    print("%s cold: %.1f s rendering the points, %.1f s for the references and the rest" % (
        r["kind"], r["cold_points_s"], r["cold_wall_s"] - r["cold_points_s"]))
print()
print("| landscape | points | images rendered (cold) | cold wall | warm wall (renders) | all-MPFR estimate | "
      "cold vs all-MPFR | paper (150 s/image) |")
print("|---|---|---|---|---|---|---|---|")
for r in rows:
    base = r["mpfr_every_point_s"]
    print("| %s | %d | %d | %.1f s | %.1f s (%d) | %s | %s | %.1f days |" % (
        r["kind"], r["cold_points"], r["cold_images_rendered"], r["cold_wall_s"], r["warm_wall_s"],
        r["warm_images_rendered"], ("%.0f s" % base) if base else "-",
        ("%.1fx" % (base / r["cold_wall_s"])) if base else "-", r["cold_points"] * 150.0 / 86400.0))
if args.json:
    with open(args.json, "w") as f:
        json.dump(rows, f, indent=2)
