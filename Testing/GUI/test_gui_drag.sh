#!/usr/bin/env bash
# Level of detail under a real mouse drag: ParaView on its own Xvfb server
# with a window manager (openbox), a Precision Volume set up by
# drag_session.py, and a left-button drag in the render view by xdotool
# (real X input events, as a user's). The test probe logs every image the
# mapper casts (its FrameCastEvent); the frames cast during the drag must be interactive and
# coarse (image sample distance > 1), the last one a still frame casting
# every pixel of the view. A screenshot of the screen after the drag is kept.
#   test_gui_drag.sh PLUGIN_DIR OUTPUT_PNG
# Every wait polls against a deadline, so that a ParaView that does not come
# up fails the test with its log instead of hanging it.
set -euo pipefail
plugin_dir="$1"
shot="$2"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/gui_common.sh"

export PV_PLUGIN_PATH="$plugin_dir" PDVR_DRAG_READY="$work/ready.json"
start_paraview "$here/drag_session.py" "$work/ready.json"

# The GUI is idle: the last image cast was a still frame, and the frame log
# has not grown for 3 s since (a still frame can take many seconds here).
lines() { local n; n="$(probe "len(d['logs'].get('frames', []))")"; echo "${n:-0}"; }
last_exact_still() {
  [ "$(probe "(lambda f: not f['interactive'] and f['image_sample_distance'] == 1)(d['logs']['frames'][-1])")" = True ]
}
settled_count=-1
settled_since=$SECONDS
log_settled() {
  gui_alive
  local n
  n="$(lines)"
  if [ "$n" != "$settled_count" ]; then settled_count="$n"; settled_since=$SECONDS; fi
  # Settled: quiet for 3 s after an exact still frame (distance 1). A
  # background frame's coarse levels (8x8, 4x4 pixels per ray) come first
  # when the frame is predicted to be long, as on a loaded machine.
  [ "$n" -gt 0 ] && [ $((SECONDS - settled_since)) -ge 3 ] && last_exact_still
}

background="$(python3 -c 'import json,sys; print(" ".join(map(str, json.load(open(sys.argv[1]))["background"])))' \
  "$work/ready.json")"
rect() { background_rect "$1" $background; }
view_shown() { log_settled && screenshot "$work/before.png" && [ -n "$(rect "$work/before.png")" ]; }
wait_for 120 "the render view on the screen (and an idle GUI)" view_shown || {
  cp "$work/before.png" "${shot%.png}_failed.png" 2>/dev/null || true
  cat "$work/paraview.log"; exit 1; }
read -r vx vy vw vh <<< "$(rect "$work/before.png")"
echo "render view on the screen: ${vw}x${vh} at ($vx, $vy)"
before="$(lines)"

# The drag: press left of the centre, move right in small steps (ParaView
# rotates about the vertical axis), release. The sleeps only pace the
# events; what follows waits on the frame log.
cx=$((vx + vw / 2))
cy=$((vy + vh / 2))
step=$((vw / 40))
xdotool mousemove "$((cx - 8 * step))" "$cy"
sleep 0.2
xdotool mousedown 1
for i in $(seq -7 8); do
  sleep 0.15
  xdotool mousemove "$((cx + i * step))" "$((cy + i))"
done
sleep 0.2
xdotool mouseup 1
xdotool mousemove "$((vx + vw + 40))" "$((vy + vh / 2))" # off the view

released=$SECONDS

# Settled again after the still frame (a loaded 2-core machine: up to 2 min).
# Without one the checks below say what was cast instead.
settled_count=-1
drag_settled() { log_settled && [ "$(lines)" -gt "$before" ]; }
if wait_for 120 "a still frame after the drag" drag_settled; then
  echo "settled $((SECONDS - released)) s after the release"
fi
screenshot "$shot"
echo "screenshot: $shot"
after_rect="$(rect "$shot")"
echo "render view after the drag: $after_rect"
echo "frames cast by the drag:"
probe "'\\n'.join(str(f) for f in d['logs']['frames'][$before:])"

PYTHONPATH="$here/../Python" python3 - "$probe" "$before" "$after_rect" "$work/before.png" "$shot" \
  "$work/ready.json" "$work/paraview.log" <<'PY'
import json, subprocess, sys
from harness import check, finish
log, before, after_rect, before_png, after_png, ready, paraview_log = sys.argv[1:8]
frames = json.load(open(log))["logs"]["frames"][int(before):]
session = json.load(open(ready))
print("session: AutoAdjustSampleDistances = %d" % session["auto_adjust"])
check(len(frames) >= 2, "the drag cast %d images (at least one while moving, one after)" % len(frames))
coarse = [f for f in frames if f["interactive"] and f["image_sample_distance"] > 1]
check(len(coarse) >= 1, "%d of them interactive with image sample distance > 1 (%s)"
      % (len(coarse), sorted({f["image_sample_distance"] for f in coarse})))
last = frames[-1] if frames else {}
check(last.get("interactive") is False and last.get("image_sample_distance") == 1,
      "the last cast is a still frame at image sample distance 1 (%s)" % last)
rect = [int(v) for v in after_rect.split()] if after_rect else []
check(len(rect) == 4 and [last.get("width"), last.get("height")] == rect[2:],
      "the last cast has the view's full size on the screen (%s, view %s)"
      % ([last.get("width"), last.get("height")], rect[2:]))
if coarse:
    c = coarse[0]
    check(c["width"] < last.get("width", 0) and c["height"] < last.get("height", 0),
          "a coarse frame casts fewer pixels (%dx%d)" % (c["width"], c["height"]))
# The drag rotated the volume: the view's pixels changed.
if len(rect) == 4:
    crop = "%dx%d+%d+%d" % (rect[2], rect[3], rect[0], rect[1])
    diff = subprocess.run(["compare", "-metric", "AE", "-fuzz", "2%",
                           before_png + "[" + crop + "]", after_png + "[" + crop + "]", "null:"],
                          capture_output=True, text=True).stderr.split()
    changed = float(diff[0]) if diff else 0.0
    check(changed > 0.02 * rect[2] * rect[3], "the drag rotated the view (%d pixels changed)" % changed)
    # The still frame is on the screen: many pixels of the view are not its
    # plain background (a frame drawn into a framebuffer Qt had bound
    # mid-render left only the background, the axes and the colour bar).
    bg = "rgb(%s)" % ",".join(map(str, session["background"]))
    volume = subprocess.run(["compare", "-metric", "AE", "-fuzz", "6%", after_png + "[" + crop + "]",
                             "(", "-size", "%dx%d" % (rect[2], rect[3]), "xc:" + bg, ")", "null:"],
                            capture_output=True, text=True).stderr.split()
    shown = float(volume[0]) if volume else 0.0
    check(shown > 0.10 * rect[2] * rect[3], "the volume is on the screen after the drag (%d of %d pixels)"
          % (shown, rect[2] * rect[3]))
# No OpenGL state changed behind VTK's back during the frames.
text = open(paraview_log, errors="replace").read()
check("Error in cache state" not in text and "vtkOpenGLState" not in text,
      "ParaView logged no OpenGL state errors (%d)" % text.count("Error in cache state"))
finish("test_gui_drag")
PY
