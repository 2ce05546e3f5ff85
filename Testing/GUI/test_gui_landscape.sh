#!/usr/bin/env bash
# The SNR Error Landscape as a new user meets it, with real input events
# (xdotool under openbox on ParaView's own Xvfb server):
#   1. ctrl+space (quick launch), "SNR Error", Return: a new landscape over
#      the active volume, which takes its colour map and opacity function;
#      its panel shows the planned renders and time before Apply, and a new
#      p range typed into the panel changes the plan before Apply;
#   2. a click on Apply, and while it runs a click on the status bar's abort
#      button: the run stops, keeps the points done (the rest NaN, noted
#      "not rendered") and Apply lights up again;
#   3. a click on Apply: the run goes on from the cache (only the missing
#      renders) and opens as labelled charts, each in a view made for it:
#      the heat map coloured by SNR in a 2-D view of its own (not the
#      volume's 3-D view), framed on the whole image, p and s axes; the
#      curves in a line chart of SNR against p with a title the view holds,
#      the p axis over the landscape's range and the key bottom right. The
#      screenshot shows them.
#   test_gui_landscape.sh PLUGIN_DIR OUTPUT_PNG
set -euo pipefail
plugin_dir="$1"
shot="$2"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/gui_common.sh"

state="$work/state.json"
export PV_PLUGIN_PATH="$plugin_dir" PDVR_LANDSCAPE_READY="$work/ready.json" PDVR_LANDSCAPE_STATE="$state" \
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
widget_is() { [ "$(probe "d['widgets']['$1']['enabled'] and d['widgets']['$1']['visible']")" = "True" ]; }
click_widget() {
  local x y
  x="$(probe "d['widgets']['$1']['rect'][0] + d['widgets']['$1']['rect'][2] // 2")"
  y="$(probe "d['widgets']['$1']['rect'][1] + d['widgets']['$1']['rect'][3] // 2")"
  xdotool mousemove "$x" "$y" click 1
  echo "clicked $1 at ($x, $y)"
}
fail() { echo "$1"; screenshot "${shot%.png}_failed.png"; cat "$work/paraview.log"; echo "state: $(cat "$state" 2>/dev/null)"; echo "widgets: $(probe "d['widgets']")"; exit 1; }

# 1. The filter from the quick launch (its dialog has the keyboard once it
# is up; pressed again if the first press came before the window took keys).
xdotool windowactivate --sync "$window" > /dev/null 2>&1 || true
for attempt in 1 2 3; do
  xdotool key --window "$window" ctrl+space
  quick_launch_up() { [ "$(xdotool getwindowfocus getwindowname 2>/dev/null)" = "Dialog" ]; }
  wait_for 5 "the quick-launch dialog" quick_launch_up && break
done
xdotool type --delay 30 "SNR Error"
sleep 0.5
xdotool key Return
plan_shown() { gui_alive; widget_is Accept && [ -n "$(probe "'renders' in d['widgets']['LandscapePlanText']['text'] and 'about' in d['widgets']['LandscapePlanText']['text'] or ''")" ]; }
wait_for 60 "the new landscape's panel with its plan" plan_shown || fail "no landscape panel"
plan="$(probe "d['widgets']['LandscapePlanText']['text']")"
echo "plan: $plan"
# A p range typed into the panel (its first field, then Tab): the plan
# follows before Apply. Then the default again.
type_p_from() {
  local x y
  x="$(probe "d['widgets']['PrecisionRange']['rect'][0] + d['widgets']['PrecisionRange']['rect'][2] // 4")"
  y="$(probe "d['widgets']['PrecisionRange']['rect'][1] + d['widgets']['PrecisionRange']['rect'][3] // 2")"
  xdotool mousemove "$x" "$y" click --repeat 3 1 sleep 0.3 key ctrl+a type --delay 50 "$1"
  xdotool key Tab
}
type_p_from 10
replanned() { gui_alive; [ "$(probe "d['widgets']['LandscapePlanText']['text'].split(' ')[0]")" = 192 ]; }
wait_for 10 "the plan of p 10..32 before Apply" replanned || fail "the plan did not follow the new p range: $(probe "d['widgets']['LandscapePlanText']['text'][:60]")"
replan="$(probe "d['widgets']['LandscapePlanText']['text']")"
echo "plan of p 10..32: $replan"
type_p_from 2
back() { gui_alive; [ "$(probe "d['widgets']['LandscapePlanText']['text'].split(' ')[0]")" = 256 ]; }
wait_for 10 "the plan of the defaults again" back || fail "the plan did not come back"
screenshot "${shot%.png}_plan.png"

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

