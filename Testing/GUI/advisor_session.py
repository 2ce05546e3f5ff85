"""Runs inside the ParaView GUI (paraview --script) for test_gui_advisor.sh:
two sources, a Marschner-Lobb volume shown as "Precision Volume" (active)
and a second one, then $PDVR_ADVISOR_READY. The clicks on Fit and Cancel
are real input events from xdotool once this script has returned to the
event loop. What a test cannot click without knowing the layout of the
colour-map editor and the pipeline browser, it asks for through files that
a repeating timer of the render view's interactor (run by Qt's event loop,
on the GUI thread) looks for: $PDVR_ADVISOR_COMMANDS/edit-tf and /edit-tf-again (apply
another colour preset to the active colour map), /select-other (make the second
source active), /select-first, /report-views (write the views, their
visible representations and colour arrays to $PDVR_ADVISOR_COMMANDS/../views.json),
/landscape (a small SNR Error Landscape of the fitted volume, its points and
the server's ranks to ../landscape.json), /delete-all (every source
deleted: nothing loaded), /report-sources (the pipeline's
sources by name to ../sources.json), /shade-on and /shade-off (the volume's
Shade, a setting the Precision Volume refuses)."""
import os
import traceback

from paraview import simple
from session_io import write_result

commands = os.environ["PDVR_ADVISOR_COMMANDS"]
try:
    other = simple.MarschnerLobb(registrationName="SecondVolume")
    other.Resolution = 24
    src = simple.MarschnerLobb(registrationName="FittedVolume")
    src.Resolution = 40
    view = simple.GetActiveViewOrCreate("RenderView")
    rep = simple.Show(src, view)
    rep.SetRepresentationType("Precision Volume")
    simple.ColorBy(rep, ("POINTS", "MarschnerLobb"))
    rep.SamplesPerVoxel = 2.0
    simple.Show(other, view).SetRepresentationType("Outline")
    simple.SetActiveSource(src)
    simple.ResetCamera(view)
    simple.Render(view)

    def on_timer(obj, event):
        for name in sorted(os.listdir(commands)):
            path = os.path.join(commands, name)
            os.remove(path)
            if name == "edit-tf":
                simple.GetColorTransferFunction("MarschnerLobb").ApplyPreset("Viridis (matplotlib)", True)
            elif name == "edit-tf-again":
                simple.GetColorTransferFunction("MarschnerLobb").ApplyPreset("Cool to Warm", True)
            elif name == "select-other":
                simple.SetActiveSource(other)
            elif name == "select-first":
                simple.SetActiveSource(src)
            elif name == "landscape":
                landscape = simple.SNRErrorLandscape(Input=src, PrecisionRange=[4, 10], SamplesPerVoxelRange=[1, 2],
                                                     ImageSize=[16, 16], CacheRenders=0)
                landscape.UpdatePipeline()
                info = landscape.GetDataInformation().DataInformation
                ranks = simple.servermanager.ActiveConnection.GetNumberOfDataPartitions()
                write_result(os.path.join(commands, "..", "landscape.json"),
                             {"points": info.GetNumberOfPoints(), "ranks": ranks,
                              "remote": simple.servermanager.ActiveConnection.IsRemote()})
            elif name == "delete-all":
                for proxy in list(simple.GetSources().values()):
                    simple.Delete(proxy)
            elif name == "report-sources":
                write_result(os.path.join(commands, "..", "sources.json"),
                             {"sources": sorted(k[0] for k in simple.GetSources())})
            elif name in ("shade-on", "shade-off"):
                simple.GetDisplayProperties(src, view).Shade = 1 if name == "shade-on" else 0
            elif name == "report-views":
                views = []
                for v in simple.GetViews():
                    shown = []
                    for r in v.Representations:
                        if getattr(r, "Visibility", 0) and hasattr(r, "ColorArrayName"):
                            producer = r.Input.SMProxy.GetXMLName()
                            shown.append({"producer": producer, "representation": str(r.Representation).strip("'"),
                                          "array": str(r.ColorArrayName[1])})
                    views.append({"type": v.GetXMLName(), "size": list(v.ViewSize), "shown": shown})
                write_result(os.path.join(commands, "..", "views.json"), {"views": views})
            simple.Render(view)

    interactor = view.GetRenderWindow().GetInteractor()
    interactor.AddObserver("TimerEvent", on_timer)
    interactor.CreateRepeatingTimer(200)
    result = {"sources": ["FittedVolume", "SecondVolume"]}
except Exception:
    result = {"error": traceback.format_exc()}
write_result(os.environ["PDVR_ADVISOR_READY"], result)
