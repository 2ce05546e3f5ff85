#!/usr/bin/env bash
# "Audit this Volume" in the real ParaView GUI (issue 16, item 4): ParaView
# on its own Xvfb with openbox, audit_session.py's Marschner-Lobb volume as
# the stock "Volume" representation, and real input events (xdotool) on the
# advisor dock: the audit size typed into its box, a click on "Audit this
# Volume" and one on Cancel (the audit process goes, the dock says so),
# then a click that audits to the end. Checks that the dock gathered the
# view's scene (camera, size, unit distance, the still-render sample
# distance by VTK's rule, the GPU mapper for "Smart", one rank), that the
# GUI's event loop kept answering while the audit ran in its own process,
# that the dock shows the real and the simulated SNR within 1 dB of each
# other with the attribution and the recommendations, and that nothing in
# the user's scene changed. ParaView runs under a comma-decimal locale (as
# test_gui.sh): the numbers passed to the audit must not follow it.
# Screenshots next to OUTPUT_PNG.
#   test_gui_audit.sh PLUGIN_DIR OUTPUT_PNG
set -euo pipefail
plugin_dir="$1"
shot="$2"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export PDVR_GUI_SCREEN=1600x1200 PDVR_GUI_FILL=1
source "$here/gui_common.sh"

mkdir -p "$work/home" "$work/commands" "$work/locales" "$work/tmp"
localedef -i de_DE -f UTF-8 "$work/locales/de_DE.UTF-8" > /dev/null 2>&1 || {
  echo "localedef -i de_DE -f UTF-8 failed (Debian's 'locales' package is missing)"; exit 1; }
export LOCPATH="$work/locales" LANG=de_DE.UTF-8 LC_ALL=de_DE.UTF-8
# The audit's folders go to $work/tmp (TMPDIR: Qt's temporary path).
export HOME="$work/home" TMPDIR="$work/tmp" PV_PLUGIN_PATH="$plugin_dir" PDVR_ADVISOR_STATE="$work/advisor.json" \
  PDVR_ADVISOR_COMMANDS="$work/commands" PDVR_AUDIT_READY="$work/ready.json"
start_paraview "$here/audit_session.py" "$work/ready.json"

PYTHONPATH="$here/../Python:$here" python3 - "$work" "$shot" "$gui" <<'PY'
import json, math, os, subprocess, sys, time
from harness import check, finish
from gui_clicks import Dock
work, shot, gui_pid = sys.argv[1], sys.argv[2], int(sys.argv[3])
dock = Dock(work, shot)
state, wait, click, screenshot = dock.state, dock.wait, dock.click, dock.screenshot


def audit(s):
    return s.get("audit", {})


def audit_processes():
    """The GUI's child processes running the audit (the launcher execs pvpython)."""
    out = subprocess.run(["ps", "-o", "pid=,args=", "--ppid", str(gui_pid)], capture_output=True, text=True).stdout
    return [l for l in out.splitlines() if "precision_dvr_main.py audit" in l or "precision-dvr audit" in l]


s = wait("the dock with the Audit button", lambda s: "AuditedVolume" in s.get("scene", "")
         and s["buttons"].get("AuditButton", [0] * 5)[4], 120)
check(audit(s).get("visible") and s["buttons"]["AuditButton"][4],
      "a stock Volume representation: the dock shows 'Audit this Volume' (%s)" % audit(s).get("status"))
time.sleep(2)  # the window laid out
before = dock.command_result("report", "scene.json")
check(before.get("representation") == "Volume" and before.get("ranks") == 1,
      "the scene: %s, mode %s, %s ranks, view %s" % (before.get("representation"), before.get("mode"),
                                                   before.get("ranks"), before.get("view_size")))

