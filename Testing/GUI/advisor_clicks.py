"""A ParaView GUI test script (paraview --test-script): clicks the Precision
Advisor dock's Fit and Apply buttons as a user does, through Qt's event
playback (QtTesting), on a Marschner-Lobb source shown as "Precision
Volume". Records what the dock reported after each click and the format the
representation ended up with. Writes $PDVR_GUI_RESULT when done."""
import json
import os
import time
import traceback

import QtTesting
from paraview import simple

DOCK = "pqClientMainWindow/pqPrecisionAdvisorDock/AdvisorBody"


def state():
    with open(os.environ["PDVR_ADVISOR_STATE"]) as f:
        return json.load(f)


result = {}
try:
    src = simple.MarschnerLobb()
    view = simple.GetActiveViewOrCreate("RenderView")
    rep = simple.Show(src, view)
    rep.SetRepresentationType("Precision Volume")
    simple.ResetCamera(view)
    simple.Render(view)
    QtTesting.playCommand(DOCK + "/MeanButton", "activate", "")
    result["before"] = state()
    result["format_before"] = str(rep.Format)
    t0 = time.time()
    QtTesting.playCommand(DOCK + "/FitButton", "activate", "")
    result["fit_seconds"] = time.time() - t0
    result["after_fit"] = state()
    result["apply_enabled"] = QtTesting.getProperty(DOCK + "/ApplyButton", "enabled")
    QtTesting.playCommand(DOCK + "/ApplyButton", "activate", "")
    simple.Render(view)
    result["format_after_apply"] = str(rep.Format)
except Exception:
    result["error"] = traceback.format_exc()
with open(os.environ["PDVR_GUI_RESULT"] + ".tmp", "w") as f:
    json.dump(result, f)
os.replace(os.environ["PDVR_GUI_RESULT"] + ".tmp", os.environ["PDVR_GUI_RESULT"])
