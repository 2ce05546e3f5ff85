#!/usr/bin/env bash
# "Audit this Volume" in the real ParaView GUI (issue 16 item 4, issue 26
# item 4): ParaView on its own Xvfb with openbox, audit_session.py's
# Marschner-Lobb volume as the stock "Volume" representation, and real
# input events (xdotool) on the advisor dock: Nearest interpolation turned
# on refuses the audit (the one rule of what the exact renderers compute),
# the audit size typed into its box, a click on "Audit this Volume" and one
# on the dock's Cancel (the audit stops, the dock says so), then Shade on
# and a click that audits the lit view to the end. Checks that the audit runs where the data is, in ParaView's own
# process (no child process: the old dock ran bash -> pvpython -> a program
# kept in a string), that the dock gathered the view's scene (camera, size,
# unit distance, the still-render sample distance by VTK's rule, the GPU
# mapper for "Smart", one rank), that the GUI's event loop kept answering,
# that the dock shows the real and the simulated SNR within 1 dB of each
# other with the attribution and the recommendations, that nothing in the
# user's scene changed, and that a new colour map marks the audit stale.
# ParaView runs under a comma-decimal locale (as test_gui.sh): the numbers
# of the scene must not follow it. What the dock shows comes from the test
# probe (PDVR_TEST_PROBE). Screenshots next to OUTPUT_PNG.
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
# The audit's folders go to $work/tmp (TMPDIR).
export HOME="$work/home" TMPDIR="$work/tmp" PV_PLUGIN_PATH="$plugin_dir" \
  PDVR_ADVISOR_COMMANDS="$work/commands" PDVR_AUDIT_READY="$work/ready.json"
start_paraview "$here/audit_session.py" "$work/ready.json"

PYTHONPATH="$here/../Python:$here" python3 - "$work" "$shot" "$gui" <<'PY'
import glob, json, os, subprocess, sys, time
from harness import check, finish
from gui_clicks import Dock
work, shot, gui_pid = sys.argv[1], sys.argv[2], int(sys.argv[3])
dock = Dock(work, shot)
state, wait, click, screenshot = dock.state, dock.wait, dock.click, dock.screenshot


def audit(s):
    return s.get("audit", {})


def job(s):
    return s.get("job", {})


def auditing(s):
    return job(s).get("running") and job(s).get("name") == "Audit"


def children():
    """The GUI's child processes (the old dock's audit ran in one)."""
    out = subprocess.run(["ps", "-o", "pid=,args=", "--ppid", str(gui_pid)], capture_output=True, text=True).stdout
    return [l.strip() for l in out.splitlines() if l.strip()]


def records():
    return glob.glob(os.path.join(work, "tmp", "precisiondvr-audit-*", "out", "audit.json"))


s = wait("the dock with the Audit button", lambda s: "AuditedVolume" in s.get("scene", "")
         and audit(s).get("enabled"), 120)
check(audit(s).get("visible") and dock.shown("AuditButton"),
      "a stock Volume representation: the dock shows 'Audit this Volume' (%s)" % audit(s).get("status"))
time.sleep(2)  # the window laid out
before = dock.command_result("report", "scene.json")
check(before.get("representation") == "Volume" and before.get("ranks") == 1,
      "the scene: %s, mode %s, %s ranks, view %s" % (before.get("representation"), before.get("mode"),
                                                   before.get("ranks"), before.get("view_size")))
children_before = children()

# Nearest interpolation: the audit's exact renderers do not compute it:
# refused, by the audit's rule (AuditRefusedSettings), with its text; the
# study renders it (nothing refused for Fit and Compare).
dock.command("nearest-on")
s = wait("the refusal", lambda s: "Nearest" in s.get("audit_refusal", ""), 30)
check(not s.get("refusal"), "Nearest on: the study (Fit, Compare) refuses nothing (%s)" % s.get("refusal"))
click("AuditButton")
s = wait("the refused audit", lambda s: job(s).get("refused") or "refused" in job(s).get("message", "").lower(), 20)
check(not auditing(s) and "Nearest" in (job(s).get("refused", "") + job(s).get("message", "")),
      "with Nearest on the audit is refused with the reason: %s" % (job(s).get("refused") or job(s).get("message")))
dock.command("nearest-off")
s = wait("the refusal to go", lambda s: not s.get("audit_refusal") and audit(s).get("enabled"), 30)
check(not s.get("audit_refusal") and audit(s).get("enabled"), "Nearest off: the audit is offered again")

# The audit's size, typed into its box: at most 96 pixels a side.
# (A click where it has settled gives it the focus: the dock's layout moves
# as the refusal goes.)
click("AuditSize")
subprocess.run(["xdotool", "key", "ctrl+a", "sleep", "0.2", "type", "--delay", "100", "96"], check=True)
subprocess.run(["xdotool", "key", "Tab", "sleep", "0.3", "mousemove", "5", "5"], check=True)
s = wait("the size", lambda s: audit(s).get("size") == 96, 20)
check(audit(s).get("size") == 96, "the audit size typed into the dock: %s px" % audit(s).get("size"))

# Audit, then Cancel while it runs.
check(click("AuditButton"), "the Audit button is on the screen and was clicked")
s = wait("the audit", lambda s: auditing(s) and dock.shown("CancelJobButton"), 60)
time.sleep(2)
s = state()
check(auditing(s) and children() == children_before,
      "the audit runs in ParaView's own process, where the data is: no new child process (%s)"
      % ([c for c in children() if c not in children_before] or "none"))
