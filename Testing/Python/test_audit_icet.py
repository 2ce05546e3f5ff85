"""paraview-icet-N (pvpython under Xvfb, with mpiexec and pvbatch): the jitter
noise measured from the real renderer; N ranks of ParaView's stock Volume
representation composited by IceT against their emulation (the extent split,
per-piece sample distances and tables, IceT's truncating blend); and bad
input (N < 1, N larger than the volume can be split, no mpiexec, a failing
rank)."""
import os

import numpy as np

from precisiondvr import audit as A
from precisiondvr import icet, icet_real
from precisiondvr import render as R
from precisiondvr import transfer_function as TF
from precisiondvr_vtk.PrecisionDVRFilters import vtkMarschnerLobbSource
from vtkmodules.vtkCommonDataModel import vtkImageData

from harness import check, finish


def raises(call, *words):
    """The RenderError call raises (its message), or None."""
    try:
        call()
    except R.RenderError as e:
        message = str(e)
        return message if all(w in message for w in words) else "(wrong message) " + message
    return None


# The noise: 64 x 64 values k / 255.0f, rows from the bottom, from the renderer.
noise = icet.noise_table()
k = noise.astype(np.float64) * 255.0
check(noise.dtype == np.float32 and noise.size == 4096, "noise table: 4096 float32 values")
check(float(noise.min()) >= 0.0 and float(noise.max()) <= 1.0, "noise table: values in [0, 1]")
check(np.abs(k - np.round(k)).max() < 1e-4 and
      np.array_equal(noise, (np.round(k) / np.float32(255.0)).astype(np.float32)),
      "noise table: steps of k / 255.0f")
check(len(np.unique(noise)) > 200 and 0.4 < float(noise.mean()) < 0.6,
      "noise table: blue noise, not a constant (%d distinct values, mean %.3f)"
      % (len(np.unique(noise)), float(noise.mean())))
check(icet.noise_table() is not icet._NOISE and np.array_equal(icet.noise_table(), noise),
      "noise table: cached per process, handed out as a copy")

# The split as vtkExtentTranslator makes it.
check(icet.split_extent([0, 31, 0, 31, 0, 31], 2) == [[0, 31, 0, 31, 0, 15], [0, 31, 0, 31, 15, 31]],
      "extent split: 2 pieces along z sharing the plane z = 15")
check(icet.split_extent([-10, 10, -10, 10, -10, 10], 3) ==
      [[-10, 10, -10, 10, -10, -4], [-10, 10, -10, 0, -4, 10], [-10, 10, 0, 10, -4, 10]],
      "extent split: 3 pieces (z at 1/3, then y)")

# Marschner-Lobb 32^3 (double), the transparent preset, 64 x 64.
src = vtkMarschnerLobbSource()
src.SetResolution(32)
src.Update()
image = src.GetOutput()
opacity, colour = TF.build(TF.load("transparent"), image.GetPointData().GetScalars().GetRange(), grey=False)
scene = A.Scene(image, opacity, colour, R.default_camera(image), [64, 64], 2.0, A.paraview_unit_distance(image))
ref, ref_s, _ = A.reference(scene, 75.0)
for ranks in (2, 4):
    real, rec = icet_real.render_real_icet(scene, ranks)
    sim, srec = icet.simulate_icet(scene, ranks)
    identical, largest = A.pixel_agreement(real, sim)
    real_snr, sim_snr = A.snr_db(ref, real), A.snr_db(ref, sim)
    print("N = %d: real %.2f dB, simulated %.2f dB (%+.2f); %.2f%% of pixels identical, largest %d/255; "
          "real %.1f s, simulated %.1f s" % (ranks, real_snr, sim_snr, sim_snr - real_snr, 100 * identical,
                                             largest, rec["seconds"], srec["seconds"]))
    check(rec["ranks"] == ranks and len(rec["pieces"]) == ranks, "N = %d: every rank reported" % ranks)
    check(rec["extents_as_expected"], "N = %d: the ranks' pieces are the translator's (%s)"
          % (ranks, [p["extent"] for p in rec["pieces"]]))
    check([p["extent"] for p in srec["pieces"]] == [p["extent"] for p in rec["pieces"]],
          "N = %d: the simulation renders the real pieces" % ranks)
    check("llvmpipe" in rec["opengl_renderer"], "N = %d: OpenGL %s" % (ranks, rec["opengl_renderer"]))
    check(real[..., 3].max() > 0.1, "N = %d: the real image shows the volume (alpha up to %.2f)"
          % (ranks, real[..., 3].max()))
    check(identical >= 0.99 and largest <= 2, "N = %d: the simulation gives the real pixels (%.4f identical, "
          "largest difference %d/255)" % (ranks, identical, largest))
    check(abs(sim_snr - real_snr) <= 1.0, "N = %d: simulated SNR within 1 dB of the real one (%+.2f dB)"
          % (ranks, sim_snr - real_snr))
    distances = [p["sample_distance"] for p in srec["pieces"]]
    check(all(abs(a - b) < 1e-12 for a, b in zip(distances, [p["sample_distance"] for p in rec["pieces"]])) and
          max(distances) < (sum(image.GetSpacing()) / 6.0),
          "N = %d: each piece steps by its own still-render distance (%s)"
          % (ranks, ", ".join("%.5f" % d for d in distances)))
    if ranks == 2:
        flt, frec = icet.simulate_icet(scene, ranks, "compositing=float,ranks=2")
        check(frec["compositing"] == "float" and A.snr_db(ref, flt) >= sim_snr - 0.05,
              "N = 2: float compositing simulated (%.2f dB)" % A.snr_db(ref, flt))

