#!/usr/bin/env bash
# The plugin in the real ParaView GUI: a window on its own Xvfb server, the
# plugin autoloaded, "Precision Volume" chosen by script as a user would,
# then a screenshot of the whole screen. Checks what the GUI behaviour set
# (colour array, scalar bar) and that the window shows a rendered volume.
#   test_gui.sh PLUGIN_DIR OUTPUT_PNG
set -euo pipefail
plugin_dir="$1"
shot="$2"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
work="$(mktemp -d)"
display=""
for n in $(seq 90 130); do
  if [ ! -e "/tmp/.X11-unix/X$n" ] && [ ! -e "/tmp/.X$n-lock" ]; then display=":$n"; break; fi
done
[ -n "$display" ] || { echo "no free X display"; exit 1; }
Xvfb "$display" -screen 0 1280x1024x24 -nolisten tcp > "$work/xvfb.log" 2>&1 &
xvfb=$!
gui=""
cleanup() {
  [ -n "$gui" ] && kill "$gui" 2>/dev/null || true
  kill "$xvfb" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
sleep 2
export PYTHONPATH="$here${PYTHONPATH:+:$PYTHONPATH}"  # session_io.py
export DISPLAY="$display" PV_PLUGIN_PATH="$plugin_dir" PDVR_GUI_RESULT="$work/result.json"
# The GUI runs under a comma-decimal locale, as a German user's does (Qt sets
# it for the whole process): what the plugin writes must not follow it.
mkdir -p "$work/locales"
localedef -i de_DE -f UTF-8 "$work/locales/de_DE.UTF-8" > /dev/null 2>&1 || {
  echo "localedef -i de_DE -f UTF-8 failed (Debian's 'locales' package is missing)"; exit 1; }
export LOCPATH="$work/locales" LANG=de_DE.UTF-8 LC_ALL=de_DE.UTF-8
export PDVR_TEST_PROBE="$work/probe.json"  # what the plugin shows (pqTestProbe)
# Starts ParaView on gui_session.py (logging to $1) and waits up to 120 s for
# the session's result file; extra environment comes before the call.
start_session() {
  paraview --script="$here/gui_session.py" > "$1" 2>&1 &
  gui=$!
  for _ in $(seq 1 120); do
    [ -f "$work/result.json" ] && return 0
    kill -0 "$gui" 2>/dev/null || { echo "paraview exited early:"; cat "$1"; exit 1; }
    sleep 1
  done
  echo "the GUI script did not finish in 120 s"; cat "$1"; exit 1
}
start_session "$work/paraview.log"
sleep 3 # let the window repaint
xwd -root -display "$display" -silent > "$work/screen.xwd"
convert "xwd:$work/screen.xwd" "$shot"
echo "screenshot: $shot"
cat "$work/result.json"; echo
PYTHONPATH="$here/../Python" python3 - "$work/result.json" "$shot" "$work/probe.json" <<'PY'
import json, os, subprocess, sys
from harness import check, finish
r = json.load(open(sys.argv[1]))
if "error" in r:
    print("the GUI script failed:\n" + r["error"]); sys.exit(1)
check(r["representation"] == "Precision Volume", "representation is Precision Volume")
check(r["color_array"][1] == "MarschnerLobb", "GUI behaviour coloured by MarschnerLobb (%s)" % r["color_array"])
check(r["scalar_bar"], "GUI behaviour showed the scalar bar")
check(r["precision"] == 10, "Precision property set")
check(r.get("decimal_point") == ",", "the GUI ran under a comma-decimal locale (%r)" % r.get("decimal_point"))
# The Precision Advisor dock followed the active representation.
a = json.load(open(sys.argv[3]))["sections"].get("advisor", {}) if os.path.exists(sys.argv[3]) else {}
check(a.get("samples_per_voxel") == 4.0 and a.get("ray_length") == 40, "advisor dock sees s = 4, l = 40 (%s)"
      % {k: a.get(k) for k in ("samples_per_voxel", "ray_length")})
check(a.get("model") == "descriptor" and a.get("formats") == 7,
      "advisor dock lists the 7 named formats (the scene's descriptor mean model: %s)" % a.get("model_label"))
check(a.get("representation_format") == "custom", "advisor dock reads the representation's format (%s)"
      % a.get("representation_format"))
check("At s = 4" in a.get("suggestion", ""), "advisor dock suggests: %s" % a.get("suggestion"))
check((a.get("smallest_p") == 0) == (a.get("cheapest") == "") and a.get("apply_enabled") == (a.get("cheapest") != ""),
      "advisor dock's suggestion and Apply button agree")
# The transfer function the dock fits with is ParaView's own preset of the
# representation's colour map and opacity function (its real colour space),
# valid JSON with '.' decimals under the comma locale.
try:
    tf = json.loads(a.get("transfer_function_json", ""))[0]
except (ValueError, IndexError, KeyError) as e:
    tf = {"error": str(e)}
check(tf.get("ColorSpace") == "Diverging" and len(tf.get("RGBPoints", [])) >= 8 and len(tf.get("Points", [])) >= 8,
      "advisor dock's transfer function is ParaView's preset (%s)" % {k: tf.get(k) for k in ("ColorSpace", "error")})
check(any(isinstance(v, float) and v != int(v) for v in tf.get("RGBPoints", [])),
      "its numbers keep their fractions under de_DE")
# The screen is not blank: many distinct colours (window, panels, volume).
colours = int(subprocess.run(["identify", "-format", "%k", sys.argv[2]], capture_output=True, text=True).stdout or 0)
check(colours > 200, "screenshot has %d distinct colours (a real window)" % colours)
finish("test_gui")
PY

# Panel hints: a second session with Format = fp16. The panel must disable the
# fields a named format replaces and show the effective p of every stage;
# a screenshot of it is kept beside the first one.
kill "$gui" 2>/dev/null || true
wait "$gui" 2>/dev/null || true
rm -f "$work/result.json"
panel_shot="${shot%.png}_panel.png"
rm -f "$work/probe.json"
export PDVR_GUI_PANEL=1
start_session "$work/paraview_panel.log"
# The panel state is written twice a second once the event loop has updated it.
for _ in $(seq 1 30); do
  [ "$(python3 "$here/probe.py" "$work/probe.json" "d['sections']['panel']['format']")" = 4 ] && break
  sleep 1
done
sleep 2
xwd -root -display "$display" -silent > "$work/screen_panel.xwd"
convert "xwd:$work/screen_panel.xwd" "$panel_shot"
echo "panel screenshot: $panel_shot"
python3 "$here/probe.py" "$work/probe.json" "d['sections']['panel']['effective_precisions']"
PYTHONPATH="$here/../Python" python3 - "$work/result.json" "$work/probe.json" <<'PY'
import json, os, sys
from harness import check, finish
r = json.load(open(sys.argv[1]))
if "error" in r:
    print("the panel session failed:\n" + r["error"]); sys.exit(1)
check(r.get("format") == 4, "panel session set Format = fp16 (%s)" % r.get("format"))
s = json.load(open(sys.argv[2]))["sections"].get("panel", {}) if os.path.exists(sys.argv[2]) else {}
check(s.get("format") == 4, "the panel state was written with Format = fp16 (%s)" % s.get("format"))
w = s.get("widgets", {})
# A named format hides the fields it replaces: greyed out, they showed the
# custom values (Precision 24 under fp16), which are not used.
for name in ("Precision", "ExponentMin", "ExponentMax", "Subnormals"):
    check(name in w and not w[name]["decorators_show"] and not w[name]["visible"],
          "%s is hidden by its decorator under fp16 (%s)" % (name, w.get(name)))
check("Format" in w and w["Format"]["enabled"] and w["Format"]["visible"], "the Format field stays shown")
for stage in ("Position", "Interpolation", "Classification", "Correction", "Shading"):
    check(stage + "Precision" in w and w[stage + "Precision"]["decorators_show"],
          "%sPrecision can be shown (its stage has no named format)" % stage)
check("CompositingPrecision" in w and not w["CompositingPrecision"]["decorators_show"],
      "CompositingPrecision is hidden by CompositingFormat = fp16")
text = s.get("effective_precisions", "")
expected = ("position 11, interpolation 11, classification 11, correction 11, compositing 11, shading 11 (fp16)")
check(text == expected, "the panel shows the effective p of each stage: %r" % text)
check("EffectivePrecisions" in w and w["EffectivePrecisions"]["visible"], "the effective-p line is shown")
# Samples Per Voxel 0 (the default): the dock takes the still frame's s, the
# stock Volume's distance on this 40^3 volume (5.067 per voxel; Python.plugin
# and Python.matches_stock_volume check the distance itself).
a = json.load(open(sys.argv[2]))["sections"].get("advisor", {}) if os.path.exists(sys.argv[2]) else {}
check(5.06 < (a.get("samples_per_voxel") or 0) < 5.08,
      "with Samples Per Voxel 0 the advisor dock sees the stock distance's s = %s" % a.get("samples_per_voxel"))
finish("test_gui panel")
PY
