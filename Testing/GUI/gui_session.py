"""Runs inside the ParaView GUI (paraview --script): the plugin was autoloaded
from PV_PLUGIN_PATH; switch a Marschner-Lobb source to "Precision Volume"
exactly as a user does, without choosing a colour array, and record what the
plugin's GUI behaviour did. Writes $PDVR_GUI_RESULT when done."""
import os

from paraview import simple
from session_io import write_result

import traceback

try:
    # ParaView 5.11's client keeps LC_NUMERIC at "C" itself, but any Qt
    # component or plugin that calls setlocale(LC_ALL, "") gives the whole
    # process the user's locale: do that here (LANG is de_DE.UTF-8, see
    # test_gui.sh) so that everything the plugin does below runs under it.
    import locale
    locale.setlocale(locale.LC_ALL, "")
    src = simple.MarschnerLobb()
    view = simple.GetActiveViewOrCreate("RenderView")
    rep = simple.Show(src, view)
    rep.SetRepresentationType("Precision Volume")
    rep.Precision = 10
    rep.SamplesPerVoxel = 4.0  # the advisor dock follows it
    simple.ResetCamera(view)
    simple.Render(view)
    lut = rep.LookupTable
    result = {
        "representation": rep.SMProxy.GetProperty("Representation").GetElement(0),
        "color_array": [str(x) for x in rep.ColorArrayName],
        "scalar_bar": bool(lut is not None and simple.GetScalarBar(lut, view).Visibility),
        "precision": int(rep.Precision),
        "decimal_point": locale.localeconv()["decimal_point"],
    }
except Exception:
    result = {"error": traceback.format_exc()}
# The panel session of test_gui.sh (PDVR_GUI_PANEL set): a named format for
# every stage, so that the panel disables Precision and shows p = 11 for
# each stage (the plugin's test probe writes what the panel shows).
if os.environ.get("PDVR_GUI_PANEL") and "error" not in result:
    try:
        rep.Format = "fp16"
        rep.CompositingFormat = "fp16"  # a stage format: disables CompositingPrecision
        rep.SamplesPerVoxel = 0.0  # the representation's default: the stock Volume's distance
        simple.Render(view)
        result["format"] = rep.SMProxy.GetProperty("Format").GetElement(0)
    except Exception:
        result = {"error": traceback.format_exc()}
write_result(os.environ["PDVR_GUI_RESULT"], result)
