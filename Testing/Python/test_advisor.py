"""pvpython: vtkPrecisionAdvisor, what the Precision Advisor dock advises
with (issue 14, items 1 and 2).

A fit runs in the background (StartFit returns at once; the caller polls)
and reports its progress; a fitted model is used only for the scene it was
fitted on: another transfer function, array, q or camera kind makes it
stale (the mean model is used, with the reason), another data set never
sees it, and returning to the fitted scene restores it. A cancel stops the
fit within one render and keeps what was rendered in the cache.
"""
import json
import math
import os
import shutil
import time

from precisiondvr import transfer_function as TF
from precisiondvr_vtk.PrecisionDVRLandscape import vtkPrecisionAdvisor, vtkPrecisionFrameCost
from precisiondvr_vtk.PrecisionDVRRendering import vtkPrecisionSceneSettings

from harness import check, finish, small_scene

work, cache, volume, tf = small_scene("advisor")
other_tf = json.dumps(TF.PRESETS["opaque"]) if "opaque" in TF.PRESETS else tf.replace("0.05", "0.06")
check(other_tf != tf, "a second transfer function for the stale checks")

a = vtkPrecisionAdvisor()
a.SetScene("7", "MarschnerLobb1", "MarschnerLobb", tf, 0, False)
check(a.GetModelState() == a.MEAN and a.GetModel().GetKind() == "mean" and a.GetStaleReason() == "",
      "before any fit: the mean model (%s)" % a.GetModelDescription())

# 1. A background fit with progress.
t0 = time.perf_counter()
started = a.StartFit(volume, 24, cache)
start_seconds = time.perf_counter() - t0
check(started and start_seconds < 0.5, "StartFit returns at once (%.3f s)" % start_seconds)
check(not a.StartFit(volume, 24, cache) and "already running" in a.GetLastError(),
      "a second fit is refused while one runs: %s" % a.GetLastError())
states, points = set(), []
while True:
    s = a.PollFit()
    states.add(s)
    points.append(a.GetFitPointsDone())
    if s != a.FIT_RUNNING:
        break
    time.sleep(0.01)
fit_seconds = time.perf_counter() - t0
check(a.FIT_RUNNING in states and s == a.FIT_DONE, "the fit ran in the background and finished (%.2f s)" % fit_seconds)
check(len(set(points)) >= 3 and points == sorted(points) and points[-1] >= 5,
      "its progress counts the images as they finish (%d distinct counts, %d images)" % (len(set(points)), points[-1]))
check(a.GetModelState() == a.FITTED and a.GetModel().GetKind() == "instance"
      and "instance model of MarschnerLobb1" in a.GetModelDescription(),
      "the fitted scene uses the instance model: %s" % a.GetModelDescription())
check(a.PollFit() == a.FIT_IDLE, "a finished fit is reported once")
fitted_k1 = a.GetModel().GetParameter("k1")
# The images the fit used, for the dock's chart: p, q, s and their SNR.
images = [[a.GetFitImage(i, c) for c in range(4)] for i in range(a.GetNumberOfFitImages())]
check(len(images) == a.GetModel().GetImagesUsed() and all(2 <= im[0] <= 100 and im[2] > 0 for im in images)
      and any(math.isfinite(im[3]) for im in images),
      "the fit keeps its %d images (p, q, s, SNR) for the chart" % len(images))

# 2. Stale: each thing the fit depends on.
for args, what in (((tf.replace("0.05", "0.07"), 0, False), "the transfer function"),
                   ((tf, 8, False), "the quantization q (0 -> 8)"),
                   ((tf, 0, True), "the camera (now parallel projection)")):
    a.SetScene("7", "MarschnerLobb1", "MarschnerLobb", *args)
    check(a.GetModelState() == a.STALE and a.GetStaleReason().startswith(what)
          and a.GetModel().GetKind() == "mean" and a.GetNumberOfFitImages() == 0,
          "changing %s makes the fit stale and the mean model is used: %s" % (what, a.GetStaleReason()))
a.SetScene("7", "MarschnerLobb1", "Other", tf, 0, False)
check(a.GetModelState() == a.STALE and "scalar array (MarschnerLobb -> Other)" in a.GetStaleReason(),
      "another array: %s" % a.GetStaleReason())
a.SetScene("7", "MarschnerLobb1", "MarschnerLobb", tf, 0, False)
check(a.GetModelState() == a.FITTED and a.GetModel().GetParameter("k1") == fitted_k1,
      "back to the fitted scene: the same instance model again")

# 3. Another data set never sees it; the first keeps its own.
a.SetScene("9", "Wavelet1", "RTData", tf, 0, False)
check(a.GetModelState() == a.MEAN and a.GetModel().GetKind() == "mean" and a.GetModel().GetForm() == "octave"
      and a.GetModelDescription() == "octave form's mean model (our training scenes)",
      "another data set gets the mean model: %s" % a.GetModelDescription())
check(a.SetModelForm("paper") and a.GetModel().GetForm() == "paper"
      and a.GetModelDescription() == "paper's mean model (Table 3)", "the paper's form on request: %s"
      % a.GetModelDescription())
