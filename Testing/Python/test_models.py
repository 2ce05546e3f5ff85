"""pvpython: the error models through vtkPrecisionErrorModel (issue 5).

On a small scene the instance model, fitted with few renders, predicts the
fully rendered p-s landscape within its stated error (the rms at its own
images, at least 1 dB, plus the paper's own noise margin of 1 dB); JSON
round trips; the advisor's pick, rendered from a view it was not fitted on,
reaches the target SNR; bad model files are refused with their problem.
"""
import json
import os
import shutil
import tempfile

from precisiondvr import landscape as L
from precisiondvr import models as M
from precisiondvr import render as R
from precisiondvr import transfer_function as TF

from harness import check, finish, small_scene

work, cache, volume, tf = small_scene("models")
scene = {"ImageSize": [20, 20], "CacheDirectory": cache, "NumberOfThreads": 2}

model = M.fitting_model(volume, tf, True, scene)
M.fit(model, "instance", "ps")
images = M.fit_images(model)
check(model.GetForm() == "octave", "fits use the octave form by default (%s)" % model.GetForm())
check(model.GetKind() == "instance" and 5 <= model.GetImagesUsed() <= 15,
      "p-s instance model fitted with %d images (at most 15)" % model.GetImagesUsed())
rms = (sum((model.PredictPS(p, s) - v) ** 2 for p, q, s, v in images) / len(images)) ** 0.5
stated = max(1.0, rms)

# The whole landscape, rendered (the fit's images come from the cache).
full = L.run(L.make_filter(volume, tf, True, dict(scene, SweepKind=1, ReferenceKind=1)), progress=False)
vti = os.path.join(work, "ps.vti")
R.write_vti(full.GetLandscape(), vti)
v = M.validate(model, vti, "ps")
check(v["points"] == 780, "validated over the 780 points of p 2..40 x s 1..20")
check(v["mean_db"] <= stated + 1.0, "instance model within its stated error: mean |model - rendered| %.2f dB, "
      "stated %.2f dB (+1)" % (v["mean_db"], stated))
# The paper's form on the same scene (its images also from the cache): the
# octave form is the more accurate here too, as on the held-out scenes.
paper = M.fitting_model(volume, tf, True, scene, form="paper")
M.fit(paper, "instance", "ps")
vp = M.validate(paper, vti, "ps")
print("small scene: octave instance %.2f dB (%d images), paper's form %.2f dB (%d images)"
      % (v["mean_db"], model.GetImagesUsed(), vp["mean_db"], paper.GetImagesUsed()))
check(paper.GetForm() == "paper" and v["mean_db"] < vp["mean_db"],
      "the octave form beats the paper's form on the small scene (%.2f < %.2f dB)" % (v["mean_db"], vp["mean_db"]))
try:
    M.fitting_model(volume, tf, True, scene, base=None, form="cubic")
    check(False, "an unknown form is refused")
except R.RenderError as e:
    check("cubic" in str(e), "an unknown form is refused by name (%s)" % e)
mean_model = M.new_model()
mean_model.SetRayLength(24)
vm = M.validate(mean_model, vti, "ps")
check(vm["mean_db"] > v["mean_db"], "the instance model beats the paper's mean model here (%.2f < %.2f dB)"
      % (v["mean_db"], vm["mean_db"]))

# JSON round trip (file), and refusals.
path = os.path.join(work, "model.json")
check(model.Save(path), "model saved")
again = M.new_model()
check(again.Load(path), "model loaded")
check(M.parameters_of(again) == M.parameters_of(model) and again.GetForm() == "octave" and
      again.GetRayLength() == model.GetRayLength() and again.GetKind() == "instance", "JSON round trip is exact")
with open(path) as f:
    doc = json.load(f)
del doc["parameters"]["k4"]
with open(path, "w") as f:
    json.dump(doc, f)
check(not again.Load(path) and "'k4'" in again.GetLastError(), "a model without k4: %r" % again.GetLastError())
check(not again.Load(os.path.join(work, "missing.json")) and "cannot read" in again.GetLastError(),
      "a missing model file: clear error")

