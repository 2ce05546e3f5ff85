"""Benchmark of lighting (Shade) against the same scene unlit, printed as a
table; not a test.

For each scene and precision it renders one still frame unlit, lit by the
headlight a renderer makes (VTK's default lighting) and lit by VTK's light
kit (ParaView's default lights: five directional lights), with the same
mapper settings, camera and sampling, and prints the seconds (the best of
--repeat casts after a first that prepares the scene) and the ratio lit /
unlit measured in this run. Issue 27's target: a lit p = 24 still frame with
the light kit costs at most 3x an unlit one.

  scripts/bench_shading.sh [--scenes marschner-lobb-40 head-mr] [--p 24 53] [--formats fp32 fp16]
                           [--size 250] [--s 2] [--tf transparent] [--json FILE]
"""
import argparse
import json
import os

from vtkmodules.vtkRenderingCore import vtkLightKit, vtkRenderer

from precisiondvr import data
from precisiondvr import render as R
from precisiondvr import transfer_function as TF

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--scenes", nargs="+", default=["marschner-lobb-40", "marschner-lobb-128", "head-mr"],
                help="marschner-lobb-N (built in) or a data set name of precision-dvr data")
ap.add_argument("--p", type=int, nargs="*", default=[24, 53])
ap.add_argument("--formats", nargs="*", default=[],
                help="named formats to bench as well (fp32: float lanes, fp16: float lanes rounded to p)")
ap.add_argument("--size", type=int, default=250)
ap.add_argument("--s", type=float, default=2.0)
ap.add_argument("--threads", type=int, default=0, help="0: every core")
ap.add_argument("--tf", default="colour", help="transfer-function preset or JSON file")
ap.add_argument("--repeat", type=int, default=3)
ap.add_argument("--json", help="also write the figures to this JSON file")
args = ap.parse_args()


def load(name):
    if name.startswith("marschner-lobb-"):
        return data.marschner_lobb(int(name.rsplit("-", 1)[1]))
    if not os.path.isdir(data.shared_data_dir()):
        return None
    return data.load(name)


def light_kit(camera):
    ren = vtkRenderer()
    ren.SetActiveCamera(camera)
    vtkLightKit().AddLightsToRenderer(ren)
    ren.UpdateLightsGeometryToFollowCamera()
    return ren.GetLights()


def seconds(image, op, col, cam, settings, shade, lights):
    volume, mapper = R.make_volume(image, op, col, dict(settings, NumberOfThreads=args.threads))
    volume.GetProperty().SetShade(1 if shade else 0)
    volume.GetProperty().SetAmbient(0.2)
    volume.GetProperty().SetDiffuse(0.7)
    volume.GetProperty().SetSpecular(0.3)
    volume.GetProperty().SetSpecularPower(20.0)
    mapper.SetComputeImageLights(lights)
    best = None
    for _ in range(args.repeat + 1):
        mapper.Modified()
        if not mapper.ComputeImage(volume, cam, args.size, args.size):
            raise SystemExit("render failed: %s" % mapper.GetLastError())
        t = mapper.GetLastRenderSeconds()
        best = t if best is None else min(best, t)
    return best, mapper.GetLastSamples()


rows = []
print("%-20s %4s %10s %12s %14s %10s %10s" % ("scene", "p", "unlit s", "headlight s", "light kit s", "head / 1", "kit / 1"))
for name in args.scenes:
    image = load(name)
    if image is None:
        print("%-20s skipped: no shared data folder at %s" % (name, data.shared_data_dir()))
        continue
    op, col = TF.build(TF.load(args.tf), image.GetPointData().GetScalars().GetRange(), grey=False)
    cam = R.default_camera(image)
    kit = light_kit(cam)
    for p in list(args.p) + list(args.formats):
        settings = ({"Format": p, "SamplesPerVoxel": args.s} if isinstance(p, str)
                    else {"Precision": p, "SamplesPerVoxel": args.s})
        unlit, samples = seconds(image, op, col, cam, settings, False, None)
        head, _ = seconds(image, op, col, cam, settings, True, None)
        lit, _ = seconds(image, op, col, cam, settings, True, kit)
        rows.append({"scene": name, "p": p, "unlit": unlit, "headlight": head, "light_kit": lit,
                     "samples": samples})
        print("%-20s %4s %10.3f %12.3f %14.3f %9.2fx %9.2fx" % (name, p, unlit, head, lit, head / unlit, lit / unlit))
if args.json:
    with open(args.json, "w") as f:
        json.dump(rows, f, indent=1)
