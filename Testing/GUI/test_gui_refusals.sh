#!/usr/bin/env bash
# A stock Volume setting the Precision Volume does not compute, set in its
# own panel with real input (xdotool under openbox on ParaView's own Xvfb),
# is refused, never ignored (issue 27, item 7), and one it computes is
# drawn: ParaView 5.11 shows Shade and Blend Mode only for "Volume"; the
# Precision Volume's panel shows them under "Stock Volume Settings". A click
# on Shade: the lit volume is drawn; a second click: the unlit image of
# before. Blend Mode from the keyboard: Isosurface is honoured (a surface is
# drawn); Slice is refused: the view shows nothing but its background (and
# ParaView's plane widget), the panel's line says why in red, Output
# Messages (the terminal log) carry the render error; back to Composite.
# Screenshots are kept next to OUTPUT_PNG.
#   test_gui_refusals.sh PLUGIN_DIR OUTPUT_PNG
set -euo pipefail
plugin_dir="$1"
shot="$2"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export PDVR_GUI_SCREEN=1600x1200 PDVR_GUI_FILL=1
source "$here/gui_common.sh"

export PV_PLUGIN_PATH="$plugin_dir" PDVR_REFUSALS_READY="$work/ready.json"
start_paraview "$here/refusals_session.py" "$work/ready.json"

PYTHONPATH="$here/../Python:$here" python3 - "$work" "$shot" <<'PY'
import json, os, subprocess, sys, time
from harness import check, finish
work, shot = sys.argv[1:3]
BACKGROUND = (51, 76, 102)  # the session's 0.2, 0.3, 0.4


from gui_clicks import Dock
dock = Dock(work, shot)


def state():
    return dock.probe.section("panel")


def wait(what, test, seconds=60):
    deadline = time.time() + seconds
    while time.time() < deadline:
        s = state()
        if s and test(s):
            return s
        time.sleep(0.2)
    print("timed out waiting for %s; panel state: %s" % (what, json.dumps(state())[:2000]))
    return state()


def screenshot(suffix):
    time.sleep(2.0)  # the view re-renders, the panel repaints
    path = shot[:-4] + suffix + ".png"
    subprocess.run("xwd -root -silent | convert xwd:- '%s'" % path, shell=True, check=True)
    print("screenshot: %s" % path)
    return path


def differing_pixels(a, b):
    """Pixels that differ between two screenshots (ImageMagick's AE count)."""
    out = subprocess.run(["compare", "-metric", "AE", a, b, "null:"], capture_output=True, text=True)
    return int(float(out.stderr.split()[0]))


def settled_screenshot(suffix):
    """A screenshot once the view has stopped changing (the still frame after
    any coarser ones): two in a row that agree."""
    path = screenshot(suffix)
    for _ in range(10):
        again = screenshot(suffix + "_again")
        same = differing_pixels(path, again) == 0
        os.replace(again, path)
        if same:
            break
    return path


def volume_pixels(path):
    """Pixels of the view (the background's bounding box) that are not the background."""
    out = subprocess.run(["convert", path, "-strip", "-depth", "8", "rgb:-"], capture_output=True, check=True).stdout
    size = subprocess.run(["identify", "-format", "%w %h", path], capture_output=True, text=True).stdout.split()
    w, h = int(size[0]), int(size[1])
    bg = bytes(BACKGROUND)
    rows = [out[3 * w * y:3 * w * (y + 1)] for y in range(h)]
    hits = [(y, x) for y in range(0, h, 2) for x in range(0, w, 2) if rows[y][3 * x:3 * x + 3] == bg]
    if not hits:
        return -1
    y0, y1 = min(p[0] for p in hits), max(p[0] for p in hits)
    x0, x1 = min(p[1] for p in hits), max(p[1] for p in hits)
    return sum(1 for y in range(y0, y1 + 1, 2) for x in range(x0, x1 + 1, 2) if rows[y][3 * x:3 * x + 3] != bg)


def xdo(*args):
    subprocess.run(["xdotool"] + [str(a) for a in args], check=True)


def reach(name):
    """Scrolls the panel until the widget `name` lies in its visible part; its rect."""
    for _ in range(40):
        s = state()
        rect = s.get("widgets", {}).get(name, {}).get("rect")
        view = s.get("panel_viewport")
        if rect and view:
            if rect[1] >= view[1] and rect[1] + rect[3] <= view[1] + view[3]:
                return rect
            xdo("mousemove", view[0] + view[2] // 2, view[1] + view[3] // 2, "sleep", "0.2",
                "click", "5" if rect[1] > view[1] else "4")
        time.sleep(0.7)
    return None


s = wait("the panel with the stock Volume settings", lambda s: "Shade" in s.get("widgets", {}) and "panel_viewport" in s)
check("Shade" in s.get("widgets", {}) and "BlendMode" in s.get("widgets", {}),
      "the Precision Volume's panel has the stock Volume's Shade and Blend Mode fields")
before = settled_screenshot("_before")
drawn = volume_pixels(before)
check(drawn > 2000, "the Precision Volume is drawn (%d view pixels of the volume)" % drawn)
check("Honoured" in s.get("refused_settings", ""), "the panel's line: %s" % s.get("refused_settings"))

