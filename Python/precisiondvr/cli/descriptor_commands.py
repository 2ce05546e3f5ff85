"""The descriptor mean model's commands (issue 15 item 2, docs/models.md):
`fit --fit descriptors` trains it over a folder of landscapes with its
leave-one-scene-out errors; `fit --fit mean --descriptors FILE` applies it
to one scene, giving an ordinary octave model of kind "descriptor"."""
import json
import math
import os

from .. import data as datasets
from .. import render as R
from .. import transfer_function as TF
from .arguments import UsageError
from .scene import tf_json


def _scene_of_landscape(folder):
    """(image, tf JSON text, normalized) of the scene a landscape folder was
    rendered from (its landscape.json record)."""
    record = json.load(open(os.path.join(folder, "landscape.json")))
    scene = record.get("scene") or {}
    preset = TF.load(scene["tf"])
    if scene.get("tf_normalized"):
        preset.pop("_absolute", None)
    normalized = not preset.pop("_absolute", False)
    return datasets.load(scene["data"]), json.dumps(preset), normalized


def _descriptor_scenes(training, base):
    """Every NAME-ps-converged landscape of the folder: its descriptors and
    its own octave fit with the rise's shape held at base's."""
    from .. import descriptors as D
    from .. import models as M
    scenes = []
    for name in sorted(os.listdir(training)):
        folder = os.path.join(training, name)
        if not name.endswith("-ps-converged") or not os.path.exists(os.path.join(folder, "landscape.json")):
            continue
        image, tf_text, normalized = _scene_of_landscape(folder)
        points, l = M.read_landscape_points(folder)
        finite = sum(math.isfinite(v) for _, _, _, v in points)
        if finite < len(points) // 2:
            # An all-black reference (the transfer function shows nothing of
            # this data) leaves the SNR undefined: nothing to learn from.
            print("  %s left out: %d of %d landscape points have an SNR" % (name, finite, len(points)))
            continue
        m = M.new_model(base, form="octave")
        m.SetRayLength(l)
        m.SetFitRiseShape(False)
        for p, q, s_, v in points:
            m.AddLandscapePoint(p, q, s_, v)
        error = m.FitToLandscapePoints(False, 0.0, 2.0)
        scenes.append({"name": name[: -len("-ps-converged")], "descriptors": D.scene_descriptors(image, tf_text, normalized),
                       "parameters": M.parameters_of(m), "fit_error_db": error, "points": points, "l": l})
    return scenes


def _landscape_error(params, scene):
    """mean |model - landscape| of octave parameters on a training scene."""
    from .. import models as M
    m = M.new_model(params, form="octave")
    m.SetRayLength(scene["l"])
    d = [abs(m.PredictPS(p, s_) - v) for p, q, s_, v in scene["points"] if math.isfinite(v)]
    return sum(d) / len(d)


def fit_descriptors(args):
    """--fit descriptors: the descriptor mean model over --training
    landscapes, with its leave-one-scene-out errors; (model dict, record)."""
    from .. import descriptors as D
    from .. import models as M
    if not args.training:
        raise UsageError("--fit descriptors needs --training DIR (landscapes from "
                         "scripts/train_descriptor_model.sh)")
    base_model = M.load_model(args.base) if args.base else M.new_model(form="octave")
    if base_model.GetForm() != "octave":
        raise UsageError("--fit descriptors: the base model must be of the octave form")
    base = M.parameters_of(base_model)
    scenes = _descriptor_scenes(args.training, base)
    if len(scenes) < 4:
        raise UsageError("--fit descriptors needs at least 4 training landscapes (NAME-ps-converged with "
                         "landscape.json) in %s; found %d" % (args.training, len(scenes)))
    model = D.train(scenes)
    model["base"] = base
    print("descriptor mean model over %d training scenes (each parameter: its descriptors, the leave-one-out rms "
          "of its prediction, the spread of the scenes' own values)" % len(scenes))
    for p, t in model["terms"].items():
        print("  %s = %.4g%s   (loo rms %.3g, spread %.3g)" % (
            p, t["intercept"], "".join(" %+.4g %s" % (k, n) for k, n in zip(t["slopes"], t["descriptors"])),
            t["loo_rms"], t["spread"]))
    # Leave one scene out, on the landscapes themselves.
    print("| training scene | own fit (rise shape shared) | descriptor model, scene left out | one mean model |")
    print("|---|---|---|---|")
    loo, const, own = [], [], []
    for i, sc in enumerate(scenes):
        rest = D.train(scenes[:i] + scenes[i + 1:])
        params = dict(base, **D.predict(rest, sc["descriptors"]))
        loo.append(_landscape_error(params, sc))
        const.append(_landscape_error(base, sc))
        own.append(sc["fit_error_db"])
        print("| %s | %.2f dB | %.2f dB | %.2f dB |" % (sc["name"], own[-1], loo[-1], const[-1]))
    mean = lambda v: sum(v) / len(v)
    print("| **mean** | %.2f dB | %.2f dB | %.2f dB |" % (mean(own), mean(loo), mean(const)))
    record = {"training": [sc["name"] for sc in scenes],
              "leave_one_out_db": {sc["name"]: e for sc, e in zip(scenes, loo)},
              "mean_leave_one_out_db": mean(loo), "mean_one_model_db": mean(const), "mean_own_fit_db": mean(own),
              "scenes": {sc["name"]: {"descriptors": sc["descriptors"], "parameters": sc["parameters"],
                                      "fit_error_db": sc["fit_error_db"]} for sc in scenes}}
    model["leave_one_out_db"] = mean(loo)
    return model, record


def mean_from_descriptors(args, path=None):
    """--fit mean --descriptors FILE (or the shipped model: --fit descriptor
    on advise): the octave mean model of this scene, of kind "descriptor"."""
    from .. import descriptors as D
    from .. import models as M
    path = path or args.descriptors
    try:
        dm = D.load(path)
    except D.DescriptorError as e:
        raise UsageError(str(e))
    image = datasets.load(args.data)
    tf_text, normalized = tf_json(args)
    params, desc = D.scene_parameters(dm, image, tf_text, normalized)
    m = M.new_model(params, form="octave")
    m.SetKind("descriptor")
    m.SetRayLength(max(image.GetDimensions()))
    m.SetScenario("descriptor mean model for %s, %s TF: %s" % (
        args.data, args.tf, ", ".join("%s %.3g" % (k, v) for k, v in desc.items())))
    m.SetCodeVersion(R.code_version())
    print("mean model of %s from its descriptors (%s)" % (args.data, ", ".join("%s %.3g" % kv for kv in desc.items())))
    print("  octave form: " + ", ".join("%s = %.4g" % kv for kv in M.parameters_of(m).items()))
    return m, {"descriptors": desc, "descriptor_model": path}
