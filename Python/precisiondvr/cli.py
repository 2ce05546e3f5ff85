"""precision-dvr: the command line of PrecisionDVR (runs under pvpython).

  precision-dvr                       demo: Marschner-Lobb at p = 4..12 against p = 100
  precision-dvr render ...            one image: PNG, float .vti and a JSON record
  precision-dvr compare REF TEST      SNR / RMSE / max error of two .vti images
  precision-dvr data                  the data sets it knows
  precision-dvr landscape ...         SNR error landscape over p x q or p x s, its features and figures
  precision-dvr banding ...           the same view at p = 6..10 with normalized difference images (Fig. 4)
  precision-dvr fit ...               fit an error model (instance, hybrid, or the mean over training landscapes)
  precision-dvr advise ...            which format and s reach a target SNR, and at what cost in time
"""
import argparse
import json
import math
import os
import sys
import time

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


def _int_range(text):
    parts = text.split(":")
    try:
        v = [int(x) for x in parts]
    except ValueError:
        v = []
    if len(v) not in (2, 3) or (len(v) == 3 and v[2] < 1) or v[0] > v[1]:
        raise argparse.ArgumentTypeError("range %r must be FIRST:LAST or FIRST:LAST:STEP with FIRST <= LAST "
                                         "and STEP >= 1" % text)
    return v if len(v) == 3 else v + [1]


def _real_range(text):
    parts = text.split(":")
    try:
        v = [float(x) for x in parts]
    except ValueError:
        v = []
    if len(v) not in (2, 3) or not all(math.isfinite(x) for x in v) or v[0] > v[1] or v[0] <= 0 \
            or (len(v) == 3 and v[2] <= 0):
        raise argparse.ArgumentTypeError("sampling-rate range %r must be FIRST:LAST[:STEP] with 0 < FIRST <= LAST "
                                         "and STEP > 0" % text)
    return v if len(v) == 3 else v + [1.0]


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


