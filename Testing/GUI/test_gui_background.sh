#!/usr/bin/env bash
# A slow still frame in the GUI, with real input events (issue 13, items 1
# and 4): ParaView on its own Xvfb with openbox, a Precision Volume in MPFR
# (background_session.py; an exact frame of several seconds). The test
# probe logs every image the mapper casts ("frames") and the GUI's polls:
# the progress shown, the time between two polls and the Cancel button's
# place ("still_frames"). Checked:
#  - the frame is cast in the background, a coarse preview first, with the
#    progress in the status bar, and the event loop answers throughout;
#  - a real drag while it is being cast gets interactive frames at once,
#    and a new still frame follows the release;
#  - a real click on Cancel stops it: no exact frame of that scene, and the
#    status bar says that a preview, not the exact image, is on screen;
#  - the next change's exact frame arrives, every pixel of the view, and
#    the notice goes.
#   test_gui_background.sh PLUGIN_DIR OUTPUT_PNG
set -euo pipefail
plugin_dir="$1"
shot="$2"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/gui_common.sh"

export PV_PLUGIN_PATH="$plugin_dir" PDVR_BACKGROUND_READY="$work/ready.json"
start_paraview "$here/background_session.py" "$work/ready.json"

count() { local n; n="$(probe "len(d['logs'].get('$1', []))")"; echo "${n:-0}"; }
poll_field() { probe "(d['logs'].get('still_frames') or [{}])[-1].get('$1', '')"; }
pending_with_progress() { gui_alive; [ "$(poll_field pending)" = 1 ] && [ "$(poll_field progress_percent)" -gt "${1:-0}" ]; }
idle() { gui_alive; [ "$(count still_frames)" -gt 0 ] && [ "$(poll_field pending)" = 0 ]; }
notice() { probe "d['widgets'].get('PrecisionStillFramePreviewNotice', {}).get('visible', False)"; }

# 1. The session's Render returned; the exact frame is being cast.
wait_for 60 "the still frame in the background, its progress above 5%" pending_with_progress 5 || {
  cat "$work/paraview.log"; exit 1; }
screenshot "${shot%.png}_progress.png"
echo "screenshot while the frame is cast: ${shot%.png}_progress.png"
background="$(python3 -c 'import json,sys; print(" ".join(map(str, json.load(open(sys.argv[1]))["background"])))' \
  "$work/ready.json")"
read -r vx vy vw vh <<< "$(background_rect "${shot%.png}_progress.png" $background)"
echo "render view on the screen: ${vw}x${vh} at ($vx, $vy)"

# 2. A real drag while it is being cast.
before_drag="$(count frames)"
cx=$((vx + vw / 2)); cy=$((vy + vh / 2)); step=$((vw / 40))
xdotool mousemove "$((cx - 4 * step))" "$cy" sleep 0.2 mousedown 1
for i in $(seq -3 4); do
  sleep 0.15
  xdotool mousemove "$((cx + i * step))" "$cy"
done
sleep 0.2
xdotool mouseup 1 mousemove "$((vx + vw + 40))" "$cy"
after_drag="$(count frames)"
sleep 1
wait_for 60 "a new still frame after the drag, progress above 5%" pending_with_progress 5 || true

# 3. A real click on Cancel (where the GUI last placed it).
before_cancel="$(count frames)"
read -r bx by bw bh visible <<< "$(probe "' '.join(map(str, d['logs']['still_frames'][-1]['cancel']))")"
echo "click Cancel at ($((bx + bw / 2)), $((by + bh / 2))), visible $visible"
clicked_ms="$(date +%s%3N)"
xdotool mousemove "$((bx + bw / 2))" "$((by + bh / 2))" sleep 0.3 mousedown 1 sleep 0.1 mouseup 1 sleep 0.2 \
  mousemove 5 5
wait_for 30 "the poll to see no frame pending" idle || true
sleep 3
after_cancel="$(count frames)"
notice_after_cancel="$(notice)"
screenshot "${shot%.png}_cancelled.png"

