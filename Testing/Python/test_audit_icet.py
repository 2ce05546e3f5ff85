"""paraview-icet-N through the audit engine (vtkPrecisionAudit; pvpython
under Xvfb, with mpiexec and pvbatch): the jitter noise measured from the
real renderer; the extent split as vtkExtentTranslator makes it; N ranks
of ParaView's stock Volume representation composited by IceT against their
emulation (per-piece sample distances and tables, IceT's truncating blend);
the audit end to end; and bad input (N < 1, N larger than the volume can be
split, no mpiexec, a failing rank named with its error)."""
import json
import os
import shutil
import tempfile

import numpy as np

from precisiondvr import audit as A
from precisiondvr import render as R
from precisiondvr import transfer_function as TF
from precisiondvr_vtk.PrecisionDVRAudit import vtkPrecisionAudit
from precisiondvr_vtk.PrecisionDVRFilters import vtkMarschnerLobbSource
from vtkmodules.vtkCommonCore import vtkFloatArray
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.util.numpy_support import vtk_to_numpy

from harness import check, finish

work = tempfile.mkdtemp(prefix="pdvr-test-audit-icet-")
A.hold_display()

# The noise: 64 x 64 values k / 255.0f, rows from the bottom, from the renderer.
values = vtkFloatArray()
why = vtkPrecisionAudit.MeasureJitterNoise(values)
check(why == "", "the jitter noise is measured from the real GPU mapper (%s)" % (why or "ok"))
noise = vtk_to_numpy(values).copy()
k = noise.astype(np.float64) * 255.0
check(noise.dtype == np.float32 and noise.size == 4096, "noise table: 4096 float32 values")
check(float(noise.min()) >= 0.0 and float(noise.max()) <= 1.0, "noise table: values in [0, 1]")
check(np.abs(k - np.round(k)).max() < 1e-4 and
      np.array_equal(noise, (np.round(k) / np.float32(255.0)).astype(np.float32)),
      "noise table: steps of k / 255.0f")
check(len(np.unique(noise)) > 200 and 0.4 < float(noise.mean()) < 0.6,
      "noise table: blue noise, not a constant (%d distinct values, mean %.3f)"
      % (len(np.unique(noise)), float(noise.mean())))
again = vtkFloatArray()
vtkPrecisionAudit.MeasureJitterNoise(again)
check(np.array_equal(vtk_to_numpy(again), noise), "noise table: the same values every time (measured once)")

tf_text, normalized = TF.json_of(TF.load("transparent"))


def simulated(image, ranks, settings=""):
    img, record = A.simulate(image, tf_text, normalized, R.default_camera(image), [32, 32],
                             "paraview-icet-%d" % ranks, settings, unit_distance=A.paraview_unit_distance(image))
    return R.to_numpy(img), record


def volume(extent):
    image = vtkImageData()
    image.SetExtent(*extent)
    image.AllocateScalars(10, 1)  # VTK_FLOAT
    a = vtk_to_numpy(image.GetPointData().GetScalars())
    a[:] = np.linspace(0.0, 1.0, a.size)
    return image


# The split as vtkExtentTranslator makes it, as the simulated pieces show it.
_, rec = simulated(volume([0, 31, 0, 31, 0, 31]), 2)
check([p["extent"] for p in rec["pieces"]] == [[0, 31, 0, 31, 0, 15], [0, 31, 0, 31, 15, 31]],
      "extent split: 2 pieces along z sharing the plane z = 15")
_, rec = simulated(volume([-10, 10, -10, 10, -10, 10]), 3)
check([p["extent"] for p in rec["pieces"]] ==
      [[-10, 10, -10, 10, -10, -4], [-10, 10, -10, 0, -4, 10], [-10, 10, 0, 10, -4, 10]],
      "extent split: 3 pieces (z at 1/3, then y)")