click("CancelJobButton", 0.2)
s = wait("the cancel", lambda s: not job(s).get("running"), 30)
time.sleep(1)
check("cancelled" in job(s).get("message", ""), "Cancel stopped the audit: %s" % job(s).get("message"))
check(not records(), "a cancelled audit left no audit.json (%s)" % records())

# Shade on (ParaView's light kit): audited, not refused; the audit to the
# end lit; the job controller measures the GUI's event loop meanwhile.
dock.command("shade-on")
time.sleep(1)
s = wait("the lit scene", lambda s: not s.get("audit_refusal") and audit(s).get("enabled"), 30)
check(not s.get("audit_refusal") and audit(s).get("enabled"), "Shade on: the audit is offered (%s)"
      % s.get("audit_refusal"))
click("AuditButton")
s = wait("the audit to start", lambda s: auditing(s), 60)
t0, shot_taken = time.time(), False
while time.time() - t0 < 900:
    s = state()
    if s and not job(s).get("running"):
        break
    if not shot_taken and time.time() - t0 > 8:
        screenshot("_running")  # with the engine's progress line
        shot_taken = True
    time.sleep(0.2)
s = wait("the result", lambda s: audit(s).get("real_snr_db") is not None or audit(s).get("failed"), 30)
a = audit(s)
print(json.dumps(a, indent=1)[:6000])
check(not job(s).get("running") and a.get("real_snr_db") is not None and not a.get("failed"),
      "the audit finished: %s" % job(s).get("message", "")[:300])
check(0 <= job(s).get("longest_stall_ms", -1) < 500,
      "the GUI's event loop answered while the audit ran (longest stall %.0f ms over %.0f s)"
      % (job(s).get("longest_stall_ms", -1), job(s).get("seconds", -1)))

# What the dock gathered: the view's scene, VTK's still-render sample
# distance, the mapper the mode picks, one rank.
scene = a.get("scene", {})
e = before["extent"]
spacing = 2.0 / (e[1] - e[0])  # Marschner-Lobb on [-1, 1]^3
half = 3 * spacing / 6.0
n = ((e[1] - e[0]) * (e[3] - e[2]) * (e[5] - e[4])) ** 0.333
d = half * (0.01 + 0.99 * n / 100) if n < 100 else half
import struct
d = struct.unpack("f", struct.pack("f", d))[0]
check(a.get("renderer") == "vtk-gpu" and before.get("mode") == "Smart",
      "mode %s: the audit renders with %s" % (before.get("mode"), a.get("renderer")))
check(scene.get("jitter") is True, "the rays are jittered as ParaView's Volume representation jitters them")
check(abs(scene.get("sample_distance", float("nan")) - d) <= 1e-9 * d,
      "the still-render sample distance by VTK's rule: %s (expected %.9g)" % (scene.get("sample_distance"), d))
check(abs(scene.get("unit_distance", float("nan")) - before["unit_distance"]) < 1e-12,
      "the representation's unit distance: %s" % scene.get("unit_distance"))
same = all(abs(x - y) < 1e-9 * max(1.0, abs(y)) for key, name in
           (("camera_position", "camera_position"), ("focal_point", "focal_point"), ("view_up", "view_up"))
           for x, y in zip(scene.get(key, [float("nan")] * 3), before[name]))
check(same and abs(scene.get("view_angle", float("nan")) - before["view_angle"]) < 1e-12,
      "the view's camera: position %s, focal point %s, up %s, angle %s"
      % (scene.get("camera_position"), scene.get("focal_point"), scene.get("view_up"), scene.get("view_angle")))
vw, vh = before["view_size"]
f = min(1.0, 96.0 / max(vw, vh))
check(scene.get("size") == [round(vw * f), round(vh * f)],
      "the view's aspect at most 96 px: %s of %dx%d" % (scene.get("size"), vw, vh))
check("1 rank" in scene.get("source", ""), "one rank (%s)" % scene.get("source"))

# The figures, in the dock and in its audit.json.
real, sim = a.get("real_snr_db"), a.get("simulated_snr_db")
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
check(record["scene"].get("sample_distance") == scene.get("sample_distance")
      and record["renderer"] == "vtk-gpu" and record["real_snr_db"] == real,
      "audit.json records the scene and the figures the dock shows: %s" % json.dumps(record["scene"])[:300])
check(not glob.glob(os.path.join(a["folder"], "*.vti")), "no copy of the input was written (the data is here)")
check(record.get("lighting", {}).get("shade") is True and record["lighting"].get("lights") == "light kit"
      and "shading" in stages,
      "the lit view audited lit, by the view's light kit, with a shading stage: %s" % record.get("lighting"))
time.sleep(1)
screenshot("")
after = dock.command_result("report", "scene.json")
check(after == before, "the user's scene is unchanged (camera, size, representation, colour map, sources)")
dock.command("shade-off")

# A new colour map: the audit is of the old scene, and says so.
dock.command("edit-tf")
s = wait("the stale audit", lambda s: audit(s).get("stale"), 30)
check("transfer function" in audit(s).get("stale", ""),
      "after a colour-map change the audit is marked stale: %s" % audit(s).get("stale"))
screenshot("_stale")
log = open(os.path.join(work, "paraview.log"), errors="replace").read()
check("Traceback" not in log, "the session script raised nothing")
finish("test_gui_audit")
PY
