"""How well can the paper's model (eqs. 4-6) fit rendered landscapes at all?

For the landscapes in a validation folder (scripts/validate_models.sh
output) or a training folder (scripts/reproduce.sh), prints the lowest mean
|model - rendered| that any parameter set achieves, found by minimizing that
error directly from several starts (robust least squares, then Nelder-Mead
on the mean absolute error). No model of that form can do better on these
points, however it is fitted or however many images it renders:

  - instance p-s: the seven p-s parameters fitted to one p-s landscape;
  - instance p-q: k1, m1 and the rise k2 p + m2 at the landscape's s fitted
    to one p-q landscape (q >= 8, as validated);
  - hybrid p-s: V held at the mean model's (--mean FILE), VI (three
    parameters) fitted to the landscape: the best any hybrid model can do;
  - mean p-s and p-q: one parameter set fitted jointly to every landscape
    of the folder (a mean model trained on the validation scenes
    themselves): the best any mean model can do on them.

The error is the one scripts/validation_table.py reports (p-q points with
q < 8 left out; at the reference's own q the model is the rise alone).

The same floors of the octave form (ours, docs/models.md) follow, from its
own whole-landscape fit (vtkPrecisionErrorModel.FitToLandscapePoints):
instance p-s and p-q per landscape, and the mean model (one parameter set
for every landscape of the folder).

  bin/precision-dvr --run tools/model_floor.py FOLDER [FOLDER...] [--mean mean-model.json]
"""
import argparse
import json
import os
import sys

import numpy as np
import scipy.optimize as so

from precisiondvr import landscape as L
from precisiondvr import models as M
from vtkmodules.vtkIOXML import vtkXMLImageDataReader

ap = argparse.ArgumentParser()
ap.add_argument("folders", nargs="+")
ap.add_argument("--mean", help="mean model JSON (the hybrid's V); default FOLDER/mean-model.json")
ap.add_argument("--fixed-s", type=float, default=2.0, help="the s of the p-q landscapes")
args = ap.parse_args()


def load(vti):
    r = vtkXMLImageDataReader()
    r.SetFileName(vti)
    r.Update()
    img = r.GetOutput()
    p, x, _ = L.axes(img)
    return np.asarray(L.grid(img), dtype=float), np.asarray(p, dtype=float), np.asarray(x, dtype=float)


class Landscape:
    """The points the validation compares, as flat arrays."""

    def __init__(self, name, vti, kind, ray_length):
        snr, p, x = load(vti)
        P, X = np.meshgrid(p, x)
        keep = np.isfinite(snr)
        if kind == "pq":
            keep &= X >= 8
        self.name, self.kind, self.l = name, kind, ray_length
        self.P, self.X, self.snr = P[keep], X[keep], snr[keep]
        self.q_ref = x.max() if kind == "pq" else None


def rise(k_k2, k_m2, m_k2, m_m2, s, l, p):
    return (k_k2 * s * l + k_m2) * p + m_k2 * s * l + m_m2


def predict_ps(v, d):
    k_k2, k_m2, m_k2, m_m2, k3, k4, m3 = v
    S = d.X
    return np.maximum(0, np.minimum(k3 * S * S + k4 * S + m3, rise(k_k2, k_m2, m_k2, m_m2, S, d.l, d.P)))


def predict_pq(k1, m1, k2, m2, d):
    iii = np.where(d.X >= d.q_ref, np.inf, k1 * d.X + m1)
    return np.maximum(0, np.minimum(iii, k2 * d.P + m2))


def lowest(error, starts):
    """The lowest mean absolute error found from the starts."""
    best = None
    for x0 in starts:
        x0 = np.asarray(x0, dtype=float)
        if not np.all(np.isfinite(x0)):
            continue
        try:
            ls = so.least_squares(lambda v: error(v, True), x0, loss="soft_l1", f_scale=1.0, max_nfev=4000)
            cands = [x0, ls.x]
        except ValueError:
            cands = [x0]
        for c in cands:
            nm = so.minimize(lambda v: error(v, False), c, method="Nelder-Mead",
                             options={"maxiter": 20000, "maxfev": 20000, "xatol": 1e-6, "fatol": 1e-6})
            val = error(nm.x, False)
            if best is None or val < best:
                best = val
    return best


