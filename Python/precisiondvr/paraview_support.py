"""Using the plugin from pvpython / pvbatch.

ParaView 5.11 picks a colour array, rescales the transfer function and shows
a scalar bar only for a representation named "Volume"; show_precision_volume
does the same for "Precision Volume" (the GUI gets it from the plugin's
pqPrecisionVolumeBehavior).
"""
import os

from . import installation


def load_plugin():
    from paraview import simple
    if not os.path.isfile(installation.PLUGIN):
        raise RuntimeError("precisiondvr: no ParaView plugin at %s (a broken build or install)" % installation.PLUGIN)
    simple.LoadPlugin(installation.PLUGIN, remote=False, ns=vars(simple))
    return installation.PLUGIN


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


def render_settings_proxy(proxy):
    """The render settings subproxy (Plugin/PrecisionDVRSettings.xml) of a
    proxy that exposes its properties (a Precision Volume representation, a
    Precision Reference Comparison): the owner of its RendererProfile."""
    owner = proxy.SMProxy.GetProperty("RendererProfile").GetParent()
    if owner is None or owner.GetXMLGroup() != "precisiondvr_settings":
        raise ValueError("%s has no render settings" % proxy.SMProxy.GetXMLName())
    return owner


def transfer_function_json(rep):
    """The representation's colour map and opacity function as ParaView
    colour-map JSON (what the colour-map editor's Export writes)."""
    import os
    import tempfile
    from paraview import servermanager as sm
    fd, path = tempfile.mkstemp(suffix=".json")
    os.close(fd)
    try:
        if not sm.vtkSMTransferFunctionProxy.ExportTransferFunction(
                rep.LookupTable.SMProxy, rep.ScalarOpacityFunction.SMProxy, "from ParaView", path):
            raise RuntimeError("the representation's transfer function could not be exported")
        import json
        with open(path, encoding="utf-8") as f:
            presets = json.load(f)
        # What the view colours with: the lookup table's steps are not in
        # ParaView's presets (the plugin's colour-map JSON takes them).
        presets[0]["Discretize"] = int(rep.LookupTable.Discretize)
        presets[0]["NumberOfTableValues"] = int(rep.LookupTable.NumberOfTableValues)
        return json.dumps(presets)
    finally:
        os.remove(path)


def scene_properties(rep, view):
    """The representation's lighting, blend mode, interpolation and region
    as the SceneSettings properties (Plugin/PrecisionDVRSettings.xml) of a
    comparison or landscape: Shade and its material, the view renderer's
    switched-on lights (its light kit, headlight and Light Inspector
    lights as they are), the blend mode with its iso-values, Nearest or
    Linear (ParaView's Cubic is VTK 9.2's Linear), and the cropping planes
    as ParaView's image volume representation makes them (origin + data
    bounds x scale). The dock's rule (pqPrecisionAdvisorScene)."""
    from precisiondvr_vtk.PrecisionDVRRendering import vtkPrecisionSceneSettings
    s = vtkPrecisionSceneSettings()
    renderer = view.GetClientSideObject().GetRenderer() if view is not None else None
    lights = renderer.GetLights() if renderer is not None else None
    for i in range(lights.GetNumberOfItems() if lights is not None else 0):
        s.AddLightCopy(lights.GetItemAsObject(i))
    flat = []
    for i in range(s.GetNumberOfLights()):
        one = [0.0] * 18
        s.GetLight(i, one)
        flat += one
    blend = int(rep.SMProxy.GetProperty("BlendMode").GetElement(0))
    props = {"Shade": int(rep.Shade), "Ambient": rep.Ambient, "Diffuse": rep.Diffuse, "Specular": rep.Specular,
             "SpecularPower": rep.SpecularPower,
             # A view without any light on stays explicit and without
             # lights: a lit comparison of it is refused by name.
             "Lighting": "Explicit Lights" if renderer is not None else "Headlight", "SceneLights": flat,
             "BlendMode": blend, "IsosurfaceValues": list(rep.IsosurfaceValues) if blend == 5 else [],
             "InterpolationType": "Nearest" if rep.InterpolationType == "Nearest" else "Linear",
             "Cropping": int(rep.UseCropping), "ClippingPlanes": []}
    if rep.UseCropping:
        bounds = rep.Input.GetDataInformation().GetBounds()
        origin, scale = list(rep.CroppingOrigin), list(rep.CroppingScale)
        props["CroppingRegionPlanes"] = [origin[i // 2] + bounds[i] * scale[i // 2] for i in range(6)]
    return props


def comparison_size(view_size, longest=400):
    """The view's aspect with at most `longest` pixels a side (the reference
    renders in MPFR: its cost grows with the pixels)."""
    w, h = int(view_size[0]), int(view_size[1])
    scale = min(1.0, float(longest) / max(w, h, 1))
    return [max(1, int(round(w * scale))), max(1, int(round(h * scale)))]


def compare_with_reference(source, view=None, longest=400, model_json="", **properties):
    """A Precision Reference Comparison of `source` as its Precision Volume
    shows it in `view`: the same numerics, array, transfer function and
    camera, at the view's aspect (at most `longest` pixels a side; None: the
    view's size). Returns the filter proxy, not yet updated. Raises
    ValueError, naming the settings, for a scene the comparison does not
    render (the representation's StudyRefusedSettings: whatever the
    Precision Volume refuses). The scene's lighting, blend mode,
    interpolation and cropping are the view's (scene_properties)."""
    from paraview import simple
    view = view or simple.GetActiveView()
    rep = simple.GetDisplayProperties(source, view)
    rep.UpdatePropertyInformation()
    refused = rep.GetPropertyValue("StudyRefusedSettings")
    if refused:
        raise ValueError("the comparison does not render this scene's settings: %s" % refused.replace("\n", "; "))
    comparison = simple.PrecisionReferenceComparison(Input=source)
    # Every render setting (the settings proxy is their one declaration),
    # then the volume property's unit distance and the execution choices.
    render_settings_proxy(comparison).Copy(render_settings_proxy(rep))
    for name in ("ScalarOpacityUnitDistance", "Backend", "NumberOfThreads"):
        setattr(comparison, name, getattr(rep, name))
    comparison.Scalars = ["POINTS", rep.ColorArrayName[1]]
    comparison.TransferFunctionJSON = transfer_function_json(rep)
    comparison.ModelJSON = model_json
    camera = view.GetActiveCamera()
    comparison.UseExplicitCamera = 1
    comparison.CameraPosition = list(camera.GetPosition())
    comparison.CameraFocalPoint = list(camera.GetFocalPoint())
    comparison.CameraViewUp = list(camera.GetViewUp())
    comparison.ViewAngle = camera.GetViewAngle()
    comparison.ParallelProjection = camera.GetParallelProjection()
    comparison.ParallelScale = camera.GetParallelScale()
    size = list(view.ViewSize)
    comparison.ImageSize = size if longest is None else comparison_size(size, longest)
    for key, value in scene_properties(rep, view).items():
        setattr(comparison, key, value)
    for key, value in properties.items():
        setattr(comparison, key, value)
    return comparison
