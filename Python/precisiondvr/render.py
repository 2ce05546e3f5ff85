"""Rendering a volume with vtkPrecisionVolumeMapper from Python, and writing
its outputs (PNG for viewing, .vti float image, JSON record) so that no file
is ever left half written: each goes to a temporary name first.
"""
import json
import math
import os
import tempfile
import time

from . import installation


class RenderError(RuntimeError):
    """The mapper refused or failed; the message names the problem."""


def default_camera(image, direction=(1.0, 1.0, 2.0), view_angle=30.0, parallel=False):
    """The commands' camera: looking at the volume's centre from `direction`,
    far enough that the bounding sphere fills the view angle. The one
    placement of every command (vtkPrecisionCameraSettings; docs/numerics.md
    section 8)."""
    from vtkmodules.vtkRenderingCore import vtkCamera
    from precisiondvr_vtk.PrecisionDVRRendering import vtkPrecisionCameraSettings
    placement = vtkPrecisionCameraSettings()
    placement.SetCameraDirection(*direction)
    placement.SetViewAngle(view_angle)
    placement.SetParallelProjection(bool(parallel))
    cam = vtkCamera()
    if not placement.PlaceCamera(image, cam):
        raise RenderError(placement.GetLastError())
    return cam


def set_values(obj, values):
    """Sets a dict of Set<Name> values on a mapper, a landscape filter or a
    comparison: each on the object itself when it has the setter, else on
    its render settings or its camera settings (the one declaration of
    those: vtkPrecisionRenderSettings, vtkPrecisionCameraSettings)."""
    holders = [obj] + [getattr(obj, g)() for g in ("GetRenderSettings", "GetCameraSettings") if hasattr(obj, g)]
    for name, value in values.items():
        target = next((h for h in holders if hasattr(h, "Set" + name)), None)
        if target is None:
            raise RenderError("%s has no setting %s" % (obj.GetClassName(), name))
        v = value if isinstance(value, (list, tuple)) else [value]
        getattr(target, "Set" + name)(*v)


def make_volume_settings_check(values):
    """Why a render would refuse these render-setting values (the first
    problem, by the settings' rules), or ""; values that are not render
    settings are ignored."""
    from precisiondvr_vtk.PrecisionDVRRendering import vtkPrecisionRenderSettings
    settings = vtkPrecisionRenderSettings()
    known = {settings.GetSettingName(i) for i in range(settings.GetNumberOfSettings())}
    set_values(settings, {k: v for k, v in values.items() if k in known})
    return settings.GetValidationError()


# VTK's vtkVolumeMapper blend modes the Precision Volume computes (Slice is
# refused), by the CLI's names.
BLEND_MODES = {"composite": 0, "maximum": 1, "minimum": 2, "average": 3, "additive": 4, "isosurface": 5}


def scene_lights(camera, light_kit):
    """The lights a render view with this camera lights a shaded volume by:
    VTK's light kit (ParaView's default lights) placed for the camera, or
    None (the mapper's headlight)."""
    if not light_kit:
        return None
    from vtkmodules.vtkRenderingCore import vtkLightKit, vtkRenderer
    ren = vtkRenderer()
    ren.SetActiveCamera(camera)
    vtkLightKit().AddLightsToRenderer(ren)
    ren.UpdateLightsGeometryToFollowCamera()
    return ren.GetLights()


