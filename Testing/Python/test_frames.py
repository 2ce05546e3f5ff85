"""The Precision Volume in a ParaView render view (issue 13, items 1-4): an
unchanged Render() draws the last image again without casting; what changes
the image casts once; a screenshot twice the view's size (tiles) equals a
render in a view of that size; an interactive render is coarse and the next
still render has the bits of a still render without interaction; an aborted
still frame returns within a tile and keeps the previous image.
Casts are counted (the mapper's NumberOfCasts), not timed."""
import math
import os
import tempfile

import numpy as np
from paraview import simple

from precisiondvr import paraview_support
import precisiondvr_vtk.PrecisionDVRRendering  # noqa: F401  (wraps the mapper for Python)
from harness import check, finish, mapper_image, plain_view, read_png_rgb

paraview_support.load_plugin()
tmp = tempfile.mkdtemp()


def show(view, **properties):
    src = simple.MarschnerLobb(Resolution=40)
    rep = paraview_support.show_precision_volume(src, view, **properties)
    rep.SetScalarBarVisibility(view, False)
    simple.ResetCamera(view)
    mapper = rep.GetClientSideObject().GetActiveRepresentation().GetActor().GetMapper()
    return rep, mapper


def snr(ref, test):
    noise = float(np.sum((ref - test) ** 2))
    return math.inf if noise == 0 else 10 * math.log10(float(np.sum(ref ** 2)) / noise)


# 1. Image reuse: repeat renders draw again, changes cast once each.
view = plain_view([200, 160])
rep, mapper = show(view)
simple.Render(view)
casts = mapper.GetNumberOfCasts()
check(casts >= 1, "the first render cast an image (%d)" % casts)
for _ in range(3):
    simple.Render(view)
check(mapper.GetNumberOfCasts() == casts, "three unchanged renders cast nothing (%d casts)" % (mapper.GetNumberOfCasts() - casts))
# The mapper reports a cast's progress (not through the representation: in
# the GUI that repaints Qt mid-render and loses the frame, see
# vtkPrecisionVolumeRepresentation's constructor; GUI.drag checks it).
progress = []
mapper.AddObserver("ProgressEvent", lambda obj, event: progress.append(obj.GetProgress()))
simple.Render(view)
check(not progress, "a repeat render reports no progress (%d events)" % len(progress))
view.GetActiveCamera().Elevation(5)
simple.Render(view)
check(len(progress) > 1 and max(progress) == 1.0,
      "a cast reports its progress (%d events, up to %s)"
      % (len(progress), max(progress) if progress else None))
casts = mapper.GetNumberOfCasts()
changes = [("camera azimuth", lambda: view.GetActiveCamera().Azimuth(10)),
           ("precision", lambda: setattr(rep, "Precision", 12)),
           ("samples per voxel", lambda: setattr(rep, "SamplesPerVoxel", 3.0)),
           ("format", lambda: setattr(rep, "Format", "fp16")),
           ("opacity function", lambda: setattr(simple.GetOpacityTransferFunction("MarschnerLobb"), "Points",
                                                 [0.0, 0.0, 0.5, 0.0, 1.0, 0.3, 0.5, 0.0])),
           ("colour map", lambda: simple.GetColorTransferFunction("MarschnerLobb").ApplyPreset("Viridis (matplotlib)", True)),
           ("view size", lambda: setattr(view, "ViewSize", [180, 160]))]
for what, change in changes:
    before = mapper.GetNumberOfCasts()
    change()
    simple.Render(view)
    simple.Render(view)
    check(mapper.GetNumberOfCasts() == before + 1, "a change of %s casts once (%d)" % (what, mapper.GetNumberOfCasts() - before))
simple.Delete(rep)
simple.Delete(view)

