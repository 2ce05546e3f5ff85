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

    def layout_name(view):
        # The layout (tab) the view is in, by its registration name.
        from paraview.modules.vtkRemotingViews import vtkSMViewLayoutProxy
        layout = vtkSMViewLayoutProxy.FindLayout(view)
        pxm = vtkSMProxyManager.GetProxyManager().GetActiveSessionProxyManager()
        return pxm.GetProxyName("layouts", layout) if layout else ""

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
            # What else the view shows (the volume's 3-D view must not get the heat map).
            others = []
            for i in range(reps.GetNumberOfElements()):
                r = reps.GetAsProxy(i)
                if r.GetProperty("Input") and helper(r, "Input").GetAsProxy() != ls and r.GetProperty("Visibility") \
                        and helper(r, "Visibility").GetAsInt():
                    others.append(helper(r, "Input").GetAsProxy().GetXMLName())
            for i in range(reps.GetNumberOfElements()):
                r = reps.GetAsProxy(i)
                if not r.GetProperty("Input") or helper(r, "Input").GetAsProxy() != ls:
                    continue
                entry = {"view": v.GetXMLName(), "view_id": v.GetGlobalIDAsString(), "others": others,
                         "port": helper(r, "Input").GetOutputPort(), "tab": layout_name(v)}
                if v.GetXMLName() == "XYChartView":
                    entry.update(x_array=helper(r, "XArrayName").GetAsString(),
                                 use_index=helper(r, "UseIndexForXAxis").GetAsInt(),
                                 bottom=helper(v, "BottomAxisTitle").GetAsString(),
                                 left=helper(v, "LeftAxisTitle").GetAsString(),
                                 title=helper(v, "ChartTitle").GetAsString(),
                                 title_size=helper(v, "ChartTitleFontSize").GetAsInt(),
                                 x_range=[helper(v, "BottomAxisUseCustomRange").GetAsInt(),
                                          helper(v, "BottomAxisRangeMinimum").GetAsDouble(),
                                          helper(v, "BottomAxisRangeMaximum").GetAsDouble()],
                                 p_range=[helper(ls, "PrecisionRange").GetAsInt(0),
                                          helper(ls, "PrecisionRange").GetAsInt(1)],
                                 legend=helper(v, "LegendLocation").GetAsInt(),
                                 labels=[helper(r, "SeriesLabel").GetAsString(k)
                                         for k in range(1, helper(r, "SeriesLabel").GetNumberOfElements(), 2)])
                elif v.GetXMLName() == "RenderView" and r.GetProperty("ColorArrayName"):
                    grid = helper(v, "AxesGrid").GetAsProxy() if v.GetProperty("AxesGrid") else None
                    entry.update(colour=helper(r, "ColorArrayName").GetInputArrayNameToProcess() or "",
                                 visible=helper(r, "Visibility").GetAsInt(),
                                 mode="2D" if helper(v, "InteractionMode").GetAsInt() == 1 else "3D",
                                 grid=helper(grid, "Visibility").GetAsInt() if grid else 0,
                                 x_title=helper(grid, "XTitle").GetAsString() if grid else "",
                                 y_title=helper(grid, "YTitle").GetAsString() if grid else "")
                    if entry["port"] == 0 and entry["visible"]:
                        # The frame: the image's (scaled) bounds against what the camera sees.
                        scale = [helper(r, "Scale").GetAsDouble(k) for k in range(3)]
                        b = ls.GetClientSideObject().GetOutputDataObject(0).GetBounds()
                        size = [helper(v, "ViewSize").GetAsInt(k) for k in range(2)]
                        cam = v.GetActiveCamera()
                        half_h = cam.GetParallelScale()
                        half_w = half_h * size[0] / max(1, size[1])
                        fp = cam.GetFocalPoint()
                        entry["frame"] = {"image": [b[0] * scale[0], b[1] * scale[0], b[2] * scale[1], b[3] * scale[1]],
                                          "seen": [fp[0] - half_w, fp[0] + half_w, fp[1] - half_h, fp[1] + half_h],
                                          "parallel": cam.GetParallelProjection(), "size": size}
                shown.append(entry)
        out["shown"] = shown
        out["volume_tab"] = layout_name(view.SMProxy)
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