PYTHONPATH="$here/../Python" python3 - "$plan" "$aborted" "$final" "$work/paraview.log" "$replan" <<'PY'
import json, re, sys
from harness import check, finish
plan, aborted, final, log = sys.argv[1], json.loads(sys.argv[2])["landscape"], json.loads(sys.argv[3])["landscape"], sys.argv[4]
replan = sys.argv[5]
check(replan.startswith("192 renders (184 points, 8 references)"),
      "a p range of 10..32 typed into the panel changes the plan before Apply (%s)" % replan[:60])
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
heat = [s for s in heat if s.get("visible")]
check(heat and heat[0].get("mode") == "2D" and heat[0].get("grid") and heat[0].get("x_title") == "p (bits)"
      and heat[0].get("y_title") == "s (samples\nper voxel)",
      "the heat map: coloured by SNR_dB in a 2-D view, axes 'p (bits)' and 's (samples per voxel)' (%s)" % heat)
check(heat and not heat[0]["others"],
      "the heat map has a view of its own, not the volume's 3-D view (it also shows %s)" % (heat[0]["others"] if heat else "-"))
hidden = [s for s in shown if s["view"] == "RenderView" and s["others"] and s.get("visible")]
check(not hidden, "nothing of the landscape is drawn in the volume's view (%s)" % hidden)
tabs = sorted(set(s["tab"] for s in heat + chart))
check(len(tabs) == 1 and tabs[0] and tabs[0] != final["volume_tab"],
      "the heat map and the curves share a layout tab of their own (%s), the volume's (%s) keeps its whole view"
      % (tabs, final["volume_tab"]))
if heat and "frame" in heat[0]:
    f = heat[0]["frame"]
    img, seen = f["image"], f["seen"]
    inside = img[0] >= seen[0] - 1e-6 and img[1] <= seen[1] + 1e-6 and img[2] >= seen[2] - 1e-6 and img[3] <= seen[3] + 1e-6
    fill = max((img[1] - img[0]) / (seen[1] - seen[0]), (img[3] - img[2]) / (seen[3] - seen[2]))
    tall = (img[3] - img[2]) / (seen[3] - seen[2])
    check(f["parallel"] and inside and fill > 0.5 and tall > 0.2,
          "the heat map is framed: the whole image in view, filling %.0f%% of it, %.0f%% of its height (%s)"
          % (100 * fill, 100 * tall, f))
check(chart and chart[0]["x_array"] == "p" and chart[0]["use_index"] == 0 and chart[0]["bottom"] == "p (bits)"
      and chart[0]["left"] == "SNR (dB)", "the curves: a line chart of SNR against p (%s)" % chart)
if chart:
    c = chart[0]
    check(c["title"] == "SNR against p, a line per s" and c["title_size"] <= 12,
          "the chart's title is short and small enough for the view (%r at %d pt)" % (c["title"], c["title_size"]))
    check(c["x_range"] == [1, c["p_range"][0], c["p_range"][1]],
          "its p axis runs over the landscape's range %s, not a rounded one (%s)" % (c["p_range"], c["x_range"]))
    check(c["legend"] == 0, "its key is top left, where the rising curves are not (LegendLocation %d)" % c["legend"])
    check(c["labels"] and all(l.startswith("s=") for l in c["labels"]),
          "the key names each curve by its s alone (%s)" % c["labels"])
text = open(log, errors="replace").read()
check("ERR|" not in text, "no error in ParaView's log (%d)" % text.count("ERR|"))
finish("test_gui_landscape")
PY