def contact_sheet(tiles, path, title, cols=5):
    """tiles: list of (rgb8 array, caption). Written with matplotlib (Agg)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    n = len(tiles)
    cols = min(n, cols)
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


def difference_rgb8(reference, image):
    """|reference - image| over the colour channels, normalized by its maximum
    (black: equal; white: the largest difference in this image)."""
    import numpy as np
    d = np.abs(R.to_numpy(reference)[:, :, :3] - R.to_numpy(image)[:, :, :3]).max(axis=2)
    top = d.max()
    g = (d / top if top > 0 else d) * 255.0 + 0.5
    g = g.astype(np.uint8)
    return np.stack([g, g, g], axis=2), top


def contact_sweep(args, configs, name, what, differences=False):
    """Renders each (label, file stem, mapper settings) of configs against the
    --reference-p image; writes the float images, NAME.png (a contact sheet
    with each SNR; with differences, a second row of normalized difference
    images) and NAME.json into --out."""
    os.makedirs(args.out, exist_ok=True)
    image, opacity, colour, camera = prepare_scene(args)
    ref_settings = mapper_settings(args, precision=args.reference_p)
    print("%s: %s, %s TF, s=%g, %dx%d; reference p=%d" % (name, args.data, args.tf, args.s, args.size[0],
                                                         args.size[1], args.reference_p))
    ref, ref_seconds, _ = R.render(image, opacity, colour, camera, args.size, ref_settings)
    R.write_vti(ref, os.path.join(args.out, "reference_p%d.vti" % args.reference_p))
    tiles, rows, diffs = [], [], []
    for label, stem, settings, key in configs:
        img, seconds, samples = R.render(image, opacity, colour, camera, args.size, settings)
        f = R.fidelity(ref, img)
        if differences:
            rgb, top = difference_rgb8(ref, img)
            diffs.append((rgb, "|ref - %s|, max %.2e" % (label, top)))
        R.write_vti(img, os.path.join(args.out, stem + ".vti"))
        tiles.append((R.display_rgb8(img), "%s: SNR %s" % (label, R.format_snr(f["snr_db"]))))
        rows.append({**key, "render_seconds": seconds, "samples": samples, **R.json_safe(f)})
        print("  %-10s SNR %-22s RMSE %.3e  max %.3e  (%.2f s)" % (label, R.format_snr(f["snr_db"]), f["rmse"],
                                                                 f["max_abs_error"], seconds))
    tiles.append((R.display_rgb8(ref), "reference p = %d" % args.reference_p))
    if differences:
        tiles += diffs
    sheet = os.path.join(args.out, name + ".png")
    contact_sheet(tiles, sheet, "%s: %s, SNR against p = %d (MPFR)" % (args.data, what, args.reference_p),
                  cols=len(configs) + 1 if differences else 5)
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


def _tf_json(args):
    """(JSON text, normalized) of --tf for the landscape filter."""
    preset = TF.load(args.tf)
    normalized = not preset.pop("_absolute", False)  # built-in presets are on [0, 1]
    return json.dumps(preset), normalized


def cmd_landscape(args):
    from . import landscape as L
    me, ranks = L.rank()
    out = args.out
    # Every rank checks (read-only, the same answer everywhere), so that all
    # fail together instead of some waiting in a collective for ever.
    if os.path.exists(os.path.join(out, "landscape.json")) and not args.overwrite:
        raise UsageError("%s already holds a landscape: pass --overwrite to replace it (earlier results are "
                         "kept otherwise)" % out)
    try:
        os.makedirs(out, exist_ok=True)
    except OSError as e:
        raise UsageError("cannot create output folder %s: %s" % (out, e.strerror))
    if not os.access(out, os.W_OK):
        raise UsageError("output folder %s is not writable" % out)
    image = datasets.load(args.data)
    tf_json, normalized = _tf_json(args)
    cache = "" if args.no_cache else (args.cache or L.default_cache_dir())
    settings = {"SweepKind": L.KINDS[args.kind], "ReferenceKind": L.REFERENCES[args.reference],
                "PrecisionRange": args.p_range[:2], "PrecisionStep": args.p_range[2],
                "QuantizationRange": args.q_range[:2], "QuantizationStep": args.q_range[2],
                "SamplesPerVoxelRange": args.s_range[:2], "SamplesPerVoxelStep": args.s_range[2],
                "FixedQuantization": args.q, "FixedSamplesPerVoxel": args.s,
                "ReferencePrecision": args.reference_p, "ReferenceSamplesPerVoxel": args.reference_s,
                "ImageSize": args.size, "CameraDirection": args.camera, "ParallelProjection": bool(args.parallel),
                "Greyscale": not args.rgb, "ExponentMin": args.emin, "ExponentMax": args.emax,
                "Subnormals": bool(args.subnormals), "Backend": BACKENDS[args.backend],
                "NumberOfThreads": args.threads, "CacheDirectory": cache}
    f = L.make_filter(image, tf_json, normalized, settings)
    t0 = time.time()
    L.run(f, progress=not args.quiet)
    seconds = time.time() - t0
    if me != 0:
        return 0
    landscape = f.GetLandscape()
    n = landscape.GetNumberOfPoints()
    fixed = ("s = %g" % args.s) if args.kind == "pq" else ("q = %s" % (args.q or "data")) if args.kind == "ps" else ""
    title = "%s, %s TF, %s landscape%s, reference %s (p = %d%s)" % (
        args.data, args.tf, {"pq": "p-q", "ps": "p-s", "pqs": "p-q-s"}[args.kind], (", " + fixed) if fixed else "",
        args.reference, args.reference_p, (", s = %g" % args.reference_s) if args.reference == "converged" else "")
    record = {"command": "landscape", "scene": scene_record(args), "kind": args.kind, "reference": args.reference,
              "filter": {k: v for k, v in settings.items() if k != "CacheDirectory"}, "cache": cache,
              "points": n, "images_rendered": f.GetLastImagesRendered(), "cache_hits": f.GetLastCacheHits(),
              "wall_seconds": seconds, "mpi_ranks": ranks, "warnings": f.GetLastWarnings(),
              "code_version": R.code_version(), "created": R.now()}
    files, features = L.write_outputs(f, args.kind, title, out, record)
    print("landscape %s: %d points, %d images rendered, %d from the cache, %.1f s on %d rank(s)" % (
        title, n, f.GetLastImagesRendered(), f.GetLastCacheHits(), seconds, ranks))
    slope = features.get("mean_rise_slope_db_per_bit")
    if isinstance(slope, (int, float)):
        print("  feature %s slope: %.2f dB/bit (std %.2f)" % ("II" if args.kind == "pq" else "V", slope,
                                                              features.get("rise_slope_std") or 0.0))
    for key, label in (("III", "III: plateau = %.3f q %+.2f dB"), ("ridge_I", "ridge I: p = %.3f q %+.2f"),
                       ("VI", "VI: plateau = %.4f s^2 %+.3f s %+.2f dB"),
                       ("ridge_IV", "ridge IV: p = %.4f s^2 %+.3f s %+.2f")):
        fit = features.get(key)
        if fit and fit.get("valid"):
            print("  " + label % tuple(fit["coefficients"]) + " (rms %.2f dB)" % fit["residual_db"])
    for w in filter(None, f.GetLastWarnings().split("\n")):
        print("  warning: " + w)
    print("wrote %s" % ", ".join([files["vti"], files["csv"], files["features"], files["record"]] + files["figures"]))
    return 0


def cmd_banding(args):
    configs = [("p = %d" % p, "p%02d" % p, mapper_settings(args, precision=p), {"p": p}) for p in args.precisions]
    return contact_sweep(args, configs, "banding", "banding and normalized difference", differences=True)


def _landscape_settings(args, cache):
    return {"ImageSize": args.size, "CameraDirection": args.camera, "ParallelProjection": bool(args.parallel),
            "Greyscale": not args.rgb, "NumberOfThreads": args.threads, "CacheDirectory": cache,
            "ReferencePrecision": args.reference_p, "ReferenceSamplesPerVoxel": args.reference_s}


def _fitted_model(args):
    """The model --model names, or one fitted now (--fit instance/hybrid) on
    the scene; with its fit record."""
    from . import models as M
    from . import landscape as L
    if getattr(args, "model", None):
        m = M.new_model()
        if not m.Load(args.model):
            raise UsageError(m.GetLastError())
        return m, {"model_file": args.model}
    image = datasets.load(args.data)
    tf_json, normalized = _tf_json(args)
    cache = "" if args.no_cache else (args.cache or L.default_cache_dir())
    m = M.fitting_model(image, tf_json, normalized, _landscape_settings(args, cache), base=args.base)
    hybrid_p = M.FORMAT_P[args.hybrid_format]
    M.fit(m, args.fit, args.landscape, fixed_s=args.s, hybrid_p=hybrid_p)
    m.SetScenario("%s, %s TF, camera %s, %dx%d" % (args.data, args.tf, ",".join("%g" % c for c in args.camera),
                                                  args.size[0], args.size[1]))
    m.SetCodeVersion(R.code_version())
    images = M.fit_images(m)
    return m, {"images": images}


def _model_residual(m, images, kind, fixed_s):
    """rms of model - rendered SNR over the fit's own images (dB)."""
    if not images:
        return None
    d = [(m.PredictPS(p, s) if kind == "ps" else m.PredictPQ(p, q, fixed_s)) - v for p, q, s, v in images
         if math.isfinite(v)]
    return math.sqrt(sum(x * x for x in d) / len(d)) if d else None