# Marschner-Lobb 32^3 (double), the transparent preset, 64 x 64: the audit of
# N ranks end to end (the real ranks through mpiexec pvbatch).
src = vtkMarschnerLobbSource()
src.SetResolution(32)
src.Update()
image = src.GetOutput()
for ranks in (2, 4):
    out = os.path.join(work, "n%d" % ranks)
    rec = A.run(image, tf_text, normalized, R.default_camera(image), [64, 64], "paraview-icet-%d" % ranks, out,
                {"data": "marschner-lobb-32"}, unit_distance=A.paraview_unit_distance(image),
                log=lambda m: print("   ", m))
    real, sim = rec["real"], rec["simulation"]
    print("N = %d: real %.2f dB, simulated %.2f dB (%+.2f); %.2f%% of pixels identical, largest %d/255; real %.1f s"
          % (ranks, rec["real_snr_db"], rec["simulated_snr_db"], rec["difference_db"], 100 * rec["pixels_identical"],
             rec["largest_pixel_difference_255"], real["seconds"]))
    check(real["ranks"] == ranks and len(real["pieces"]) == ranks, "N = %d: every rank reported" % ranks)
    check(real["extents_as_expected"], "N = %d: the ranks' pieces are the translator's (%s)"
          % (ranks, [p["extent"] for p in real["pieces"]]))
    check([p["extent"] for p in sim["pieces"]] == [p["extent"] for p in real["pieces"]],
          "N = %d: the simulation renders the real pieces" % ranks)
    check("llvmpipe" in real["opengl_renderer"], "N = %d: OpenGL %s" % (ranks, real["opengl_renderer"]))
    check(rec["pixels_identical"] >= 0.99 and rec["largest_pixel_difference_255"] <= 2,
          "N = %d: the simulation gives the real pixels (%.4f identical, largest difference %d/255)"
          % (ranks, rec["pixels_identical"], rec["largest_pixel_difference_255"]))
    check(abs(rec["difference_db"]) <= 1.0, "N = %d: simulated SNR within 1 dB of the real one (%+.2f dB)"
          % (ranks, rec["difference_db"]))
    distances = [p["sample_distance"] for p in sim["pieces"]]
    check(all(abs(a - b) < 1e-12 for a, b in zip(distances, [p["sample_distance"] for p in real["pieces"]])) and
          max(distances) < (sum(image.GetSpacing()) / 6.0),
          "N = %d: each piece steps by its own still-render distance (%s)"
          % (ranks, ", ".join("%.5f" % d for d in distances)))
    stages = [st["stage"] for st in rec["attribution"]]
    check(stages[-2:] == ["compositing", "output"], "N = %d: the compositing stage before the output (%s)"
          % (ranks, ", ".join(stages)))
    floats = [r for r in rec["recommendations"] if r["settings"] == "compositing=float"]
    check(len(floats) == 1 and floats[0]["predicted_gain_db"] > 0.0,
          "N = %d: float compositing recommended (%+.2f dB)"
          % (ranks, floats[0]["predicted_gain_db"] if floats else float("nan")))
    check(os.path.isfile(os.path.join(out, "audit.json")), "N = %d: audit.json written" % ranks)
    if ranks == 2:
        byte, _ = simulated(image, 2)
        flt, frec = simulated(image, 2, "compositing=float,ranks=2")
        check(frec["compositing"] == "float" and not np.array_equal(byte, flt),
              "N = 2: float compositing simulated (other pixels than the bytes' blend)")


def raises(call, *words):
    """The message of the error call raises when it has every word, else a note."""
    try:
        call()
    except R.RenderError as e:
        message = str(e)
        return message if all(w in message for w in words) else "(wrong message) " + message
    return None


# Bad input.
msg = raises(lambda: A.check_renderer("paraview-icet-0"), "number of ranks", "1..1024")
check(msg is not None and not msg.startswith("(wrong"), "N = 0 is refused: %s" % msg)
tiny = vtkImageData()
tiny.SetDimensions(3, 3, 3)
tiny.AllocateScalars(10, 1)
tiny.GetPointData().GetScalars().Fill(1.0)
msg = raises(lambda: A.run(tiny, tf_text, normalized, R.default_camera(tiny), [16, 16], "paraview-icet-9",
                           os.path.join(work, "tiny"), log=None), "cannot be split", "9 pieces")
check(msg is not None and not msg.startswith("(wrong"), "N = 9 on 2 x 2 x 2 cells is refused: %s" % msg)
_, rec = simulated(tiny, 8)
check(len(rec["pieces"]) == 8, "8 pieces of 2 x 2 x 2 cells are possible")
path = os.environ["PATH"]
os.environ["PATH"] = "/nonexistent"
try:
    msg = raises(lambda: A.run(image, tf_text, normalized, R.default_camera(image), [16, 16], "paraview-icet-2",
                               os.path.join(work, "nompi"), log=None), "mpiexec is not on PATH")
finally:
    os.environ["PATH"] = path
check(msg is not None and not msg.startswith("(wrong"), "no mpiexec: %s" % msg)
# A rank that fails: the ranks' script (a file of its own) with rank 1 raising.
script = open(A.icet_script()).read()
marker = '    w, h = sc["size"]\n'
check(marker in script, "the ranks' script has the line the failing rank is put after")
failing = os.path.join(work, "icet_ranks_failing.py")
with open(failing, "w") as f:
    f.write(script.replace(marker, marker + "    if rank == 1:\n        raise RuntimeError('rank one gives up')\n"))
a = A.engine(image, tf_text, normalized, R.default_camera(image), [16, 16], "paraview-icet-2")
a.SetIceTScript(failing)
check(not a.Run(), "a failing rank fails the audit")
msg = a.GetLastError()
check("rank 1" in msg and "rank one gives up" in msg, "a failing rank is named with its error: %s"
      % msg.splitlines()[:1])
shutil.rmtree(work, ignore_errors=True)
finish("test_audit_icet")