check(not a.SetModelForm("cubic") and "cubic" in a.GetLastError(), "an unknown form is refused by name")
check(a.SetModelForm("octave") and a.GetModel().GetForm() == "octave", "back to the octave form")
a.SetScene("7", "MarschnerLobb1", "MarschnerLobb", tf, 0, False)
check(a.GetModelState() == a.FITTED, "the first data set keeps its fit")
check(a.GetModel().GetForm() == "octave", "the fit is of the advisor's form (octave)")
a.SetModelForm("paper")
check(a.GetModelState() == a.MEAN, "in the paper's form the octave fit is not used")
a.SetModelForm("octave")
check(a.GetModelState() == a.FITTED and a.GetModel().GetParameter("k1") == fitted_k1,
      "back in the octave form its fit is found again")

# 4. Cancel within one render, without a cache (every image renders).
a.SetScene("7", "MarschnerLobb1", "MarschnerLobb", other_tf, 0, False)
check(a.StartFit(volume, 64, ""), "a second fit starts")
while a.GetFitPointsDone() < 1 and a.PollFit() == a.FIT_RUNNING:
    time.sleep(0.005)
t0 = time.perf_counter()
a.CancelFit()
result = a.WaitForFit()
cancel_seconds = time.perf_counter() - t0
check(result == a.FIT_CANCELLED and "cancelled" in a.GetLastError(),
      "CancelFit stops the fit (%s, %.3f s after the request)" % (a.GetLastError(), cancel_seconds))
check(cancel_seconds < 2.0, "within one render (%.3f s)" % cancel_seconds)
check(a.GetModelState() == a.MEAN or a.GetModelState() == a.STALE,
      "a cancelled fit installs nothing (state %d)" % a.GetModelState())

# 4b. The scene's lighting (issue 27 item 9): an unlit fit is stale for the
# lit scene; a fit of the lit scene renders it lit (other SNRs at the same
# p and s) and is in turn stale for the unlit one.
a.SetScene("7", "MarschnerLobb1", "MarschnerLobb", tf, 0, False)
check(a.GetModelState() == a.FITTED, "the unlit scene's fit again")
lit = vtkPrecisionSceneSettings()
lit.SetShade(True)
lit.SetLighting(vtkPrecisionSceneSettings.LIGHT_KIT)
a.SetSceneSettings(lit)
check(a.GetModelState() == a.STALE and "lighting" in a.GetStaleReason() and "plain -> shade (light kit" in a.GetStaleReason(),
      "Shade on: the unlit fit is stale (%s)" % a.GetStaleReason())
check(a.StartFit(volume, 24, cache) and a.WaitForFit() == a.FIT_DONE and a.GetModelState() == a.FITTED,
      "a fit of the lit scene (%s)" % a.GetLastError())
lit_images = {(im[0], im[2]): im[3] for im in ([a.GetFitImage(i, c) for c in range(4)]
                                               for i in range(a.GetNumberOfFitImages()))}
unlit_images = {(im[0], im[2]): im[3] for im in images}
common = [k for k in lit_images if k in unlit_images and math.isfinite(unlit_images[k])]
check(len(common) >= 3 and all(lit_images[k] != unlit_images[k] for k in common),
      "the lit fit's images are lit: another SNR at each of %d common (p, s)" % len(common))
a.SetSceneSettings(vtkPrecisionSceneSettings())
check(a.GetModelState() == a.STALE and "shade (light kit" in a.GetStaleReason() and "-> plain" in a.GetStaleReason(),
      "Shade off: the lit fit is stale (%s)" % a.GetStaleReason())

# 5. Forget (the source was deleted) and a loaded model.
a.SetScene("7", "MarschnerLobb1", "MarschnerLobb", tf, 0, False)
a.Forget("7")
check(a.GetModelState() == a.MEAN, "a forgotten data set has no fit")
path = os.path.join(work, "model.json")
with open(path, "w") as f:
    f.write('{"kind": "mean"}')
loaded = a.LoadModel(path)
check(loaded or "could not load" in a.GetLastError(), "LoadModel reads a file or says why: %s" % a.GetLastError())
check(not a.LoadModel(os.path.join(work, "missing.json")) and "could not load" in a.GetLastError(),
      "a missing model file is refused: %s" % a.GetLastError())

# 6. What a format costs per sample on this machine (the dock's frame times).
measure = vtkPrecisionFrameCost.MeasureSecondsPerSample
costs = {f: measure(f, 24, 1) for f in ("fp64", "fp32", "fp16")}
check(all(0 < c < 1e-5 for c in costs.values()), "costs per sample measured: %s ns"
      % ", ".join("%s %.1f" % (f, c * 1e9) for f, c in costs.items()))
mpfr = vtkPrecisionFrameCost.MeasureSecondsPerSample("custom", 100, 1)
check(mpfr > 5 * costs["fp64"], "p = 100 (MPFR) costs more than 5x fp64 (%.0f ns)" % (mpfr * 1e9))
check(math.isnan(vtkPrecisionFrameCost.MeasureSecondsPerSample("fp7", 24, 1)), "an unknown format has no cost")
fp8 = vtkPrecisionFrameCost.MeasureSecondsPerSample("fp8-e4m3", 24, 1)
check(0 < fp8 < 1e-5, "fp8 takes every sample too (no skipping of its zero opacities): %.1f ns" % (fp8 * 1e9))
check(vtkPrecisionFrameCost.PredictFrameSeconds(0.5, 2e-8, 4e-8) == 1.0
      and math.isnan(vtkPrecisionFrameCost.PredictFrameSeconds(0.0, 2e-8, 4e-8)),
      "a frame of 0.5 s at cost 20 ns takes 1 s at 40 ns; no frame, no prediction")
shutil.rmtree(work, ignore_errors=True)
finish("test_advisor")
