"""pvpython: the SNR landscape filter (issue 4).

A small landscape whose SNRs equal independently rendered pairs; the cache
(hits give the same bits, an extended range renders only new points, a
changed transfer function misses); abort leaves no half-written entry; the
ParaView proxy with its three outputs; bad parameters give clear errors.
"""
import glob
import json
import math
import os
import shutil
import tempfile

import numpy as np

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand

from precisiondvr import landscape as L
from precisiondvr import render as R
from precisiondvr import transfer_function as TF
from precisiondvr_vtk.PrecisionDVRFilters import vtkMarschnerLobbSource

from harness import check, finish

work = tempfile.mkdtemp(prefix="pdvr-test-landscape-")
src = vtkMarschnerLobbSource()
src.SetResolution(12)
src.Update()
volume = src.GetOutput()
preset = TF.PRESETS["iso"]
size = [32, 28]


def landscape(**settings):
    base = {"SweepKind": 1, "PrecisionRange": [3, 14], "SamplesPerVoxelRange": [1.0, 3.0],
            "SamplesPerVoxelStep": 1.0, "ImageSize": size, "NumberOfThreads": 2}
    base.update(settings)
    return L.make_filter(volume, json.dumps(preset), True, base)


def snr(f, name="SNR_raw_dB"):
    return vtk_to_numpy(f.GetLandscape().GetPointData().GetArray(name)).copy()


# 1. SNRs equal independently rendered pairs (same mapper, fidelity filter).
cache = os.path.join(work, "cache")
f = L.run(landscape(CacheDirectory=cache), progress=False)
img = f.GetLandscape()
check(img.GetDimensions() == (12, 3, 1), "p-s landscape of 12 x 3 points (%s)" % (img.GetDimensions(),))
check(img.GetOrigin()[:2] == (3.0, 1.0), "origin at p = 3, s = 1")
check(f.GetLastImagesRendered() == 36 + 3, "36 points + 3 shared references rendered (%d)" % f.GetLastImagesRendered())
opacity, colour = TF.build(preset, volume.GetPointData().GetScalars().GetRange(0))
camera = R.default_camera(volume)
values = snr(f)
table = f.GetTable()
worst = 0.0
for i in range(table.GetNumberOfRows()):
    p, s = int(table.GetValueByName(i, "p").ToDouble()), table.GetValueByName(i, "s").ToDouble()
    if i % 5 and i not in (0, 35):
        continue  # a spread of points, the corners included
    ref, _, _ = R.render(volume, opacity, colour, camera, size, {"Precision": 100, "SamplesPerVoxel": s})
    test, _, _ = R.render(volume, opacity, colour, camera, size, {"Precision": p, "SamplesPerVoxel": s})
    expect = R.fidelity(ref, test)["snr_db"]
    worst = max(worst, abs(expect - values[i]) if math.isfinite(expect) else (0 if expect == values[i] else 1e9))
check(worst == 0.0, "landscape SNRs equal independently rendered pairs exactly (worst %.3g dB)" % worst)
check(values.max() > 40 and values.min() < 1, "the landscape spans the flat region and the rise (%.1f..%.1f dB)"
      % (values.min(), values.max()))
cols = [table.GetColumnName(k) for k in range(table.GetNumberOfColumns())]
check(all(c in cols for c in ("p", "q", "s", "SNR_dB", "render_seconds", "backend", "reference_p", "note")),
      "table columns %s" % cols)
feat = json.loads(f.GetFeaturesJSON())
check(feat["kind"] == "p-s" and len(feat["columns"]) == 3, "features JSON has one column per s")
check(f.GetFeatures().GetNumberOfRows() == 3, "features table has one row per s")

# 2. Cache: a re-run renders nothing and gives the same bits.
g = L.run(landscape(CacheDirectory=cache), progress=False)
check(g.GetLastImagesRendered() == 0 and g.GetLastCacheHits() == 36, "re-run: 0 renders, 36 cache hits (%d, %d)"
      % (g.GetLastImagesRendered(), g.GetLastCacheHits()))
