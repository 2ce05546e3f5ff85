"""Runs inside the ParaView GUI (paraview --script) for
test_gui_background.sh: a Marschner-Lobb source shown as "Precision Volume"
with every operation in MPFR (a still frame of many seconds), over a plain
background of one exact colour (the test finds the view by it); one Render,
which returns at once since the GUI casts slow still frames in the
background; then $PDVR_BACKGROUND_READY. What follows is real input from
xdotool."""
import os
import traceback

from paraview import simple
from session_io import write_result

BACKGROUND = [40 / 255.0, 48 / 255.0, 64 / 255.0]

try:
    src = simple.MarschnerLobb()
    src.Resolution = int(os.environ.get("PDVR_BACKGROUND_RESOLUTION", "32"))
    view = simple.GetActiveViewOrCreate("RenderView")
    view.UseColorPaletteForBackground = 0
    view.BackgroundColorMode = "Single Color"
    view.Background = BACKGROUND
    view.OrientationAxesVisibility = 0
    rep = simple.Show(src, view)
    rep.SetRepresentationType("Precision Volume")
    rep.Backend = 1  # MPFR for every operation
    rep.Precision = 30
    rep.SamplesPerVoxel = 1.0
    simple.ResetCamera(view)
    simple.Render(view)
    result = {
        "view_size": [int(x) for x in view.ViewSize],
        "background_still_frames": int(rep.BackgroundStillFrames),
        "background": [int(round(c * 255)) for c in BACKGROUND],
    }
except Exception:
    result = {"error": traceback.format_exc()}
write_result(os.environ["PDVR_BACKGROUND_READY"], result)