def cmd_fit(args):
    from . import models as M
    if os.path.exists(args.out) and not args.overwrite:
        raise UsageError("%s exists: pass --overwrite to replace it" % args.out)
    if args.fit == "mean":
        if not args.training:
            raise UsageError("--fit mean needs --training DIR (landscapes from scripts/reproduce.sh)")
        sets, used = [], []
        for name in sorted(os.listdir(args.training)):
            if not name.endswith("-ps-converged"):
                continue
            stem = name[: -len("-ps-converged")]

            def features(n):
                path = os.path.join(args.training, n, "features.json")
                return json.load(open(path)) if os.path.exists(path) else None
            params = M.parameters_from_features(features(stem + "-pq-same"), features(name))
            if params:
                sets.append(params)
                used.append(stem)
        if not sets:
            raise UsageError("no training landscapes (NAME-ps-converged, NAME-pq-same) in %s" % args.training)
        t3 = M.table3(sets)
        m = M.new_model({k: v["mean"] for k, v in t3.items() if v["mean"] is not None})
        m.SetScenario("mean over %d training scenarios: %s" % (len(used), ", ".join(used)))
        m.SetCodeVersion(R.code_version())
        print("| parameter | ours: mean | std | max | min | scenarios | paper: mean | std | max | min |")
        print("|---|---|---|---|---|---|---|---|---|---|")
        for k in M.PARAMETERS:
            r, pp = t3[k], M.PAPER_TABLE3[k]

            def g(v):
                return "-" if v is None else "%.3g" % v
            print("| %s | %s | %s | %s | %s | %d | %s | %s | %s | %s |" % (k, g(r["mean"]), g(r["std"]), g(r["max"]),
                                                                     g(r["min"]), r["scenarios"], *map(g, pp)))
        record = {"table3": t3, "training": used}
    else:
        m, record = _fitted_model(args)
        record["residual_db"] = _model_residual(m, record.get("images"), args.landscape, args.s)
        print("%s model of %s (%s landscape): %d images; rms at its images %.2f dB" % (
            args.fit, m.GetScenario(), args.landscape, m.GetImagesUsed(), record["residual_db"] or 0.0))
        print("  " + ", ".join("%s = %.4g" % (k, m.GetParameter(k)) for k in M.PARAMETERS))
    if not m.Save(args.out):
        raise UsageError(m.GetLastError())
    side = os.path.splitext(args.out)[0] + ".fit.json"
    R.write_json(R.json_safe(record), side)
    print("wrote %s and %s" % (args.out, side))
    return 0