# 4. A change (two steps of a drag) and its exact frame, to the end.
xdotool mousemove "$cx" "$cy" sleep 0.2 mousedown 1 sleep 0.15 mousemove "$((cx + step))" "$cy" sleep 0.15 \
  mouseup 1 mousemove "$((vx + vw + 40))" "$cy"
sleep 1
wait_for 240 "the exact frame after the last change" idle || true
sleep 1
screenshot "$shot"
echo "screenshot: $shot"
notice_at_end="$(notice)"
echo "frames: $(probe "d['logs']['frames']")"
echo "polls: $(count still_frames); the last: $(probe "d['logs']['still_frames'][-1]")"

PYTHONPATH="$here/../Python" python3 - "$probe" "$notice_after_cancel" "$before_drag" "$after_drag" "$before_cancel" \
  "$after_cancel" "$vw" "$vh" "$work/ready.json" "$work/paraview.log" "$clicked_ms" "$notice_at_end" <<'PY'
import json, sys
from harness import check, finish
probe_path, notice_after_cancel = sys.argv[1:3]
before_drag, after_drag, before_cancel, after_cancel, vw, vh = map(int, sys.argv[3:9])
ready, paraview_log = sys.argv[9:11]
clicked_ms = int(sys.argv[11])
notice_at_end = sys.argv[12]
logs = json.load(open(probe_path))["logs"]
frames, polls = logs["frames"], logs["still_frames"]
for p in polls:
    p["msecs"] = p["poll_msecs"]
check(json.load(open(ready)).get("background_still_frames") == 1,
      "the GUI turned BackgroundStillFrames on for the new representation")
first = frames[:before_drag]
check(len(first) >= 1 and first[0]["background"] and first[0]["image_sample_distance"] > 1,
      "the first image was a coarse preview cast in the background (%s)" % (first[:1],))
shown = [p["progress_percent"] for p in polls if p["pending"]]
check(len(set(shown)) >= 3,
      "the status bar showed the progress (%d distinct values, up to %d%%)" % (len(set(shown)), max(shown or [0])))
drag = frames[before_drag:after_drag + 2]
check(any(f["interactive"] for f in drag),
      "the drag while the frame was cast got interactive frames (%s)" % [(f["interactive"], f["image_sample_distance"]) for f in drag])
cancelled = frames[before_cancel:after_cancel]
check(not any(f["image_sample_distance"] == 1 for f in cancelled),
      "after the click on Cancel no exact frame was cast (%s)" % cancelled)
before_click = [p for p in polls if p["msecs"] < clicked_ms]
after_click = [p for p in polls if p["msecs"] >= clicked_ms]
stopped = next((p for p in after_click if p["pending"] == 0), None)
check(before_click and before_click[-1]["pending"] == 1 and before_click[-1]["progress_percent"] < 100,
      "a frame was being cast when Cancel was clicked (%s)" % (before_click[-1:],))
check(stopped is not None and stopped["msecs"] - clicked_ms < 2000,
      "the click on Cancel stopped it within 2 s (%s ms)" % (stopped["msecs"] - clicked_ms if stopped else None))
check(notice_after_cancel == "True" and stopped is not None and stopped.get("preview_shown"),
      "after the Cancel the status bar says a preview, not the exact image, is on screen (%s)" % notice_after_cancel)
check(notice_at_end == "False", "once the next exact frame is drawn the notice goes (%s)" % notice_at_end)
last = frames[-1] if frames else {}
check(last.get("background") and last.get("image_sample_distance") == 1 and not last.get("interactive")
      and [last.get("width"), last.get("height")] == [vw, vh],
      "the last change's exact frame arrived: every pixel of the %dx%d view (%s)" % (vw, vh, last))
gaps = [p["gap_msecs"] for p in polls if p["pending"]]
longest = max(gaps or [0])
print("longest time between two polls while a frame was cast: %d ms (asked 100 ms), over %d polls"
      % (longest, len(gaps)))
check(gaps and longest < 1000, "the event loop answered at least every second while MPFR frames were cast")
text = open(paraview_log, errors="replace").read()
check("Error in cache state" not in text, "ParaView logged no OpenGL state errors")
finish("test_gui_background")
PY
