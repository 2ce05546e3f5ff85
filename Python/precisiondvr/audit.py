"""precision-dvr audit: a real renderer against the exact converged
reference, and the simulation of its pipeline profile against the same
reference (docs/audit.md).

Four images of one scene (same data, transfer function, camera, size):
  real        VTK's mapper through this machine's OpenGL, read back
  reference   the exact, converged image: our ray caster at p = 53 with s
              doubled until two renders agree far beyond the real error
  simulated   the renderer's profile (Base/Pipeline) as it is
  variants    the profile with stages made exact in turn (the attribution)
              or changed one at a time (the recommendations)
"""
import math
import os
import time

import numpy as np

from . import icet
from . import icet_real
from . import render as R
from . import real_renderers

# The GPU profile's stages in the order the attribution makes them exact,
# each with the profile setting that makes it exact ("s" is special: the
# reference's sampling).
GPU_STAGES = (("table width", "table=exact"), ("texture quantization", "storage=exact"),
              ("sampling s", "s"), ("arithmetic", "arithmetic=fp64"), ("output", "output=float"))
# The fixed-point mapper's (FixedPointStages in Base/Pipeline/FixedPointRayCaster.h):
# its 15-bit tables, the truncated table index of the sample's scalar, the
# sampling, its 15-bit loop, and its unsigned-short image's display into RGBA8.
# N ranks of the GPU mapper composited by IceT: the GPU's stages, with the
# compositing of the ranks' RGBA8 images before the output's 8 bits.
ICET_STAGES = GPU_STAGES[:4] + (("compositing", "compositing=float"), GPU_STAGES[4])
FIXED_POINT_STAGES = (("table", "table=exact"), ("texture quantization (the scalar index)", "storage=exact"),
                      ("sampling s", "s"), ("arithmetic", "arithmetic=fp64"), ("output", "output=float"))

# Scalar types for which the fixed-point mapper takes one table entry per
# integer value (when the range spans at most 32767): cast to float, the
# data get 32768 entries.
_FIXED_POINT_INTEGER_TYPES = ("unsigned char", "signed char", "char", "unsigned short", "short")


class AuditError(R.RenderError):
    """The audit cannot run as asked; the message says why."""


def snr_db(reference, test):
    """SNR (dB) over the colour channels, as docs/numerics.md section 4."""
    ref = reference[..., :3]
    noise = float(((ref - test[..., :3]) ** 2).sum())
    signal = float((ref ** 2).sum())
    if signal == 0.0:
        raise AuditError("the reference image is black: the scene shows nothing (camera or transfer function?)")
    return math.inf if noise == 0.0 else 10.0 * math.log10(signal / noise)


def ranks_of(renderer):
    """N of paraview-icet-N (0 for the one-rank renderers)."""
    if not renderer.startswith("paraview-icet-"):
        return 0
    text = renderer[len("paraview-icet-"):]
    if not text.isdigit() or not 1 <= int(text) <= 1024:
        raise AuditError("renderer '%s': N in paraview-icet-N must be a number of ranks, 1..1024" % renderer)
    return int(text)


def family_of(renderer):
    if renderer == "vtk-gpu" or renderer.startswith("paraview-icet-"):
        return "vtk-gpu"
    if renderer == "vtk-fixed-point":
        return "vtk-fixed-point"
    raise AuditError("unknown renderer '%s' (known: vtk-gpu, vtk-fixed-point, paraview-icet-N)" % renderer)


class Scene:
    """The data, its VTK transfer functions and property, camera and size."""

    def __init__(self, image, opacity, colour, camera, size, s, unit_distance, jitter=False):
        from vtkmodules.vtkRenderingCore import vtkVolumeProperty
        self.image, self.opacity, self.colour, self.camera, self.size = image, opacity, colour, camera, size
        spacing = image.GetSpacing()
        dims = image.GetDimensions()
        self.voxel = min(abs(spacing[k]) for k in range(3) if dims[k] > 1) if max(dims) > 1 else abs(spacing[0])
        self.s = s
        self.sample_distance = self.voxel / s
        self.unit_distance = unit_distance
        # Ray jitter as VTK's GPU mapper does it with UseJittering (ParaView's
        # Volume representation): the real renderer jitters, the simulation
        # takes VTK's noise as measured from it (icet.noise_table).
        self.jitter = jitter
        self.prop = vtkVolumeProperty()
        self.prop.SetScalarOpacity(opacity)
        self.prop.SetColor(colour)
        self.prop.SetInterpolationTypeToLinear()
        self.prop.SetScalarOpacityUnitDistance(unit_distance)
        self._clip_camera()

    def _clip_camera(self):
        """The clipping range a renderer gives this camera for this volume
        (ResetCameraClippingRange): the real renderers reset it before they
        render, and the fixed-point mapper's rays depend on it, so the
        simulation gets the same."""
        from vtkmodules.vtkRenderingCore import vtkRenderer, vtkVolume
        from precisiondvr_vtk.PrecisionDVRRendering import vtkPrecisionVolumeMapper
        mapper = vtkPrecisionVolumeMapper()
        mapper.SetInputData(self.image)
        volume = vtkVolume()
        volume.SetMapper(mapper)
        ren = vtkRenderer()
        ren.AddVolume(volume)
        ren.SetActiveCamera(self.camera)
        ren.ResetCameraClippingRange()


