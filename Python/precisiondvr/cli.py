"""precision-dvr: the command line of PrecisionDVR (runs under pvpython).

  precision-dvr                       demo: Marschner-Lobb at p = 4..12 against p = 100
  precision-dvr render ...            one image: PNG, float .vti and a JSON record
  precision-dvr compare REF TEST      SNR / RMSE / max error of two .vti images
  precision-dvr data                  the data sets it knows
"""
import argparse
import json
import math
import os
import sys

from . import data as datasets
from . import render as R
from . import transfer_function as TF


class UsageError(ValueError):
    pass


def _precision(text):
    try:
        p = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError("precision %r is not an integer number of bits" % text)
    if not 2 <= p <= 4096:
        raise argparse.ArgumentTypeError("precision p=%d is outside the supported 2..4096 bits" % p)
    return p


def _quant(text):
    try:
        q = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError("quantization %r is not an integer number of bits" % text)
    if q != 0 and not 2 <= q <= 53:
        raise argparse.ArgumentTypeError("quantization q=%d is outside 2..53 bits (0 keeps the data)" % q)
    return q


def _rate(text):
    try:
        s = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError("sampling rate %r is not a number" % text)
    if not (math.isfinite(s) and s > 0):
        raise argparse.ArgumentTypeError("sampling rate s=%s must be a positive number of samples per voxel" % text)
    return s


def _vector3(text):
    try:
        v = [float(x) for x in text.split(",")]
    except ValueError:
        v = []
    if len(v) != 3 or not all(math.isfinite(x) for x in v) or not any(v):
        raise argparse.ArgumentTypeError("camera direction %r must be three numbers x,y,z, not all zero" % text)
    return v


# The mapper's named formats (pdvr::FormatByName) and back-end codes.
FORMATS = ("fp64", "fp32", "tf32", "fp16", "bf16", "fp8-e4m3", "fp8-e5m2")
BACKENDS = {"automatic": 0, "mpfr": 1, "fast": 2}


def _format(text):
    if text not in FORMATS:
        raise argparse.ArgumentTypeError("unknown format %r (known: %s)" % (text, ", ".join(FORMATS)))
    return text


def _size(text):
    try:
        parts = [int(x) for x in text.lower().split("x")]
    except ValueError:
        parts = []
    if len(parts) == 1:
        parts = parts * 2
    if len(parts) != 2 or not all(1 <= x <= 16384 for x in parts):
        raise argparse.ArgumentTypeError("image size %r must be N or WxH with 1..16384 pixels" % text)
    return parts


def add_render_options(p):
    p.add_argument("--data", default="marschner-lobb",
                   help="catalogue name (see 'precision-dvr data') or a .vti/.mhd/.vtk/.slc file")
    p.add_argument("--tf", default="transparent",
                   help="transfer function: preset (%s) or a ParaView colour-map JSON file"
                        % ", ".join(sorted(TF.PRESETS)))
    p.add_argument("--rgb", action="store_true", help="colour (RGB) instead of the paper's greyscale")
    p.add_argument("--p", type=_precision, default=24, help="pipeline precision in bits (default 24)")
    for stage in ("position", "interpolation", "classification", "correction", "compositing"):
        p.add_argument("--%s-p" % stage, type=_precision, default=None,
                       help="override the precision of the %s stage" % stage)
    p.add_argument("--format", type=_format, default=None,
                   help="named hardware format for every stage (%s); replaces --p/--emin/--emax/"
                        "--subnormals" % ", ".join(FORMATS))
    for stage in ("position", "interpolation", "classification", "correction", "compositing"):
        p.add_argument("--%s-format" % stage, type=_format, default=None,
                       help="named format of the %s stage (overrides --%s-p)" % (stage, stage))
    p.add_argument("--backend", choices=("automatic", "mpfr", "fast"), default="automatic",
                   help="arithmetic back-end (default automatic: exact fast kernels where every stage has "
                        "one, else MPFR; all give the same bits)")
    p.add_argument("--no-skipping", action="store_true",
                   help="turn off empty-space skipping (the image is the same; for timing)")
    p.add_argument("--q", type=_quant, default=0, help="input quantization in bits (0: the data as is)")
    p.add_argument("--s", type=_rate, default=2.0, help="samples per voxel (default 2)")
    p.add_argument("--emin", type=int, default=-1000, help="minimum exponent, MPFR convention (default -1000)")
    p.add_argument("--emax", type=int, default=1000, help="maximum exponent, MPFR convention (default 1000)")
    p.add_argument("--subnormals", action="store_true", help="gradual underflow (mpfr_subnormalize)")
    p.add_argument("--camera", type=_vector3, default=[1.0, 1.0, 2.0], help="view direction x,y,z (default 1,1,2)")
    p.add_argument("--parallel", action="store_true", help="orthographic instead of perspective projection")
    p.add_argument("--size", type=_size, default=[250, 250], help="image size N or WxH (default 250)")
    p.add_argument("--threads", type=int, default=0, help="worker threads (0: all cores)")


def mapper_settings(args, precision=None):
    """The mapper's Set<Name> values. An explicit precision (references, sweeps)
    replaces any named format."""
    s = {"Precision": precision if precision is not None else args.p,
         "Quantization": args.q, "SamplesPerVoxel": args.s,
         "ExponentMin": args.emin, "ExponentMax": args.emax,
         "Subnormals": bool(args.subnormals), "NumberOfThreads": args.threads,
         "Backend": BACKENDS[getattr(args, "backend", "automatic")],
         "EmptySpaceSkipping": not getattr(args, "no_skipping", False)}
    if getattr(args, "format", None) and precision is None:
        s["Format"] = args.format
    for stage in ("position", "interpolation", "classification", "correction", "compositing"):
        v = getattr(args, "%s_p" % stage)
        if v is not None:
            s[stage.capitalize() + "Precision"] = v
        f = getattr(args, "%s_format" % stage, None)
        if f and precision is None:
            s[stage.capitalize() + "Format"] = f
    return s


