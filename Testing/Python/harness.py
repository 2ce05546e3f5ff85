"""Shared checks for the pvpython tests: each check prints ok/FAIL, and
finish() exits non-zero when any failed."""
import os
import sys

_failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        _failures.append(what)
    return cond


def small_scene(name):
    """A work directory with its render-cache path, Marschner-Lobb 24^3 and the
    transparent preset's JSON: the small scene the model tests fit to."""
    import json
    import tempfile
    from precisiondvr import transfer_function as TF
    from precisiondvr_vtk.PrecisionDVRFilters import vtkMarschnerLobbSource
    work = tempfile.mkdtemp(prefix="pdvr-test-%s-" % name)
    src = vtkMarschnerLobbSource()
    src.SetResolution(24)
    src.Update()
    return work, os.path.join(work, "cache"), src.GetOutput(), json.dumps(TF.PRESETS["transparent"])


def plain_view(size):
    """A render view of that size on black, without the orientation axes
    (pvpython image tests)."""
    from paraview import simple
    view = simple.CreateRenderView()
    view.ViewSize = size
    view.OrientationAxesVisibility = 0
    view.Background = [0, 0, 0]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    return view


def mapper_image(mapper):
    """A Precision Volume mapper's last image (RGBA doubles) and its size."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    out = mapper.GetOutputImage()
    return vtk_to_numpy(out.GetPointData().GetScalars()).copy(), out.GetDimensions()[:2]


def read_png_rgb(path):
    """A PNG's RGB as a height x width x 3 array (row 0 at the bottom)."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    d = r.GetOutput().GetDimensions()
    return vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).reshape(d[1], d[0], -1)[:, :, :3].astype(np.float64)


def blend_scene_property(lo, hi, nearest=False):
    """The blend-mode tests' volume property over the data range [lo, hi]:
    opacity from 0.05 to 0.6 (nowhere 0, so that Minimum Intensity shows
    something), an RGB ramp, linear or nearest interpolation, iso-values at
    40% and 70% of the range."""
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkVolumeProperty
    op = vtkPiecewiseFunction()
    op.AddPoint(lo, 0.05)
    op.AddPoint(lo + 0.3 * (hi - lo), 0.1)
    op.AddPoint(hi, 0.6)
    col = vtkColorTransferFunction()
    col.AddRGBPoint(lo, 0.1, 0.2, 0.9)
    col.AddRGBPoint(0.5 * (lo + hi), 0.9, 0.9, 0.2)
    col.AddRGBPoint(hi, 1.0, 0.3, 0.1)
    prop = vtkVolumeProperty()
    prop.SetScalarOpacity(op)
    prop.SetColor(col)
    if nearest:
        prop.SetInterpolationTypeToNearest()
    else:
        prop.SetInterpolationTypeToLinear()
    prop.GetIsoSurfaceValues().SetValue(0, lo + 0.4 * (hi - lo))
    prop.GetIsoSurfaceValues().SetValue(1, lo + 0.7 * (hi - lo))
    return prop


def smallest_spacing(image):
    """The voxel size the samples per voxel refer to: the smallest spacing
    over the axes with more than one point."""
    spacing, dims = image.GetSpacing(), image.GetDimensions()
    return min(abs(spacing[k]) for k in range(3) if dims[k] > 1)


def blend_scene(image):
    """The blend-mode tests' scene of `image`: (blend_scene_property over its
    finite range, the CLI's default camera, the smallest spacing)."""
    from precisiondvr import render as R
    lo, hi = image.GetPointData().GetScalars().GetFiniteRange(0)
    return blend_scene_property(lo, hi), R.default_camera(image), smallest_spacing(image)


def precision_image(image, prop, camera, size, s, blend, setup=None):
    """Our mapper's image of the scene at fp64 (rows from the bottom,
    premultiplied RGBA), s samples per voxel, the property's opacity unit
    distance, VTK blend mode `blend`; setup(mapper) sets more of the mapper
    (clipping planes, cropping); a failed render is a failed check."""
    from precisiondvr import render as R
    from precisiondvr_vtk.PrecisionDVRRendering import vtkPrecisionVolumeMapper
    from vtkmodules.vtkRenderingCore import vtkVolume
    mapper = vtkPrecisionVolumeMapper()
    mapper.SetInputData(image)
    R.set_values(mapper, {"Format": "fp64", "SamplesPerVoxel": s, "VoxelOpacityUnitDistance": 0})
    mapper.SetBlendMode(blend)
    if setup is not None:
        setup(mapper)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    ok = mapper.ComputeImage(volume, camera, size[0], size[1])
    check(ok, "our mapper renders blend mode %d at s = %g (%s)" % (blend, s, mapper.GetLastError()))
    return R.to_numpy(mapper.GetOutputImage()).copy()


