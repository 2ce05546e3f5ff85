"""The error-model commands: fit (an instance, hybrid or mean model, saved
as JSON), advise (the cheapest format and s that reach a target SNR, with
its Pareto plot) and predict (a model's SNR over a grid, as CSV)."""
import json
import math
import os

from .. import data as datasets
from .. import render as R
from .. import transfer_function as TF
from .arguments import (UsageError, _format, _precision, _rate, add_render_options, add_scene_options, plain_scene,
                        scene_options)
from .descriptor_commands import fit_descriptors, mean_from_descriptors
from .scene import load_tf, scene_record, tf_json


def _landscape_settings(args, cache):
    return {"ImageSize": args.size, "CameraDirection": args.camera, "ParallelProjection": bool(args.parallel),
            "Grayscale": not args.rgb, "NumberOfThreads": args.threads, "CacheDirectory": cache,
            "ReferencePrecision": args.reference_p, "ReferenceSamplesPerVoxel": args.reference_s}


def _fitted_model(args):
    """The model --model names, the scene's descriptor mean model (--fit
    descriptor on advise: no images), or one fitted now (--fit
    instance/hybrid) on the scene; with its fit record."""
    from .. import descriptors as D
    from .. import models as M
    from .. import landscape as L
    scene = scene_options(args)
    if getattr(args, "model", None):
        return M.load_model(args.model), {"model_file": args.model}
    if args.fit == "descriptor" and not plain_scene(scene):
        raise UsageError("--fit descriptor predicts from the descriptor model, trained on unlit composite "
                         "trilinear scenes without a region: for --shade, --blend, --interpolation, --crop or "
                         "--clip use --fit instance")
    if args.fit == "descriptor":
        return mean_from_descriptors(args, D.default_model_path())
    image = datasets.load(args.data)
    tf_text, normalized = tf_json(args)
    cache = "" if args.no_cache else (args.cache or L.default_cache_dir())
    m = M.fitting_model(image, tf_text, normalized, _landscape_settings(args, cache), base=args.base,
                        form=args.form, scene=scene)
    record = {"scene": scene}
    if args.fit == "hybrid" and not args.base and m.GetForm() == "octave" and not plain_scene(scene):
        raise UsageError("the hybrid's V comes from the descriptor model, trained on unlit composite trilinear "
                         "scenes without a region: with --shade, --blend, --interpolation, --crop or --clip pass "
                         "--base or use --fit instance")
    if args.fit == "hybrid" and not args.base and m.GetForm() == "octave":
        # The hybrid's V from the scene's descriptors (validated at 1.35 dB
        # against 2.45 with the constant mean model's V, docs/models.md).
        try:
            params, desc = D.scene_parameters(D.load(D.default_model_path()), image, tf_text, normalized)
        except D.DescriptorError as e:
            raise UsageError("the hybrid's V comes from the descriptor model: %s (or pass --base)" % e)
        for k, v in params.items():
            m.SetParameter(k, v)
        record["v_from_descriptors"] = desc
    hybrid_p = M.format_precision(args.hybrid_format)
    M.fit(m, args.fit, args.landscape, fixed_s=args.s, hybrid_p=hybrid_p)
    described = R.scene_settings(scene).GetDescription()
    m.SetScenario("%s, %s TF%s, camera %s, %dx%d" % (args.data, args.tf, "" if described == "plain" else ", " + described,
                                                    ",".join("%g" % c for c in args.camera), args.size[0], args.size[1]))
    m.SetCodeVersion(R.code_version())
    images = M.fit_images(m)
    return m, dict(record, images=images)


def _model_residual(m, images, kind, fixed_s):
    """rms of model - rendered SNR over the fit's own images (dB)."""
    if not images:
        return None
    d = [(m.PredictPS(p, s) if kind == "ps" else m.PredictPQ(p, q, fixed_s)) - v for p, q, s, v in images
         if math.isfinite(v)]
    return math.sqrt(sum(x * x for x in d) / len(d)) if d else None


def _training_parameters(training, form):
    """The model parameters of each training scenario in the folder (its
    NAME-pq-same and NAME-ps-converged landscapes), with the names used:
    the paper's form from the landscapes' features, the octave form fitted
    to the whole landscapes."""
    from .. import models as M
    sets, used = [], []
    for name in sorted(os.listdir(training)):
        if not name.endswith("-ps-converged"):
            continue
        stem = name[: -len("-ps-converged")]

        def features(n):
            path = os.path.join(training, n, "features.json")
            return json.load(open(path)) if os.path.exists(path) else None
        if form == "octave":
            params, _ = M.octave_parameters_from_landscapes(os.path.join(training, stem + "-pq-same"),
                                                            os.path.join(training, name))
        else:
            params = M.parameters_from_features(features(stem + "-pq-same"), features(name))
        if params:
            sets.append(params)
            used.append(stem)
    return sets, used