check(snr(g).tobytes() == values.tobytes(), "cache hits give the same SNR bits")
backend = vtk_to_numpy(g.GetLandscape().GetPointData().GetArray("Backend"))
check((backend == 2).all(), "Backend array marks cache hits (2)")
# An extended range renders only the new points (and not the references).
h = L.run(landscape(CacheDirectory=cache, PrecisionRange=[3, 16]), progress=False)
check(h.GetLastImagesRendered() == 2 * 3, "p range 3..16 renders only the 6 new points (%d)" % h.GetLastImagesRendered())
check(snr(h).reshape(3, 14)[:, :12].tobytes() == values.reshape(3, 12).tobytes(), "old points unchanged")
# A changed transfer function, camera or size misses.
changed = dict(preset)
changed["Points"] = list(preset["Points"])
changed["Points"][9] = 0.8  # the peak opacity
k = L.make_filter(volume, json.dumps(changed), True, {"SweepKind": 1, "PrecisionRange": [3, 14],
                                                      "SamplesPerVoxelRange": [1.0, 3.0], "ImageSize": size,
                                                      "CacheDirectory": cache})
L.run(k, progress=False)
check(k.GetLastImagesRendered() == 39, "changed TF: every point re-rendered (%d)" % k.GetLastImagesRendered())
m = L.run(landscape(CacheDirectory=cache, CameraDirection=[1, 0.5, 2]), progress=False)
check(m.GetLastImagesRendered() == 39, "changed camera: every point re-rendered")
check(not glob.glob(os.path.join(cache, "*tmp*")), "no temporary files in the cache")

# 3. Abort during the run (ParaView's abort button sets AbortExecute): a
# warning naming it, the points done in the outputs and the rest NaN and
# noted, no half-written cache entries, and the next run keeps what was
# finished.
abort_cache = os.path.join(work, "abort")
a = landscape(CacheDirectory=abort_cache)
a.AddObserver(vtkCommand.ProgressEvent, lambda obj, ev: obj.SetAbortExecute(1) if obj.GetProgress() > 0.3 else None)
a.Update()
check("aborted after" in a.GetLastError() and "Apply again" in a.GetLastWarnings(),
      "abort reported: %r" % a.GetLastError())
partial = snr(a)
notes = [a.GetTable().GetColumnByName("note").GetValue(i) for i in range(a.GetTable().GetNumberOfRows())]
reached = ~np.isnan(partial)
check(a.GetLandscape().GetNumberOfPoints() == len(values) and 0 < reached.sum() < len(values)
      and partial[reached].tobytes() == values[reached].tobytes()
      and all(("not rendered" in n) == (not r) for n, r in zip(notes, reached)),
      "an aborted landscape keeps its %d points done (bit for bit), the rest NaN and noted" % reached.sum())
done = len(glob.glob(os.path.join(abort_cache, "*.pdvrimg")))
check(0 < done < 39 and not glob.glob(os.path.join(abort_cache, "*tmp*")),
      "%d complete entries kept, no temporary files" % done)
b = L.run(landscape(CacheDirectory=abort_cache), progress=False)
check(b.GetLastImagesRendered() == 39 - done and snr(b).tobytes() == values.tobytes(),
      "resumed run renders only the rest (%d) and equals the first" % b.GetLastImagesRendered())
# The abort flag ParaView set does not stop the next run of the same filter.
a.RemoveAllObservers()
a.Modified()
a.Update()
check(a.GetLastError() == "" and a.GetLastImagesRendered() == 0 and snr(a).tobytes() == values.tobytes(),
      "the aborted filter's next run completes (from the cache): %r" % a.GetLastError())

# 4. p-q and converged references.
pq = L.run(landscape(SweepKind=0, QuantizationRange=[4, 10], QuantizationStep=3, FixedSamplesPerVoxel=1.5),
           progress=False)
check(pq.GetLandscape().GetDimensions() == (12, 3, 1), "p-q landscape 12 x 3")
check(pq.GetLastImagesRendered() == 37, "p-q: one shared reference (%d renders)" % pq.GetLastImagesRendered())
conv = L.run(landscape(ReferenceKind=1, ReferenceSamplesPerVoxel=8.0, PrecisionRange=[10, 14]), progress=False)
cs = snr(conv).reshape(3, 5)
check(conv.GetLastImagesRendered() == 16, "converged: one reference for all (%d)" % conv.GetLastImagesRendered())
check(cs[2, -1] > cs[0, -1], "converged reference: higher s is closer (%.1f > %.1f dB)" % (cs[2, -1], cs[0, -1]))

