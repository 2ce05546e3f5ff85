"""The imaging commands: render (one image), compare (two images), data (the
catalogue), demo (a precision sweep) and formats (the named hardware
formats), each as a contact sheet against a high-precision reference."""
import json
import os
import time

from .. import data as datasets
from .. import render as R
from .arguments import (FORMATS, UsageError, _format, _precision, add_profile_options, add_render_options,
                        add_scene_options, plain_scene, scene_options)
from .contact_sheets import contact_sweep
from .scene import mapper_settings, prepare_scene, scene_record, tf_json


def _check_render_outputs(args):
    """Refuses a missing --out, or outputs that exist without --overwrite."""
    out = args.out
    if not out:
        raise UsageError("--out PREFIX is required: the image goes to PREFIX.png, PREFIX.vti, PREFIX.json")
    for ext in (".png", ".vti", ".json"):
        if os.path.exists(out + ext) and not args.overwrite:
            raise UsageError("%s exists: pass --overwrite to replace it (earlier results are kept otherwise)"
                             % (out + ext))


def _render_profile(args, image, camera):
    """One image through a renderer profile (the audit engine's simulation)."""
    from .. import audit as A
    tf_text, normalized = tf_json(args)
    t0 = time.time()
    img, record = A.simulate(image, tf_text, normalized, camera, args.size, args.profile, args.profile_settings,
                             s=args.s, unit_distance=A.paraview_unit_distance(image), shade=args.shade,
                             light_kit=args.light_kit)
    return img, time.time() - t0, record


def cmd_render(args):
    _check_render_outputs(args)
    out = args.out
    if args.profile:
        args.rgb = True  # the real renderers' tables are RGB
    scene = scene_options(args)
    material = any(scene[k] is not None for k in ("ambient", "diffuse", "specular", "specular_power"))
    if args.profile and (material or not plain_scene(dict(scene, shade=False))):
        raise UsageError("--profile renders the plain scene, or with --shade [--light-kit] its lit version in VTK's "
                         "default material, as yet (no --ambient, --diffuse, --specular, --specular-power, --blend, "
                         "--interpolation, --crop or --clip): the renderer profiles do not take them from the "
                         "command line")
    image, opacity, colour, camera = prepare_scene(args)
    settings = mapper_settings(args)
    if args.profile:
        result, seconds, profile = _render_profile(args, image, camera)
        settings, samples = {"profile": profile}, 0
        if args.reference_p:
            raise UsageError("--reference-p compares the idealized pipeline; for a profile use "
                             "`precision-dvr audit`")
    else:
        result, seconds, samples = R.render(image, opacity, colour, camera, args.size, settings, scene=scene)
    record = {"command": "render", "scene": dict(scene_record(args), **scene), "mapper": settings,
              "render_seconds": seconds, "samples": samples, "code_version": R.code_version(),
              "created": R.now(), "outputs": [out + ".png", out + ".vti", out + ".json"]}
    fid = None
    if args.reference_p:
        ref, _, _ = R.render(image, opacity, colour, camera, args.size,
                             mapper_settings(args, precision=args.reference_p), scene=scene)
        fid = R.fidelity(ref, result)
        record["fidelity_vs_p%d" % args.reference_p] = R.json_safe(fid)
    R.write_vti(result, out + ".vti")
    R.write_png(result, out + ".png")
    R.write_json(R.json_safe(record), out + ".json")
    if args.profile:
        msg = "rendered %s as %s (%s) %dx%d in %.2f s" % (args.data, args.profile, settings["profile"]["description"],
                                                         args.size[0], args.size[1], seconds)
    else:
        msg = "rendered %s p=%d q=%d s=%g %dx%d in %.2f s (%d samples)" % (
            args.data, args.p, args.q, args.s, args.size[0], args.size[1], seconds, samples)
    if fid is not None:
        msg += "; SNR vs p=%d: %s" % (args.reference_p, R.format_snr(fid["snr_db"]))
    print(msg)
    print("wrote %s.png, %s.vti, %s.json" % (out, out, out))
    return 0


def read_vti(path):
    from vtkmodules.vtkIOXML import vtkXMLImageDataReader
    if not os.path.isfile(path):
        raise UsageError("image %s does not exist" % path)
    r = vtkXMLImageDataReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    if img.GetNumberOfPoints() == 0 or img.GetPointData().GetScalars() is None:
        raise UsageError("%s is not a readable .vti image with point scalars" % path)
    return img


def cmd_compare(args):
    f = R.fidelity(read_vti(args.reference), read_vti(args.test))
    print(json.dumps(R.json_safe(f), indent=2, sort_keys=True))
    return 0


def cmd_data(args):
    for name, (_, text) in sorted(datasets.CATALOGUE.items()):
        print("%-18s %s" % (name, text))
    print("shared data folder: %s" % datasets.shared_data_dir())
    return 0


def cmd_demo(args):
    configs = [("p = %d" % p, "p%02d" % p, mapper_settings(args, precision=p), {"p": p})
               for p in range(args.p_min, args.p_max + 1)]
    return contact_sweep(args, configs, "demo", "precision p")


def cmd_formats(args):
    configs = []
    for name in args.names:
        settings = mapper_settings(args)
        settings.pop("Precision", None)
        settings["Format"] = name
        configs.append((name, name, settings, {"format": name}))
    return contact_sweep(args, configs, "formats", "hardware formats")


def add_parsers(sub):
    """render, compare, data, demo and formats, in the order --help lists them."""
    r = sub.add_parser("render", help="render one image")
    add_render_options(r)
    add_scene_options(r)
    add_profile_options(r)
    r.add_argument("--out", help="output prefix: PREFIX.png, PREFIX.vti, PREFIX.json")
    r.add_argument("--reference-p", type=_precision, default=None,
                   help="also render at this precision and report the SNR against it")
    r.add_argument("--overwrite", action="store_true", help="replace existing outputs")
    r.set_defaults(func=cmd_render)
    c = sub.add_parser("compare", help="SNR of a test image against a reference (.vti)")
    c.add_argument("reference")
    c.add_argument("test")
    c.set_defaults(func=cmd_compare)
    d = sub.add_parser("data", help="list the known data sets")
    d.set_defaults(func=cmd_data)
    m = sub.add_parser("demo", help="Marschner-Lobb at p = 4..12 against p = 100")
    add_render_options(m)
    m.add_argument("--out", default="precision-dvr-demo", help="output folder (default ./precision-dvr-demo)")
    m.add_argument("--p-min", type=_precision, default=4)
    m.add_argument("--p-max", type=_precision, default=12)
    m.add_argument("--reference-p", type=_precision, default=100)
    m.set_defaults(func=cmd_demo)
    f = sub.add_parser("formats", help="the named hardware formats (fp8 .. fp64) against p = 100")
    add_render_options(f)
    f.add_argument("--out", default="precision-dvr-formats", help="output folder (default ./precision-dvr-formats)")
    f.add_argument("--names", type=_format, nargs="+", default=list(reversed(FORMATS)),
                   help="formats to render (default all: %s)" % ", ".join(reversed(FORMATS)))
    f.add_argument("--reference-p", type=_precision, default=100)
    f.set_defaults(func=cmd_formats)
