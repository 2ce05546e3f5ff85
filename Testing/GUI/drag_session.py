"""Runs inside the ParaView GUI (paraview --script) for test_gui_drag.sh: a
Marschner-Lobb source shown as "Precision Volume" over a plain background of
one exact colour (the test finds the render view on the screen by it), one
still render, then $PDVR_DRAG_READY with the view's size. The drag itself is
real mouse input from xdotool once this script has returned to the event loop.
PDVR_DRAG_LOD=0 turns the level of detail off (AutoAdjustSampleDistances = 0),
to show that the test's checks fail without it."""
import os
import traceback

from paraview import simple
from session_io import write_result

# 8-bit exact (k / 255), and not a colour of ParaView's widgets.
BACKGROUND = [40 / 255.0, 48 / 255.0, 64 / 255.0]

try:
    src = simple.MarschnerLobb()
    src.Resolution = 64
    view = simple.GetActiveViewOrCreate("RenderView")
    view.UseColorPaletteForBackground = 0
    view.BackgroundColorMode = "Single Color"
    view.Background = BACKGROUND
    rep = simple.Show(src, view)
    rep.SetRepresentationType("Precision Volume")
    # Enough samples that a still frame costs more than ParaView's
    # interactive budget (1/5 s) even on a fast machine: otherwise the
    # mapper may rightly keep every pixel while the mouse moves.
    rep.SamplesPerVoxel = 4.0
    rep.AutoAdjustSampleDistances = 0 if os.environ.get("PDVR_DRAG_LOD") == "0" else 1
    simple.ResetCamera(view)
    simple.Render(view)
    result = {
        "view_size": [int(x) for x in view.ViewSize],
        "auto_adjust": int(rep.AutoAdjustSampleDistances),
        "background": [int(round(c * 255)) for c in BACKGROUND],
    }
except Exception:
    result = {"error": traceback.format_exc()}
write_result(os.environ["PDVR_DRAG_READY"], result)