# Bad input.
check(raises(lambda: icet.simulate_icet(scene, 0), "ranks", ">= 1") is not None, "N = 0 is refused (simulation)")
msg = raises(lambda: icet_real.render_real_icet(scene, 0), "ranks", ">= 1")
check(msg is not None and not msg.startswith("(wrong"), "N = 0 is refused (real): %s" % msg)
tiny = vtkImageData()
tiny.SetDimensions(3, 3, 3)
tiny.AllocateScalars(10, 1)  # VTK_FLOAT
tiny.GetPointData().GetScalars().Fill(1.0)
tiny_scene = A.Scene(tiny, opacity, colour, R.default_camera(tiny), [16, 16], 2.0, 1.0)
msg = raises(lambda: icet_real.render_real_icet(tiny_scene, 9), "cannot be split", "9 pieces")
check(msg is not None and not msg.startswith("(wrong"), "N = 9 on 2 x 2 x 2 cells is refused: %s" % msg)
check(len(icet.split_extent(list(tiny.GetExtent()), 8)) == 8, "8 pieces of 2 x 2 x 2 cells are possible")
path = os.environ["PATH"]
os.environ["PATH"] = "/nonexistent"
try:
    msg = raises(lambda: icet_real.render_real_icet(scene, 2), "mpiexec is not on PATH")
finally:
    os.environ["PATH"] = path
check(msg is not None and not msg.startswith("(wrong"), "no mpiexec: %s" % msg)
script = icet_real.PVBATCH_SCRIPT
marker = '    w, h = sc["size"]\n'
check(marker in script, "the pvbatch script has the line the failing rank is put after")
icet_real.PVBATCH_SCRIPT = script.replace(marker, marker + "    if rank == 1:\n        raise RuntimeError('rank one gives up')\n")
try:
    msg = raises(lambda: icet_real.render_real_icet(scene, 2), "rank 1", "rank one gives up")
finally:
    icet_real.PVBATCH_SCRIPT = script
check(msg is not None and not msg.startswith("(wrong"), "a failing rank is named with its error: %s"
      % (msg or "").splitlines()[:1])

# The audit of paraview-icet-2 end to end: compositing is a stage of its
# own, and float compositing is recommended with its simulated gain.
import tempfile  # noqa: E402
out = tempfile.mkdtemp(prefix="pdvr-test-audit-icet-")
rec = A.run(scene, "paraview-icet-2", out, {"data": "marschner-lobb-32"}, log=lambda m: print("   ", m))
check(abs(rec["difference_db"]) <= 1.0 and rec["pixels_identical"] >= 0.98,
      "audit paraview-icet-2: real %.2f dB, simulated %.2f dB, %.2f%% identical"
      % (rec["real_snr_db"], rec["simulated_snr_db"], 100 * rec["pixels_identical"]))
stages = [st["stage"] for st in rec["attribution"]]
check(stages[-2:] == ["compositing", "output"], "the compositing stage before the output (%s)" % ", ".join(stages))
floats = [r for r in rec["recommendations"] if r["settings"] == "compositing=float"]
check(len(floats) == 1 and floats[0]["predicted_gain_db"] > 0.0,
      "float compositing recommended (%+.2f dB)" % (floats[0]["predicted_gain_db"] if floats else float("nan")))
check(os.path.isfile(os.path.join(out, "audit.json")) and rec["real"]["ranks"] == 2, "audit.json of 2 ranks written")
finish("test_audit_icet")
