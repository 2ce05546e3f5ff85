"""Error models from Python (issue 5): fitting (instance, hybrid), the mean
model over training landscapes (our Table 3), validation against rendered
landscapes (our Table 4), a measured cost model of rendering time, and the
precision advisor that puts the two together.
"""
import json
import math
import os
import statistics

from . import landscape as L
from . import render as R

PARAMETERS = ("k1", "m1", "k_k2", "k_m2", "m_k2", "m_m2", "k3", "k4", "m3")
# The octave form (ours, docs/models.md): III as the paper's; V's start c0,
# its SNR m2 and slope k2 there, its curvature k5; VI in log2 s.
OCTAVE_PARAMETERS = ("k1", "m1", "c0", "m2", "k2", "k5", "k3", "k4", "m3")
FORMS = ("paper", "octave")
# Where the octave mean model's joint fit starts.
OCTAVE_FIT_START = {"k1": 6.02, "m1": 0.0, "c0": 0.0, "m2": 10.0, "k2": 3.0, "k5": 0.2, "k3": 0.0, "k4": 6.0,
                    "m3": 30.0}
# The form the fits and the advisor use unless told otherwise: the octave
# form beat the paper's on the held-out scenarios (docs/models.md).
DEFAULT_FORM = "octave"
PAPER_TABLE3 = {  # mean, std, max, min (Table 3; READING-NOTES pairing)
    "k1": (6.34, 0.59, None, None), "m1": (-1.53, None, None, None), "k_k2": (6.96e-4, None, None, None),
    "k_m2": (4.92, None, None, None), "m_k2": (-1.13e-2, None, None, None), "m_m2": (-19.8, None, None, None),
    "k3": (-0.106, None, None, None), "k4": (3.50, 1.64, 5.86, 0.666), "m3": (34.0, 16.6, 64.5, 3.13)}
# The pipeline precision p of each named format (significand bits, the
# leading one included), as the model sees it.
def format_precision(name):
    """p of a named format, from NumberFormat's one table (fp16 -> 11)."""
    from precisiondvr_vtk.PrecisionDVRRendering import vtkPrecisionRenderSettings
    return vtkPrecisionRenderSettings.GetFormatPrecision(name)


def validated_error_db(model):
    """The mean |model - rendered| of the model's form and kind on held-out
    real scenarios (our Table 4, docs/models.md; the one table is in
    Base/Study/ErrorModel.cxx): the advisor's uncertainty when the fit
    itself does not show a larger one."""
    return model.GetValidatedError()


def parameter_names(form):
    return OCTAVE_PARAMETERS if form == "octave" else PARAMETERS


def new_model(parameters=None, form="paper"):
    """A model of the form, at its mean model, with the given parameters."""
    from precisiondvr_vtk.PrecisionDVRLandscape import vtkPrecisionErrorModel
    m = vtkPrecisionErrorModel()
    if not m.SetForm(form):
        raise R.RenderError(m.GetLastError())
    for k, v in (parameters or {}).items():
        m.SetParameter(k, float(v))
    return m


def parameters_of(model):
    return {k: model.GetParameter(k) for k in parameter_names(model.GetForm())}


def fitting_model(image, tf_json, normalized, settings, base=None, form=None, scene=None):
    """A model whose landscape filter renders the scenario (settings:
    Set<Name> values of vtkSNRLandscape: ImageSize, CameraDirection,
    CacheDirectory, Grayscale, NumberOfThreads...). base: a model file whose
    parameters the fit starts from and keeps where it fits nothing (the
    hybrid model's V; default the form's mean model). form: paper or octave
    (default: the base's, else DEFAULT_FORM); a base of another form is
    refused. scene: the lighting, blend mode, interpolation and region
    its renders take (render.scene_settings' dict; default the plain
    scene)."""
    m = new_model(form=form or DEFAULT_FORM)
    if base:
        if not m.Load(base):
            raise R.RenderError(m.GetLastError())
        if form and m.GetForm() != form:
            raise R.RenderError("the base model %s is of the %s form, not %s" % (base, m.GetForm(), form))
    m.SetInputData(image)
    f = m.GetLandscapeFilter()
    f.SetTransferFunctionJSON(tf_json)
    f.SetNormalizedTransferFunction(bool(normalized))
    R.set_values(f, settings)
    f.GetSceneSettings().DeepCopy(R.scene_settings(scene))
    return m