# Over several scenes the error is the mean of the scenes' mean errors (as
# Table 4's "mean over scenarios"); the least-squares stage weights each
# scene's residuals by 1 / its number of points to match.
def joint_error(ds, predict):
    def error(v, residuals):
        rs = [predict(v, d) - d.snr for d in ds]
        if residuals:
            return np.concatenate([r / np.sqrt(len(r)) for r in rs])
        return float(np.mean([np.abs(r).mean() for r in rs]))
    return error


def ps_error(ds):
    return joint_error(ds, predict_ps)


def pq_error(ds):
    return joint_error(ds, lambda v, d: predict_pq(*v, d))


def ps_starts(feat, mean):
    """Starts for the seven p-s parameters: the landscape's own features, the
    mean model, the paper's Table 3."""
    keys = ("k_k2", "k_m2", "m_k2", "m_m2", "k3", "k4", "m3")
    starts = [[src[k] for k in keys] for src in (feat, mean) if src and all(src.get(k) is not None for k in keys)]
    return starts + [[0.0007, 4.9, -0.011, -19.8, -0.106, 3.5, 34.0]]


def features_parameters(d):
    path = os.path.join(d, "features.json")
    if not os.path.exists(path):
        return {}, 40.0
    with open(path) as f:
        feat = json.load(f)
    out = {}
    k2, m2 = feat.get("k2_of_sl") or {}, feat.get("m2_of_sl") or {}
    if k2.get("valid") and m2.get("valid"):
        out["k_k2"], out["k_m2"] = k2["coefficients"]
        out["m_k2"], out["m_m2"] = m2["coefficients"]
    vi = feat.get("VI") or {}
    if vi.get("valid"):
        out["k3"], out["k4"], out["m3"] = vi["coefficients"]
    iii = feat.get("III") or {}
    if iii.get("valid"):
        out["k1"], out["m1"] = iii["coefficients"]
    return out, feat.get("ray_length") or 40.0