def scene_settings(scene):
    """A scene dict (every key optional): shade, light_kit, ambient,
    diffuse, specular, specular_power, blend (a BLEND_MODES name),
    iso_values, interpolation ("linear", "nearest"), crop (six region planes
    in data coordinates), crop_flags (VTK's region flags), clip (a list of
    (ox, oy, oz, nx, ny, nz) planes), as the vtkPrecisionSceneSettings that
    the mapper, the landscape filter, the reference comparison and the fits
    all take it from (the one declaration; docs/numerics.md 2.5,
    3.10-3.12). Raises RenderError for settings that describe no scene."""
    from precisiondvr_vtk.PrecisionDVRRendering import vtkPrecisionSceneSettings
    scene = scene or {}
    s = vtkPrecisionSceneSettings()
    s.SetShade(bool(scene.get("shade")))
    for key, setter in (("ambient", s.SetAmbient), ("diffuse", s.SetDiffuse), ("specular", s.SetSpecular),
                        ("specular_power", s.SetSpecularPower)):
        if scene.get(key) is not None:
            setter(scene[key])
    s.SetLighting(vtkPrecisionSceneSettings.LIGHT_KIT if scene.get("light_kit")
                  else vtkPrecisionSceneSettings.HEADLIGHT)
    s.SetBlendMode(BLEND_MODES[scene.get("blend") or "composite"])
    for v in scene.get("iso_values") or []:
        s.AddIsoValue(v)
    s.SetInterpolationType(0 if scene.get("interpolation") == "nearest" else 1)
    if scene.get("crop"):
        s.SetCropping(True)
        s.SetCroppingRegionPlanes(*scene["crop"])
        s.SetCroppingRegionFlags(scene.get("crop_flags", 0x2000))
    for plane in scene.get("clip") or []:
        s.AddClippingPlane(*plane)
    if s.GetValidationError():
        raise RenderError("scene: " + s.GetValidationError())
    return s


def apply_scene(volume, camera, scene):
    """The scene beyond the transfer function (scene_settings' dict) on a
    volume with our mapper, the lights placed for camera."""
    s = scene_settings(scene)
    if not s.Apply(volume.GetMapper(), volume.GetProperty(), camera):
        raise RenderError("scene: " + s.GetLastError())


def make_volume(image, opacity, colour, mapper_settings, unit_distance=None):
    """A vtkVolume with our mapper configured from a dict of Set<Name> values
    (render settings and the mapper's own; unit_distance: the property's
    scalar opacity unit distance, else VTK's 1). apply_scene adds the rest
    of a scene."""
    from vtkmodules.vtkRenderingCore import vtkVolume, vtkVolumeProperty
    from precisiondvr_vtk.PrecisionDVRRendering import vtkPrecisionVolumeMapper
    mapper = vtkPrecisionVolumeMapper()
    mapper.SetInputData(image)
    set_values(mapper, mapper_settings)
    prop = vtkVolumeProperty()
    prop.SetScalarOpacity(opacity)
    prop.SetColor(colour)
    prop.SetInterpolationTypeToLinear()
    if unit_distance is not None:
        prop.SetScalarOpacityUnitDistance(unit_distance)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    return volume, mapper


def render(image, opacity, colour, camera, size, mapper_settings, unit_distance=None, scene=None):
    """Returns (float RGBA vtkImageData copy, seconds, samples); scene:
    apply_scene's dict (Shade, blend mode, interpolation, cropping,
    clipping), default the plain composite scene."""
    volume, mapper = make_volume(image, opacity, colour, mapper_settings, unit_distance)
    if scene:
        apply_scene(volume, camera, scene)
    ok = mapper.ComputeImage(volume, camera, size[0], size[1])
    if not ok:
        raise RenderError(mapper.GetLastError() or "render failed")
    out = mapper.GetOutputImage().NewInstance()
    out.DeepCopy(mapper.GetOutputImage())
    return out, mapper.GetLastRenderSeconds(), mapper.GetLastSamples()


def clip_camera(image, camera):
    """Gives camera the clipping range a renderer gives it for this volume
    (vtkRenderer::ResetCameraClippingRange), as the real renderers reset it
    before they render (the fixed-point mapper's rays depend on it); returns
    the camera."""
    from vtkmodules.vtkRenderingCore import vtkRenderer, vtkVolume
    from precisiondvr_vtk.PrecisionDVRRendering import vtkPrecisionVolumeMapper
    mapper = vtkPrecisionVolumeMapper()
    mapper.SetInputData(image)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    ren = vtkRenderer()
    ren.AddVolume(volume)
    ren.SetActiveCamera(camera)
    ren.ResetCameraClippingRange()
    return camera


