"""The imaging commands: render (one image), compare (two images, or the
scene against its reference), data (the
catalogue), demo (a precision sweep) and formats (the named hardware
formats), each as a contact sheet against a high-precision reference."""
import json
import os
import time

from .. import data as datasets
from .. import render as R
from .arguments import (FORMATS, UsageError, _format, _format_or_preset, _precision, add_profile_options, add_render_options,
                        add_scene_options, plain_scene, render_setting_table, scene_options)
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


def stage_precisions(settings):
    """'position 24 (fp32), interpolation 11 (fp16), ...': what each stage
    computes in (the settings' own description: a named format or preset
    sets p, whatever --p says)."""
    import json
    from precisiondvr_vtk.PrecisionDVRRendering import vtkPrecisionRenderSettings
    holder = vtkPrecisionRenderSettings()
    if not holder.SetSettingsJSON(json.dumps({k: v for k, v in settings.items()
                                               if k in {row[0] for row in render_setting_table()}})):
        return "settings %s" % settings
    return holder.GetEffectivePrecisions()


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
        msg = "rendered %s at %s, q=%d s=%g %dx%d in %.2f s (%d samples)" % (
            args.data, stage_precisions(settings), args.q, args.s, args.size[0], args.size[1], seconds, samples)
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


def _tf_in_data_units(args, data_range):
    """--tf as ParaView colour-map JSON in data units (the comparison's
    form): a built-in preset's [0, 1] nodes scaled to the data's range."""
    from .scene import load_tf
    preset = load_tf(args)
    if not preset.pop("_absolute", False):
        lo, hi = data_range
        for key, stride in (("RGBPoints", 4), ("Points", 4)):
            if key in preset:
                values = [float(v) for v in preset[key]]
                for i in range(0, len(values), stride):
                    values[i] = lo + values[i] * (hi - lo)
                preset[key] = values
    return json.dumps([preset])


def _compare_scene(args):
    """The scene at the settings under test against its reference at
    --reference-p (vtkPrecisionReferenceComparison, the dock's Compare):
    measured and predicted SNR as JSON."""
    from precisiondvr_vtk.PrecisionDVRLandscape import vtkPrecisionReferenceComparison
    scene = scene_options(args)
    image = datasets.load(args.data)
    c = vtkPrecisionReferenceComparison()
    c.SetInputDataObject(0, image)
    c.SetTransferFunctionJSON(_tf_in_data_units(args, image.GetPointData().GetScalars().GetRange(0)))
    c.SetGrayscale(not args.rgb)
    values = {k: v for k, v in mapper_settings(args).items() if k != "EmptySpaceSkipping"}
    values.update({"ImageSize": args.size, "CameraDirection": args.camera, "ParallelProjection": bool(args.parallel),
                   "ReferencePrecision": args.reference_p, "ReferenceSamplesPerVoxel": args.reference_s})
    R.set_values(c, values)
    c.GetSceneSettings().DeepCopy(R.scene_settings(scene))
    c.Update()
    if c.GetLastError():
        raise R.RenderError(c.GetLastError())
    result = {"scene": dict(scene_record(args), **scene), "measured_snr_db": c.GetMeasuredSNR(),
              "predicted_snr_db": c.GetPredictedSNR(), "summary": c.GetLastSummary(),
              "render_seconds": c.GetLastRenderSeconds(), "reference_seconds": c.GetLastReferenceSeconds()}
    print(json.dumps(R.json_safe(result), indent=2, sort_keys=True))
    return 0


def cmd_compare(args):
    if args.reference is None and args.test is None:
        return _compare_scene(args)
    if args.reference is None or args.test is None:
        raise UsageError("compare takes two .vti images (reference and test), or none: then it renders the scene "
                         "(--data, --tf, --p ..., the scene options) against --reference-p")
    if not plain_scene(scene_options(args)):
        raise UsageError("two .vti images are compared as they are: the scene options (--shade, --blend, "
                         "--interpolation, --crop, --clip) describe a render; give them without the images")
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
    c = sub.add_parser("compare", help="SNR of a test image against a reference (.vti), or of the scene at the "
                                       "settings under test against its reference")
    c.add_argument("reference", nargs="?", help="the reference .vti (with test; none: render the scene)")
    c.add_argument("test", nargs="?", help="the test .vti")
    add_render_options(c)
    add_scene_options(c)
    c.add_argument("--reference-p", type=_precision, default=100,
                   help="without images: the reference's precision (default 100)")
    c.add_argument("--reference-s", type=float, default=0.0,
                   help="without images: the reference's samples per voxel (default 0: the same s)")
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
    f.add_argument("--names", type=_format_or_preset, nargs="+", default=list(reversed(FORMATS)),
                   help="formats (or pipeline presets, e.g. fp16-fp32-addressing) to render "
                        "(default all formats: %s)" % ", ".join(reversed(FORMATS)))
    f.add_argument("--reference-p", type=_precision, default=100)
    f.set_defaults(func=cmd_formats)
