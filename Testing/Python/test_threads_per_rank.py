"""NumberOfThreads = 0 means this MPI rank's share of the node's cores, not
every core on every rank (issue 17, defect 5): the hardware threads divided
by the ranks on this node, at least 1, with the ranks taken from the MPI
launcher's environment (OMPI_COMM_WORLD_LOCAL_SIZE, MPI_LOCALNRANKS,
SLURM_NTASKS_PER_NODE, in that order). ctest sets
OMPI_COMM_WORLD_LOCAL_SIZE=2; the rest is set here (os.environ reaches the
C library's getenv). A render's thread count is read back from the mapper."""
import os

from precisiondvr import data
from precisiondvr import render as R
from precisiondvr import transfer_function as TF
from precisiondvr_vtk.PrecisionDVRRendering import vtkPrecisionVolumeMapper

from harness import check, finish

LAUNCHER_VARIABLES = ("OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS", "SLURM_NTASKS_PER_NODE")
hardware = os.cpu_count() or 1
share = vtkPrecisionVolumeMapper.ThreadsForThisRank


def launched(**variables):
    """Only these launcher variables set (the others removed)."""
    for name in LAUNCHER_VARIABLES:
        os.environ.pop(name, None)
    for name, value in variables.items():
        os.environ[name] = value


check(os.environ.get("OMPI_COMM_WORLD_LOCAL_SIZE") == "2", "ctest set OMPI_COMM_WORLD_LOCAL_SIZE=2")
check(share(0) == max(1, hardware // 2),
      "2 Open MPI ranks on the node: %d of %d threads each" % (share(0), hardware))

# A render with the default NumberOfThreads runs on the rank's share. With as
# many ranks as cores that is 1 thread (every core on every rank would be
# `hardware` threads here).
image = data.marschner_lobb(16)
op, col = TF.build(TF.load("transparent"), image.GetPointData().GetScalars().GetRange(0))
cam = R.default_camera(image)
volume, mapper = R.make_volume(image, op, col, {"Precision": 8})
check(mapper.GetNumberOfThreads() == 0, "NumberOfThreads defaults to 0")
launched(OMPI_COMM_WORLD_LOCAL_SIZE=str(hardware))
ok = mapper.ComputeImage(volume, cam, 32, 32)
check(ok and mapper.GetLastThreads() == 1,
      "%d ranks on %d cores: a default render runs 1 thread (ran %d)" % (hardware, hardware, mapper.GetLastThreads()))
shared = R.to_numpy(mapper.GetOutputImage()).copy()
launched()
mapper.Modified()
ok = mapper.ComputeImage(volume, cam, 32, 32)
check(ok and mapper.GetLastThreads() == min(hardware, 32),
      "no launcher: a default render runs every core (ran %d)" % mapper.GetLastThreads())
check((R.to_numpy(mapper.GetOutputImage()).view("u8") == shared.view("u8")).all(),
      "the image does not depend on the thread count")

# The launchers' variables, in order, and what is ignored.
launched()
check(share(0) == hardware, "no launcher: every hardware thread (%d)" % share(0))
launched(MPI_LOCALNRANKS="2")
check(share(0) == max(1, hardware // 2), "MPICH / Hydra: MPI_LOCALNRANKS=2")
launched(SLURM_NTASKS_PER_NODE="2")
check(share(0) == max(1, hardware // 2), "Slurm: SLURM_NTASKS_PER_NODE=2")
launched(SLURM_NTASKS_PER_NODE="2(x3)")
check(share(0) == max(1, hardware // 2), "Slurm's repeat form 2(x3) counts 2 ranks")
launched(OMPI_COMM_WORLD_LOCAL_SIZE=str(4 * hardware), MPI_LOCALNRANKS="1")
check(share(0) == 1, "more ranks than cores: at least 1 thread; Open MPI's variable comes first")
launched(OMPI_COMM_WORLD_LOCAL_SIZE="0", MPI_LOCALNRANKS="abc")
check(share(0) == hardware, "counts that are not positive integers are ignored")
launched(OMPI_COMM_WORLD_LOCAL_SIZE="2")
check(share(3) == 3 and share(64) == 64, "an explicit count is kept as it is")

finish("test_threads_per_rank")