rect = reach("Shade")
check(rect is not None, "the Shade field scrolled into the panel's view (%s)" % rect)
x, y, w, h = rect
xdo("mousemove", x + 9, y + h // 2, "sleep", "0.3", "click", "1", "sleep", "0.2", "mousemove", 5, 5)
shaded = screenshot("_shade")
for _ in range(15):  # until the view shows the lit volume
    if differing_pixels(shaded, before) > 500:
        break
    shaded = screenshot("_shade")
s = state()
check("Honoured" in s.get("refused_settings", ""), "after the click Shade is honoured: %s" % s.get("refused_settings"))
check(volume_pixels(shaded) > 1000 and differing_pixels(shaded, before) > 500,
      "with Shade on the lit volume is drawn (%d pixels, %d differ from the unlit view)"
      % (volume_pixels(shaded), differing_pixels(shaded, before)))
# The Precision Volume draws the lit scene, and the study renders it too
# (issue 27 item 9: Fit, Compare and the landscapes take the view's
# lighting), as does the audit (item 8: both renderer profiles light as
# their mappers do): the dock advises on it, nothing refused.
a = dock.wait("the dock's advice on the lit scene", lambda a: not a.get("refusal_notice") and a.get("formats") == 7, 30)
check(not a.get("refusal_notice") and a.get("formats") == 7 and not a.get("audit_refusal"),
      "Shade on: the dock advises on the lit scene, naming nothing (%s), nor does the audit refuse it (%s)"
      % (a.get("refusal_notice", "")[:80], a.get("audit_refusal", "")[:60]))
dock.screenshot("_dock_lit")

rect = reach("Shade")
x, y, w, h = rect
xdo("mousemove", x + 9, y + h // 2, "sleep", "0.3", "click", "1", "sleep", "0.2", "mousemove", 5, 5)
s = wait("Shade off again", lambda s: "Honoured" in s.get("refused_settings", ""))
a = dock.wait("the dock's advice again", lambda a: not a.get("refusal_notice") and a.get("formats") == 7, 30)
check(not a.get("refusal_notice") and a.get("formats") == 7, "Shade off: the dock still advises (%s)"
      % a.get("suggestion", "")[:80])
back = settled_screenshot("_shade_off")
for _ in range(10):
    if volume_pixels(back) == drawn:
        break
    back = settled_screenshot("_shade_off")
check(volume_pixels(back) == drawn, "Shade off: the unlit volume of before (%d pixels, %d before)" % (volume_pixels(back), drawn))

# Blend Mode from the keyboard: a click gives the combo box the focus (and
# opens its list), Down picks the next mode, Return takes it. Isosurface is
# honoured (another image, still drawn); Slice is refused.
def pick_blend_mode(key, times):
    rect = reach("BlendMode")
    check(rect is not None, "the Blend Mode field scrolled into view (%s)" % rect)
    x, y, w, h = rect
    # (the combo box may reach past the panel's visible width: click its left part)
    keys = []
    for _ in range(times):
        keys += ["key", key, "sleep", "0.3"]
    xdo("mousemove", x + 30, y + h // 2, "sleep", "0.3", "click", "1", "sleep", "0.8", *keys, "key", "Return")


pick_blend_mode("Down", 1)
iso = screenshot("_isosurface")
for _ in range(15):  # until the view shows the new blend mode
    if differing_pixels(iso, before) > 500:
        break
    iso = screenshot("_isosurface")
s = state()
check("Honoured" in s.get("refused_settings", ""), "Isosurface blending honoured: %s" % s.get("refused_settings"))
check(volume_pixels(iso) > 1000, "with Blend Mode Isosurface the surface is drawn (%d pixels)" % volume_pixels(iso))
check(differing_pixels(iso, before) > 500,
      "Isosurface gives another image than Composite (%d pixels differ)" % differing_pixels(iso, before))
pick_blend_mode("Down", 1)
s = wait("the refusal of the Slice blend", lambda s: "Not drawn" in s.get("refused_settings", ""))
check("Blend Mode Slice" in s.get("refused_settings", ""), "Slice blending refused: %s" % s.get("refused_settings"))
def log_has(text, seconds=20):
    deadline = time.time() + seconds
    while time.time() < deadline:
        if text in open(os.path.join(work, "paraview.log"), errors="replace").read():
            return True
        time.sleep(0.5)
    return False


check(log_has("Blend Mode Slice: slicing"), "Output Messages carry the render error naming Slice")
sliced = screenshot("_slice")
# ParaView shows its slice-plane widget (thin lines and arrows) with Slice:
# those pixels only, a few percent of the volume's.
check(0 <= volume_pixels(sliced) < drawn // 20,
      "with Blend Mode Slice the volume is not drawn (%d pixels: ParaView's plane widget)" % volume_pixels(sliced))
pick_blend_mode("Up", 2)
s = wait("Composite again", lambda s: "Honoured" in s.get("refused_settings", ""))
final = settled_screenshot("")
check(volume_pixels(final) == drawn, "Composite again: the volume is back (%d pixels)" % volume_pixels(final))
finish("test_gui_refusals")
PY