def fit(model, kind, landscape_kind="ps", fixed_s=2.0, hybrid_p=53):
    ok = {"instance": lambda: model.FitInstancePS() if landscape_kind == "ps" else model.FitInstancePQ(fixed_s),
          "hybrid": lambda: model.FitHybridPS(hybrid_p)}[kind]()
    if not ok:
        raise R.RenderError("model fit failed: %s" % model.GetLastError())
    return model


def fit_images(model):
    return [[model.GetFitImage(i, k) for k in range(4)] for i in range(model.GetNumberOfFitImages())]


def predict_grid(model, kind, p_axis, x_axis, fixed_s=2.0):
    """Model SNR on a landscape's grid: rows x (s or q), columns p."""
    if kind == "ps":
        return [[model.PredictPS(p, s) for p in p_axis] for s in x_axis]
    return [[model.PredictPQ(p, q, fixed_s) for p in p_axis] for q in x_axis]


PREDICTION_COLUMNS = ("p", "q", "s", "predicted_snr_db")


def load_model(path):
    """A model file from `precision-dvr fit` (or the dock's Save)."""
    m = new_model()
    if not m.Load(path):
        raise R.RenderError(m.GetLastError())
    return m


def predict(model, kind, p_values, q_values=None, s_values=None, fixed_s=2.0):
    """The model's SNR (dB, clamped at 0) over a grid, as rows (p, q, s,
    predicted_snr_db): kind "ps" over p x s (q None: the data as it is),
    "pq" over p x q at fixed_s, "pqs" over p x q x s. model: a
    vtkPrecisionErrorModel or the path of a model file."""
    m = load_model(model) if isinstance(model, str) else model
    need = {"ps": ("s",), "pq": ("q",), "pqs": ("q", "s")}
    if kind not in need:
        raise R.RenderError("unknown prediction kind %r (ps, pq or pqs)" % (kind,))
    given = {"q": q_values, "s": s_values}
    for axis in need[kind]:
        if not given[axis]:
            raise R.RenderError("a %s prediction needs %s values (--%s-range)" % (kind, axis, axis))
    if not p_values:
        raise R.RenderError("a prediction needs p values (--p-range)")
    rows = []
    if kind == "ps":
        for s in s_values:
            rows += [(p, None, s, m.PredictPS(p, s)) for p in p_values]
    elif kind == "pq":
        for q in q_values:
            rows += [(p, q, fixed_s, m.PredictPQ(p, q, fixed_s)) for p in p_values]
    else:
        for s in s_values:
            for q in q_values:
                rows += [(p, q, s, m.PredictPQS(p, q, s)) for p in p_values]
    return rows


def write_prediction_csv(rows, path):
    """rows of predict() as CSV (columns PREDICTION_COLUMNS; q empty for a
    p-s prediction), written whole or not at all; numbers locale-free, the
    predictions with every digit."""
    lines = [",".join(PREDICTION_COLUMNS)]
    for p, q, s, snr in rows:
        lines.append("%d,%s,%s,%s" % (p, "" if q is None else "%d" % q, repr(float(s)), repr(float(snr))))
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, path)