def _print_table3(t3, form):
    """Ours against the paper's Table 3, as a Markdown table (the octave
    form's parameters have no counterpart in the paper)."""
    from .. import models as M
    print("| parameter | ours (%s form): mean | std | max | min | scenarios | paper: mean | std | max | min |" % form)
    print("|---|---|---|---|---|---|---|---|---|---|")
    for k in M.parameter_names(form):
        r = t3[k]
        pp = M.PAPER_TABLE3[k] if form == "paper" or k in ("k1", "m1") else (None,) * 4

        def g(v):
            return "-" if v is None else "%.3g" % v
        print("| %s | %s | %s | %s | %s | %d | %s | %s | %s | %s |" % (k, g(r["mean"]), g(r["std"]), g(r["max"]),
                                                                 g(r["min"]), r["scenarios"], *map(g, pp)))


def _fit_mean(args):
    """--fit mean: Table 3 over the --training landscapes; (model, record)."""
    from .. import models as M
    if not args.training:
        raise UsageError("--fit mean needs --training DIR (landscapes from scripts/reproduce.sh)")
    form = args.form or M.DEFAULT_FORM
    sets, used = _training_parameters(args.training, form)
    if not sets:
        raise UsageError("no training landscapes (NAME-ps-converged, NAME-pq-same) in %s" % args.training)
    t3 = M.table3(sets, M.parameter_names(form))
    _print_table3(t3, form)
    record = {"table3": t3, "training": used}
    if form == "octave":
        # One parameter set fitted to every training landscape at once (the
        # table above shows how the scenes' own fits spread).
        joint, errors = M.octave_mean_from_landscapes(
            [(os.path.join(args.training, n + "-pq-same"), os.path.join(args.training, n + "-ps-converged"))
             for n in used])
        m = M.new_model(joint, form=form)
        record["joint_fit_mean_error_db"] = errors
        print("the mean model: one parameter set fitted to all %d scenarios (mean |error| p-s %.2f dB, p-q %.2f dB)"
              % (len(used), errors.get("ps", float("nan")), errors.get("pq", float("nan"))))
        print("  " + ", ".join("%s = %.4g" % (k, v) for k, v in M.parameters_of(m).items()))
    else:
        m = M.new_model({k: v["mean"] for k, v in t3.items() if v["mean"] is not None}, form=form)
    m.SetScenario("mean over %d training scenarios: %s" % (len(used), ", ".join(used)))
    m.SetCodeVersion(R.code_version())
    return m, record


def _fit_scene(args):
    """--fit instance/hybrid: a model fitted on this scene; (model, record)."""
    from .. import models as M
    m, record = _fitted_model(args)
    record["residual_db"] = _model_residual(m, record.get("images"), args.landscape, args.s)
    print("%s model of %s (%s landscape): %d images; rms at its images %.2f dB" % (
        args.fit, m.GetScenario(), args.landscape, m.GetImagesUsed(), record["residual_db"] or 0.0))
    print("  %s form: " % m.GetForm() + ", ".join("%s = %.4g" % (k, v) for k, v in M.parameters_of(m).items()))
    return m, record


def cmd_fit(args):
    if os.path.exists(args.out) and not args.overwrite:
        raise UsageError("%s exists: pass --overwrite to replace it" % args.out)
    if args.fit in ("mean", "descriptors") and not plain_scene(scene_options(args)):
        raise UsageError("--fit %s fits over the --training landscapes (or descriptors), not this scene: the scene "
                         "options (--shade, --blend, --interpolation, --crop, --clip) go with --fit instance or "
                         "hybrid" % args.fit)
    if args.fit == "descriptors":
        from .. import descriptors as D
        model, record = fit_descriptors(args)
        D.save(model, args.out)
        side = os.path.splitext(args.out)[0] + ".fit.json"
        R.write_json(R.json_safe(record), side)
        print("wrote %s and %s" % (args.out, side))
        return 0
    if args.fit == "mean" and args.descriptors:
        m, record = mean_from_descriptors(args)
    else:
        m, record = _fit_mean(args) if args.fit == "mean" else _fit_scene(args)
    if not m.Save(args.out):
        raise UsageError(m.GetLastError())
    side = os.path.splitext(args.out)[0] + ".fit.json"
    R.write_json(R.json_safe(record), side)
    print("wrote %s and %s" % (args.out, side))
    return 0


