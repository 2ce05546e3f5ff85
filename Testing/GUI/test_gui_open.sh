#!/usr/bin/env bash
# File > Open with real keyboard input (xdotool under openbox on ParaView's
# own Xvfb server) opens the volumes ParaView 5.11 has no reader for:
#   walnut.dat  ParaView's Tecplot reader claims .dat too, so ParaView asks
#               which reader: typing "Raw" picks the plugin's, Return opens;
#   neghip.slc  only the plugin reads .slc: no question.
# open_session.py turns Auto Apply on and reports every source (proxy,
# extent, arrays) to a state file; the last one is then shown as Precision
# Volume for the screenshot. Skipped (exit 77) without ../shared/data.
#   test_gui_open.sh PLUGIN_DIR DATA_DIR OUTPUT_PNG
set -euo pipefail
plugin_dir="$1"
data_dir="$2"
shot="$3"
if [ ! -d "$data_dir" ]; then
  echo "SKIP: no shared data folder at $data_dir (set PRECISIONDVR_DATA)"
  exit 77
fi
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/gui_common.sh"

mkdir -p "$work/commands"
state="$work/state.json"
export PV_PLUGIN_PATH="$plugin_dir" PDVR_OPEN_READY="$work/ready.json" PDVR_OPEN_STATE="$state" \
  PDVR_OPEN_COMMANDS="$work/commands"
start_paraview "$here/open_session.py" "$work/ready.json"

# window_named TITLE: a visible window whose title starts with TITLE.
window_named() { xdotool search --onlyvisible --name "^$1" > /dev/null 2>&1; }
sources() { [ -f "$state" ] && python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["sources"]))' "$state" || echo 0; }
has_sources() { gui_alive && [ "$(sources)" -ge "$1" ]; }

# open_file PATH [READER_PREFIX]: File > Open (ctrl+o), the path typed into
# the dialog's file name field, Return; when ParaView asks which reader,
# the first letters of the plugin's reader's label select it.
open_file() {
  local before
  before="$(sources)"
  xdotool windowactivate --sync "$window" > /dev/null 2>&1 || true
  xdotool key --window "$window" ctrl+o
  wait_for 30 "the Open File dialog" window_named "Open File" || { screenshot "${shot%.png}_failed.png"; exit 1; }
  sleep 0.5
  xdotool type --delay 15 "$1"
  xdotool key Return
  if [ -n "${2:-}" ]; then
    wait_for 30 "ParaView's question which reader" window_named "Open Data With" || {
      screenshot "${shot%.png}_failed.png"; exit 1; }
    sleep 0.5
    xdotool type --delay 50 "$2"
    xdotool key Return
  fi
  wait_for 60 "$(basename "$1") in the pipeline" has_sources "$((before + 1))" || {
    screenshot "${shot%.png}_failed.png"; cat "$work/paraview.log"; exit 1; }
  echo "opened $1"
}

open_file "$data_dir/walnut_ct/walnut.dat" "Raw"
open_file "$data_dir/neghip_vtk/neghip.slc"

touch "$work/commands/precision"
shown() { [ ! -e "$work/commands/precision" ]; }
wait_for 60 "the Precision Volume" shown
sleep 3
screenshot "$shot"
echo "screenshot: $shot"
cat "$state"; echo

PYTHONPATH="$here/../Python" python3 - "$state" "$work/paraview.log" <<'PY'
import json, sys
from harness import check, finish
state, log = sys.argv[1:3]
by_name = {s["name"]: s for s in json.load(open(state))["sources"]}
walnut, neghip = by_name.get("walnut.dat", {}), by_name.get("neghip.slc", {})
check(walnut.get("proxy") == "DVRRawVolumeReader" and walnut.get("extent") == [0, 127, 0, 95, 0, 113]
      and walnut.get("arrays") == ["walnut"],
      "walnut.dat opened from File > Open with the plugin's raw volume reader (%s)" % walnut)
check(neghip.get("proxy") == "DVRSLCReader" and neghip.get("extent") == [0, 65, 0, 65, 0, 65]
      and neghip.get("points") == 66 ** 3,
      "neghip.slc opened from File > Open with the plugin's SLC reader, without a question (%s)" % neghip)
text = open(log, errors="replace").read()
check("ERR|" not in text and "Tecplot" not in text, "ParaView logged no error while opening (%d)" % text.count("ERR|"))
finish("test_gui_open")
PY
