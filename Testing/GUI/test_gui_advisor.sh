#!/usr/bin/env bash
# The Precision Advisor dock in the real ParaView GUI (issues 14 and 26):
# ParaView on its own Xvfb with openbox, advisor_session.py's two sources,
# and real clicks (xdotool) on the dock's widgets where the test probe says
# they are. Before a fit the octave form's mean model is the descriptor
# mean model of the scene; a fit runs in the background (the GUI's event
# loop never stalls 250 ms) and Cancel stops it; a fit finishes and is
# used; another colour preset makes it stale ("Re-fit"), and a click
# re-fits; the other data set never shows it, and going back restores it;
# Compare renders the view against p = 100 and shows the difference image
# in a view below; the comparison is marked stale after a colour-map change
# (its chart marker goes) and is not shown for the other data set; the
# chart's key is below the plot and the frame-time page's axis has a few
# ticks; the paper's form can be chosen; with every source deleted the
# dock shows nothing. Screenshots of the dock are kept next to OUTPUT_PNG.
#   test_gui_advisor.sh PLUGIN_DIR OUTPUT_PNG
set -euo pipefail
plugin_dir="$1"
shot="$2"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# A screen large enough to show the dock's chart below its controls.
export PDVR_GUI_SCREEN=1600x1200 PDVR_GUI_FILL=1
source "$here/gui_common.sh"

mkdir -p "$work/home" "$work/commands"
# An empty render cache (the fits must render).
export HOME="$work/home" XDG_CACHE_HOME="$work/home/cache" PV_PLUGIN_PATH="$plugin_dir" \
  PDVR_ADVISOR_COMMANDS="$work/commands" PDVR_ADVISOR_READY="$work/ready.json"
start_paraview "$here/advisor_session.py" "$work/ready.json"

PYTHONPATH="$here/../Python:$here" python3 - "$work" "$shot" <<'PY'
import json, os, subprocess, sys, time
from harness import check, finish
from gui_clicks import Dock
work, shot = sys.argv[1:3]
dock = Dock(work, shot)
state, wait, click, command, screenshot = dock.state, dock.wait, dock.click, dock.command, dock.screenshot
job = lambda s: s.get("job", {})
fitting = lambda s: job(s).get("running") and job(s).get("name") == "Fit"

s = wait("the dock", lambda s: "FittedVolume" in s.get("scene", "") and s.get("descriptors") == "known"
         and dock.shown("FitButton"))
time.sleep(2)  # the window laid out
s = state()
check(s.get("model_state") == 0 and s.get("model") == "descriptor" and s.get("model_form") == "octave",
      "before a fit: the descriptor mean model of the scene (%s)" % s.get("model_label"))
check(abs(s.get("uncertainty_db", 0) - 3.7) < 1e-9, "its validated error is the uncertainty (%.1f dB)"
      % s.get("uncertainty_db", -1))

# Fit, then Cancel while it renders.
check(click("FitButton"), "the Fit button is on the screen and was clicked")
s = wait("the fit to start", lambda s: fitting(s) and dock.shown("CancelJobButton"))
check(fitting(s), "the fit runs in the background, with the Cancel button")
t0 = time.time()
click("CancelJobButton", 0.2)
s = wait("the cancel", lambda s: not job(s).get("running"))
check("cancelled" in job(s).get("message", "") and s.get("model_state") == 0,
      "Cancel stopped the fit %.1f s after the click: %s" % (time.time() - t0, job(s).get("message")))

# Fit to the end; the event loop stays responsive.
click("FitButton")
s = wait("the fit", lambda s: fitting(s) or s.get("model_state") == 1, 30)
s = wait("the fit to finish", lambda s: not job(s).get("running"), 300)
check(s.get("model_state") == 1 and "instance model of FittedVolume" in s.get("model_label", ""),
      "the fit finished and is used: %s (%s)" % (s.get("model_label"), job(s).get("message")))
