"""Still frames in the background (issue 13, items 1 and 4: progressive
refinement, progress and abort without freezing the GUI). With
BackgroundStillFrames on (the GUI's setting), a slow still frame (MPFR)
returns from Render() at once with a preview drawn, reports its state and
progress through the representation's information properties, and the
exact image that replaces the preview has the bits of a still frame cast
without the background. Any change cancels the frame; CancelStillFrame
keeps the image on screen and casts nothing more; a screenshot taken while
the frame is being cast waits for the exact image, also when tiled.
Casts, states and bits are checked, not times."""
import json
import os
import tempfile
import time

import numpy as np
from paraview import simple

from precisiondvr import paraview_support
import precisiondvr_vtk.PrecisionDVRRendering  # noqa: F401  (wraps the mapper for Python)
from harness import check, finish, mapper_image, plain_view, read_png_rgb

paraview_support.load_plugin()
tmp = tempfile.mkdtemp()
# Every image the mapper casts into the window, as its FrameCastEvent tells
# (what the GUI's test probe observes).
cast_frames = []


def frame_log():
    return list(cast_frames)


def state(rep):
    rep.SMProxy.UpdatePropertyInformation()
    return (rep.SMProxy.GetProperty("StillFrameState").GetElement(0),
            rep.SMProxy.GetProperty("StillFrameProgress").GetElement(0))


def wait_until_drawn(view, rep, limit=300.0):
    """What the GUI's poll does: render whenever a level waits, until none is pending."""
    deadline = time.time() + limit
    progress_seen = []
    while time.time() < deadline:
        s, p = state(rep)
        progress_seen.append(p)
        if s == 2:
            simple.Render(view)
        elif s == 0:
            return progress_seen
        time.sleep(0.02)
    raise SystemExit("FAIL: the background still frame did not finish in %.0f s" % limit)


view = plain_view([160, 128])
src = simple.MarschnerLobb(Resolution=40)
rep = paraview_support.show_precision_volume(src, view)
rep.SetScalarBarVisibility(view, False)
simple.ResetCamera(view)
mapper = rep.GetClientSideObject().GetActiveRepresentation().GetActor().GetMapper()
from vtkmodules.util.misc import calldata_type  # noqa: E402
from vtkmodules.util.vtkConstants import VTK_STRING  # noqa: E402


@calldata_type(VTK_STRING)
def on_cast(obj, event, text):
    cast_frames.append(json.loads(text))


mapper.AddObserver(mapper.FrameCastEvent, on_cast)
check(rep.BackgroundStillFrames == 0, "scripts cast still frames in Render() by default")

# 1. A slow frame (MPFR) in the background: Render returns with a preview.
rep.Backend = 1
rep.Precision = 30
rep.BackgroundStillFrames = 1
still_before = mapper.GetLastStillFrameSeconds()
simple.Render(view)
s, _ = state(rep)
check(s in (1, 2), "Render() left the MPFR still frame to the worker (state %d)" % s)
check(mapper.GetLastStillFrameSeconds() == still_before, "no exact frame was cast on the render thread")
simple.Render(view)
simple.Render(view)
check(state(rep)[0] in (1, 2), "renders while it is being cast do not restart it")
progress = wait_until_drawn(view, rep)
log = frame_log()
background = [e for e in log if e["background"]]
check(len(background) >= 2 and background[0]["image_sample_distance"] > 1
      and sum(e["image_sample_distance"] == 1 for e in background) == 1,
      "a coarse preview came first (%s)" % [(e["image_sample_distance"], e["sample_fraction_x1000"]) for e in background])
last = background[-1]
check(last["image_sample_distance"] == 1 and last["width"] == 160 and last["height"] == 128
      and last["sample_fraction_x1000"] == 1000, "then the exact frame: every pixel, every sample (%s)" % last)
check(any(0.0 < p < 1.0 for p in progress), "its progress was reported between 0 and 1 (%d polls)" % len(progress))
check(mapper.GetLastStillFrameSeconds() > 0.0, "the exact frame's time is recorded (%.2f s)" % mapper.GetLastStillFrameSeconds())
background_image, size = mapper_image(mapper)
check(size == (160, 128), "the output image is the exact frame's size (%s)" % (size,))
casts = mapper.GetNumberOfCasts()
simple.Render(view)
check(mapper.GetNumberOfCasts() == casts and state(rep)[0] == 0, "a repeat render casts nothing")