def validate(model, landscape_vti, kind, fixed_s=2.0):
    """mean and std of |model - rendered| over every point of a rendered
    landscape (.vti from `precision-dvr landscape`); p-q points with q < 8
    left out, as the paper does; identical-image (+inf) points left out."""
    from vtkmodules.vtkIOXML import vtkXMLImageDataReader
    r = vtkXMLImageDataReader()
    r.SetFileName(landscape_vti)
    r.Update()
    img = r.GetOutput()
    snr = L.grid(img)
    p_axis, x_axis, _ = L.axes(img)
    # The same-s reference of a p-q landscape has the data's own q (the
    # largest q swept): there the image has no quantization error at all,
    # SNR_III is infinite and the model is the rise alone.
    q_ref = max(x_axis) if kind == "pq" else None
    errors = []
    for j, x in enumerate(x_axis):
        if kind == "pq" and x < 8:
            continue
        for i, p in enumerate(p_axis):
            true = snr[j][i]
            if not math.isfinite(true):
                continue
            if kind == "ps":
                pred = model.PredictPS(p, x)
            elif x >= q_ref:
                pred = max(0.0, model.PredictPQ(p, 1e9, fixed_s))
            else:
                pred = model.PredictPQ(p, x, fixed_s)
            errors.append(abs(pred - true))
    if not errors:
        raise R.RenderError("%s has no finite landscape points to validate against" % landscape_vti)
    return {"mean_db": statistics.fmean(errors), "std_db": statistics.pstdev(errors), "points": len(errors)}


ADVICE_TARGETS_DB = (30.0, 40.0, 50.0, 60.0)
ADVICE_RATES = (1.0, 2.0, 4.0, 8.0)


def read_landscape(landscape):
    """A landscape image, or the path of its .vti."""
    if not isinstance(landscape, str):
        return landscape
    from vtkmodules.vtkIOXML import vtkXMLImageDataReader
    r = vtkXMLImageDataReader()
    r.SetFileName(landscape)
    r.Update()
    if r.GetOutput().GetPointData().GetArray("SNR_dB") is None:
        raise R.RenderError("%s is not a landscape (no SNR_dB array)" % landscape)
    return r.GetOutput()


def check_advice(model, landscape, margin_db, targets=ADVICE_TARGETS_DB, rates=ADVICE_RATES):
    """Whether the advisor's smallest p is right on a rendered p-s landscape
    (issue 15 item 5). For each target T and s on the landscape's s axis:
    the advised p is the smallest p whose prediction less margin_db reaches
    T (vtkPrecisionErrorModel.Advise, p <= 53, 0: none); the true p the
    smallest p of the landscape whose measured SNR reaches T. A case fails
    when the advised p, rendered, falls short of T (or is beyond the
    landscape's p axis); it declines when the advisor names no p although
    one reaches T. Waste: advised minus true p, over the cases that met T.
    Returns the cases and the summary."""
    img = read_landscape(landscape)
    snr = L.grid(img)
    p_axis, s_axis, _ = L.axes(img)
    p_list = [int(round(p)) for p in p_axis]
    cases = []
    for s in rates:
        rows = [j for j, x in enumerate(s_axis) if abs(x - s) < 1e-9]
        if not rows:
            continue
        measured = {p: float(snr[rows[0]][i]) for i, p in enumerate(p_list)}
        for t in targets:
            model.Advise(s, t, margin_db)
            advised = model.GetAdvisedSmallestPrecision()
            true_p = next((p for p in p_list if measured[p] >= t), 0)
            case = {"s": s, "target_db": t, "advised_p": advised, "true_p": true_p}
            if advised == 0:
                case["outcome"] = "declined" if true_p else "none reaches it"
            elif advised not in measured or measured[advised] < t:
                case["outcome"] = "fails"
                case["measured_db"] = measured.get(advised)
            else:
                case["outcome"] = "meets"
                case["measured_db"] = measured[advised]
                case["waste_bits"] = advised - true_p
            cases.append(case)
    met = [c for c in cases if c["outcome"] == "meets"]
    advised = [c for c in cases if c["advised_p"]]
    summary = {"cases": len(cases), "advised": len(advised),
               "failures": sum(c["outcome"] == "fails" for c in cases),
               "declined": sum(c["outcome"] == "declined" for c in cases),
               "failure_rate": (sum(c["outcome"] == "fails" for c in cases) / len(advised)) if advised else 0.0,
               "mean_waste_bits": statistics.fmean(c["waste_bits"] for c in met) if met else None,
               "margin_db": margin_db}
    return cases, summary


