"""mpiexec -np 2 pvbatch --symmetric: a landscape shared out over the MPI
ranks equals the serial one bit for bit, with no reference rendered twice,
and only rank 0 holds the output. Both kinds of reference grouping: p-s
(one reference per s: whole groups per rank) and p-q (one shared reference:
points split, each rank renders it)."""
import json

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkParallelCore import vtkMultiProcessController

from precisiondvr import landscape as L
from precisiondvr import transfer_function as TF
from precisiondvr_vtk.PrecisionDVRFilters import vtkMarschnerLobbSource

from harness import check, finish

controller = vtkMultiProcessController.GetGlobalController()
ranks, me = controller.GetNumberOfProcesses(), controller.GetLocalProcessId()
src = vtkMarschnerLobbSource()
src.SetResolution(12)
src.Update()
tf = json.dumps(TF.PRESETS["transparent"])
ok = True
for kind, extra, groups in ((1, {"SamplesPerVoxelRange": [1.0, 4.0]}, 4), (0, {"QuantizationRange": [4, 12],
                                                                              "QuantizationStep": 4}, 1)):
    settings = {"SweepKind": kind, "PrecisionRange": [3, 16], "ImageSize": [24, 24], "NumberOfThreads": 1, **extra}
    dist = L.run(L.make_filter(src.GetOutput(), tf, True, dict(settings, DistributeOverRanks=True)), progress=False)
    serial = L.run(L.make_filter(src.GetOutput(), tf, True, dict(settings, DistributeOverRanks=False)), progress=False)
    points = 14 * (4 if kind == 1 else 3)
    if me == 0:
        check(ranks == 2, "running on %d MPI ranks" % ranks)
        a = vtk_to_numpy(dist.GetLandscape().GetPointData().GetArray("SNR_raw_dB"))
        b = vtk_to_numpy(serial.GetLandscape().GetPointData().GetArray("SNR_raw_dB"))
        check(a.size == points and a.tobytes() == b.tobytes(),
              "kind %d: distributed landscape equals the serial one bit for bit (%d points)" % (kind, a.size))
        # References: p-s groups are whole per rank (none twice); the single
        # p-q reference is rendered once per rank.
        expect = points + (groups if groups > 1 else ranks)
        check(dist.GetLastImagesRendered() == expect,
              "kind %d: %d renders over all ranks (expected %d)" % (kind, dist.GetLastImagesRendered(), expect))
    else:
        check(dist.GetLandscape().GetNumberOfPoints() == 0, "rank %d holds no output (rank 0 gathers)" % me)
finish("test_landscape_mpi (rank %d)" % me, controller)