def cmd_advise(args):
    from . import models as M
    os.makedirs(args.out, exist_ok=True)
    m, record = _fitted_model(args)
    residual = _model_residual(m, record.get("images"), "ps", args.s)
    # The larger of the fit's own rms and the validated error of its kind.
    kind = m.GetKind()
    uncertainty = args.uncertainty if args.uncertainty is not None else max(
        M.VALIDATED_ERROR_DB.get(kind, 10.0), residual or 0.0)
    image = datasets.load(args.data)
    opacity, colour = TF.build(TF.load(args.tf), image.GetPointData().GetScalars().GetRange(0), grey=not args.rgb,
                               source=args.tf)
    camera = R.default_camera(image, args.camera)
    costs = M.measure_costs(image, opacity, colour, camera, args.size, args.formats, args.threads)
    rows, best, smallest = M.advise(m, costs, args.target_snr, args.rates, uncertainty)
    print("advice for %s, %s TF, %dx%d, target %.0f dB (model: %s, uncertainty +-%.1f dB)" % (
        args.data, args.tf, args.size[0], args.size[1], args.target_snr, m.GetKind(), uncertainty))
    print("| format | p | s | predicted SNR (dB) | predicted time (s) | meets target | Pareto |")
    print("|---|---|---|---|---|---|---|")
    for r in sorted(rows, key=lambda r: (r["s"], r["p"])):
        print("| %s%s | %d | %g | %.1f | %.3f | %s | %s |" % (
            r["format"], " (cheapest)" if r["cheapest"] else "", r["p"], r["s"], r["predicted_snr_db"],
            r["predicted_seconds"], "yes" if r["meets_target"] else "no", "yes" if r["pareto"] else ""))
    for name, c in costs.items():
        print("  cost of %s here: %.3f s per frame at s = 1, +%.3f s per unit of s; %.0f ns per sample" % (
            name, c["seconds_at_s1"], c["seconds_per_unit_s"], c["ns_per_sample"] or 0))
    for s in args.rates:
        print("  s = %g: smallest p for %.0f dB: %s; ridge IV (more precision buys nothing) at p = %.1f" % (
            s, args.target_snr, smallest[s], m.RidgeIV(s)))
    if best:
        print("cheapest meeting the target: %s at s = %g, %.1f dB predicted, %.3f s per frame" % (
            best["format"], best["s"], best["predicted_snr_db"], best["predicted_seconds"]))
    else:
        print("no candidate meets %.0f dB (with the uncertainty margin)" % args.target_snr)
    advice = {"command": "advise", "scene": scene_record(args), "target_snr_db": args.target_snr,
              "uncertainty_db": uncertainty, "model": json.loads(m.ToJSON()), "costs": costs, "candidates": rows,
              "cheapest": best, "smallest_p": {str(k): v for k, v in smallest.items()},
              "code_version": R.code_version(), "created": R.now(), **record}
    R.write_json(R.json_safe(advice), os.path.join(args.out, "advice.json"))
    _pareto_plot(rows, args, os.path.join(args.out, "advice.png"))
    print("wrote %s and %s" % (os.path.join(args.out, "advice.json"), os.path.join(args.out, "advice.png")))
    return 0