# The audit's size, typed into its box: at most 96 pixels a side.
box = audit(state()).get("size_rect")
x, y, w, h = box[:4]
subprocess.run(["xdotool", "mousemove", str(x + w // 3), str(y + h // 2), "sleep", "0.3", "click", "--repeat", "3",
                "1", "sleep", "0.3", "key", "ctrl+a", "type", "--delay", "100", "96"], check=True)
subprocess.run(["xdotool", "key", "Tab", "sleep", "0.3", "mousemove", "5", "5"], check=True)
s = wait("the size", lambda s: audit(s).get("size") == 96, 20)
check(audit(s).get("size") == 96, "the audit size typed into the dock: %s px" % audit(s).get("size"))

# Audit, then Cancel while it runs: the process goes.
check(click("AuditButton"), "the Audit button is on the screen and was clicked")
s = wait("the audit process", lambda s: audit(s).get("running") and s["buttons"]["AuditCancelButton"][4]
         and "Auditing" in audit(s).get("status", ""), 60)
time.sleep(2)
check(audit(s).get("running") and len(audit_processes()) == 1,
      "the audit runs in a process of its own: %s" % (audit_processes() or ["none"])[0][:150])
click("AuditCancelButton", 0.2)
s = wait("the cancel", lambda s: not audit(s).get("running"), 30)
time.sleep(1)
check("cancelled" in audit(s).get("status", "") and not audit_processes(),
      "Cancel stopped the audit and its process: %s" % audit(s).get("status"))
check(not os.path.exists(os.path.join(audit(s).get("folder", "/nonexistent"), "out", "audit.json")),
      "a cancelled audit left no audit.json")

# Audit to the end, measuring the GUI's event loop meanwhile (xdotool asks
# the window for its geometry: the X server answers, Qt must not be needed,
# so the dock's 0.2 s poll is the measure: its seconds keep counting).
click("AuditButton")
s = wait("the audit to start", lambda s: audit(s).get("running"), 60)
t0 = time.time()
polls, last, longest, shot_taken = 0, None, 0.0, False
while time.time() - t0 < 900:
    s = state()
    if not s:  # between the dock's remove and rename of its state file
        time.sleep(0.05)
        continue
    a = audit(s)
    if not a.get("running"):
        break
    seconds = a.get("seconds", 0)
    if last is not None and seconds != last[0]:
        polls += 1
        longest = max(longest, time.time() - last[1])
    if last is None or seconds != last[0]:
        last = (seconds, time.time())
    if not shot_taken and polls >= 60:
        screenshot("_running")  # about 12 s in, with the process's progress line
        shot_taken = True
    time.sleep(0.05)
a = audit(state())
print(json.dumps(a, indent=1)[:6000])
check(not a.get("running") and not a.get("error"), "the audit finished: %s" % a.get("status", "")[:300])
check(polls >= 5 and 0 <= a.get("longest_poll_gap_ms", -1) < 1000,
      "the GUI's event loop answered while the audit ran: the dock's 0.2 s poll came %d times, its longest "
      "delay %.0f ms (the state file's longest gap %.2f s)" % (polls, a.get("longest_poll_gap_ms", -1), longest))

# What the dock gathered: the view's scene, VTK's still-render sample
# distance, the mapper the mode picks, one rank.
args = a.get("arguments", [])
opt = {args[i]: args[i + 1] for i in range(1, len(args) - 1) if args[i].startswith("--")}
e = before["extent"]
spacing = 2.0 / (e[1] - e[0])  # Marschner-Lobb on [-1, 1]^3
half = 3 * spacing / 6.0
n = ((e[1] - e[0]) * (e[3] - e[2]) * (e[5] - e[4])) ** 0.333
d = half * (0.01 + 0.99 * n / 100) if n < 100 else half
import struct
d = struct.unpack("f", struct.pack("f", d))[0]
check(opt.get("--renderer") == "vtk-gpu" and before.get("mode") == "Smart",
      "mode %s: the audit renders with %s" % (before.get("mode"), opt.get("--renderer")))
check("--jitter" in args, "the rays are jittered as ParaView's Volume representation jitters them")
check(abs(float(opt.get("--sample-distance", "nan")) - d) <= 1e-9 * d,
      "the still-render sample distance by VTK's rule: %s (expected %.9g)" % (opt.get("--sample-distance"), d))
check(abs(float(opt.get("--unit-distance", "nan")) - before["unit_distance"]) < 1e-12,
      "the representation's unit distance: %s" % opt.get("--unit-distance"))
same = all(abs(float(x) - y) < 1e-9 * max(1.0, abs(y)) for key, name in
           (("--camera-position", "camera_position"), ("--focal-point", "focal_point"), ("--view-up", "view_up"))
           for x, y in zip(opt.get(key, "nan,nan,nan").split(","), before[name]))
check(same and abs(float(opt.get("--view-angle", "nan")) - before["view_angle"]) < 1e-12,
      "the view's camera: position %s, focal point %s, up %s, angle %s"
      % (opt.get("--camera-position"), opt.get("--focal-point"), opt.get("--view-up"), opt.get("--view-angle")))
vw, vh = before["view_size"]
f = min(1.0, 96.0 / max(vw, vh))
check(opt.get("--size") == "%dx%d" % (round(vw * f), round(vh * f)),
      "the view's aspect at most 96 px: %s of %dx%d" % (opt.get("--size"), vw, vh))
check(all("," not in v or v.count(",") == 2 for v in opt.values()) and "1 rank" in opt.get("--source", ""),
      "numbers with decimal points under a comma locale; one rank (%s)" % opt.get("--source"))

# The figures, in the dock and in its audit.json.
real, sim, diff = a.get("real_snr_db"), a.get("simulated_snr_db"), a.get("difference_db")
check(isinstance(real, float) and isinstance(sim, float) and abs(sim - real) <= 1.0,
      "real %.2f dB and simulated %.2f dB differ by %.2f dB (at most 1 dB)" % (real or -1, sim or -1,
                                                                         abs((sim or 0) - (real or 0))))
summary = a.get("summary", "")
check(("%.2f dB" % real) in summary and ("%.2f dB" % sim) in summary and "identical" in summary,
      "the dock shows them: %s" % summary)
rows = a.get("table", [])
stages = [r[0] for r in rows]
check("table width" in stages and "sampling s" in stages and "output" in stages
      and any(r[0].startswith("s = ") and r[2] != "-" for r in rows),
      "the table: the attribution (gain in turn, alone) and the recommendations with predicted and real gains "
      "(%d rows)" % len(rows))
record = json.load(open(os.path.join(a["folder"], "out", "audit.json")))
check(record["scene"].get("sample_distance") == float(opt["--sample-distance"])
      and record["scene"].get("view_angle") == float(opt["--view-angle"]) and record["renderer"] == "vtk-gpu",
      "audit.json records the scene: %s" % json.dumps(record["scene"])[:300])
check(not os.path.exists(os.path.join(a["folder"], "volume.vti")), "the input copy was removed after the audit")
time.sleep(1)
screenshot("")
after = dock.command_result("report", "scene.json")
check(after == before, "the user's scene is unchanged (camera, size, representation, colour map, sources)")
log = open(os.path.join(work, "paraview.log"), errors="replace").read()
check("Traceback" not in log, "the session script raised nothing")
finish("test_gui_audit")
PY