def _measure_scene_costs(args):
    """Seconds per frame of each --formats on this scene (M.measure_costs)."""
    from .. import models as M
    image = datasets.load(args.data)
    opacity, colour = TF.build(load_tf(args), image.GetPointData().GetScalars().GetRange(0), grey=not args.rgb,
                               source=args.tf)
    camera = R.default_camera(image, args.camera)
    return M.measure_costs(image, opacity, colour, camera, args.size, args.formats, args.threads,
                           scene=scene_options(args))


def _print_advice(args, m, uncertainty, costs, rows, best, smallest, narrowest):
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
        print("  s = %g: smallest p for %.0f dB: %s (narrowest named format: %s); ridge IV (beyond it more precision "
              "buys at most 3 dB) at p = %.1f" % (s, args.target_snr, smallest[s], narrowest[s] or "none", m.RidgeIV(s)))
    if best:
        print("cheapest meeting the target: %s at s = %g, %.1f dB predicted, %.3f s per frame" % (
            best["format"], best["s"], best["predicted_snr_db"], best["predicted_seconds"]))
    else:
        print("no candidate meets %.0f dB (with the uncertainty margin)" % args.target_snr)


def cmd_advise(args):
    from .. import models as M
    os.makedirs(args.out, exist_ok=True)
    m, record = _fitted_model(args)
    residual = _model_residual(m, record.get("images"), "ps", args.s)
    # The larger of the fit's own rms and the validated error of its kind.
    uncertainty = args.uncertainty if args.uncertainty is not None else max(
        M.validated_error_db(m), residual or 0.0)
    costs = _measure_scene_costs(args)
    rows, best, smallest, narrowest = M.advise(m, costs, args.target_snr, args.rates, uncertainty)
    _print_advice(args, m, uncertainty, costs, rows, best, smallest, narrowest)
    advice = {"command": "advise", "scene": dict(scene_record(args), **scene_options(args)), "target_snr_db": args.target_snr,
              "uncertainty_db": uncertainty, "model": json.loads(m.ToJSON()), "costs": costs, "candidates": rows,
              "cheapest": best, "smallest_p": {str(k): v for k, v in smallest.items()},
              "narrowest_format": {str(k): v for k, v in narrowest.items()},
              "code_version": R.code_version(), "created": R.now(), **record}
    R.write_json(R.json_safe(advice), os.path.join(args.out, "advice.json"))
    _pareto_plot(rows, args, os.path.join(args.out, "advice.png"))
    print("wrote %s and %s" % (os.path.join(args.out, "advice.json"), os.path.join(args.out, "advice.png")))
    return 0


def _range(text, integer, name):
    """A:B or A:B:STEP (inclusive; STEP default 1) as a list of values."""
    parts = text.split(":")
    try:
        if len(parts) not in (2, 3):
            raise ValueError
        a, b = (int(parts[0]), int(parts[1])) if integer else (float(parts[0]), float(parts[1]))
        step = (int(parts[2]) if integer else float(parts[2])) if len(parts) == 3 else 1
    except ValueError:
        raise UsageError("--%s-range %r: expected A:B or A:B:STEP%s" % (
            name, text, " with integers" if integer else "")) from None
    if not (math.isfinite(a) and math.isfinite(b) and math.isfinite(step)) or step <= 0 or b < a:
        raise UsageError("--%s-range %r: needs A <= B and a positive step" % (name, text))
    count = int(math.floor((b - a) / step + 1e-9)) + 1
    if count > 100000:
        raise UsageError("--%s-range %r has %d values (at most 100000)" % (name, text, count))
    return [a + i * step for i in range(count)]


def cmd_predict(args):
    from .. import models as M
    if not os.path.exists(args.model):
        raise UsageError("model file %s does not exist (make one with 'precision-dvr fit')" % args.model)
    p_values = _range(args.p_range, True, "p")
    if p_values[0] < 2 or p_values[-1] > 4096:
        raise UsageError("--p-range %s: p must lie in 2..4096" % args.p_range)
    q_values = _range(args.q_range, True, "q") if args.q_range else None
    s_values = _range(args.s_range, False, "s") if args.s_range else None
    if s_values and s_values[0] <= 0:
        raise UsageError("--s-range %s: s must be positive" % args.s_range)
    if q_values and q_values[0] < 1:
        raise UsageError("--q-range %s: q must be at least 1" % args.q_range)
    extra = {"ps": ("q", q_values), "pq": ("s", s_values)}.get(args.kind)
    if extra and extra[1]:
        raise UsageError("--%s-range does not apply to a %s prediction" % (extra[0], args.kind))
    model = M.load_model(args.model)
    rows = M.predict(model, args.kind, p_values, q_values, s_values, fixed_s=args.s)
    M.write_prediction_csv(rows, args.out)
    print("%s model (%s; %d images): %d predictions written to %s" % (
        model.GetKind(), model.GetScenario() or "no scenario", model.GetImagesUsed(), len(rows), args.out))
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

    R.write_figure(fig, path)
    plt.close(fig)