def table3(parameter_sets, names=PARAMETERS):
    """mean, std, max, min of each parameter over training scenarios."""
    rows = {}
    for k in names:
        v = [ps[k] for ps in parameter_sets if ps.get(k) is not None and math.isfinite(ps[k])]
        rows[k] = {"mean": statistics.fmean(v) if v else None, "std": statistics.pstdev(v) if len(v) > 1 else 0.0,
                   "max": max(v) if v else None, "min": min(v) if v else None, "scenarios": len(v)}
    return rows


def parameters_from_features(pq_features, ps_features):
    """One training scenario's parameters from its landscapes' features.json
    (p-q against the same-s reference; p-s against the converged one)."""
    out = {}
    iii = (pq_features or {}).get("III") or {}
    if iii.get("valid"):
        out["k1"], out["m1"] = iii["coefficients"]
    k2, m2 = (ps_features or {}).get("k2_of_sl") or {}, (ps_features or {}).get("m2_of_sl") or {}
    if k2.get("valid") and m2.get("valid"):
        out["k_k2"], out["k_m2"] = k2["coefficients"]
        out["m_k2"], out["m_m2"] = m2["coefficients"]
    vi = (ps_features or {}).get("VI") or {}
    if vi.get("valid"):
        out["k3"], out["k4"], out["m3"] = vi["coefficients"]
    return out


def read_landscape_points(folder):
    """The points of a rendered landscape folder (landscape.csv) as (p, q,
    s, SNR) tuples, with its l (features.json, else the data's largest
    dimension is unknown: 40)."""
    import csv
    with open(os.path.join(folder, "landscape.csv")) as f:
        # An undefined SNR (the CSV's note says why) is an empty field: NaN,
        # which the fits and the validation leave out.
        points = [(float(r["p"]), float(r["q"]), float(r["s"]), float(r["SNR_dB"]) if r["SNR_dB"] else math.nan)
                  for r in csv.DictReader(f)]
    path = os.path.join(folder, "features.json")
    l = json.load(open(path)).get("ray_length") if os.path.exists(path) else None
    return points, float(l or 40.0)


def _octave_fit(scenes, start=None):
    """The octave parameters that fit the scenes' whole landscapes best (one
    set for all of them): V and VI over the p-s landscapes (converged
    reference), III over the p-q ones (same s), each point with its own
    scene's l and reference q. scenes: (pq_folder, ps_folder) pairs, either
    may be None; start: the parameters the fit starts from (default the
    octave mean model). Returns the parameters and the fits' mean |error|."""
    out, errors = {}, {}
    for index, pq in ((1, False), (0, True)):
        m = new_model(start, form="octave")
        fixed_s, used = 2.0, 0
        for pair in scenes:
            folder = pair[index]
            if not folder or not os.path.exists(os.path.join(folder, "landscape.csv")):
                continue
            points, l = read_landscape_points(folder)
            q_ref = max(q for _, q, _, _ in points) if pq else 0.0
            fixed_s = points[0][2] if pq else fixed_s
            for p, q, s, v in points:
                m.AddSceneLandscapePoint(p, q, s, v, l, q_ref)
            used += 1
        if not used:
            continue
        errors["pq" if pq else "ps"] = m.FitToLandscapePoints(pq, 0.0, fixed_s)
        fitted = parameters_of(m)
        for k in (("k1", "m1") if pq else ("c0", "m2", "k2", "k5", "k3", "k4", "m3")):
            out[k] = fitted[k]
    return out, errors


