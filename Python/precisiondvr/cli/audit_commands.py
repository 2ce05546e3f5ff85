"""precision-dvr audit: a real renderer (VTK's GPU or fixed-point ray caster)
against the exact converged reference, the simulation of its pipeline
profile, the error attributed to its stages and what would improve it
(docs/audit.md)."""
import math
import os

from .. import audit as A
from .. import data as datasets
from .. import render as R
from .. import transfer_function as TF
from .arguments import UsageError, _rate, _size, _vector3


def _unit_distance(text):
    try:
        v = float(text)
    except ValueError:
        v = float("nan")
    if not (math.isfinite(v) and v > 0):
        raise UsageError("--unit-distance %r must be a positive number of world units" % text)
    return v


def cmd_audit(args):
    if os.path.exists(os.path.join(args.out, "audit.json")) and not args.overwrite:
        raise UsageError("%s/audit.json exists: pass --overwrite to replace it (earlier results are kept "
                         "otherwise)" % args.out)
    A.family_of(args.renderer)  # a bad name fails before any rendering
    image = datasets.load(args.data)
    rng = image.GetPointData().GetScalars().GetRange(0)
    preset = TF.load(args.tf)
    if args.tf_normalized:
        preset.pop("_absolute", None)
    opacity, colour = TF.build(preset, rng, grey=False, source=args.tf)
    camera = R.default_camera(image, args.camera)
    unit = _unit_distance(args.unit_distance) if args.unit_distance else A.paraview_unit_distance(image)
    scene = A.Scene(image, opacity, colour, camera, args.size, args.s, unit)
    record = {"data": args.data, "tf": args.tf, "tf_normalized": bool(args.tf_normalized),
              "camera_direction": args.camera, "size": args.size}
    result = A.run(scene, args.renderer, args.out, record)
    print("attribution (each stage made exact in turn; alone in brackets):")
    for step in result["attribution"]:
        print("  %-22s %+7.2f dB -> %7.2f dB  (%+.2f dB)" % (step["stage"], step["gain_db"], step["snr_db"],
                                                         step["gain_alone_db"]))
    print("recommendations (simulated gain; real where the renderer can do it):")
    for rec in result["recommendations"]:
        real = " (real %+.2f dB)" % rec["real_gain_db"] if "real_gain_db" in rec else ""
        print("  %-45s %+7.2f dB%s" % (rec["change"] + ":", rec["predicted_gain_db"], real))
    print("wrote %s/audit.json, real/reference/simulated .vti and .png, error maps" % args.out)
    return 0


def add_parsers(sub):
    a = sub.add_parser("audit", help="a real renderer against the exact reference and its simulated profile")
    a.add_argument("--renderer", required=True,
                   help="vtk-gpu (VTK's OpenGL GPU ray caster) or vtk-fixed-point (its CPU fixed-point one)")
    a.add_argument("--data", default="marschner-lobb", help="catalogue name or a volume file")
    a.add_argument("--tf", default="transparent", help="transfer function: preset or ParaView colour-map JSON")
    a.add_argument("--tf-normalized", action="store_true", help="the --tf file's nodes are on [0, 1]")
    a.add_argument("--size", type=_size, default=[200, 200], help="image size N or WxH (default 200)")
    a.add_argument("--camera", type=_vector3, default=[1.0, 1.0, 2.0], help="view direction x,y,z (default 1,1,2)")
    a.add_argument("--s", type=_rate, default=2.0,
                   help="samples per smallest voxel spacing of the real renderer (default 2: ParaView's still "
                        "renders step half the mean spacing)")
    a.add_argument("--unit-distance", default=None,
                   help="scalar opacity unit distance (default ParaView's: bounds diagonal / cube root of cells)")
    a.add_argument("--out", required=True, help="output folder")
    a.add_argument("--overwrite", action="store_true", help="replace an earlier audit in --out")
    a.set_defaults(func=cmd_audit)
