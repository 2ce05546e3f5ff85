#!/usr/bin/env bash
# The advisor and the landscape against a pvserver of 2 MPI ranks on
# localhost (issue 14, item 7): the GUI connects with --server-url, the
# plugin loads on both sides (PV_PLUGIN_PATH), and with real clicks
# (xdotool): Fit runs where the data is (vtkPrecisionRemoteFit, polled; the
# event loop never stalls 250 ms), Compare renders on the server (rank 0)
# and the dock reads its SNRs from the output's data information, a
# landscape runs on the server's ranks and is gathered on rank 0.
#   test_gui_client_server.sh PLUGIN_DIR OUTPUT_PNG
set -euo pipefail
plugin_dir="$1"
shot="$2"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export PDVR_GUI_SCREEN=1600x1200 PDVR_GUI_FILL=1
source "$here/gui_common.sh"

mkdir -p "$work/home" "$work/commands"
export HOME="$work/home" PV_PLUGIN_PATH="$plugin_dir" \
  PDVR_ADVISOR_COMMANDS="$work/commands" PDVR_ADVISOR_READY="$work/ready.json"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
port="$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
mpiexec -np 2 pvserver --server-port="$port" > "$work/pvserver.log" 2>&1 &
extra_pids="$!"
server_listening() { grep -q "Accepting connection" "$work/pvserver.log"; }
wait_for 60 "pvserver on port $port" server_listening || { cat "$work/pvserver.log"; exit 1; }
export PDVR_PARAVIEW_ARGS="--server-url=cs://localhost:$port"
start_paraview "$here/advisor_session.py" "$work/ready.json"

PYTHONPATH="$here/../Python:$here" python3 - "$work" "$shot" <<'PY'
import json, os, subprocess, sys, time
from harness import check, finish
from gui_clicks import Dock
work, shot = sys.argv[1:3]
dock = Dock(work, shot)
job = lambda s: s.get("job", {})

s = dock.wait("the dock", lambda s: "FittedVolume" in s.get("scene", "") and dock.shown("FitButton"))
time.sleep(2)
check(dock.click("FitButton"), "the Fit button is on the screen and was clicked")
s = dock.wait("the fit", lambda s: job(s).get("name") == "Fit" and (job(s).get("running") or s.get("model_state") == 1), 60)
s = dock.wait("the fit to finish", lambda s: not job(s).get("running") and s.get("model_state") == 1, 300)
check(s.get("model_state") == 1 and "on the server" in job(s).get("message", "")
      and "instance model of FittedVolume" in s.get("model_label", ""),
      "Fit ran on the server and its model is used: %s (%s)" % (s.get("model_label"), job(s).get("message")))
# A fit that blocked the event loop would stall it for the whole fit (seconds);
# on a loaded 2-core machine the timers alone are late by up to ~150 ms.
check(job(s).get("longest_stall_ms", 1e9) < 250,
      "the GUI's event loop never stalled 250 ms during the remote fit (longest %.0f ms; the gaps over 100 ms: %s)"
      % (job(s).get("longest_stall_ms", -1),
         [(g["at_ms"], g["gap_ms"]) for g in dock.probe.log("stalls") if g["job"] == "Fit" and g["gap_ms"] > 100]))
check(s.get("chart", {}).get("fit_points_shown", 0) >= 3, "the chart shows the server's fit images (%s)"
      % s.get("chart", {}).get("fit_points_shown"))

check(dock.click("CompareButton"), "the Compare button was clicked")
s = dock.wait("the comparison", lambda s: "measured" in s.get("comparison_result", "") and not job(s).get("running"), 120)
check("measured" in s.get("comparison_result", "") and "instance" in s.get("comparison_result", ""),
      "the comparison rendered on the server: %s" % s.get("comparison_result"))
views = dock.command_result("report-views", "views.json")
difference = [v for v in views.get("views", []) if any(r["producer"] == "PrecisionReferenceComparison" for r in v["shown"])]
check(len(difference) == 1, "its difference image is shown below the volume")
dock.screenshot("")

landscape = dock.command_result("landscape", "landscape.json", 120)
check(landscape.get("remote") and landscape.get("ranks") == 2 and landscape.get("points") == 14,
      "a landscape ran on the server's %s ranks and was gathered once: %s points (7 p x 2 s)"
      % (landscape.get("ranks"), landscape.get("points")))
log = open(os.path.join(work, "paraview.log"), errors="replace").read()
check("Traceback" not in log, "the session script raised nothing")
server_log = open(os.path.join(work, "pvserver.log"), errors="replace").read()
check("ERR|" not in server_log and "Client connected" in server_log, "the server reported no error")
finish("test_gui_client_server")
PY