def octave_parameters_from_landscapes(pq_folder, ps_folder):
    """One training scenario's octave parameters, fitted to its whole
    landscapes; with the fits' mean |error| (dB)."""
    return _octave_fit([(pq_folder, ps_folder)])


def octave_mean_from_landscapes(scenes):
    """The octave form's mean model: the one parameter set that fits every
    training scenario's landscapes best, since means of its parameters,
    which trade off against each other (k2 against k5), would fit none.
    It starts from a fixed point (the ideal 6.02 dB/bit, a plateau at
    30 dB), not the current mean model: the result must not depend on it."""
    return _octave_fit(scenes, OCTAVE_FIT_START)


# --- what accuracy costs in time -------------------------------------------

def measure_costs(image, opacity, colour, camera, size, formats, threads=0, scene=None):
    """Each named format's cost line on this scene and machine: seconds per
    frame at s = 1 and per unit of s, from renders at s = 1 and s = 4
    (vtkPrecisionFrameCost.MeasureScene; the samples, hence the time, grow
    linearly with s). scene: its lighting and interpolation (the volume
    property's part of render.scene_settings' dict) are measured with."""
    from precisiondvr_vtk.PrecisionDVRLandscape import vtkPrecisionFrameCost
    volume, _ = R.make_volume(image, opacity, colour, {})
    R.apply_scene(volume, camera, scene)
    meter = vtkPrecisionFrameCost()
    costs = {}
    for name in formats:
        if not meter.MeasureScene(image, volume.GetProperty(), camera, size[0], size[1], name, threads):
            raise R.RenderError("measuring %s: %s" % (name, meter.GetLastError()))
        at4 = meter.GetLastSecondsAtS1() + 3.0 * meter.GetLastSecondsPerUnitS()
        samples = meter.GetLastSamplesAtS4()
        costs[name] = {"seconds_at_s1": meter.GetLastSecondsAtS1(), "seconds_per_unit_s": meter.GetLastSecondsPerUnitS(),
                       "ns_per_sample": 1e9 * at4 / samples if samples else None, "samples_at_s4": samples}
    return costs


def advise(model, costs, target_snr, rates, uncertainty_db):
    """Candidates (format, s) with predicted SNR (p-s model) and time; the
    fastest that meets the target; the Pareto front of SNR against time; per
    s the smallest p and the narrowest named format that meet it (what the
    dock applies). The one advisor engine of the dock and the command
    line (vtkPrecisionAdvice, Base/Study/Advice.cxx)."""
    from precisiondvr_vtk.PrecisionDVRLandscape import vtkPrecisionAdvice
    engine = vtkPrecisionAdvice()
    for name, cost in costs.items():
        engine.AddFormat(name, cost["seconds_at_s1"], cost["seconds_per_unit_s"])
    for s in rates:
        engine.AddRate(s)
    engine.Compute(model, target_snr, uncertainty_db)
    rows = [{"format": engine.GetCandidateFormat(i), "p": engine.GetCandidatePrecision(i),
             "s": engine.GetCandidateS(i), "predicted_snr_db": engine.GetCandidateSNR(i),
             "predicted_seconds": engine.GetCandidateSeconds(i), "ridge_p": engine.GetCandidateRidge(i),
             "pareto": engine.GetCandidateIsPareto(i), "meets_target": engine.GetCandidateMeetsTarget(i),
             "cheapest": engine.GetCandidateIsFastest(i)}
            for i in range(engine.GetNumberOfCandidates())]
    best = rows[engine.GetFastestCandidate()] if engine.GetFastestCandidate() >= 0 else None
    smallest = {engine.GetRateS(j): engine.GetRateSmallestPrecision(j) or None for j in range(engine.GetNumberOfRates())}
    narrowest = {engine.GetRateS(j): engine.GetRateNarrowestFormat(j) or None for j in range(engine.GetNumberOfRates())}
    return rows, best, smallest, narrowest
