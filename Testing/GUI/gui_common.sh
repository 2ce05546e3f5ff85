# Sourced by the GUI tests: an Xvfb server of their own (it picks a free
# display itself and writes its number to fd 3: no race with another test
# starting one), a window manager (openbox: xdotool's window commands need
# one), polling waits against deadlines, and a cleanup on exit. Sets
# $work (a temporary directory), $display, DISPLAY, and runs "cleanup" on
# exit (kills $gui, $wm and $xvfb). PDVR_GUI_SCREEN sets the screen
# (default 1280x1024); PDVR_GUI_FILL=1 makes ParaView's window fill it.
# The plugin's test probe writes what the GUI shows to $probe
# (PDVR_TEST_PROBE, pqTestProbe); probe EXPRESSION prints a Python
# expression over it as "d" (probe.py).
for tool in Xvfb openbox xdotool xwd convert; do
  command -v "$tool" > /dev/null || { echo "$tool is missing (scripts/setup.sh installs it)"; exit 1; }
done
work="$(mktemp -d)"
screen_size="${PDVR_GUI_SCREEN:-1280x1024}"
Xvfb -displayfd 3 -screen 0 "${screen_size}x24" -nolisten tcp 3> "$work/display" > "$work/xvfb.log" 2>&1 &
xvfb=$!
wm=""
gui=""
cleanup() {
  [ -n "$gui" ] && kill "$gui" 2>/dev/null || true
  # A test's own servers (pvserver): PIDs in $extra_pids.
  for pid in ${extra_pids:-}; do kill "$pid" 2>/dev/null || true; done
  [ -n "$wm" ] && kill "$wm" 2>/dev/null || true
  kill "$xvfb" 2>/dev/null || true
  # Until the server is gone: the next test's Xvfb may take the same display
  # number, and its clients must not reach this one while it dies.
  wait "$xvfb" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

# wait_for SECONDS WHAT COMMAND...: polls COMMAND twice a second.
wait_for() {
  local seconds="$1" what="$2"
  shift 2
  local deadline=$((SECONDS + seconds))
  until "$@"; do
    [ "$SECONDS" -lt "$deadline" ] || { echo "timed out after $seconds s waiting for $what"; return 1; }
    sleep 0.5
  done
}
display_chosen() { kill -0 "$xvfb" 2>/dev/null && grep -q '^[0-9]' "$work/display"; }
wait_for 30 "Xvfb to choose a display" display_chosen || { cat "$work/xvfb.log"; exit 1; }
display=":$(head -n 1 "$work/display")"
export DISPLAY="$display"
# session_io.py, for the session scripts run inside ParaView.
export PYTHONPATH="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)${PYTHONPATH:+:$PYTHONPATH}"
probe="$work/probe.json"
export PDVR_TEST_PROBE="$probe"
probe() { python3 "$(dirname "${BASH_SOURCE[0]}")/probe.py" "$probe" "$1"; }
xserver_up() { kill -0 "$xvfb" 2>/dev/null && xdotool getmouselocation > /dev/null 2>&1; }
wait_for 30 "Xvfb on $display" xserver_up || { cat "$work/xvfb.log"; exit 1; }
echo "Xvfb on $display"

# openbox, started again (three times at most) when it exits at once: now
# and then it fails to open a display that a test just before this one had
# used, although xdotool reaches the new server.
wm_running() { kill -0 "$wm" 2>/dev/null && xdotool get_num_desktops > /dev/null 2>&1; }
for attempt in 1 2 3; do
  openbox --sm-disable > "$work/openbox.log" 2>&1 &
  wm=$!
  # Only a running (EWMH) window manager sets the number of desktops.
  wm_up_or_gone() { wm_running || ! kill -0 "$wm" 2>/dev/null; }
  wait_for 30 "openbox" wm_up_or_gone || true
  wm_running && break
  echo "openbox exited (attempt $attempt): $(cat "$work/openbox.log")"
  sleep 1
done
wm_running || { echo "no window manager"; cat "$work/openbox.log"; exit 1; }

# screenshot PNG: the whole screen.
screenshot() {
  xwd -root -display "$display" -silent > "$work/screen.xwd"
  convert "xwd:$work/screen.xwd" "$1"
}

# background_rect PNG R G B: the rectangle "x y width height" of a render
# view whose background is the colour R G B (a session script sets one exact
# 8-bit colour; it shows at every edge of the view): its bounding box.
background_rect() {
  local png="$1"
  shift
  convert "$png" -strip -depth 8 ppm:- | python3 -c '
import sys
data = sys.stdin.buffer.read()
# P6 header: magic, width, height, maxval, then the pixels.
fields, pos = [], 0
while len(fields) < 4:
    while data[pos:pos + 1].isspace() or data[pos:pos + 1] == b"#":
        if data[pos:pos + 1] == b"#":  # a comment, to the end of its line
            pos = data.index(b"\n", pos)
        pos += 1
    end = pos
    while not data[end:end + 1].isspace():
        end += 1
    fields.append(data[pos:end])
    pos = end
pos += 1
w, h = int(fields[1]), int(fields[2])
pixel = bytes(int(c) for c in sys.argv[1:4])
box = None
for y in range(h):
    row = data[pos + 3 * w * y: pos + 3 * w * (y + 1)]
    first = row.find(pixel)
    while first != -1 and first % 3:
        first = row.find(pixel, first + 1)
    if first == -1:
        continue
    last = row.rfind(pixel)
    while last % 3:
        last = row.rfind(pixel, 0, last + 2)
    x0, x1 = first // 3, last // 3
    box = [x0, y, x1, y] if box is None else [min(box[0], x0), box[1], max(box[2], x1), y]
if box:
    print(box[0], box[1], box[2] - box[0] + 1, box[3] - box[1] + 1)
' "$@"
}

# start_paraview SCRIPT READY_FILE: ParaView (--dr: its defaults, not the
# settings of whoever runs the test) on SCRIPT, logging to
# $work/paraview.log, with the environment the caller exported; waits for
# the script's READY_FILE (no "error" in it) and for the main window,
# shown and raised (the pointer's events go to it): $window.
gui_alive() {
  kill -0 "$gui" 2>/dev/null && return 0
  echo "paraview exited early:"; cat "$work/paraview.log"; exit 1
}
start_paraview() {
  local script="$1"
  ready_file="$2"
  # PDVR_PARAVIEW_ARGS: more arguments (--server-url=... for a pvserver).
  paraview --dr ${PDVR_PARAVIEW_ARGS:-} --script="$script" > "$work/paraview.log" 2>&1 &
  gui=$!
  session_ready() { gui_alive && [ -f "$ready_file" ]; }
  wait_for 180 "the session script" session_ready || { cat "$work/paraview.log"; exit 1; }
  cat "$ready_file"; echo
  if grep -q '"error"' "$ready_file"; then echo "the session script failed"; exit 1; fi
  window="$(timeout 60 xdotool search --sync --onlyvisible --class "paraview" | head -n 1)" || true
  [ -n "$window" ] || { echo "no visible ParaView window within 60 s"; cat "$work/paraview.log"; exit 1; }
  timeout 30 xdotool windowactivate --sync "$window" || echo "(windowactivate did not confirm; going on)"
  if [ "${PDVR_GUI_FILL:-0}" = 1 ]; then
    xdotool windowmove "$window" 0 0 windowsize "$window" "${screen_size%x*}" "${screen_size#*x}"
    sleep 1
  fi
  xdotool getwindowgeometry "$window"
}
