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


def finish(name, mpi_controller=None):
    print("%s: %d checks failed" % (name, len(_failures)))
    if mpi_controller is not None:
        sys.stdout.flush()
        # mpiexec counts a rank that exits without MPI_Finalize as failed.
        mpi_controller.Barrier()
        mpi_controller.Finalize(0)
    leave(1 if _failures else 0)