# A fit that blocked the event loop would stall it for the whole fit (seconds);
# on a loaded 2-core machine the timers alone are late by up to ~150 ms.
xdg = os.path.join(work, "home", "cache", "precisiondvr", "renders")
home_cache = os.path.join(work, "home", ".cache", "precisiondvr")
check(os.path.isdir(xdg) and os.listdir(xdg) and not os.path.exists(home_cache),
      "the fit's renders are cached under $XDG_CACHE_HOME, the landscape's rule (%d entries; ~/.cache/precisiondvr %s)"
      % (len(os.listdir(xdg)) if os.path.isdir(xdg) else 0, "exists" if os.path.exists(home_cache) else "absent"))
check(job(s).get("longest_stall_ms", 1e9) < 250,
      "the GUI's event loop never stalled 250 ms during the fit (longest %.0f ms, fit %.1f s)"
      % (job(s).get("longest_stall_ms", -1), s.get("last_fit_seconds", -1)))
screenshot("_fitted")

# Another colour preset: stale, with the reason; Re-fit on one click.
command("edit-tf")
s = wait("the stale notice", lambda s: s.get("model_state") == 2 and s.get("descriptors") == "known", 30)
check(s.get("model_state") == 2 and "transfer function" in s.get("stale_reason", "")
      and s.get("model") == "descriptor" and s.get("fit_button") == "Re-fit",
      "a new colour map makes the fit stale: '%s'; the mean model advises; the button says %s"
      % (s.get("stale_reason"), s.get("fit_button")))
screenshot("_stale")
click("FitButton")
s = wait("the re-fit", lambda s: not job(s).get("running") and s.get("model_state") == 1, 300)
check(s.get("model_state") == 1, "Re-fit fitted the new transfer function (%s)" % job(s).get("message"))

# The other data set never shows this fit; back, and it is there.
command("select-other")
s = wait("the other data set", lambda s: "SecondVolume" in s.get("scene", ""), 30)
check(s.get("model_state") == 0 and "instance" not in s.get("model_label", ""),
      "the other data set gets the mean model: %s" % s.get("model_label"))
command("select-first")
s = wait("the fitted data set", lambda s: "FittedVolume" in s.get("scene", ""), 30)
check(s.get("model_state") == 1, "back on the fitted data set, its model again: %s" % s.get("model_label"))
screenshot("")

# Compare with the reference: the view at its format against p = 100, the
# difference image in a new view below it, measured beside predicted.
check(click("CompareButton"), "the Compare button is on the screen and was clicked")
s = wait("the comparison", lambda s: "measured" in s.get("comparison_result", "") and not job(s).get("running"), 240)
result = s.get("comparison_result", "")
check("measured" in result and "predicted" in result and "instance" in result and not s.get("comparison_stale"),
      "the dock shows the measured SNR beside the instance model's prediction: %s" % result)
check("Where the error comes from, each stage alone in fp64: " in result and "position" in result
      and "compositing" in result, "and which stage the error comes from")
check(0 <= job(s).get("longest_stall_ms", -1) < 250,
      "the comparison rendered in the background: the event loop's longest stall %.0f ms"
      % job(s).get("longest_stall_ms", -1))
views = dock.command_result("report-views", "views.json").get("views", [])
difference = [v for v in views if any(r["producer"] == "PrecisionReferenceComparison" for r in v["shown"])]
check(len(views) == 2 and len(difference) == 1 and difference[0]["shown"][0]["array"] == "Log10Error"
      and difference[0]["shown"][0]["representation"] == "Slice",
      "a second view shows the difference image as a slice coloured by Log10Error (%s)" % json.dumps(views))
volume = [v for v in views if v not in difference]
check(volume and difference and volume[0]["size"][0] == difference[0]["size"][0]
      and volume[0]["size"][1] < volume[0]["size"][0] * 1.5,
      "the difference view is below the volume's, as wide (the volume is not clipped at its sides): %s"
      % [v["size"] for v in views])
s = state()
check("FittedVolume" in s.get("scene", ""), "the dock still advises on the volume after Compare")
screenshot("_compared")

# The chart: the model against p at the view's s with the fit's images, the
# operating point and the comparison's measured SNR; its key below the plot.
chart = s.get("chart", {})
check(chart.get("page") == 0 and chart.get("fit_points_shown", 0) >= 3 and chart.get("operating_p") == 24
      and chart.get("measured_shown") and chart.get("plots", 0) >= 8,
      "the chart draws the model, %d fit images, ridge IV at p = %.1f, the operating point p = %s and the measured SNR"
      % (chart.get("fit_points_shown", -1), chart.get("ridge_p", -1), chart.get("operating_p")))