# Advisor: every candidate it says meets 30 dB, rendered from a view the
# model was not fitted on (against the converged reference), reaches 30 dB
# within the model's stated error; its cheapest pick is one of them. (Which
# one is cheapest depends on measured times, so every such candidate is
# checked, not only the pick.)
opacity, colour = TF.build(TF.PRESETS["transparent"], volume.GetPointData().GetScalars().GetRange(0))
camera = R.default_camera(volume)
costs = M.measure_costs(volume, opacity, colour, camera, [20, 20], ["bf16", "fp16", "fp32"], 2)
stated = max(stated, M.validated_error_db(model))
rows, best, smallest, narrowest = M.advise(model, costs, 30.0, [1.0, 2.0, 4.0, 8.0], stated)
check(best is not None and best["meets_target"], "the advisor finds a candidate for 30 dB: %s" % (best,))
other = R.default_camera(volume, (2.0, -1.0, 1.0))
ref, _, _ = R.render(volume, opacity, colour, other, [20, 20], {"Precision": 100, "SamplesPerVoxel": 100.0})
worst = None
for r in rows:
    if r["meets_target"]:
        img, _, _ = R.render(volume, opacity, colour, other, [20, 20], {"Format": r["format"], "SamplesPerVoxel": r["s"]})
        snr = R.fidelity(ref, img)["snr_db"]
        worst = snr if worst is None else min(worst, snr)
check(worst is not None and worst >= 30.0 - stated,
      "every advised candidate reaches 30 dB within the stated %.2f dB from an unseen view (worst %.1f dB)"
      % (stated, worst if worst is not None else float("nan")))
check(all(r["predicted_seconds"] > 0 for r in rows), "every candidate has a positive predicted time")
# The advice check (issue 15 item 5) on the rendered landscape: each case's
# outcome follows from the landscape, and the summary counts them.
cases, summary = M.check_advice(model, vti, stated)
print("advice on the small scene (instance model, margin %.2f dB): %s" % (stated, summary))
check(summary["cases"] == 16, "16 cases: targets 30..60 dB x s = 1, 2, 4, 8 (%d)" % summary["cases"])
grid_snr = L.grid(full.GetLandscape())
p_axis, s_axis, _ = L.axes(full.GetLandscape())
consistent = True
for c in cases:
    row = [j for j, x in enumerate(s_axis) if x == c["s"]][0]
    at = {int(round(p)): grid_snr[row][i] for i, p in enumerate(p_axis)}
    true_p = min([p for p, v in at.items() if v >= c["target_db"]], default=0)
    consistent = consistent and c["true_p"] == true_p
    if c["outcome"] == "meets":
        consistent = consistent and at[c["advised_p"]] >= c["target_db"] and c["waste_bits"] == c["advised_p"] - true_p
    if c["outcome"] == "fails":
        consistent = consistent and (c["advised_p"] not in at or at[c["advised_p"]] < c["target_db"])
check(consistent, "every case's outcome, true p and waste follow from the rendered landscape")
check(summary["failures"] == sum(c["outcome"] == "fails" for c in cases), "the summary counts the failures")
check(summary["failure_rate"] <= 0.05, "the advice fails in at most 5%% of the advised cases here (%.0f%%)"
      % (100 * summary["failure_rate"]))
shutil.rmtree(work, ignore_errors=True)
# predict round-trips through the model file: the same bits as the model
# that was saved, and the CSV's numbers read back to them.
tmp_predict = tempfile.mkdtemp()
saved = os.path.join(tmp_predict, "m.json")
m = M.new_model({"k1": 6.1, "k3": -0.12, "k4": 3.2, "m3": 31.0})
check(m.Save(saved), "a model saves")
rows = M.predict(saved, "pqs", list(range(3, 30, 3)), q_values=[6, 10], s_values=[0.5, 2.0, 7.0])
direct = [m.PredictPQS(p, q, s) for s in (0.5, 2.0, 7.0) for q in (6, 10) for p in range(3, 30, 3)]
check([r[3] for r in rows] == direct, "predictions from the saved file equal the model's own (%d points)" % len(rows))
ps = M.predict(saved, "ps", [8, 16, 24], s_values=[1.0, 4.0])
check([r[3] for r in ps] == [m.PredictPS(p, s) for s in (1.0, 4.0) for p in (8, 16, 24)], "p-s predictions too")
csv_path = os.path.join(tmp_predict, "pred.csv")
M.write_prediction_csv(rows, csv_path)
back = [float(l.split(",")[3]) for l in open(csv_path).read().splitlines()[1:]]
check(back == direct, "the CSV holds every digit of the predictions")
octave = M.new_model({"c0": 0.3, "m2": 9.0, "k2": 2.0, "k5": 0.3}, form="octave")
check(octave.Save(saved), "an octave model saves")
rows = M.predict(saved, "pqs", list(range(3, 30, 3)), q_values=[6, 10], s_values=[0.5, 2.0, 7.0])
check([r[3] for r in rows] == [octave.PredictPQS(p, q, s) for s in (0.5, 2.0, 7.0) for q in (6, 10)
                                for p in range(3, 30, 3)], "octave predictions from the saved file equal its own")
try:
    M.predict(saved, "ps", [8], q_values=None, s_values=None)
    check(False, "a p-s prediction without s values is refused")
except R.RenderError as e:
    check("needs s values" in str(e), "a p-s prediction without s values is refused (%s)" % e)
finish("test_models")
