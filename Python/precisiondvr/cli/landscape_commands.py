"""The landscape commands: landscape (the SNR error landscape over p x q,
p x s or p x q x s, its features and figures; MPI-aware) and banding (the
same view at several p with normalized difference images, Fig. 4)."""
import os
import time

from .. import data as datasets
from .. import render as R
from .arguments import (BACKENDS, UsageError, _int_range, _precision, _rate, _real_range,
                        add_profile_options, add_render_options, add_scene_options, scene_options)
from .contact_sheets import contact_sweep
from .scene import mapper_settings, scene_record, tf_json


def _prepare_output_folder(out, overwrite):
    # Every rank checks (read-only, the same answer everywhere), so that all
    # fail together instead of some waiting in a collective for ever.
    if os.path.exists(os.path.join(out, "landscape.json")) and not overwrite:
        raise UsageError("%s already holds a landscape: pass --overwrite to replace it (earlier results are "
                         "kept otherwise)" % out)
    try:
        os.makedirs(out, exist_ok=True)
    except OSError as e:
        raise UsageError("cannot create output folder %s: %s" % (out, e.strerror))
    if not os.access(out, os.W_OK):
        raise UsageError("output folder %s is not writable" % out)


def _filter_settings(args, cache):
    """The landscape filter's Set<Name> values: its sweep, and the render
    settings every point starts from (the filter refuses a named format or a
    per-stage setting, since it sweeps one p for every stage)."""
    from .. import landscape as L
    # (It skips empty space whenever it may: skipping changes no bit.)
    values = {k: v for k, v in mapper_settings(args).items()
              if k not in ("Precision", "Quantization", "SamplesPerVoxel", "EmptySpaceSkipping")}
    values.update({"SweepKind": L.KINDS[args.kind], "ReferenceKind": L.REFERENCES[args.reference],
                   "PrecisionRange": args.p_range[:2], "PrecisionStep": args.p_range[2],
                   "QuantizationRange": args.q_range[:2], "QuantizationStep": args.q_range[2],
                   "SamplesPerVoxelRange": args.s_range[:2], "SamplesPerVoxelStep": args.s_range[2],
                   "FixedQuantization": args.q, "FixedSamplesPerVoxel": args.s,
                   "ReferencePrecision": args.reference_p, "ReferenceSamplesPerVoxel": args.reference_s,
                   "ImageSize": args.size, "CameraDirection": args.camera, "ParallelProjection": bool(args.parallel),
                   "Grayscale": not args.rgb, "CacheDirectory": cache})
    return values


def _landscape_title(args, scene=None):
    fixed = ("s = %g" % args.s) if args.kind == "pq" else ("q = %s" % (args.q or "data")) if args.kind == "ps" else ""
    described = R.scene_settings(scene).GetDescription()
    return "%s, %s TF%s, %s landscape%s, reference %s (p = %d%s)" % (
        args.data, args.tf, "" if described == "plain" else ", " + described,
        {"pq": "p-q", "ps": "p-s", "pqs": "p-q-s"}[args.kind], (", " + fixed) if fixed else "",
        args.reference, args.reference_p, (", s = %g" % args.reference_s) if args.reference == "converged" else "")


def _print_features(args, f, features):
    """The fitted features (slopes, plateaus, ridges) and the filter's warnings."""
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


def cmd_landscape(args):
    from .. import landscape as L
    me, ranks = L.rank()
    out = args.out
    scene = scene_options(args)
    _prepare_output_folder(out, args.overwrite)
    image = datasets.load(args.data)
    tf_text, normalized = tf_json(args)
    cache = "" if args.no_cache else (args.cache or L.default_cache_dir())
    settings = _filter_settings(args, cache)
    f = L.make_filter(image, tf_text, normalized, settings, scene=scene)
    t0 = time.time()
    L.run(f, progress=not args.quiet)
    seconds = time.time() - t0
    if me != 0:
        return 0
    landscape = f.GetLandscape()
    n = landscape.GetNumberOfPoints()
    title = _landscape_title(args, scene)
    record = {"command": "landscape", "scene": dict(scene_record(args), **scene), "kind": args.kind, "reference": args.reference,
              "filter": {k: v for k, v in settings.items() if k != "CacheDirectory"}, "cache": cache,
              "points": n, "images_rendered": f.GetLastImagesRendered(), "cache_hits": f.GetLastCacheHits(),
              "wall_seconds": seconds, "mpi_ranks": ranks, "warnings": f.GetLastWarnings(),
              "code_version": R.code_version(), "created": R.now()}
    files, features = L.write_outputs(f, args.kind, title, out, record)
    print("landscape %s: %d points, %d images rendered, %d from the cache, %.1f s on %d rank(s)" % (
        title, n, f.GetLastImagesRendered(), f.GetLastCacheHits(), seconds, ranks))
    _print_features(args, f, features)
    print("wrote %s" % ", ".join([files["vti"], files["csv"], files["features"], files["record"]] + files["figures"]))
    return 0


def cmd_banding(args):
    configs = [("p = %d" % p, "p%02d" % p, mapper_settings(args, precision=p), {"p": p}) for p in args.precisions]
    return contact_sweep(args, configs, "banding", "banding and normalized difference", differences=True)


def add_parsers(sub):
    """landscape and banding, in the order --help lists them."""
    ls = sub.add_parser("landscape", help="SNR error landscape over p x q, p x s or p x q x s, with its features")
    add_render_options(ls)
    add_scene_options(ls)
    add_profile_options(ls)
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
