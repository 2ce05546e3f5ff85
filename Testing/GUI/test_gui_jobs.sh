#!/usr/bin/env bash
# One job at a time in the Precision Advisor dock (issue 26 item 2), with
# real input events (xdotool under openbox on ParaView's own Xvfb):
#   1. a click on Compare starts the comparison (a p = 100 reference of a
#      40^3 volume: tens of seconds here);
#   2. a click on Fit while it runs is refused, and the dock says so on the
#      screen; no fit runs;
#   3. a click on Cancel stops the Compare (the job that runs): its filter
#      goes, nothing runs afterwards;
#   4. a click on Fit now starts the fit, and a click on Cancel stops it:
#      Cancel always stops the job that runs.
# On main a Fit clicked during a Compare started (fitModel never asked) and
# Cancel then stopped only the Compare: its handler cancelled a running
# Compare and returned, so the fit could not be cancelled.
#   test_gui_jobs.sh PLUGIN_DIR OUTPUT_PNG
set -euo pipefail
plugin_dir="$1"
shot="$2"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export PDVR_GUI_SCREEN=1600x1200 PDVR_GUI_FILL=1
source "$here/gui_common.sh"

mkdir -p "$work/home" "$work/commands"
# An empty render cache: the comparison and the fit must render.
export HOME="$work/home" XDG_CACHE_HOME="$work/home/cache" PV_PLUGIN_PATH="$plugin_dir" \
  PDVR_ADVISOR_COMMANDS="$work/commands" PDVR_ADVISOR_READY="$work/ready.json"
start_paraview "$here/advisor_session.py" "$work/ready.json"

PYTHONPATH="$here/../Python:$here" python3 - "$work" "$shot" <<'PY'
import sys, time
from harness import check, finish
from gui_clicks import Dock
work, shot = sys.argv[1:3]
dock = Dock(work, shot)
job = lambda s: s.get("job", {})

dock.wait("the dock on the volume", lambda s: "FittedVolume" in s.get("scene", "") and dock.shown("CompareButton"))

# 1. Compare.
check(dock.click("CompareButton"), "the Compare button is on the screen and was clicked")
s = dock.wait("the comparison to run", lambda s: job(s).get("running") and job(s).get("name") == "Compare", 60)
check(job(s).get("running") and job(s).get("name") == "Compare", "the comparison runs in the background (%s)"
      % job(s).get("status"))
check(dock.shown("CancelJobButton"), "Cancel is shown and enabled while it runs")

# 2. Fit while it runs: refused, with a message on the screen.
check(dock.click("FitButton", 0.5), "the Fit button was clicked while the comparison runs")
s = dock.wait("the refusal", lambda s: "Fit refused" in job(s).get("refused", ""), 20)
check("Fit refused" in job(s).get("refused", "") and "Compare is running" in job(s).get("refused", ""),
      "the Fit is refused: %s" % job(s).get("refused"))
check("Fit refused" in job(s).get("status", ""), "the dock shows the refusal below the job's progress")
time.sleep(1.0)
s = dock.state()
check(job(s).get("running") and job(s).get("name") == "Compare" and s.get("model_state") == 0,
      "no fit runs: the job is still the Compare and the model the mean one (%s, state %s)"
      % (job(s).get("name"), s.get("model_state")))
dock.screenshot("_refused")

# 3. Cancel: the Compare stops, its filter goes.
t0 = time.time()
check(dock.click("CancelJobButton", 0.2), "Cancel was clicked")
s = dock.wait("the comparison to stop", lambda s: not job(s).get("running"), 60)
check(not job(s).get("running") and job(s).get("name") == "Compare" and "cancelled" in job(s).get("message", ""),
      "Cancel stopped the Compare %.1f s after the click: %s" % (time.time() - t0, job(s).get("message")))
sources = dock.command_result("report-sources", "sources.json").get("sources", [])
check(not any(n.startswith("PrecisionReferenceComparison") for n in sources),
      "the cancelled comparison's filter is gone (%s)" % sources)
time.sleep(2.0)
s = dock.state()
check(not job(s).get("running") and s.get("model_state") == 0, "nothing runs after the Cancel, no fit was made")

# 4. Fit now starts, and Cancel stops it.
check(dock.click("FitButton"), "Fit was clicked with nothing running")
s = dock.wait("the fit to run", lambda s: job(s).get("running") and job(s).get("name") == "Fit", 30)
check(job(s).get("running") and job(s).get("name") == "Fit" and not job(s).get("refused"),
      "the fit runs (not refused): %s" % job(s).get("status"))
dock.click("CancelJobButton", 0.2)
s = dock.wait("the fit to stop", lambda s: not job(s).get("running"), 60)
check(not job(s).get("running") and "cancelled" in job(s).get("message", "") and s.get("model_state") == 0,
      "Cancel stopped the fit: %s" % job(s).get("message"))
dock.screenshot("")
finish("test_gui_jobs")
PY
