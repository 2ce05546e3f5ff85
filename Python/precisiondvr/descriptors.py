"""Scene descriptors and the descriptor mean model (issue 15 item 2).

A mean model with one parameter set for every scene cannot fit scenes whose
landscapes differ (docs/models.md: its floor is 9.4 dB on the held-out
scenes). The descriptor model predicts the octave form's scene-dependent
parameters from quantities computed without rendering:

  log2_l      octaves of the lattice resolution along the rays (l)
  log2_depth  log2 of the mean optical depth along a ray: l times the mean
              opacity the transfer function gives the voxels
  coverage    the fraction of voxels the transfer function makes visible
              (opacity above 0.001)
  sharpness   mean |gradient of the opacity| over the visible voxels,
              relative to their mean opacity (per voxel): how thin the
              visible layers are (an iso-surface-like function is sharp)
  tf_width    the fraction of the data range where the transfer function
              gives any opacity (above 0.1% of its largest): narrow for an
              iso-surface-like function, wide for a transparent one
  data_bits   the data's resolution in bits (8 for uint8 ... 24 for float
              and double, where it stops mattering)

Each of c0, m2, k3, k4 and m3 is a line in at most two descriptors, chosen
by leave-one-scene-out on the training scenes; the rise's shape (k2, k5)
and III (k1, m1) stay the octave mean model's. Trained by
`precision-dvr fit --fit descriptors --training DIR`; applied to a scene by
`precision-dvr fit --fit mean --descriptors MODEL.json --data D --tf TF`,
which writes an ordinary octave mean model for that scene.
"""
import itertools
import json
import math
import os

def default_model_path():
    """The descriptor model trained by scripts/train_descriptor_model.sh that
    ships with the project (Data/descriptor-model.json, copied into the
    package's resources)."""
    from . import installation
    return os.path.join(installation.RESOURCES, "descriptor-model.json")


def scene_parameters(model, image, tf_json, normalized):
    """The octave parameters of a scene from a descriptor model: its base
    with the predicted ones; and the scene's descriptors."""
    desc = scene_descriptors(image, tf_json, normalized)
    return dict(model["base"], **predict(model, desc)), desc


NAMES = ("log2_l", "log2_depth", "coverage", "sharpness", "tf_width", "data_bits")
PREDICTED = ("c0", "m2", "k3", "k4", "m3")
FORMAT = "precisiondvr-descriptor-model-1"


class DescriptorError(ValueError):
    """A descriptor model that cannot be used, with the reason."""


def _opacity_nodes(tf_json, lo, hi, normalized):
    doc = json.loads(tf_json)
    doc = doc[0] if isinstance(doc, list) else doc
    pts = doc.get("Points") or []
    xs = [float(pts[i]) for i in range(0, len(pts), 4)]
    ys = [float(pts[i + 1]) for i in range(0, len(pts), 4)]
    if not xs:
        return [lo, hi], [1.0, 1.0]  # no opacity function: opaque (as the renderer)
    if normalized:
        xs = [lo + x * (hi - lo) for x in xs]
    return xs, ys


