"""precision-dvr audit: a real renderer (VTK's GPU or fixed-point ray caster)
against the exact converged reference, the simulation of its pipeline
profile, the error attributed to its stages and what would improve it
(docs/audit.md). The engine is vtkPrecisionAudit (precisiondvr.audit), the
one the advisor dock runs."""
import argparse
import math
import os

from .. import audit as A
from .. import data as datasets
from .. import render as R
from .arguments import UsageError, _point3, _rate, _size, _vector3, add_scene_options, scene_options
from .scene import tf_json


DEFAULT_DIRECTION = [1.0, 1.0, 2.0]
# vtkVolumeProperty's ambient, diffuse, specular and specular power.
VTK_MATERIAL = (0.1, 0.7, 0.2, 10.0)


def _unit_distance(text):
    try:
        v = float(text)
    except ValueError:
        v = float("nan")
    if not (math.isfinite(v) and v > 0):
        raise UsageError("--unit-distance %r must be a positive number of world units" % text)
    return v


def _positive(what):
    def parse(text):
        try:
            v = float(text)
        except ValueError:
            v = float("nan")
        if not (math.isfinite(v) and v > 0):
            raise argparse.ArgumentTypeError("%s %r must be a positive number" % (what, text))
        return v
    return parse


CAMERA_OPTIONS = ("camera_position", "focal_point", "view_up", "view_angle")


def explicit_camera(args):
    """The camera of --camera-position, --focal-point, --view-up and
    --view-angle (a ParaView view's, as its properties give it), or None when
    none is given; all four or none."""
    given = [getattr(args, k) is not None for k in CAMERA_OPTIONS]
    if not any(given):
        return None
    if not all(given):
        missing = ", ".join("--" + k.replace("_", "-") for k, g in zip(CAMERA_OPTIONS, given) if not g)
        raise UsageError("an explicit camera needs --camera-position, --focal-point, --view-up and --view-angle "
                         "together (missing: %s); or give none and --camera x,y,z for a view direction" % missing)
    if args.camera is not None:
        raise UsageError("--camera (a view direction) and an explicit camera (--camera-position ...) exclude "
                         "each other")
    position, focal, up = args.camera_position, args.focal_point, args.view_up
    direction = [focal[k] - position[k] for k in range(3)]
    length = math.sqrt(sum(d * d for d in direction))
    if length == 0:
        raise UsageError("--camera-position and --focal-point are the same point")
    up_length = math.sqrt(sum(u * u for u in up))
    if up_length == 0:
        raise UsageError("--view-up must not be zero")
    cos = abs(sum(d * u for d, u in zip(direction, up))) / (length * up_length)
    if cos > 0.999999:
        raise UsageError("--view-up is parallel to the view direction (from --camera-position to --focal-point)")
    if not 0 < args.view_angle < 180:
        raise UsageError("--view-angle %g must be between 0 and 180 degrees" % args.view_angle)
    from vtkmodules.vtkRenderingCore import vtkCamera
    cam = vtkCamera()
    # In ParaView's order (vtkSMCameraProxy): position, focal point, view up,
    # angle; no orthogonalization, so the camera is the view's, bit for bit.
    cam.SetPosition(*position)
    cam.SetFocalPoint(*focal)
    cam.SetViewUp(*up)
    cam.SetViewAngle(args.view_angle)
    return cam


