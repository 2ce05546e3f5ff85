"""Benchmark of the arithmetic back-ends, printed as a table; not a test.

Times are the best of --repeat casts with one mapper, as when the camera
moves: the first cast's preparation (voxels rounded into the format, empty-
space blocks) is reused by the later ones, for MPFR and fast alike; the
"prepare s" column is that first preparation.

For each scene (Marschner-Lobb at 40^3 and at 256^3 by default; s = 2,
250x250 pixels, the paper's timing configuration) and each precision p it
renders the same image with the MPFR back-end, with the exact fast back-end
(vectorized, and one ray per instruction; checking that all are
bit-identical), with our renderer's native-double
kernel (fp64), and with VTK's vtkFixedPointVolumeRayCastMapper on the same
scene and sampling; all in this run, on this machine's cores. Ratios are
against figures measured in the same run. Peak memory is the process's
maximum resident set size after each scene.

  scripts/bench.sh [--resolutions 40 256] [--p 8 11 24 40 53] [--size 250] [--s 2]
                   [--skip-mpfr-above N] [--json FILE]
"""
import argparse
import json
import resource
import time

from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkRenderer, vtkVolume, vtkVolumeProperty
from vtkmodules.vtkRenderingVolume import vtkFixedPointVolumeRayCastMapper
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401

from precisiondvr import data
from precisiondvr import render as R
from precisiondvr import transfer_function as TF

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--resolutions", type=int, nargs="+", default=[40, 256],
                help="Marschner-Lobb lattice points per axis, one scene each")
ap.add_argument("--p", type=int, nargs="+", default=[8, 11, 24, 40, 53])
ap.add_argument("--size", type=int, default=250)
ap.add_argument("--s", type=float, default=2.0)
ap.add_argument("--threads", type=int, default=0, help="0: every core")
ap.add_argument("--tf", default="transparent", help="transfer-function preset or JSON file")
ap.add_argument("--repeat", type=int, default=2,
                help="renders per configuration; the fastest counts (the same for every renderer)")
ap.add_argument("--json", help="also write the figures to this JSON file")
args = ap.parse_args()


def peak_mib():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def ours(image, op, col, cam, settings):
    volume, mapper = R.make_volume(image, op, col, dict(settings, NumberOfThreads=args.threads))
    best = None
    prepare = None
    for _ in range(args.repeat):
        mapper.Modified()  # cast again (the preparation of the first render is reused)
        if not mapper.ComputeImage(volume, cam, args.size, args.size):
            raise SystemExit("render failed: %s" % mapper.GetLastError())
        best = mapper.GetLastRenderSeconds() if best is None else min(best, mapper.GetLastRenderSeconds())
        if prepare is None:
            prepare = mapper.GetLastPrepareSeconds()
    out = R.to_numpy(mapper.GetOutputImage()).copy()
    return {"seconds": best, "prepare": prepare, "samples": mapper.GetLastSamples(),
            "skipped": mapper.GetLastSamplesSkipped(), "fallbacks": mapper.GetLastFallbacks(),
            "backend": mapper.GetLastBackend(), "kernel": mapper.GetLastKernel(4), "lanes": mapper.GetLastLanes(),
            "image": out}


def fixed_point(image, op, col, cam):
    voxel = min(abs(x) for x in image.GetSpacing())
    fp = vtkFixedPointVolumeRayCastMapper()
    fp.SetInputData(image)
    fp.SetSampleDistance(voxel / args.s)
    fp.SetInteractiveSampleDistance(voxel / args.s)
    fp.AutoAdjustSampleDistancesOff()
    fp.SetImageSampleDistance(1.0)
    if args.threads:
        fp.SetNumberOfThreads(args.threads)
    vol = vtkVolume()
    vol.SetMapper(fp)
    prop = vtkVolumeProperty()
    prop.SetScalarOpacity(op)
    prop.SetColor(col)
    prop.SetInterpolationTypeToLinear()
    vol.SetProperty(prop)
    ren = vtkRenderer()
    ren.AddVolume(vol)
    ren.SetActiveCamera(cam)
    win = vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetSize(args.size, args.size)
    win.AddRenderer(ren)
    win.Render()  # warm-up: builds the fixed-point tables
    best = None
    for _ in range(max(args.repeat, 1)):
        vol.Modified()
        t0 = time.perf_counter()
        win.Render()
        dt = time.perf_counter() - t0
        best = dt if best is None else min(best, dt)
    win.Finalize()
    return best