def _add_model_options(q, kinds):
    """The options fit and advise share: the scene, the kind of fit, its landscape and reference."""
    add_render_options(q)
    add_scene_options(q)
    q.add_argument("--fit", choices=kinds, default="instance",
                   help="instance: a few arbitrary-precision images of this scene; hybrid: images at one standard "
                        "format only (VI), V from the scene's descriptors (octave form, no --base) or the --base "
                        "model" + ("; descriptor: no images, the scene's descriptor mean model "
                                   "(Data/descriptor-model.json)" if "descriptor" in kinds else "")
                        + ("; mean: Table 3 over --training landscapes, or this scene's from --descriptors; "
                           "descriptors: the descriptor mean model over --training landscapes" if "mean" in kinds else ""))
    q.add_argument("--landscape", choices=("ps", "pq"), default="ps", help="the landscape the model predicts")
    q.add_argument("--form", choices=("paper", "octave"), default=None,
                   help="the model's form: octave (ours, the default: octaves of s and of the samples along a "
                        "ray, errors added as noise powers) or paper (eqs. 4-6); docs/models.md. Default: the "
                        "--base model's form, else octave")
    q.add_argument("--hybrid-format", type=_format, default="fp64",
                   help="the standard format of a hybrid fit (default fp64: at fp32 the reference itself is "
                        "limited by precision at high s)")
    q.add_argument("--reference-p", type=_precision, default=100)
    q.add_argument("--reference-s", type=_rate, default=100.0)
    q.add_argument("--cache", default=None, help="render cache folder (default ~/.cache/precisiondvr/renders)")
    q.add_argument("--no-cache", action="store_true")
    q.add_argument("--base", default=None,
                   help="a model file (e.g. the mean model from --fit mean) the fit starts from and keeps where "
                        "it fits nothing: the hybrid model's V (default: the paper's Table 3)")


def add_parsers(sub):
    """fit and advise, in the order --help lists them."""
    fi = sub.add_parser("fit", help="fit an error model and save it as JSON")
    _add_model_options(fi, ("instance", "hybrid", "mean", "descriptors"))
    fi.add_argument("--training", help="with --fit mean: a folder of training landscapes (scripts/reproduce.sh); "
                                       "with --fit descriptors: scripts/train_descriptor_model.sh's folder")
    fi.add_argument("--descriptors", help="with --fit mean: a descriptor model (--fit descriptors): the octave mean "
                                          "model of this scene (--data, --tf) from its descriptors")
    fi.add_argument("--out", default="model.json", help="the model file (default model.json)")
    fi.add_argument("--overwrite", action="store_true")
    fi.set_defaults(func=cmd_fit)
    ad = sub.add_parser("advise", help="the cheapest format and s that reach a target SNR")
    _add_model_options(ad, ("instance", "hybrid", "descriptor"))
    ad.add_argument("--model", help="a model file from 'precision-dvr fit' (default: fit one on this scene now)")
    ad.add_argument("--target-snr", type=float, default=40.0)
    ad.add_argument("--uncertainty", type=float, default=None,
                    help="dB subtracted from predictions before comparing with the target (default: the larger of "
                         "the fit's rms and the validated error of its kind, docs/models.md)")
    ad.add_argument("--rates", type=_rate, nargs="+", default=[1.0, 2.0, 4.0, 8.0, 16.0])
    ad.add_argument("--formats", type=_format, nargs="+", default=["bf16", "fp16", "fp32", "fp64"])
    ad.add_argument("--out", default="precision-dvr-advice", help="output folder")
    ad.set_defaults(func=cmd_advise)
    pr = sub.add_parser("predict", help="a model's predicted SNR over a grid of p and s or q, as CSV")
    pr.add_argument("--model", required=True, help="a model file from 'precision-dvr fit'")
    pr.add_argument("--kind", choices=("ps", "pq", "pqs"), default="ps",
                    help="ps: p x s (the data as it is); pq: p x q at --s; pqs: p x q x s")
    pr.add_argument("--p-range", required=True, help="A:B or A:B:STEP, bits (inclusive)")
    pr.add_argument("--s-range", help="A:B or A:B:STEP, samples per voxel (ps, pqs)")
    pr.add_argument("--q-range", help="A:B or A:B:STEP, data bits (pq, pqs)")
    pr.add_argument("--s", type=_rate, default=2.0, help="s of a pq prediction (default 2)")
    pr.add_argument("--out", default="prediction.csv", help="the CSV file: p, q, s, predicted_snr_db")
    pr.set_defaults(func=cmd_predict)
