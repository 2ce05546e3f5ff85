#!/usr/bin/env bash
# The SNR Error Landscape as a new user meets it, with real input events
# (xdotool under openbox on ParaView's own Xvfb server):
#   1. ctrl+space (quick launch), "SNR Error", Return: a new landscape over
#      the active volume, which takes its colour map and opacity function;
#      its panel shows the planned renders and time before Apply;
#   2. a click on Apply, and while it runs a click on the status bar's abort
#      button: the run stops, keeps the points done (the rest NaN, noted
#      "not rendered") and Apply lights up again;
#   3. a click on Apply: the run goes on from the cache (only the missing
#      renders) and opens as labelled charts: the heat map coloured by SNR
#      in a 2-D view with a p axis, the curves in a line chart of SNR
#      against p. The screenshot shows them.
#   test_gui_landscape.sh PLUGIN_DIR OUTPUT_PNG
set -euo pipefail
plugin_dir="$1"
shot="$2"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/gui_common.sh"

state="$work/state.json"
widgets="$work/widgets.json"
export PV_PLUGIN_PATH="$plugin_dir" PDVR_LANDSCAPE_READY="$work/ready.json" PDVR_LANDSCAPE_STATE="$state" \
  PDVR_WIDGET_STATE="$widgets" PDVR_WIDGET_NAMES="Accept,AbortButton,LandscapePlanText" \
  XDG_CACHE_HOME="$work/xdg" PYTHONPATH="$PYTHONPATH:$(echo "$(cd "$plugin_dir/../../.." && pwd)"/lib/python3*/site-packages)"
start_paraview "$here/landscape_session.py" "$work/ready.json"

# value FILE EXPRESSION: a Python expression over the JSON in FILE as "d".
value() { python3 -c 'import json,sys
try:
    d = json.load(open(sys.argv[1]))
except Exception:
    d = {}
try:
    print(eval(sys.argv[2]))
except Exception:
    print("")' "$1" "$2"; }
widget_is() { [ "$(value "$widgets" "d['$1']['enabled'] and d['$1']['visible']")" = "True" ]; }
click_widget() {
  local x y
  x="$(value "$widgets" "d['$1']['rect'][0] + d['$1']['rect'][2] // 2")"
  y="$(value "$widgets" "d['$1']['rect'][1] + d['$1']['rect'][3] // 2")"
  xdotool mousemove "$x" "$y" click 1
  echo "clicked $1 at ($x, $y)"
}
fail() { echo "$1"; screenshot "${shot%.png}_failed.png"; cat "$work/paraview.log"; echo "state: $(cat "$state" 2>/dev/null)"; echo "widgets: $(cat "$widgets" 2>/dev/null)"; exit 1; }

# 1. The filter from the quick launch.
xdotool windowactivate --sync "$window" > /dev/null 2>&1 || true
xdotool key --window "$window" ctrl+space
sleep 1
xdotool type --delay 30 "SNR Error"
sleep 0.5
xdotool key Return
plan_shown() { gui_alive; widget_is Accept && [ -n "$(value "$widgets" "'renders' in d['LandscapePlanText']['text'] and 'about' in d['LandscapePlanText']['text'] or ''")" ]; }
wait_for 60 "the new landscape's panel with its plan" plan_shown || fail "no landscape panel"
plan="$(value "$widgets" "d['LandscapePlanText']['text']")"
echo "plan: $plan"

# 2. Apply, then abort it from the status bar once a few points are done.
click_widget Accept
running() { gui_alive; widget_is AbortButton; }
wait_for 60 "the run to start (abort button enabled)" running || fail "the landscape did not start"
sleep 4
click_widget AbortButton
stopped() { gui_alive; [ -n "$(value "$state" "'aborted after' in d['landscape']['last_error'] or ''")" ]; }
wait_for 120 "the aborted run's outputs" stopped || fail "the run was not aborted"
aborted="$(cat "$state")"
echo "after the abort: $aborted"
sleep 1
screenshot "${shot%.png}_aborted.png"
relit() { gui_alive; widget_is Accept; }
wait_for 30 "Apply to light up again" relit || fail "Apply stayed greyed after the abort"

# 3. Apply again: the rest, from the cache.
click_widget Accept
done_run() { gui_alive; [ "$(value "$state" "d['landscape']['last_error'] == '' and d['landscape']['rows'] > 0")" = "True" ]; }
wait_for 300 "the completed run" done_run || fail "the second run did not complete"
sleep 3
screenshot "$shot"
echo "screenshot: $shot"
final="$(cat "$state")"
echo "after the second Apply: $final"

PYTHONPATH="$here/../Python" python3 - "$plan" "$aborted" "$final" "$work/paraview.log" <<'PY'
import json, re, sys
from harness import check, finish
plan, aborted, final, log = sys.argv[1], json.loads(sys.argv[2])["landscape"], json.loads(sys.argv[3])["landscape"], sys.argv[4]
m = re.match(r"(\d+) renders \((\d+) points, (\d+) references\)", plan)
check(m and int(m.group(1)) == 256 and "about" in plan and "ns a sample" in plan,
      "before Apply the panel plans 256 renders of the defaults and a time (%s)" % plan[:90])
check(aborted["json_is_the_volumes"], "the new landscape took the volume's colour map and opacity (%s)"
      % aborted.get("json_error", "same points"))
done = aborted["rows"] - aborted["not_rendered"]
check(aborted["rows"] == 248 and 0 < done < 248 and aborted["images_rendered"] < 256,
      "the abort stopped the run: %d of 248 points done, %d 'not rendered', %d renders"
      % (done, aborted["not_rendered"], aborted["images_rendered"]))
check(final["rows"] == 248 and final["not_rendered"] == 0 and final["cache_hits"] == done
      and final["images_rendered"] == 256 - aborted["images_rendered"],
      "Apply again completed it, taking the %d points done from the cache (%d rendered now, %d cache hits)"
      % (done, final["images_rendered"], final["cache_hits"]))
shown = final["shown"]
heat = [s for s in shown if s["view"] == "RenderView" and s.get("colour") == "SNR_dB"]
chart = [s for s in shown if s["view"] == "XYChartView"]
check(heat and heat[0].get("mode") == "2D" and heat[0].get("x_title") == "p (bits)",
      "the heat map: coloured by SNR_dB in a 2-D view, x axis 'p (bits)' (%s)" % heat)
check(chart and chart[0]["x_array"] == "p" and chart[0]["use_index"] == 0 and chart[0]["bottom"] == "p (bits)"
      and chart[0]["left"] == "SNR (dB)", "the curves: a line chart of SNR against p (%s)" % chart)
text = open(log, errors="replace").read()
check("ERR|" not in text, "no error in ParaView's log (%d)" % text.count("ERR|"))
finish("test_gui_landscape")
PY
