"""Runs inside the ParaView GUI (paraview --script) for test_gui_refusals.sh:
the Wavelet shown as "Precision Volume" on one exact background colour, no
orientation axes and no scalar bar (so that any pixel of another colour in
the view is the volume), one iso-value at mid-range. The panel's fields are
clicked by xdotool; the plugin's test probe (PDVR_TEST_PROBE) writes what
the panel and the advisor dock show."""
import os
import traceback

from paraview import simple
from session_io import write_result

try:
    view = simple.GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.2, 0.3, 0.4]
    source = simple.Wavelet()
    rep = simple.Show(source, view)
    rep.SetRepresentationType("Precision Volume")
    simple.ColorBy(rep, ("POINTS", "RTData"))
    rep.SetScalarBarVisibility(view, False)
    # One iso-value at mid-range, so that Isosurface blending draws a surface.
    lo, hi = source.PointData["RTData"].GetRange()
    rep.IsosurfaceValues = [0.5 * (lo + hi)]
    simple.SetActiveSource(source)
    simple.ResetCamera(view)
    simple.Render(view)
    result = {"representation": rep.SMProxy.GetProperty("Representation").GetElement(0)}
except Exception:
    result = {"error": traceback.format_exc()}
write_result(os.environ["PDVR_REFUSALS_READY"], result)