results = []
for res in args.resolutions:
    image = data.marschner_lobb(res)
    op, col = TF.build(TF.load(args.tf), image.GetPointData().GetScalars().GetRange(0))
    cam = R.default_camera(image)
    fixed = fixed_point(image, op, col, cam)
    native = ours(image, op, col, cam, {"Format": "fp64", "SamplesPerVoxel": args.s, "Backend": 2})
    print()
    print("scene: Marschner-Lobb %d^3, s=%g, %dx%d pixels, tf %s, %s threads, best of %d" % (
        res, args.s, args.size, args.size, args.tf, args.threads or "all", args.repeat))
    print("vtkFixedPointVolumeRayCastMapper: %.3f s;  ours native double (fp64): %.3f s "
          "(%d samples, %d skipped)" % (fixed, native["seconds"], native["samples"], native["skipped"]))
    print("%4s  %-18s %-25s %8s %8s %8s %9s %11s %12s %9s %9s %9s %9s" % (
        "p", "fast kernel", "lanes", "MPFR s", "scalar s", "fast s", "MPFR/fast", "scalar/fast",
        "fast/fixedpt", "ns/sample", "fallbacks", "identical", "prepare s"))
    for p in args.p:
        base = {"Precision": p, "SamplesPerVoxel": args.s}
        fast = ours(image, op, col, cam, dict(base, Backend=0))
        # The same fast kernels one ray per instruction (the vector integrator off).
        scalar = ours(image, op, col, cam, dict(base, Backend=0, Vectorized=0))
        mp = ours(image, op, col, cam, dict(base, Backend=1))
        same = bool((fast["image"].view("u8") == mp["image"].view("u8")).all() and
                    (scalar["image"].view("u8") == mp["image"].view("u8")).all())
        row = {"resolution": res, "p": p, "kernel": fast["kernel"], "lanes": fast["lanes"],
               "mpfr_seconds": mp["seconds"], "scalar_fast_seconds": scalar["seconds"],
               "fast_seconds": fast["seconds"], "native_double_seconds": native["seconds"],
               "fixed_point_seconds": fixed, "samples": fast["samples"], "skipped": fast["skipped"],
               "fallbacks": fast["fallbacks"], "identical": same,
               "speedup": mp["seconds"] / fast["seconds"], "vs_fixed_point": fast["seconds"] / fixed}
        results.append(row)
        row["fast_prepare_seconds"] = fast["prepare"]
        print("%4d  %-18s %-25s %8.3f %8.3f %8.3f %8.1fx %10.1fx %11.2fx %9.1f %9d %9s %9.3f" % (
            p, fast["kernel"], fast["lanes"], mp["seconds"], scalar["seconds"], fast["seconds"], row["speedup"],
            scalar["seconds"] / fast["seconds"], row["vs_fixed_point"],
            1e9 * fast["seconds"] / max(fast["samples"], 1), fast["fallbacks"], "yes" if same else "NO",
            fast["prepare"]))
    print("peak resident memory so far: %.0f MiB (volume as doubles: %.0f MiB)" % (
        peak_mib(), res ** 3 * 8 / 2.0 ** 20))

print()
print("targets: fast >= 50x MPFR for p <= 24, >= 20x for 25..53; fast within 3x of the fixed-point mapper")
print("paper (GMP 4.2.4 + MPFR 2.4.0, 2.4 GHz Core 2 Duo): 120-180 s for the 256^3 configuration")
if args.json:
    with open(args.json, "w") as f:
        json.dump({"rows": results, "peak_mib": peak_mib(), "size": args.size, "s": args.s}, f, indent=1)
if not all(r["identical"] for r in results):
    raise SystemExit("fast (vector or scalar) and MPFR images differ: a bug")