for folder in args.folders:
    mean_path = args.mean or os.path.join(folder, "mean-model.json")
    mean = {}
    if os.path.exists(mean_path):
        with open(mean_path) as f:
            mean = json.load(f).get("parameters") or {}
    ps, pq = [], []
    for name in sorted(os.listdir(folder)):
        d = os.path.join(folder, name)
        vti = os.path.join(d, "landscape.vti")
        if not os.path.isdir(d) or not os.path.exists(vti):
            continue
        feat, l = features_parameters(d)
        if name.endswith("-ps") or name.endswith("-ps-converged"):
            ps.append((Landscape(name, vti, "ps", l), feat))
        elif name.endswith("-pq") or name.endswith("-pq-same"):
            pq.append((Landscape(name, vti, "pq", l), feat))

    print("## %s\n" % folder)
    print("| landscape | points | instance floor | hybrid floor (V from the mean model) |")
    print("|---|---|---|---|")
    inst_ps, hyb_ps, inst_pq = [], [], []
    for d, feat in ps:
        inst = lowest(ps_error([d]), ps_starts(feat, mean))
        hyb = None
        if mean and all(mean.get(k) is not None for k in ("k_k2", "k_m2", "m_k2", "m_m2")):
            v_mean = [mean[k] for k in ("k_k2", "k_m2", "m_k2", "m_m2")]

            def hybrid_error(v, residuals, d=d, v_mean=v_mean):
                r = predict_ps(list(v_mean) + list(v), d) - d.snr
                return r if residuals else float(np.abs(r).mean())
            vi_starts = [[feat[k] for k in ("k3", "k4", "m3")]] if all(k in feat for k in ("k3", "k4", "m3")) else []
            vi_starts.append([mean.get("k3", -0.106), mean.get("k4", 3.5), mean.get("m3", 34.0)])
            hyb = lowest(hybrid_error, vi_starts)
        inst_ps.append(inst)
        if hyb is not None:
            hyb_ps.append(hyb)
        print("| %s | %d | %.2f dB | %s |" % (d.name, len(d.snr), inst, "%.2f dB" % hyb if hyb is not None else "-"))
    for d, feat in pq:
        # Starts: the landscape's own features (III, and its rise at s from V's
        # co-dependency if present), else generic ones.
        k1, m1 = feat.get("k1", 6.3), feat.get("m1", 0.0)
        starts = [[k1, m1, 6.0, -30.0], [k1, m1, 5.0, -50.0], [6.3, -1.5, 6.0, -20.0]]
        inst = lowest(pq_error([d]), starts)
        inst_pq.append(inst)
        print("| %s | %d | %.2f dB | - |" % (d.name, len(d.snr), inst))
    print()
    if inst_ps:
        print("instance p-s floor, mean over scenes: %.2f dB" % np.mean(inst_ps))
    if hyb_ps:
        print("hybrid p-s floor (V from %s), mean over scenes: %.2f dB" % (mean_path, np.mean(hyb_ps)))
    if len(ps) > 1 and hyb_ps:
        # Any mean model's V: V shared by every scene, each scene's VI fitted
        # to it (nested: Nelder-Mead over V, VI refitted per scene inside).
        ds = [(d, feat) for d, feat in ps]
        v_keys = ("k_k2", "k_m2", "m_k2", "m_m2")

        def best_vi(v, d, feat):
            def e(vi, residuals):
                r = predict_ps(list(v) + list(vi), d) - d.snr
                return r if residuals else float(np.abs(r).mean())
            x0 = [feat.get("k3", mean.get("k3", -0.106)), feat.get("k4", mean.get("k4", 3.5)),
                  feat.get("m3", mean.get("m3", 34.0))]
            nm = so.minimize(lambda vi: e(vi, False), x0, method="Nelder-Mead",
                             options={"maxiter": 600, "xatol": 1e-4, "fatol": 1e-4})
            return nm.fun

        def shared_v(v):
            return float(np.mean([best_vi(v, d, feat) for d, feat in ds]))
        nm = so.minimize(shared_v, [mean[k] for k in v_keys], method="Nelder-Mead",
                         options={"maxiter": 400, "xatol": 1e-4, "fatol": 1e-3})
        print("hybrid p-s floor with the best V any mean model could give (shared by all %d scenes): %.2f dB"
              % (len(ds), nm.fun))
    if len(ps) > 1:
        ds = [d for d, _ in ps]
        joint = lowest(ps_error(ds), ps_starts({}, mean))
        print("mean-model p-s floor (one parameter set for all %d scenes): %.2f dB" % (len(ds), joint))
    if pq:
        ds = [d for d, _ in pq]
        print("instance p-q floor, mean over scenes: %.2f dB" % np.mean(inst_pq))
        if len(ds) > 1:
            starts = [[6.3, -1.5, 6.0, -20.0], [6.1, 2.8, 5.0, -40.0]]
            joint = lowest(pq_error(ds), starts)
            print("mean-model p-q floor (one parameter set for all %d scenes): %.2f dB" % (len(ds), joint))
    print()
    # The octave form's floors: its whole-landscape fit per landscape, and
    # jointly over all of them (the best any octave mean model could do).
    def octave_points(d, model):
        q_ref = max(d.X) if d.kind == "pq" else 0.0
        for p, x, v in zip(d.P, d.X, d.snr):
            q, s = (x, args.fixed_s) if d.kind == "pq" else (0.0, x)
            model.AddSceneLandscapePoint(float(p), float(q), float(s), float(v), d.l, float(q_ref))

    for kind, group in (("ps", [d for d, _ in ps]), ("pq", [d for d, _ in pq])):
        if not group:
            continue
        floors = []
        for d in group:
            m = M.new_model(form="octave")
            m.SetRayLength(d.l)
            octave_points(d, m)
            floors.append(m.FitToLandscapePoints(kind == "pq", 0.0, args.fixed_s))
            print("octave form, %s: instance floor %.2f dB" % (d.name, floors[-1]))
        print("octave form: instance %s floor, mean over scenes: %.2f dB" % (kind, np.mean(floors)))
        if len(group) > 1:
            m = M.new_model(form="octave")
            for d in group:
                octave_points(d, m)
            print("octave form: mean-model %s floor (one parameter set for all %d scenes): %.2f dB"
                  % (kind, len(group), m.FitToLandscapePoints(kind == "pq", 0.0, args.fixed_s)))
    print()
sys.stdout.flush()
os._exit(0)  # pvpython can hang at exit after VTK readers