def cmd_audit(args):
    if os.path.exists(os.path.join(args.out, "audit.json")) and not args.overwrite:
        raise UsageError("%s/audit.json exists: pass --overwrite to replace it (earlier results are kept "
                         "otherwise)" % args.out)
    A.check_renderer(args.renderer)  # a bad name fails before any rendering
    image = datasets.load(args.data)
    tf_text, normalized = tf_json(args)
    camera = explicit_camera(args)
    record = {"data": args.data, "tf": args.tf, "tf_normalized": bool(args.tf_normalized), "size": args.size}
    if camera is None:
        direction = args.camera if args.camera is not None else DEFAULT_DIRECTION
        camera = R.default_camera(image, direction)
        record["camera_direction"] = direction
    else:
        record.update({k: getattr(args, k) for k in CAMERA_OPTIONS})
    unit = _unit_distance(args.unit_distance) if args.unit_distance else A.paraview_unit_distance(image)
    if args.sample_distance is not None:
        # World units, as a renderer's SampleDistance (the engine counts s
        # per smallest spacing from it).
        record["sample_distance"] = args.sample_distance
    record["unit_distance"] = unit
    if args.source:
        record["source"] = args.source
    record["jitter"] = bool(args.jitter)
    scene = scene_options(args)  # the one declaration of the scene's options (render's)
    if scene["interpolation"] != "linear" or scene["crop"] or scene["clip"]:
        raise UsageError("the audit renders trilinear samples of the whole volume, as yet: no --interpolation "
                         "nearest, --crop or --clip")
    material = [scene[k] for k in ("ambient", "diffuse", "specular", "specular_power")]
    material = [d if v is None else v for v, d in zip(material, VTK_MATERIAL)]
    if args.shade:
        record.update({"shade": True, "light_kit": bool(args.light_kit), "ambient": material[0],
                       "diffuse": material[1], "specular": material[2], "specular_power": material[3]})
    if scene["blend"] != "composite":
        record.update({"blend": scene["blend"], "iso_values": scene["iso_values"]})
    result = A.run(image, tf_text, normalized, camera, args.size, args.renderer, args.out, record,
                   s=args.s, sample_distance=args.sample_distance, unit_distance=unit, jitter=args.jitter,
                   shade=args.shade, light_kit=args.light_kit, material=material,
                   blend_mode=R.BLEND_MODES[scene["blend"]], iso_values=scene["iso_values"])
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
                   help="vtk-gpu (VTK's OpenGL GPU ray caster), vtk-fixed-point (its CPU fixed-point one) or "
                        "paraview-icet-N (N ranks of ParaView's stock Volume composited by IceT, through "
                        "mpiexec pvbatch; the sample distance is then ParaView's)")
    a.add_argument("--data", default="marschner-lobb", help="catalogue name or a volume file")
    a.add_argument("--tf", default="transparent", help="transfer function: preset or ParaView colour-map JSON")
    a.add_argument("--tf-normalized", action="store_true", help="the --tf file's nodes are on [0, 1]")
    a.add_argument("--size", type=_size, default=[200, 200], help="image size N or WxH (default 200)")
    a.add_argument("--camera", type=_vector3, default=None,
                   help="view direction x,y,z (default 1,1,2), the camera fitting the volume into the view")
    a.add_argument("--camera-position", type=_point3, default=None,
                   help="an explicit camera (a ParaView view's): its position x,y,z; needs --focal-point, "
                        "--view-up and --view-angle too")
    a.add_argument("--focal-point", type=_point3, default=None, help="the explicit camera's focal point x,y,z")
    a.add_argument("--view-up", type=_point3, default=None, help="the explicit camera's view up x,y,z")
    a.add_argument("--view-angle", type=_positive("view angle"), default=None,
                   help="the explicit camera's (vertical) view angle in degrees")
    a.add_argument("--s", type=_rate, default=2.0,
                   help="samples per smallest voxel spacing of the real renderer (default 2: ParaView's still "
                        "renders step half the mean spacing)")
    a.add_argument("--sample-distance", type=_positive("sample distance"), default=None,
                   help="the real renderer's sample distance in world units (overrides --s), e.g. the one "
                        "ParaView's Volume representation uses in a still render")
    a.add_argument("--source", default=None,
                   help="where the scene comes from, recorded in audit.json (the advisor dock passes "
                        "'paraview: SOURCE')")
    a.add_argument("--unit-distance", default=None,
                   help="scalar opacity unit distance (default ParaView's: bounds diagonal / cube root of cells)")
    a.add_argument("--jitter", action="store_true",
                   help="ray jitter as ParaView's Volume representation always has it (vtk-gpu only; VTK's "
                        "blue noise, measured from the real renderer, in the simulation)")
    # The scene's options are render's (one declaration): the real renderer,
    # the simulation and the reference take Shade with its lights and
    # material and the blend mode alike; --shade under vtk-gpu adds a
    # shading stage to the attribution.
    add_scene_options(a)
    a.add_argument("--out", required=True, help="output folder")
    a.add_argument("--overwrite", action="store_true", help="replace an earlier audit in --out")
    a.set_defaults(func=cmd_audit)