check(chart.get("legend_inside") is False and len(chart.get("key", [])) == chart.get("plots"),
      "the key lists every plot below the chart, none inside it (%d entries)" % len(chart.get("key", [])))

# Then, chosen with real clicks and keys, every format against its predicted frame time.
click("ChartPage")
subprocess.run(["xdotool", "key", "--delay", "200", "Down", "Down", "Return"], check=True)
s = wait("the frame-time page", lambda s: s.get("chart", {}).get("page") == 2
         and len(s.get("chart", {}).get("pareto", [])) >= 5 and s.get("frame_seconds", 0) > 0, 60)
pareto = s.get("chart", {}).get("pareto", [])
front = [p["format"] for p in pareto if p["front"]]
check(len(pareto) >= 5 and s.get("frame_seconds", 0) > 0 and front,
      "the frame-time page: %d formats at the view's still frame of %.3f s scaled by their measured costs; "
      "Pareto front %s" % (len(pareto), s.get("frame_seconds", 0), ", ".join(front)))
times = {p["format"]: p["time"] for p in pareto}
check(all(t > 0 for t in times.values()) and times.get("fp32", 0) < times.get("fp64", 0),
      "measured costs: fp32 %.3g s < fp64 %.3g s a frame" % (times.get("fp32", 0), times.get("fp64", 0)))
check(abs(s.get("chart", {}).get("view_time", 0) - s.get("frame_seconds", -1)) < 1e-12,
      "the view's own point (custom p = 24) sits at its measured still frame (%.3f s)" % s.get("frame_seconds", 0))
ticks = s.get("chart", {}).get("x_tick_labels", [])
check(2 <= len(ticks) <= 6, "the frame-time axis has a few round ticks, not overlapping ones (%s)" % ticks)
screenshot("_chart_time")

# A new colour map: the comparison is stale (it measured another scene),
# and its marker leaves the chart; another data set does not show it.
subprocess.run(["xdotool", "key", "--delay", "200", "Up", "Up", "Return"], check=True)
command("edit-tf-again")
s = wait("the stale comparison", lambda s: "transfer function" in s.get("comparison_stale", ""), 30)
check("transfer function" in s.get("comparison_stale", "") and "Stale" in s.get("comparison_result", "")
      and not s.get("chart", {}).get("measured_shown"),
      "after a colour-map change the comparison is marked stale (%s) and its chart marker is gone"
      % s.get("comparison_stale"))
command("select-other")
s = wait("the other data set", lambda s: "SecondVolume" in s.get("scene", ""), 30)
check(s.get("comparison_result") == "" and not s.get("chart", {}).get("measured_shown"),
      "with the other data set active no comparison is shown (%r)" % s.get("comparison_result"))
command("select-first")
wait("the fitted data set", lambda s: "FittedVolume" in s.get("scene", ""), 30)

# The paper's form, chosen in the dock: its mean model advises.
click("ModelForm")
subprocess.run(["xdotool", "key", "--delay", "200", "Down", "Return"], check=True)
s = wait("the paper's form", lambda s: s.get("model_form") == "paper", 30)
check(s.get("model_form") == "paper" and "paper's mean model" in s.get("model_label", ""),
      "the paper's form is chosen in the dock: %s" % s.get("model_label"))

# Nothing loaded, nothing shown.
command("delete-all")
s = wait("an empty pipeline", lambda s: s.get("scene_kind") == 0, 30)
check(s.get("formats") == 0 and s.get("suggestion") == "" and s.get("comparison_result") == ""
      and s.get("chart", {}).get("plots", 0) == 0,
      "with nothing loaded the dock shows no advice, chart or comparison (%s)" % s.get("scene"))
log = open(os.path.join(work, "paraview.log"), errors="replace").read()
check("Traceback" not in log, "the session script raised nothing")
# Nothing the fit thread did reached ParaView's output window (a message
# from it once left the GUI deaf to clicks).
check("vtkSNRLandscape" not in log and "render aborted" not in log,
      "the fits reported nothing to ParaView's output (a cancel is not an error)")
finish("test_gui_advisor")
PY