def _pareto_plot(rows, args, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for name in args.formats:
        rs = [r for r in rows if r["format"] == name]
        ax.plot([r["predicted_seconds"] for r in rs], [r["predicted_snr_db"] for r in rs], "o-", markersize=3,
                linewidth=0.8, label=name)
    front = sorted([r for r in rows if r["pareto"]], key=lambda r: r["predicted_seconds"])
    ax.step([r["predicted_seconds"] for r in front], [r["predicted_snr_db"] for r in front], "k--", where="post",
            linewidth=0.8, label="Pareto front")
    best = [r for r in rows if r["cheapest"]]
    if best:
        ax.plot([best[0]["predicted_seconds"]], [best[0]["predicted_snr_db"]], "r*", markersize=12,
                label="cheapest >= %.0f dB" % args.target_snr)
    ax.axhline(args.target_snr, color="red", linewidth=0.6)
    ax.set_xlabel("predicted time per frame (s, this machine)")
    ax.set_ylabel("predicted SNR (dB)")
    ax.set_title("%s, %s TF: SNR against time (s = %s)" % (args.data, args.tf, ", ".join("%g" % s for s in args.rates)),
                 fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()

    def write(tmp):
        fig.savefig(tmp, dpi=110, format="png")
    R._atomic(path, write)
    plt.close(fig)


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
    ls = sub.add_parser("landscape", help="SNR error landscape over p x q, p x s or p x q x s, with its features")
    add_render_options(ls)
    ls.add_argument("--kind", choices=("pq", "ps", "pqs"), default="ps",
                    help="p-q at fixed --s, p-s at fixed --q (default), or the full p-q-s volume")
    ls.add_argument("--reference", choices=("same", "converged"), default="same",
                    help="same: reference at the point's own s (no truncation, Fig. 1b); converged: at "
                         "--reference-s too (Fig. 1a)")
    ls.add_argument("--p-range", type=_int_range, default=[2, 40, 1], help="FIRST:LAST[:STEP] (default 2:40)")
    ls.add_argument("--q-range", type=_int_range, default=[2, 40, 1],
                    help="FIRST:LAST[:STEP] (default 2:40, capped at the data's resolution)")
    ls.add_argument("--s-range", type=_real_range, default=[1.0, 20.0, 1.0], help="FIRST:LAST[:STEP] (default 1:20)")
    ls.add_argument("--reference-p", type=_precision, default=100)
    ls.add_argument("--reference-s", type=_rate, default=100.0)
    ls.add_argument("--cache", default=None, help="render cache folder (default %s)" % "~/.cache/precisiondvr/renders")
    ls.add_argument("--no-cache", action="store_true", help="render every point (nothing read or written)")
    ls.add_argument("--out", default="precision-dvr-landscape", help="output folder")
    ls.add_argument("--overwrite", action="store_true", help="replace a landscape already in --out")
    ls.add_argument("--quiet", action="store_true", help="no progress lines")
    ls.set_defaults(func=cmd_landscape)
    b = sub.add_parser("banding", help="the same view at several p with normalized difference images (Fig. 4)")
    add_render_options(b)
    b.add_argument("--precisions", type=_precision, nargs="+", default=[6, 7, 8, 9, 10])
    b.add_argument("--reference-p", type=_precision, default=100)
    b.add_argument("--out", default="precision-dvr-banding", help="output folder")
    b.set_defaults(func=cmd_banding)

    def model_options(q, kinds):
        add_render_options(q)
        q.add_argument("--fit", choices=kinds, default="instance", help="instance: a few arbitrary-precision images of this scene; hybrid: "
                       "images at one standard format only (VI), V from the mean model" + ("; mean: Table 3 over --training landscapes"
                       if "mean" in kinds else ""))
        q.add_argument("--landscape", choices=("ps", "pq"), default="ps", help="the landscape the model predicts")
        q.add_argument("--hybrid-format", type=_format, default="fp64",
                       help="the standard format of a hybrid fit (default fp64: at fp32 the reference itself is limited by precision at high s)")
        q.add_argument("--reference-p", type=_precision, default=100)
        q.add_argument("--reference-s", type=_rate, default=100.0)
        q.add_argument("--cache", default=None, help="render cache folder (default ~/.cache/precisiondvr/renders)")
        q.add_argument("--no-cache", action="store_true")
        q.add_argument("--base", default=None,
                       help="a model file (e.g. the mean model from --fit mean) the fit starts from and keeps where "
                            "it fits nothing: the hybrid model's V (default: the paper's Table 3)")
    fi = sub.add_parser("fit", help="fit an error model and save it as JSON")
    model_options(fi, ("instance", "hybrid", "mean"))
    fi.add_argument("--training", help="with --fit mean: a folder of training landscapes (scripts/reproduce.sh)")
    fi.add_argument("--out", default="model.json", help="the model file (default model.json)")
    fi.add_argument("--overwrite", action="store_true")
    fi.set_defaults(func=cmd_fit)
    ad = sub.add_parser("advise", help="the cheapest format and s that reach a target SNR")
    model_options(ad, ("instance", "hybrid"))
    ad.add_argument("--model", help="a model file from 'precision-dvr fit' (default: fit one on this scene now)")
    ad.add_argument("--target-snr", type=float, default=40.0)
    ad.add_argument("--uncertainty", type=float, default=None,
                    help="dB subtracted from predictions before comparing with the target (default: the larger of "
                         "the fit's rms and the validated error of its kind, docs/models.md)")
    ad.add_argument("--rates", type=_rate, nargs="+", default=[1.0, 2.0, 4.0, 8.0, 16.0])
    ad.add_argument("--formats", type=_format, nargs="+", default=["bf16", "fp16", "fp32", "fp64"])
    ad.add_argument("--out", default="precision-dvr-advice", help="output folder")
    ad.set_defaults(func=cmd_advise)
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
    finally:
        _finish_mpi()


def _finish_mpi():
    """Under mpiexec pvbatch --symmetric: wait until rank 0 has written its
    files, then finalize MPI (mpiexec counts a rank that exits without it as
    failed and kills the others)."""
    try:
        from vtkmodules.vtkParallelCore import vtkMultiProcessController
    except ImportError:
        return
    c = vtkMultiProcessController.GetGlobalController()
    if c is not None and c.GetNumberOfProcesses() > 1:
        c.Barrier()
        c.Finalize(0)


if __name__ == "__main__":
    sys.exit(main())
