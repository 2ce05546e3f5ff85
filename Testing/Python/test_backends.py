"""The mapper's arithmetic back-ends give the same bits: fast against MPFR
for uniform, named and mixed per-stage formats, one thread against two,
empty-space skipping on against off, on a volume with empty space
(Shepp-Logan's zero background) and on Marschner-Lobb."""
from precisiondvr import data
from precisiondvr import render as R
from precisiondvr import transfer_function as TF
from harness import check, finish


def render(image, op, col, cam, size=(48, 40), **settings):
    volume, mapper = R.make_volume(image, op, col, settings)
    ok = mapper.ComputeImage(volume, cam, size[0], size[1])
    img = R.to_numpy(mapper.GetOutputImage()).copy()
    info = {"ok": ok, "error": mapper.GetLastError(), "backend": mapper.GetLastBackend(),
            "kernels": [mapper.GetLastKernel(k) for k in range(5)],
            "skipped": mapper.GetLastSamplesSkipped(), "samples": mapper.GetLastSamples()}
    return img, info


def same(a, b):
    return a.shape == b.shape and (a.view("u8") == b.view("u8")).all()


scenes = []
ml = data.marschner_lobb(24)
scenes.append(("Marschner-Lobb 24^3", ml, TF.build(TF.load("transparent"), ml.GetPointData().GetScalars().GetRange(0))))
sl = data.shepp_logan(40)
scenes.append(("Shepp-Logan 40^3", sl, TF.build(TF.load("iso"), sl.GetPointData().GetScalars().GetRange(0))))

configs = [
    ("p=8", {"Precision": 8}),
    ("p=24", {"Precision": 24}),
    ("p=40", {"Precision": 40}),
    ("fp16", {"Format": "fp16"}),
    ("fp32", {"Format": "fp32"}),
    ("fp64", {"Format": "fp64"}),
    ("bf16 interpolation, fp32 rest", {"Format": "fp32", "InterpolationFormat": "bf16"}),
    ("fp8-e4m3 compositing, p=12 rest", {"Precision": 12, "CompositingFormat": "fp8-e4m3"}),
]
for name, image, (op, col) in scenes:
    cam = R.default_camera(image)
    for label, cfg in configs:
        ref, ri = render(image, op, col, cam, Backend=1, EmptySpaceSkipping=False, NumberOfThreads=1, **cfg)
        fast, fi = render(image, op, col, cam, Backend=0, EmptySpaceSkipping=True, NumberOfThreads=2, **cfg)
        noskip, ni = render(image, op, col, cam, Backend=0, EmptySpaceSkipping=False, NumberOfThreads=1, **cfg)
        check(ri["ok"] and fi["ok"] and ni["ok"], "%s, %s renders on every back-end (%s %s)" % (name, label, ri["error"], fi["error"]))
        check(ri["backend"] == "mpfr" and fi["backend"] == "fast",
              "%s, %s: back-ends used mpfr / fast (kernels %s)" % (name, label, ",".join(fi["kernels"])))
        check(same(ref, fast) and same(ref, noskip) and ref.any(),
              "%s, %s: MPFR, fast (2 threads, skipping) and fast (1 thread, no skipping) are bit-identical "
              "(%d of %d samples skipped)" % (name, label, fi["skipped"], fi["skipped"] + fi["samples"]))

# The kernel each named format gets, as documented.
image, (op, col) = scenes[0][1], scenes[0][2]
cam = R.default_camera(image)
for fmt, kernel in (("fp32", "native-float"), ("fp64", "native-double"), ("fp16", "rounded-double")):
    _, info = render(image, op, col, cam, Format=fmt)
    check(info["kernels"] == [kernel] * 5, "%s runs on %s (%s)" % (fmt, kernel, info["kernels"]))
_, info = render(image, op, col, cam, Precision=40)
check(info["kernels"] == ["error-free-double"] * 5, "p=40 runs on error-free-double")
_, info = render(image, op, col, cam, Precision=64)
check(info["backend"] == "mpfr" and info["kernels"] == ["mpfr"] * 5, "p=64 runs on MPFR")
# Skipping is exercised where there is empty space.
_, info = render(scenes[1][1], scenes[1][2][0], scenes[1][2][1], R.default_camera(scenes[1][1]), Precision=24)
check(info["skipped"] > 0, "Shepp-Logan's background is skipped (%d samples)" % info["skipped"])
# The preparation (rounded voxels, blocks) is reused for a new camera, and
# redone when the data change; the image is always the fresh one.
image = data.shepp_logan(32)
op, col = TF.build(TF.load("iso"), image.GetPointData().GetScalars().GetRange(0))
volume, mapper = R.make_volume(image, op, col, {"Precision": 12})
cam = R.default_camera(image)
mapper.ComputeImage(volume, cam, 32, 32)
first = mapper.GetLastPreparedFromCache()
cam2 = R.default_camera(image, (1.0, 0.3, 0.2))
mapper.ComputeImage(volume, cam2, 32, 32)
check(not first and mapper.GetLastPreparedFromCache(), "a new camera reuses the preparation")
arr = image.GetPointData().GetScalars()
for i in range(arr.GetNumberOfTuples()):
    arr.SetValue(i, arr.GetValue(i) * 0.5)
arr.Modified()
mapper.ComputeImage(volume, cam2, 32, 32)
reused = mapper.GetLastPreparedFromCache()
changed = R.to_numpy(mapper.GetOutputImage()).copy()
check(not reused, "changed data are prepared again")
check(changed.shape == (32, 32, 4) and same(changed, render(image, op, col, cam2, (32, 32), Precision=12)[0]),
      "after the change the image equals a fresh mapper's")
finish("test_backends")