def to_numpy(image):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    dims = image.GetDimensions()
    a = vtk_to_numpy(image.GetPointData().GetScalars())
    return a.reshape(dims[1], dims[0], -1)


def fidelity(reference, test):
    """SNR (dB), RMSE and max abs error of `test` against `reference` via
    vtkImageFidelity; raises RenderError on mismatched or undefined input."""
    from precisiondvr_vtk.PrecisionDVRFilters import vtkImageFidelity
    f = vtkImageFidelity()
    f.SetReferenceData(reference)
    f.SetTestData(test)
    f.Update()
    if f.GetLastError():
        raise RenderError(f.GetLastError())
    return {"snr_db": f.GetSNR(), "rmse": f.GetRMSE(), "max_abs_error": f.GetMaxAbsError(),
            "identical": bool(f.GetIdentical())}


def format_snr(snr):
    return "+inf dB (identical)" if math.isinf(snr) and snr > 0 else "%.2f dB" % snr


def _atomic(path, write):
    """Write via a temporary file in the same folder, then rename."""
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise RenderError("output folder %s does not exist" % folder)
    if not os.access(folder, os.W_OK):
        raise RenderError("output folder %s is not writable" % folder)
    fd, tmp = tempfile.mkstemp(prefix=".pdvr-", suffix=os.path.splitext(path)[1], dir=folder)
    os.close(fd)
    try:
        write(tmp)
        # mkstemp makes the file private; outputs get the usual umask mode.
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def display_rgb8(image):
    """8-bit RGB over a black background (premultiplied colour, clamped)."""
    import numpy as np
    a = to_numpy(image)[:, :, :3]
    return (np.clip(a, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)


def write_png(image, path):
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.util.numpy_support import numpy_to_vtk
    rgb = display_rgb8(image)
    h, w = rgb.shape[:2]
    img = vtkImageData()
    img.SetDimensions(w, h, 1)
    arr = numpy_to_vtk(rgb.reshape(-1, 3), deep=True)
    arr.SetName("RGB")
    img.GetPointData().SetScalars(arr)

    def write(tmp):
        wtr = vtkPNGWriter()
        wtr.SetFileName(tmp)
        wtr.SetInputData(img)
        wtr.Write()
        if wtr.GetErrorCode():
            raise RenderError("could not write PNG %s" % path)
    _atomic(path, write)


def write_vti(image, path):
    from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

    def write(tmp):
        wtr = vtkXMLImageDataWriter()
        wtr.SetFileName(tmp)
        wtr.SetInputData(image)
        wtr.SetDataModeToBinary()
        if not wtr.Write():
            raise RenderError("could not write %s" % path)
    _atomic(path, write)


def write_figure(fig, path, dpi=110):
    """A matplotlib figure as PNG, written atomically like every output."""
    def write(tmp):
        fig.savefig(tmp, dpi=dpi, format="png")
    _atomic(path, write)


def write_json(record, path):
    def write(tmp):
        with open(tmp, "w") as f:
            json.dump(record, f, indent=2, sort_keys=True, allow_nan=False,
                      default=lambda o: str(o))
            f.write("\n")
    _atomic(path, write)


def json_safe(v):
    """JSON has no infinities: +inf SNR is written as the string "inf"."""
    if isinstance(v, float) and not math.isfinite(v):
        return "inf" if v > 0 else ("-inf" if v < 0 else "nan")
    if isinstance(v, dict):
        return {k: json_safe(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [json_safe(x) for x in v]
    return v


def code_version():
    """Project version plus the git commit the package was built from, if known."""
    return installation.code_version()


def now():
    return time.strftime("%Y-%m-%dT%H:%M:%S%z")