def paraview_unit_distance(image):
    """ParaView's default ScalarOpacityUnitDistance: the bounds' diagonal over
    the cube root of the number of cells (vtkSMBoundsDomain approximate_cell_length)."""
    b = image.GetBounds()
    diagonal = math.sqrt((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2)
    cells = max(1, image.GetNumberOfCells())
    return diagonal / cells ** (1.0 / 3.0) if diagonal > 0 else 1.0


def simulate(scene, profile, settings="", s=None):
    """The profile's image (H x W x 4) and its resolved description."""
    from precisiondvr_vtk.PrecisionDVRRendering import vtkPipelineProfileRenderer
    if ranks_of(profile):
        return icet.simulate_icet(scene, ranks_of(profile), settings, s)
    r = vtkPipelineProfileRenderer()
    r.SetProfile(profile)
    r.SetProfileSettings(settings)
    r.SetSampleDistance(scene.voxel / (s if s is not None else scene.s))
    if getattr(scene, "jitter", False):
        r.SetJitterTable(icet.noise_array())
    if not r.ComputeImage(scene.image, scene.prop, scene.camera, scene.size[0], scene.size[1]):
        raise AuditError("simulation of %s (%s): %s" % (profile, settings or "as is", r.GetLastError()))
    return R.to_numpy(r.GetOutputImage()).copy(), {
        "profile": profile, "settings": settings, "description": r.GetLastDescription(),
        "opacity_table": r.GetLastOpacityTableWidth(), "colour_table": r.GetLastColourTableWidth()}


def reference(scene, floor_db, first_s=8.0, last_s=256.0):
    """The converged exact image: p = 53, s doubled from first_s until the
    last doubling changed the image by less than floor_db (SNR between the
    two above it) or s reached last_s. Returns (image, s, convergence dB)."""
    def one(s):
        img, _, _ = R.render(scene.image, scene.opacity, scene.colour, scene.camera, scene.size,
                             {"Precision": 53, "SamplesPerVoxel": s, "VoxelOpacityUnitDistance": 0},
                             unit_distance=scene.unit_distance)
        return R.to_numpy(img).copy()
    s = first_s
    previous = one(s)
    while True:
        current = one(2 * s)
        s *= 2
        converged = snr_db(current, previous)
        if converged >= floor_db or s >= last_s:
            return current, s, converged
        previous = current


def error_map(path, reference, test, scale):
    """|test - reference| over the colour channels, times scale, as a grey PNG."""
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.util.numpy_support import numpy_to_vtk
    diff = np.abs(test[..., :3] - reference[..., :3]).max(axis=2)
    grey = np.clip(diff * scale, 0.0, 1.0)
    img = vtkImageData()
    h, w = grey.shape
    img.SetDimensions(w, h, 1)
    rgba = np.repeat(grey.reshape(-1, 1), 4, axis=1)
    rgba[:, 3] = 1.0
    arr = numpy_to_vtk(rgba, deep=True)
    arr.SetName("RGBA")
    img.GetPointData().SetScalars(arr)
    R.write_png(img, path)


def as_vti(array):
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.util.numpy_support import numpy_to_vtk
    h, w = array.shape[:2]
    img = vtkImageData()
    img.SetDimensions(w, h, 1)
    arr = numpy_to_vtk(np.ascontiguousarray(array.reshape(-1, 4)), deep=True)
    arr.SetName("RGBA")
    img.GetPointData().SetScalars(arr)
    return img


def pixel_agreement(a, b):
    """Fraction of pixels whose four 8-bit values agree, and the largest difference."""
    qa, qb = np.round(a * 255.0), np.round(b * 255.0)
    d = np.abs(qa - qb).max(axis=2)
    return float((d == 0).mean()), int(d.max())


def attribution(scene, profile, stages, ref, ref_s, start_snr):
    """The SNR gained by making each stage exact in turn, in `stages` order
    (gain_db), and by making it exact alone (gain_alone_db): errors of two
    stages can partly cancel, so the two differ."""
    settings, s, previous, steps = [], None, start_snr, []
    for stage, change in stages:
        if change == "s":
            s = ref_s
        else:
            settings.append(change)
        img, _ = simulate(scene, profile, ",".join(settings), s)
        snr = snr_db(ref, img)
        alone, _ = simulate(scene, profile, "" if change == "s" else change, ref_s if change == "s" else None)
        steps.append({"stage": stage, "made_exact_by": "s=%g" % ref_s if change == "s" else change,
                      "snr_db": snr, "gain_db": snr - previous, "gain_alone_db": snr_db(ref, alone) - start_snr})
        previous = snr
    return steps


def _cast_to_float(image):
    from vtkmodules.vtkImagingCore import vtkImageCast
    cast = vtkImageCast()
    cast.SetInputData(image)
    cast.SetOutputScalarTypeToFloat()
    cast.Update()
    return cast.GetOutput()


def _candidates(scene, renderer, family, sim_record, storage):
    """(label, profile settings, s, how the real renderer can check it)."""
    out = []
    if family == "vtk-gpu":
        width = max(sim_record["opacity_table"], sim_record["colour_table"])
        if 0 < width < 4096:
            out.append(("transfer-function table 4096", "table=4096", None, None))
        if storage in ("unorm8", "snorm8", "unorm16", "snorm16"):
            out.append(("float volume texture (data cast to float)", "storage=fp32", None, "float data"))
        if ranks_of(renderer) > 1:
            out.append(("float compositing (IceT RGBA_FLOAT; ParaView 5.11 composites volumes in bytes)",
                        "compositing=float", None, None))
            out.append(("float framebuffer and compositing (no such option in VTK 9.2)",
                        "output=float,compositing=float", None, None))
        else:
            out.append(("float framebuffer (no such option in VTK 9.2)", "output=float", None, None))
    elif family == "vtk-fixed-point":
        if _fixed_point_integer_table(scene.image):
            out.append(("float data (32768-entry tables instead of one per integer value)", "",
                        None, "float data"))
        out.append(("float output (no such option in VTK 9.2)", "output=float", None, None))
    # ParaView's Volume representation has no sample-distance setting: the
    # ranks' s is simulated only.
    s_check, base = "s", scene.s
    if ranks_of(renderer):
        s_check = None
        base = max(scene.voxel / p["sample_distance"] for p in sim_record["pieces"])
    for factor in (2, 4):
        s = float("%.3g" % (base * factor))
        out.append(("s = %g" % s, "", s, s_check))
    return out


def _fixed_point_integer_table(image):
    scalars = image.GetPointData().GetScalars()
    if scalars is None or scalars.GetDataTypeAsString() not in _FIXED_POINT_INTEGER_TYPES:
        return False
    low, high = scalars.GetRange(0)
    return high - low <= 32767


def recommendations(scene, renderer, family, ref, real_snr, sim_snr, sim_record, storage):
    """Single changes to the renderer with their simulated SNR gain; where
    the real renderer can make the change (s, float data) it is rendered too."""
    out = []
    for label, settings, s, check in _candidates(scene, renderer, family, sim_record, storage):
        if check == "float data" and family == "vtk-fixed-point":
            # The simulation's tables follow the data type: simulate the cast data.
            cast = Scene(_cast_to_float(scene.image), scene.opacity, scene.colour, scene.camera, scene.size,
                         scene.s, scene.unit_distance, scene.jitter)
            img, _ = simulate(cast, renderer, settings, s)
        else:
            img, _ = simulate(scene, renderer, settings, s)
        predicted = snr_db(ref, img)
        entry = {"change": label, "settings": settings or None, "s": s, "predicted_snr_db": predicted,
                 "predicted_gain_db": predicted - sim_snr}
        if check:
            image = _cast_to_float(scene.image) if check == "float data" else scene.image
            real, _ = render_real(scene, renderer, image, s)
            entry["real_snr_db"] = snr_db(ref, real)
            entry["real_gain_db"] = entry["real_snr_db"] - real_snr
        out.append(entry)
    out.sort(key=lambda e: -e["predicted_gain_db"])
    return out


def _storage_of(description):
    for item in description.split(","):
        if item.startswith("storage="):
            return item.split("=", 1)[1]
    return ""


def render_real(scene, renderer, image=None, s=None):
    """The real renderer's image of the scene (optionally of other data or
    at another s) and its record."""
    image = scene.image if image is None else image
    ranks = ranks_of(renderer)
    if ranks:
        # ParaView's own representation: its still-render sample distance per piece.
        if image is not scene.image:
            scene = Scene(image, scene.opacity, scene.colour, scene.camera, scene.size, scene.s,
                          scene.unit_distance)
        return icet_real.render_real_icet(scene, ranks)
    d = scene.voxel / (s if s else scene.s)
    return real_renderers.render_real(family_of(renderer), image, scene.prop, scene.camera, scene.size, d,
                                      jitter=scene.jitter)


def run(scene, renderer, out_dir, scene_record, log=print):
    """The whole audit; writes its files into out_dir and returns the record."""
    family = family_of(renderer)
    ranks = ranks_of(renderer)
    if scene.jitter and family != "vtk-gpu":
        raise AuditError("jitter: VTK's %s has no ray jitter (only the GPU ray caster has)" % renderer)
    stages = ICET_STAGES if ranks else GPU_STAGES if family == "vtk-gpu" else FIXED_POINT_STAGES
    t0 = time.time()
    real, real_record = render_real(scene, renderer)
    log("real %s: %s%s" % (renderer, real_record.get("opengl_renderer", "?"),
                           ", %d frame(s)" % real_record["frames"] if "frames" in real_record else ""))
    if family == "vtk-gpu" and "llvmpipe" not in real_record.get("opengl_renderer", "llvmpipe"):
        real_record["note"] = ("the vtk-gpu profile emulates Mesa llvmpipe's texture unit; this OpenGL (%s) "
                               "filters differently, so expect the simulation to differ more"
                               % real_record["opengl_renderer"])
        log("note: " + real_record["note"])
    simulated, sim_record = simulate(scene, renderer)
    log("simulated: %s" % sim_record["description"])
    ref, ref_s, convergence = reference(scene, floor_db=75.0)
    real_snr, sim_snr = snr_db(ref, real), snr_db(ref, simulated)
    identical, largest = pixel_agreement(real, simulated)
    log("reference: p = 53, s = %g (last doubling %.1f dB)" % (ref_s, convergence))
    log("real %.2f dB, simulated %.2f dB against the reference (difference %+.2f dB); "
        "%.2f%% of pixels identical, largest difference %d/255"
        % (real_snr, sim_snr, sim_snr - real_snr, 100 * identical, largest))
    steps = attribution(scene, renderer, stages, ref, ref_s, sim_snr)
    recs = recommendations(scene, renderer, family, ref, real_snr, sim_snr, sim_record,
                           _storage_of(sim_record["description"]))
    record = {
        "command": "audit", "renderer": renderer, "scene": scene_record,
        "real_snr_db": real_snr, "simulated_snr_db": sim_snr, "difference_db": sim_snr - real_snr,
        "pixels_identical": identical, "largest_pixel_difference_255": largest,
        "real": real_record, "simulation": sim_record,
        "reference": {"precision": 53, "s": ref_s, "last_doubling_snr_db": convergence,
                      "unit_distance": scene.unit_distance},
        "sample_distance": "ParaView's still-render rule per piece" if ranks else scene.sample_distance,
        "s": None if ranks else scene.s,
        "attribution": steps, "recommendations": recs,
        "seconds": time.time() - t0, "code_version": R.code_version(), "created": R.now()}
    write_outputs(out_dir, record, real, ref, simulated)
    return record


def write_outputs(out_dir, record, real, ref, simulated):
    if not os.path.isdir(out_dir):
        os.makedirs(out_dir)
    for name, img in (("real", real), ("reference", ref), ("simulated", simulated)):
        vti = as_vti(img)
        R.write_vti(vti, os.path.join(out_dir, name + ".vti"))
        R.write_png(vti, os.path.join(out_dir, name + ".png"))
    # Errors of 1/255 show as 1/16 grey, 16/255 and more as white.
    error_map(os.path.join(out_dir, "error-real.png"), ref, real, 16.0)
    error_map(os.path.join(out_dir, "error-simulated.png"), ref, simulated, 16.0)
    error_map(os.path.join(out_dir, "real-vs-simulated.png"), real, simulated, 16.0)
    R.write_json(R.json_safe(record), os.path.join(out_dir, "audit.json"))