def real_image(renderer, image, prop, camera, size, sample_distance, blend_mode=0, light_kit=False, setup=None):
    """The image VTK's own mapper draws (`renderer`: "vtk-gpu" or
    "vtk-fixed-point"; vtkRealMapperImage, the audit's real renderer) as
    an H x W x 4 array of floats k / 255 (premultiplied, rows from the
    bottom), and a record of how it was drawn. blend_mode: VTK's blend mode
    number; light_kit: VTK's light kit (ParaView's default lights) instead
    of the headlight; setup(real) sets more (its clipping planes and
    cropping). A failed render raises, naming the problem."""
    import numpy as np
    from precisiondvr import render as R
    from precisiondvr_vtk.PrecisionDVRAudit import vtkRealMapperImage
    real = vtkRealMapperImage()
    real.SetRenderer(renderer)
    real.SetSampleDistance(sample_distance)
    real.SetBlendMode(blend_mode)
    real.SetLightKit(light_kit)
    if setup is not None:
        setup(real)
    if not real.Render(image, prop, camera, size[0], size[1]):
        raise RuntimeError("%s did not render: %s" % (renderer, real.GetLastError()))
    rgba = np.asarray(R.to_numpy(real.GetOutputImage()), dtype=np.float64).copy()
    rays = None
    if real.GetRayImage().GetNumberOfPoints() > 0:
        # vtk-fixed-point: its 16-bit image before the display, as the
        # profile's output=float gives it.
        rays = np.asarray(R.to_numpy(real.GetRayImage()), dtype=np.float64).copy()
    return rgba, {"renderer": renderer, "opengl_renderer": real.GetOpenGLRenderer(),
                  "opengl_version": real.GetOpenGLVersion(), "frames": real.GetFrames(),
                  "lights": real.GetNumberOfLights(), "ray_image": rays}


def snr_db(reference, test):
    """10 log10(sum X^2 / sum (X - Y)^2) of two arrays (docs/numerics.md
    section 4); +inf when they are equal."""
    import math
    noise = ((reference - test) ** 2).sum()
    return math.inf if noise == 0 else 10.0 * math.log10((reference ** 2).sum() / noise)


def leave(code):
    """Exits at once with `code`, after everything printed is out.

    Without interpreter teardown: under Xvfb, Mesa's GLX can raise
    GLXBadContext while ParaView destroys its windows at exit, after every
    check has run, which would turn a passing run into a crash report. Under
    pvpython sys.stdout is ParaView's vtkPythonStdStreamCaptureHelper, which
    writes through the C library's buffered stdout: os._exit skips its
    flush, and without PYTHONUNBUFFERED every line printed would be lost (a
    failing test's checks with it)."""
    import ctypes
    sys.stdout.flush()
    sys.stderr.flush()
    ctypes.CDLL(None).fflush(None)
    os._exit(code)


def on_builtin_and_real_volume(name, run, real="head-mr", after=None):
    """Runs `run(label, image)` on the built-in Marschner-Lobb 40^3 and on
    the real volume `real` of the shared data folder, then `after()` (a
    summary) and finish(name). Without that folder the built-in scene still
    runs, and the test exits 77 (ctest's skip, visible in its summary)
    unless a check failed."""
    from precisiondvr import data
    run("marschner-lobb", data.marschner_lobb(40))
    have_real = os.path.isdir(data.shared_data_dir())
    if have_real:
        run(real, data.load(real))
    if after is not None:
        after()
    if not have_real:
        print("SKIP: no shared data folder at %s (set PRECISIONDVR_DATA); the built-in scene ran"
              % data.shared_data_dir())
        if not _failures:
            leave(77)
    finish(name)


def finish(name, mpi_controller=None):
    print("%s: %d checks failed" % (name, len(_failures)))
    if mpi_controller is not None:
        sys.stdout.flush()
        # mpiexec counts a rank that exits without MPI_Finalize as failed.
        mpi_controller.Barrier()
        mpi_controller.Finalize(0)
    leave(1 if _failures else 0)
