"""Runs inside the ParaView GUI (paraview --script) for test_gui_audit.sh: a
Marschner-Lobb volume (the plugin's source, 24^3) shown as ParaView's stock
"Volume" representation with its default colour map and opacity function,
the Precision Advisor dock shown, then $PDVR_AUDIT_READY with what the dock
should audit (the view's camera and size, the unit distance). The clicks on
"Audit this Volume" and Cancel are real input events from xdotool once this
script has returned to the event loop. $PDVR_ADVISOR_COMMANDS/report (polled
by a timer of the render view's interactor, on the GUI thread) writes the
same scene again to ../scene.json: the test checks that the audit changed
nothing in it; /shade-on and /shade-off set the Volume's Shade (lit by
ParaView's light kit, which the audit renders), /nearest-on and
/nearest-off its Nearest interpolation (a setting the audit's exact
renderers do not compute); /edit-tf applies another colour preset."""
import os
import traceback

from paraview import simple
from session_io import write_result

commands = os.environ["PDVR_ADVISOR_COMMANDS"]


def scene(view, rep, src):
    lut = simple.GetColorTransferFunction("MarschnerLobb")
    otf = simple.GetOpacityTransferFunction("MarschnerLobb")
    return {"camera_position": list(view.CameraPosition), "focal_point": list(view.CameraFocalPoint),
            "view_up": list(view.CameraViewUp), "view_angle": view.CameraViewAngle, "view_size": list(view.ViewSize),
            "representation": str(rep.Representation).strip("'"),
            "mode": str(rep.VolumeRenderingMode).strip("'"),
            "unit_distance": rep.ScalarOpacityUnitDistance, "rgb_points": list(lut.RGBPoints),
            "opacity_points": list(otf.Points), "extent": list(src.GetDataInformation().GetExtent()),
            "sources": sorted(k[0] for k in simple.GetSources()),
            "ranks": simple.servermanager.ActiveConnection.GetNumberOfDataPartitions()}


try:
    src = simple.MarschnerLobb(registrationName="AuditedVolume")
    src.Resolution = 24
    view = simple.GetActiveViewOrCreate("RenderView")
    rep = simple.Show(src, view)
    rep.SetRepresentationType("Volume")
    simple.ColorBy(rep, ("POINTS", "MarschnerLobb"))
    simple.SetActiveSource(src)
    view.CameraPosition = [2.5, 2.0, 5.5]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    simple.ResetCamera(view)
    simple.Render(view)

    def on_timer(obj, event):
        for name in sorted(os.listdir(commands)):
            os.remove(os.path.join(commands, name))
            if name == "report":
                write_result(os.path.join(commands, "..", "scene.json"), scene(view, rep, src))
            elif name in ("shade-on", "shade-off"):
                rep.Shade = 1 if name == "shade-on" else 0
                simple.Render(view)
            elif name in ("nearest-on", "nearest-off"):
                rep.InterpolationType = "Nearest" if name == "nearest-on" else "Linear"
                simple.Render(view)
            elif name == "edit-tf":
                simple.GetColorTransferFunction("MarschnerLobb").ApplyPreset("Viridis (matplotlib)", True)
                simple.Render(view)

    interactor = view.GetRenderWindow().GetInteractor()
    interactor.AddObserver("TimerEvent", on_timer)
    interactor.CreateRepeatingTimer(200)
    result = scene(view, rep, src)
except Exception:
    result = {"error": traceback.format_exc()}
write_result(os.environ["PDVR_AUDIT_READY"], result)
