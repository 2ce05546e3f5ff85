"""Runs inside the ParaView GUI (paraview --script) for test_gui_open.sh:
turns Auto Apply on (so that a file opened from File > Open is read without a
click on Apply, whose place on the screen the test does not know), then,
from a repeating timer of the render view's interactor (Qt's event loop, GUI
thread), writes $PDVR_OPEN_STATE: every source with its proxy, file, extent,
point count and arrays. The File > Open dialogs themselves are driven by
xdotool. A file "precision" in $PDVR_OPEN_COMMANDS shows the newest source
as "Precision Volume" and renders it, for the screenshot."""
import os
import traceback

from paraview import simple, servermanager
from session_io import write_result

commands = os.environ["PDVR_OPEN_COMMANDS"]
try:
    simple.GetSettingsProxy("GeneralSettings").AutoApply = 1
    view = simple.GetActiveViewOrCreate("RenderView")

    def sources():
        out = []
        for (name, _), proxy in sorted(simple.GetSources().items()):
            info = proxy.GetDataInformation()
            pd = info.GetPointDataInformation()
            out.append({
                "name": name,
                "proxy": proxy.GetXMLName(),
                "file": str(proxy.FileName) if hasattr(proxy, "FileName") else "",
                "extent": list(info.GetExtent()),
                "points": info.GetNumberOfPoints(),
                "arrays": [pd.GetArrayInformation(i).GetName() for i in range(pd.GetNumberOfArrays())],
            })
        return out

    def on_timer(obj, event):
        for name in sorted(os.listdir(commands)):
            os.remove(os.path.join(commands, name))
            if name == "precision":
                newest = simple.GetActiveSource()
                rep = simple.Show(newest, view)
                rep.SetRepresentationType("Precision Volume")
                simple.ResetCamera(view)
                simple.Render(view)
        write_result(os.environ["PDVR_OPEN_STATE"], {"sources": sources()})

    interactor = view.GetRenderWindow().GetInteractor()
    interactor.AddObserver("TimerEvent", on_timer)
    interactor.CreateRepeatingTimer(500)
    result = {"auto_apply": 1}
except Exception:
    result = {"error": traceback.format_exc()}
write_result(os.environ["PDVR_OPEN_READY"], result)