def scene_descriptors(image, tf_json, normalized):
    """The descriptors of a volume (vtkImageData, its active scalars) under a
    transfer function (ParaView colour-map JSON; normalized: nodes on [0, 1]
    of the data range). The opacity between nodes is taken as linear (the
    presets' midpoint 0.5, sharpness 0)."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    scalars = image.GetPointData().GetScalars()
    if scalars is None:
        raise DescriptorError("the volume has no scalars")
    v = vtk_to_numpy(scalars)
    if v.ndim > 1:
        v = v[:, 0]
    v = v.astype(np.float64)
    lo, hi = float(v.min()), float(v.max())
    xs, ys = _opacity_nodes(tf_json, lo, hi, normalized)
    alpha = np.interp(v, xs, ys)
    dims = image.GetDimensions()
    l = float(max(dims))
    visible = alpha > 1e-3
    coverage = float(visible.mean())
    mean_alpha = float(alpha.mean())
    grid = alpha.reshape(dims[2], dims[1], dims[0])
    grads = np.gradient(grid) if min(dims) > 1 else [np.zeros_like(grid)]
    magnitude = np.sqrt(sum(g * g for g in grads)).reshape(-1)
    sharp = float(magnitude[visible].mean() / alpha[visible].mean()) if visible.any() else 0.0
    # The transfer function over the data range, finely sampled.
    samples = np.linspace(lo, hi, 4097)
    tf_alpha = np.interp(samples, xs, ys)
    width = float((tf_alpha > 1e-3 * max(tf_alpha.max(), 1e-30)).mean())
    from precisiondvr_vtk.PrecisionDVRFilters import vtkFixedPointQuantizer
    bits = min(24, vtkFixedPointQuantizer.ResolutionBits(scalars.GetDataType()))
    return {"log2_l": math.log2(l), "log2_depth": math.log2(l * mean_alpha + 2.0 ** -20),
            "coverage": coverage, "sharpness": sharp, "tf_width": width, "data_bits": float(bits)}


def _solve(rows, ys, ridge=1e-6):
    """Least squares with a small ridge: coefficients of [1, x...]."""
    import numpy as np
    a = np.array([[1.0] + list(r) for r in rows])
    y = np.array(ys)
    reg = ridge * np.eye(a.shape[1])
    reg[0, 0] = 0.0
    return list(np.linalg.solve(a.T @ a + reg, a.T @ y))


def _loo_rms(rows, ys):
    """Leave-one-out rms error of the line in rows' columns."""
    err = []
    for i in range(len(ys)):
        c = _solve(rows[:i] + rows[i + 1:], ys[:i] + ys[i + 1:])
        err.append(c[0] + sum(k * x for k, x in zip(c[1:], rows[i])) - ys[i])
    return math.sqrt(sum(e * e for e in err) / len(err))


def train(scenes, max_terms=2):
    """scenes: dicts with 'descriptors' and 'parameters' (the scene's own
    octave fit). For each predicted parameter the subset of at most
    max_terms descriptors with the lowest leave-one-out rms (the constant
    alone included). Returns the model dict."""
    terms = {}
    for p in PREDICTED:
        ys = [s["parameters"][p] for s in scenes]
        best = None
        for k in range(0, max_terms + 1):
            for subset in itertools.combinations(NAMES, k):
                rows = [[s["descriptors"][n] for n in subset] for s in scenes]
                rms = _loo_rms(rows, ys) if len(scenes) > k + 1 else float("inf")
                if best is None or rms < best[0] - 1e-12:
                    best = (rms, subset)
        rows = [[s["descriptors"][n] for n in best[1]] for s in scenes]
        c = _solve(rows, ys)
        terms[p] = {"descriptors": list(best[1]), "intercept": c[0], "slopes": c[1:],
                    "loo_rms": best[0], "spread": _spread(ys)}
    return {"format": FORMAT, "terms": terms, "scenes": [s["name"] for s in scenes]}


def _spread(ys):
    m = sum(ys) / len(ys)
    return math.sqrt(sum((y - m) ** 2 for y in ys) / len(ys))


def predict(model, descriptors):
    """The predicted parameters for a scene's descriptors."""
    out = {}
    for p, t in model["terms"].items():
        out[p] = t["intercept"] + sum(k * descriptors[n] for k, n in zip(t["slopes"], t["descriptors"]))
    return out


def load(path):
    try:
        with open(path) as f:
            model = json.load(f)
    except (OSError, ValueError) as e:
        raise DescriptorError("cannot read descriptor model %s: %s" % (path, e))
    if not isinstance(model, dict) or model.get("format") != FORMAT:
        raise DescriptorError("%s is not a descriptor model (format %s)" % (path, FORMAT))
    for p in PREDICTED:
        t = (model.get("terms") or {}).get(p)
        if not t or any(n not in NAMES for n in t.get("descriptors", [])) or \
                len(t.get("slopes", [])) != len(t.get("descriptors", [])) or \
                not all(math.isfinite(x) for x in [t.get("intercept", float("nan"))] + list(t["slopes"])):
            raise DescriptorError("%s: the term for %s is missing or invalid" % (path, p))
    return model


def save(model, path):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(model, f, indent=2)
        f.write("\n")
    os.replace(tmp, path)