# 2. Tiles: a 2x screenshot against a render in a 2x view (8-bit SNR), for
# Precision Volume and, as the bar it must reach, the stock Volume.
for kind in ("Precision Volume", "Volume"):
    shots = {}
    for name, size in (("view", [400, 320]), ("shot", [200, 160])):
        view = plain_view(size)
        rep, mapper = show(view)
        if kind != "Precision Volume":
            rep.SetRepresentationType(kind)
        path = os.path.join(tmp, "%s-%s.png" % (kind.replace(" ", "_"), name))
        simple.SaveScreenshot(path, view, ImageResolution=[400, 320], TransparentBackground=0)
        shots[name] = read_png_rgb(path)
        simple.Delete(rep)
        simple.Delete(view)
    value = snr(shots["view"], shots["shot"])
    half = shots["shot"].shape[1] // 2
    quadrants = snr(shots["shot"][:, :half], shots["shot"][:, half:2 * half])
    check(value >= 40.0 and quadrants < 20.0,
          "%s: 2x screenshot against a 2x view %.1f dB (>= 40), its left and right halves differ (%.1f dB)"
          % (kind, value, quadrants))

# 3. Level of detail: an interactive render is coarse; the still render after
# it has the bits of a still render that never saw interaction. The frame
# rate interactive frames aim at (InteractiveFrameRate, default 10) decides
# how coarse: at 1000 frames per second a frame has a quarter of a
# millisecond, far below what every pixel of this view costs.
view = plain_view([300, 240])
rep, mapper = show(view)
simple.Render(view)
reference, ref_size = mapper_image(mapper)
check(mapper.GetLastImageSampleDistance() == 1 and not mapper.GetLastInteractive(), "a still render casts every pixel")
check(abs(float(rep.InteractiveFrameRate) - 10.0) < 1e-12, "InteractiveFrameRate defaults to 10")
view.GetActiveCamera().Azimuth(5)
view.SMProxy.InteractiveRender()
distance_at_10 = mapper.GetLastImageSampleDistance()
rep.InteractiveFrameRate = 1000.0
view.GetActiveCamera().Azimuth(-5)
view.SMProxy.InteractiveRender()
coarse_size = mapper_image(mapper)[1]
check(mapper.GetLastInteractive() and mapper.GetLastImageSampleDistance() > 1
      and coarse_size[0] < 300 and distance_at_10 <= mapper.GetLastImageSampleDistance(),
      "an interactive render at 1000 frames/s is coarse: image sample distance %d (%d at 10 "
      "frames/s), image %s" % (mapper.GetLastImageSampleDistance(), distance_at_10, coarse_size))
rep.InteractiveFrameRate = 10.0
simple.Render(view)
still, still_size = mapper_image(mapper)
check(not mapper.GetLastInteractive() and still_size == ref_size and np.array_equal(still.view(np.uint64), reference.view(np.uint64)),
      "the still render after interaction is bit-identical to the one before (%s)" % (still_size,))
simple.Delete(rep)
simple.Delete(view)

# 4. Abort: a slow still frame (MPFR) aborted from the render window's abort
# check returns within a tile and keeps the previous image.
view = plain_view([240, 200])
rep, mapper = show(view)
simple.Render(view)
previous, previous_size = mapper_image(mapper)
window = view.GetRenderWindow()
polls = {"n": 0}


def abort_soon(obj, event):
    polls["n"] += 1
    if polls["n"] >= 3:
        obj.SetAbortRender(1)


tag = window.AddObserver("AbortCheckEvent", abort_soon)
rep.Backend = 1  # MPFR: seconds per frame, so the abort lands mid-frame
rep.Precision = 30
casts = mapper.GetNumberOfCasts()
simple.Render(view)
window.RemoveObserver(tag)
kept, kept_size = mapper_image(mapper)
check(mapper.GetLastAborted() and mapper.GetNumberOfCasts() == casts,
      "the MPFR frame was aborted after %d abort checks" % polls["n"])
check(kept_size == previous_size and np.array_equal(kept.view(np.uint64), previous.view(np.uint64)),
      "the aborted frame left the previous image, not half an image")
rep.Backend = 0
simple.Render(view)
check(not mapper.GetLastAborted() and mapper.GetNumberOfCasts() == casts + 1, "the next render casts the new settings")
simple.Delete(rep)
simple.Delete(view)
finish("test_frames")
