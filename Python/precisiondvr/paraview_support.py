"""Using the plugin from pvpython / pvbatch.

ParaView 5.11 picks a colour array, rescales the transfer function and shows
a scalar bar only for a representation named "Volume"; show_precision_volume
does the same for "Precision Volume" (the GUI gets it from the plugin's
pqPrecisionVolumeBehavior).
"""
from . import _build_paths


def load_plugin():
    from paraview import simple
    simple.LoadPlugin(_build_paths.PLUGIN, remote=False, ns=vars(simple))
    return _build_paths.PLUGIN


def show_precision_volume(source, view=None, **properties):
    """Shows `source` as "Precision Volume", coloured by its first
    single-component point array, with a scalar bar; properties (Precision,
    Quantization, SamplesPerVoxel, ...) are set on the representation."""
    from paraview import simple
    view = view or simple.GetActiveViewOrCreate("RenderView")
    rep = simple.Show(source, view)
    rep.SetRepresentationType("Precision Volume")
    info = source.GetPointDataInformation()
    name = None
    for i in range(info.GetNumberOfArrays()):
        a = info.GetArray(i)
        if a.GetNumberOfComponents() == 1:
            name = a.GetName()
            break
    if name is None:
        raise ValueError("the source has no single-component point array to volume render")
    simple.ColorBy(rep, ("POINTS", name))
    rep.RescaleTransferFunctionToDataRange(False, True)
    rep.SetScalarBarVisibility(view, True)
    for key, value in properties.items():
        setattr(rep, key, value)
    return rep