# 4b. The chart outputs: SNR against p, a column per s, +inf as NaN; the
# 10 dB iso-lines and the p = 11 (and, in range, 24) lines.
curves = f.GetCurves()
names = [curves.GetColumnName(i) for i in range(curves.GetNumberOfColumns())]
clamped = snr(f, "SNR_dB").reshape(3, 12)
ok = names == ["p", "SNR_dB s=1", "SNR_dB s=2", "SNR_dB s=3"] and curves.GetNumberOfRows() == 12
for k in range(3):
    col = vtk_to_numpy(curves.GetColumn(k + 1)) if ok else np.zeros(0)
    want = np.where(np.isfinite(clamped[k]), clamped[k], np.nan)
    ok = ok and np.array_equal(col, want, equal_nan=True)
check(ok and list(vtk_to_numpy(curves.GetColumn(0))) == list(range(3, 15)),
      "curves: p 3..14 and one SNR column per s equal to the landscape's (%s)" % names)
contours = f.GetContours()
marks = vtk_to_numpy(contours.GetCellData().GetArray("mark_p"))
levels = vtk_to_numpy(contours.GetPointData().GetArray("SNR_dB"))
iso = levels[np.isfinite(levels)]
finite = clamped[np.isfinite(clamped)]
check(sorted(set(marks.tolist()) - {0}) == [11] and (marks == 0).sum() > 0
      and set(np.round(iso, 9).tolist()) == set(range(10, int(finite.max() // 10) * 10 + 1, 10)),
      "contours: 10 dB iso-lines at %s and the p = 11 line (p = 24 is out of range)" % sorted(set(iso.tolist())))
feature_notes = [f.GetFeatures().GetColumnByName("note").GetValue(i) for i in range(3)]
check(len(feature_notes) == 3, "features: a note column, one per s (%s)" % feature_notes)

# 5. Bad parameters: clear errors, no output.
from vtkmodules.vtkImagingCore import vtkImageShiftScale
to8 = vtkImageShiftScale()
to8.SetInputData(volume)
to8.SetScale(255.0)
to8.SetOutputScalarTypeToUnsignedChar()
to8.Update()


def error_of(**settings):
    tf = settings.pop("tf", json.dumps(preset))
    data = to8.GetOutput() if settings.pop("uint8", False) else volume
    f = L.make_filter(data, tf, True, {"SweepKind": 1, "PrecisionRange": [3, 5], "SamplesPerVoxelRange": [1.0, 1.0],
                                         "ImageSize": [8, 8], **settings})
    f.Update()
    return f.GetLastError(), f.GetLandscape().GetNumberOfPoints()


for settings, expect in (({"tf": "{\"RGBPoints\": [0, 0, 0]}"}, "4-tuples"),
                         ({"tf": "not json"}, "not valid JSON"),
                         ({"PrecisionRange": [9, 3]}, "precision range 9..3"),
                         ({"PrecisionRange": [1, 3]}, "p = 1"),
                         ({"SamplesPerVoxelRange": [-1.0, 1.0]}, "sampling rate"),
                         ({"FixedQuantization": 12, "uint8": True}, "exceeds the data's own resolution of 8 bits"),
                         ({"FixedQuantization": 60}, "q=60"),
                         ({"ImageSize": [0, 8]}, "image size 0x8"),
                         ({"CameraDirection": [0, 0, 0]}, "camera direction"),
                         ({"CacheDirectory": os.path.join(work, "cache", os.listdir(cache)[0])}, "not a directory")):
    err, points = error_of(**settings)
    check(expect in err and points == 0, "%s -> %r" % (settings, err))

# 6. The ParaView proxy, its outputs, the panel's defaults and its plan.
from paraview import simple, servermanager as sm
from precisiondvr import paraview_support
paraview_support.load_plugin()
# The proxies cache by default, in the CLI's folder: this test's own.
os.environ["XDG_CACHE_HOME"] = os.path.join(work, "xdg")
ml = simple.MarschnerLobb(Resolution=10)
pv = simple.SNRErrorLandscape(Input=ml, SweepKind=1, PrecisionRange=[4, 8], SamplesPerVoxelRange=[1, 2],
                         ImageSize=[16, 16], TransferFunctionJSON=json.dumps(preset), NormalizedTransferFunction=1)
pv.UpdatePipeline()
land = sm.Fetch(pv)
check(land.GetDimensions() == (5, 2, 1) and land.GetPointData().GetArray("SNR_dB") is not None,
      "proxy output 0: 5 x 2 landscape with SNR_dB")
tab = sm.Fetch(pv, idx=1)
check(tab.GetNumberOfRows() == 10, "proxy output 1: table of 10 rows (%d)" % tab.GetNumberOfRows())
feats = sm.Fetch(pv, idx=2)
check(feats.GetNumberOfRows() == 2, "proxy output 2: features, one row per s")
check(sm.Fetch(pv, idx=3).GetNumberOfColumns() == 3 and sm.Fetch(pv, idx=4).GetNumberOfCells() > 0,
      "proxy outputs 3 and 4: the curves (p + 2 columns) and the contour lines")
# The panel's defaults: a first try, cached in the CLI's folder.
first = simple.SNRErrorLandscape(Input=ml)
check(list(first.PrecisionRange) == [2, 32] and list(first.SamplesPerVoxelRange) == [1, 8]
      and list(first.ImageSize) == [128, 128] and first.CacheRenders == 1,
      "panel defaults: p 2..32, s 1..8, 128 x 128, cache on (%s %s %s %s)"
      % (list(first.PrecisionRange), list(first.SamplesPerVoxelRange), list(first.ImageSize), first.CacheRenders))
small = simple.SNRErrorLandscape(Input=ml, PrecisionRange=[4, 6], SamplesPerVoxelRange=[1, 1], ImageSize=[8, 8],
                                 TransferFunctionJSON=json.dumps(preset), NormalizedTransferFunction=1)
small.UpdatePipeline()
cached = os.path.join(work, "xdg", "precisiondvr", "renders")
check(small.GetClientSideObject().GetLastCacheDirectory() == cached
      and len(glob.glob(os.path.join(cached, "*.pdvrimg"))) == 4 + 12,
      "with an empty Cache Directory the renders go to $XDG_CACHE_HOME/precisiondvr/renders, as the CLI's")
# The plan the panel shows before Apply (vtkSNRLandscape::PlanRenders).
planner = first.GetClientSideObject()
check(planner.PlanRenders(10, 10, 10, 53) and planner.GetPlannedPoints() == 31 * 8
      and planner.GetPlannedReferences() == 8
      and planner.GetPlannedFastSamples() == 128 * 128 * 10 * sum(range(1, 9)) * 31
      and planner.GetPlannedMpfrSamples() == 128 * 128 * 10 * sum(range(1, 9)),
      "plan: 248 points and 8 references; samples split fast / MPFR")
planner.SetPrecisionRange(9, 3)
check(not planner.PlanRenders(10, 10, 10, 53) and "precision range 9..3" in planner.GetPlanError(),
      "an empty plan says why (%s)" % planner.GetPlanError())
fast, mpfr = planner.GetFastSecondsPerSample(), planner.GetMpfrSecondsPerSample()
check(0 < fast < mpfr, "this machine's costs per sample: %.1f ns fast, %.0f ns MPFR" % (fast * 1e9, mpfr * 1e9))
shutil.rmtree(work, ignore_errors=True)
# A renderer profile's landscape: p is the precision of its ray loop, the
# rest stays the renderer's (here the RGBA8 output, so the SNR against the
# same profile at p = 100 reaches +inf once the 8-bit pixels agree); p-q
# sweeps are refused by name.
prof = L.run(landscape(SweepKind=1, PrecisionRange=[4, 24], PrecisionStep=4, SamplesPerVoxelRange=[2.0, 2.0],
                       RendererProfile="vtk-gpu", RendererProfileSettings="table=2048"), progress=False)
values = snr(prof)
check(prof.GetLastError() == "" and len(values) == 6, "vtk-gpu p-s landscape rendered (%s)" % prof.GetLastError())
finite = [v for v in values if v != float("inf")]
check(all(b >= a - 0.5 for a, b in zip(finite, finite[1:])) and values[-1] == float("inf"),
      "its SNR rises with the ray loop's p until the 8-bit images agree (%s)" % values.round(1))
refused = landscape(SweepKind=0, RendererProfile="vtk-gpu")
refused.Update()
check("only p-s sweeps take a profile" in refused.GetLastError(), "a p-q sweep with a profile is refused")
finish("test_landscape")
