"""The audit of real renderers (docs/audit.md) from Python: the engine is
vtkPrecisionAudit (Audit/, C++), the same one the advisor dock's *Audit
this Volume* runs where the data is (vtkPrecisionAuditJob); this module
hands it a scene as the command line builds it and gives its record back
as a dict.

The one process outside the engine is paraview-icet-N's real image:
`mpiexec -np N pvbatch --symmetric` on icet_ranks.py, a script file of this
package (the engine starts it; pvbatch is the one installed beside the
running pvpython, else the first on PATH)."""
import json
import os

from . import render as R


class AuditError(R.RenderError):
    """The audit cannot run as asked; the message says why."""


def icet_script():
    """The ranks' script paraview-icet-N runs (a file of this package)."""
    return os.path.join(os.path.dirname(os.path.abspath(__file__)), "icet_ranks.py")


def check_renderer(renderer):
    """Raises AuditError for a name the engine does not take (before any render)."""
    from precisiondvr_vtk.PrecisionDVRAudit import vtkPrecisionAudit
    why = vtkPrecisionAudit.CheckRenderer(renderer)
    if why:
        raise AuditError(why)


def paraview_unit_distance(image):
    """ParaView's default ScalarOpacityUnitDistance: the bounds' diagonal over
    the cube root of the number of cells (vtkSMBoundsDomain approximate_cell_length)."""
    from precisiondvr_vtk.PrecisionDVRAudit import vtkPrecisionAudit
    return vtkPrecisionAudit.ParaViewUnitDistance(image)


_DISPLAY = None


def hold_display():
    """Opens one connection to $DISPLAY and keeps it for the life of the
    process. Xvfb (xvfb-run) resets when its last client disconnects and
    refuses connections meanwhile; this process and the IceT ranks opening
    and closing windows at different moments would otherwise fail now and
    then with "bad X server connection"."""
    global _DISPLAY
    if _DISPLAY is not None or not os.environ.get("DISPLAY"):
        return
    import ctypes
    import ctypes.util
    name = ctypes.util.find_library("X11")
    if not name:
        return
    lib = ctypes.CDLL(name)
    lib.XOpenDisplay.restype = ctypes.c_void_p
    lib.XOpenDisplay.argtypes = [ctypes.c_char_p]
    dpy = lib.XOpenDisplay(None)
    if dpy:
        _DISPLAY = (lib, dpy)


def engine(image, tf_text, normalized, camera, size, renderer, s=2.0, sample_distance=None, unit_distance=None,
           jitter=False, scene_record=None, out_dir=None, log=None, shade=False, light_kit=False, material=None,
           blend_mode=0, iso_values=None):
    """A vtkPrecisionAudit set up for the scene (tf_text: ParaView colour-map
    JSON, on [0, 1] of the data range when normalized; sample_distance in
    world units replaces s; unit_distance None: ParaView's default; shade:
    lit by the headlight, or by VTK's light kit with light_kit; material:
    (ambient, diffuse, specular, specular power), None: VTK's defaults;
    blend_mode: vtkVolumeMapper's number, iso_values Isosurface's)."""
    from precisiondvr_vtk.PrecisionDVRAudit import vtkPrecisionAudit
    a = vtkPrecisionAudit()
    a.SetInputData(image)
    a.SetTransferFunctionJSON(tf_text)
    a.SetNormalizedTransferFunction(bool(normalized))
    a.SetCamera(camera)
    a.SetImageSize(int(size[0]), int(size[1]))
    a.SetRenderer(renderer)
    a.SetSamplesPerVoxel(float(s))
    a.SetSampleDistance(float(sample_distance or 0.0))
    a.SetUnitDistance(float(unit_distance or 0.0))
    a.SetJitter(bool(jitter))
    a.SetShade(bool(shade))
    a.SetLightKit(bool(light_kit))
    if material is not None:
        a.SetMaterial(*[float(v) for v in material])
    a.SetBlendMode(int(blend_mode))
    for v in iso_values or []:
        a.AddIsoValue(float(v))
    a.SetSceneRecordJSON(json.dumps(R.json_safe(scene_record or {}), allow_nan=False))
    a.SetCodeVersion(R.code_version())
    a.SetIceTScript(icet_script())
    if out_dir:
        a.SetOutputDirectory(out_dir)
    if log:
        from vtkmodules.util.misc import calldata_type
        from vtkmodules.util.vtkConstants import VTK_STRING

        @calldata_type(VTK_STRING)
        def on_message(obj, event, line):
            log(line)
        a.AddObserver(vtkPrecisionAudit.MessageEvent, on_message)
        a._on_message = on_message  # kept as long as the engine
    return a


def run(image, tf_text, normalized, camera, size, renderer, out_dir, scene_record=None, log=print, **scene):
    """The whole audit; writes its files into out_dir and returns the record
    (audit.json as a dict; +inf SNRs as float("inf"))."""
    hold_display()
    a = engine(image, tf_text, normalized, camera, size, renderer, scene_record=scene_record, out_dir=out_dir,
               log=log, **scene)
    if not a.Run():
        raise AuditError(a.GetLastError())
    return json.loads(a.GetResultJSON(), parse_constant=float,
                      object_hook=lambda d: {k: _number(v) for k, v in d.items()})


def _number(v):
    # audit.json writes non-finite numbers as strings (JSON has none).
    return float(v) if v in ("inf", "-inf", "nan") else v


def simulate(image, tf_text, normalized, camera, size, profile, settings="", s=2.0, unit_distance=None, shade=False,
             light_kit=False):
    """One image of a renderer profile (vtkPipelineProfileRenderer, or the
    pieces of paraview-icet-N composited as IceT does): (float RGBA
    vtkImageData, record)."""
    hold_display()
    a = engine(image, tf_text, normalized, camera, size, profile, s=s, unit_distance=unit_distance, shade=shade,
               light_kit=light_kit)
    if not a.SimulateProfile(settings or ""):
        raise AuditError(a.GetLastError())
    out = a.GetSimulatedImage().NewInstance()
    out.DeepCopy(a.GetSimulatedImage())
    return out, json.loads(a.GetSimulationRecordJSON())