# The same frame cast in Render() (background off; another p and back, so
# that it is cast again): the same bits.
rep.BackgroundStillFrames = 0
rep.Precision = 29
simple.Render(view)
rep.Precision = 30
simple.Render(view)
synchronous, _ = mapper_image(mapper)
check(np.array_equal(background_image.view(np.uint64), synchronous.view(np.uint64)),
      "the exact background frame has the bits of a frame cast in Render()")
rep.BackgroundStillFrames = 1

# 2. Cancel: the image on screen stays; the same frame is not cast again.
camera = view.GetActiveCamera()
camera.Azimuth(20)
simple.Render(view)
check(state(rep)[0] in (1, 2), "a camera change starts a background frame")
deadline = time.time() + 60
while state(rep)[0] != 2 and time.time() < deadline:
    time.sleep(0.02)  # a coarse level finished and waits to be drawn
n_log = len(frame_log())
rep.SMProxy.InvokeCommand("CancelStillFrame")
check(state(rep)[0] == 0, "CancelStillFrame stops it")
kept = frame_log()[n_log:]
check(kept and kept[-1]["background"] and kept[-1]["image_sample_distance"] > 1,
      "the level it had finished is kept for the screen (%s)" % kept)
casts = mapper.GetNumberOfCasts()
n_log = len(frame_log())
simple.Render(view)
simple.Render(view)
check(state(rep)[0] == 0 and len(frame_log()) == n_log, "renders after the cancel cast nothing")
camera.Azimuth(5)
simple.Render(view)
check(state(rep)[0] in (1, 2), "the next change casts again")

# 3. A change while it is being cast: the worker stops and the new scene
# is cast (here the transfer function).
lut = simple.GetColorTransferFunction("Density")
lut.ApplyPreset("Grayscale", True)
simple.Render(view)
wait_until_drawn(view, rep)
after_change, _ = mapper_image(mapper)
rep.BackgroundStillFrames = 0
rep.Precision = 29
simple.Render(view)
rep.Precision = 30
simple.Render(view)
check(np.array_equal(after_change.view(np.uint64), mapper_image(mapper)[0].view(np.uint64)),
      "after a change mid-frame the exact frame is the new scene's")
rep.BackgroundStillFrames = 1

# 4. A screenshot while the frame is being cast waits for the exact image,
# at the view's size and tiled at twice it.
camera.Elevation(15)
simple.Render(view)
check(state(rep)[0] in (1, 2), "a background frame is being cast before the screenshot")
shot = os.path.join(tmp, "shot.png")
simple.SaveScreenshot(shot, view, ImageResolution=[160, 128])
from_screenshot, _ = mapper_image(mapper)
big = os.path.join(tmp, "shot_2x.png")
simple.SaveScreenshot(big, view, ImageResolution=[320, 256])
rep.BackgroundStillFrames = 0
rep.Precision = 29
simple.Render(view)
rep.Precision = 30
simple.SaveScreenshot(os.path.join(tmp, "sync.png"), view, ImageResolution=[160, 128])
check(np.array_equal(from_screenshot.view(np.uint64), mapper_image(mapper)[0].view(np.uint64)),
      "the screenshot waited for the exact frame (its bits)")
check(np.array_equal(read_png_rgb(shot), read_png_rgb(os.path.join(tmp, "sync.png"))),
      "the screenshot's pixels equal a screenshot without the background")
simple.SaveScreenshot(os.path.join(tmp, "sync_2x.png"), view, ImageResolution=[320, 256])
check(np.array_equal(read_png_rgb(big), read_png_rgb(os.path.join(tmp, "sync_2x.png"))),
      "a tiled screenshot (2x) taken with the background on equals one without it")
rep.BackgroundStillFrames = 1

# 5. The data change while the frame is being cast (the worker reads the
# voxels): it is stopped before they are rebuilt.
camera.Azimuth(10)
simple.Render(view)
src.Resolution = 36
simple.Render(view)
wait_until_drawn(view, rep)
check(mapper.GetOutputImage().GetDimensions()[:2] == (160, 128) and not mapper.GetLastError(),
      "a data change mid-frame casts the new data (%s)" % mapper.GetLastError())

# 6. A fast frame stays in Render(): no preview, no worker.
rep.Backend = 0
rep.Precision = 24
simple.Render(view)  # the cost of a fast frame is not known yet: in the background
wait_until_drawn(view, rep)
camera.Azimuth(10)
n_log = len(frame_log())
simple.Render(view)
entries = frame_log()[n_log:]
check(state(rep)[0] == 0 and len(entries) == 1 and not entries[0]["background"],
      "a frame predicted to be fast is cast in Render() (%s)" % entries)

simple.Delete(rep)
simple.Delete(view)
finish("test_background_frames")
