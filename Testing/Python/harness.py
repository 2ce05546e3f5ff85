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


def finish(name, mpi_controller=None):
    print("%s: %d checks failed" % (name, len(_failures)))
    sys.stdout.flush()
    sys.stderr.flush()
    if mpi_controller is not None:
        # mpiexec counts a rank that exits without MPI_Finalize as failed.
        mpi_controller.Barrier()
        mpi_controller.Finalize(0)
    # Exit without interpreter teardown: under Xvfb, Mesa's GLX can raise
    # GLXBadContext while ParaView destroys its windows at exit, after every
    # check has run, which would turn a passing run into a crash report.
    os._exit(1 if _failures else 0)
