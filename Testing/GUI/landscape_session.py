"""Runs inside the ParaView GUI (paraview --script) for test_gui_landscape.sh:
a Marschner-Lobb volume shown as "Precision Volume" in the Viridis colour map,
active, then $PDVR_LANDSCAPE_READY. The landscape itself is made, applied and
aborted with real input events by xdotool. A repeating timer of the render
view's interactor (Qt's event loop; during a landscape run ParaView's
progress handling keeps it going) writes $PDVR_LANDSCAPE_STATE: the
landscape's transfer function against the volume's, its last run, its
table's notes and how its outputs are shown."""
import json
import os
import traceback

from paraview import simple
from session_io import write_result
# The plugin's classes in Python (GetClientSideObject gives a vtkSNRLandscape).
import precisiondvr_vtk.PrecisionDVRLandscape  # noqa: F401

state_path = os.environ["PDVR_LANDSCAPE_STATE"]
try:
    src = simple.MarschnerLobb(registrationName="Volume", Resolution=24)
    view = simple.GetActiveViewOrCreate("RenderView")
    rep = simple.Show(src, view)
    rep.SetRepresentationType("Precision Volume")
    simple.ColorBy(rep, ("POINTS", "MarschnerLobb"))
    lut = simple.GetColorTransferFunction("MarschnerLobb")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    opacity = simple.GetOpacityTransferFunction("MarschnerLobb")
    simple.SetActiveSource(src)
    simple.Render(view)

    # The state is read through the server-manager API itself, not through
    # paraview.servermanager's wrappers: wrapping a proxy anew pushes all its
    # properties (UpdateVTKObjects), also those the panel has not applied
    # yet, the run token after an abort among them.
    from paraview.modules.vtkRemotingServerManager import (vtkSMPropertyHelper, vtkSMProxyIterator,
                                                          vtkSMProxyManager)

    def proxies(group):
        it = vtkSMProxyIterator()
        it.SetSessionProxyManager(vtkSMProxyManager.GetProxyManager().GetActiveSessionProxyManager())
        it.SetModeToOneGroup()
        it.Begin(group)
        while not it.IsAtEnd():
            yield it.GetProxy()
            it.Next()

    def helper(proxy, name):
        return vtkSMPropertyHelper(proxy, name)

    def landscape_state():
        found = [p for p in proxies("sources") if p.GetXMLName() == "SNRLandscape"]
        if not found:
            return None
        ls = found[0]
        out = {"json_is_the_volumes": False}
        try:
            preset = json.loads(helper(ls, "TransferFunctionJSON").GetAsString())[0]
            out["json_is_the_volumes"] = (preset["RGBPoints"] == list(lut.RGBPoints)
                                          and preset["Points"] == list(opacity.Points))
        except Exception as e:  # empty or not JSON
            out["json_error"] = str(e)
        vtk = ls.GetClientSideObject()
        out["last_error"] = vtk.GetLastError()
        out["images_rendered"] = vtk.GetLastImagesRendered()
        out["cache_hits"] = vtk.GetLastCacheHits()
        table = vtk.GetTable()
        notes = table.GetColumnByName("note") if table is not None else None
        out["rows"] = table.GetNumberOfRows() if table is not None else 0
        out["not_rendered"] = sum(1 for i in range(notes.GetNumberOfValues())
                                  if notes.GetValue(i).startswith("not rendered")) if notes is not None else 0
        shown = []
        for v in proxies("views"):
            reps = helper(v, "Representations")
            for i in range(reps.GetNumberOfElements()):
                r = reps.GetAsProxy(i)
                if not r.GetProperty("Input") or helper(r, "Input").GetAsProxy() != ls:
                    continue
                entry = {"view": v.GetXMLName(), "port": helper(r, "Input").GetOutputPort()}
                if v.GetXMLName() == "XYChartView":
                    entry.update(x_array=helper(r, "XArrayName").GetAsString(),
                                 use_index=helper(r, "UseIndexForXAxis").GetAsInt(),
                                 bottom=helper(v, "BottomAxisTitle").GetAsString(),
                                 left=helper(v, "LeftAxisTitle").GetAsString())
                elif v.GetXMLName() == "RenderView" and r.GetProperty("ColorArrayName"):
                    grid = helper(r, "DataAxesGrid").GetAsProxy() if r.GetProperty("DataAxesGrid") else None
                    entry.update(colour=helper(r, "ColorArrayName").GetInputArrayNameToProcess() or "",
                                 visible=helper(r, "Visibility").GetAsInt(),
                                 mode="2D" if helper(v, "InteractionMode").GetAsInt() == 1 else "3D",
                                 x_title=helper(grid, "XTitle").GetAsString() if grid else "")
                shown.append(entry)
        out["shown"] = shown
        return out

    def on_timer(obj, event):
        try:
            write_result(state_path, {"landscape": landscape_state()})
        except Exception:
            write_result(state_path, {"error": traceback.format_exc()})

    interactor = view.GetRenderWindow().GetInteractor()
    interactor.AddObserver("TimerEvent", on_timer)
    interactor.CreateRepeatingTimer(300)
    result = {"volume": "Volume"}
except Exception:
    result = {"error": traceback.format_exc()}
write_result(os.environ["PDVR_LANDSCAPE_READY"], result)