def prepare_scene(args):
    image = datasets.load(args.data)
    rng = image.GetPointData().GetScalars().GetRange(0)
    preset = TF.load(args.tf)
    opacity, colour = TF.build(preset, rng, grey=not args.rgb, source=args.tf)
    camera = R.default_camera(image, args.camera)
    if args.parallel:
        camera.ParallelProjectionOn()
        b = image.GetBounds()
        camera.SetParallelScale(0.5 * math.sqrt((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2))
    return image, opacity, colour, camera


def scene_record(args):
    return {"data": args.data, "tf": args.tf, "rgb": bool(args.rgb), "camera_direction": args.camera,
            "parallel": bool(args.parallel), "size": args.size}


def cmd_render(args):
    out = args.out
    if not out:
        raise UsageError("--out PREFIX is required: the image goes to PREFIX.png, PREFIX.vti, PREFIX.json")
    for ext in (".png", ".vti", ".json"):
        if os.path.exists(out + ext) and not args.overwrite:
            raise UsageError("%s exists: pass --overwrite to replace it (earlier results are kept otherwise)"
                             % (out + ext))
    image, opacity, colour, camera = prepare_scene(args)
    settings = mapper_settings(args)
    result, seconds, samples = R.render(image, opacity, colour, camera, args.size, settings)
    record = {"command": "render", "scene": scene_record(args), "mapper": settings,
              "render_seconds": seconds, "samples": samples, "code_version": R.code_version(),
              "created": R.now(), "outputs": [out + ".png", out + ".vti", out + ".json"]}
    fid = None
    if args.reference_p:
        ref, _, _ = R.render(image, opacity, colour, camera, args.size,
                             mapper_settings(args, precision=args.reference_p))
        fid = R.fidelity(ref, result)
        record["fidelity_vs_p%d" % args.reference_p] = R.json_safe(fid)
    R.write_vti(result, out + ".vti")
    R.write_png(result, out + ".png")
    R.write_json(R.json_safe(record), out + ".json")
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


def contact_sheet(tiles, path, title):
    """tiles: list of (rgb8 array, caption). Written with matplotlib (Agg)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    n = len(tiles)
    cols = min(n, 5)
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(2.6 * cols, 2.9 * rows + 0.4), squeeze=False)
    for ax in axes.flat:
        ax.axis("off")
    for ax, (rgb, caption) in zip(axes.flat, tiles):
        ax.imshow(rgb[::-1], interpolation="nearest")  # VTK rows start at the bottom
        ax.set_title(caption, fontsize=9, y=-0.16)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()

    def write(tmp):
        fig.savefig(tmp, dpi=100, format="png")
    R._atomic(path, write)
    plt.close(fig)


def contact_sweep(args, configs, name, what):
    """Renders each (label, file stem, mapper settings) of configs against the
    --reference-p image; writes the float images, NAME.png (a contact sheet
    with each SNR) and NAME.json into --out."""
    os.makedirs(args.out, exist_ok=True)
    image, opacity, colour, camera = prepare_scene(args)
    ref_settings = mapper_settings(args, precision=args.reference_p)
    print("%s: %s, %s TF, s=%g, %dx%d; reference p=%d" % (name, args.data, args.tf, args.s, args.size[0],
                                                         args.size[1], args.reference_p))
    ref, ref_seconds, _ = R.render(image, opacity, colour, camera, args.size, ref_settings)
    R.write_vti(ref, os.path.join(args.out, "reference_p%d.vti" % args.reference_p))
    tiles, rows = [], []
    for label, stem, settings, key in configs:
        img, seconds, samples = R.render(image, opacity, colour, camera, args.size, settings)
        f = R.fidelity(ref, img)
        R.write_vti(img, os.path.join(args.out, stem + ".vti"))
        tiles.append((R.display_rgb8(img), "%s: SNR %s" % (label, R.format_snr(f["snr_db"]))))
        rows.append({**key, "render_seconds": seconds, "samples": samples, **R.json_safe(f)})
        print("  %-10s SNR %-22s RMSE %.3e  max %.3e  (%.2f s)" % (label, R.format_snr(f["snr_db"]), f["rmse"],
                                                                 f["max_abs_error"], seconds))
    tiles.append((R.display_rgb8(ref), "reference p = %d" % args.reference_p))
    sheet = os.path.join(args.out, name + ".png")
    contact_sheet(tiles, sheet, "%s: %s, SNR against p = %d (MPFR)" % (args.data, what, args.reference_p))
    record = {"command": name, "scene": scene_record(args), "reference_p": args.reference_p,
              "reference_seconds": ref_seconds, "rows": rows, "code_version": R.code_version(),
              "created": R.now()}
    R.write_json(R.json_safe(record), os.path.join(args.out, name + ".json"))
    print("wrote %s and %s.json" % (sheet, name))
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


def parser():
    top = argparse.ArgumentParser(prog="precision-dvr", description=__doc__,
                                  formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = top.add_subparsers(dest="command")
    r = sub.add_parser("render", help="render one image")
    add_render_options(r)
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
    return top


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    top = parser()
    args = top.parse_args(argv if argv else ["demo"])
    if getattr(args, "func", None) is None:
        args = top.parse_args(["demo"] + argv)
    try:
        return args.func(args)
    except (UsageError, datasets.DataError, TF.TransferFunctionError, R.RenderError) as e:
        print("precision-dvr: error: %s" % e, file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
