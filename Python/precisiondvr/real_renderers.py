"""The real renderers the audit measures: VTK's own mappers, rendered by the
OpenGL this machine has (Mesa's llvmpipe under Xvfb here), read back as the
framebuffer holds them (premultiplied RGBA8 over a black background with
alpha 0) and returned as floats k / 255, laid out like our images (rows
from the bottom).

Each renderer is set up the way the audit's simulation assumes
(docs/audit.md): automatic sample distances off, the sample distance given,
jitter off, one still render repeated until two agree (VTK's GPU mapper skips
the opacity correction of its first table build after a transfer-function
change, so the first frame differs from all later ones)."""
import os

import numpy as np

from .render import RenderError

_DISPLAY = None


def hold_display(required=True):
    """Opens one connection to $DISPLAY and keeps it for the life of the
    process. Xvfb resets when its last client disconnects and refuses
    connections meanwhile; ranks (and this process) opening and closing
    windows at different moments would otherwise fail now and then with
    "bad X server connection"."""
    global _DISPLAY
    if not os.environ.get("DISPLAY"):
        if not required:
            return
        raise RenderError("no X server: pvbatch needs one here (run under xvfb-run)")
    if _DISPLAY is None:
        import ctypes
        import ctypes.util
        name = ctypes.util.find_library("X11")
        if not name:
            return
        lib = ctypes.CDLL(name)
        lib.XOpenDisplay.restype = ctypes.c_void_p
        lib.XOpenDisplay.argtypes = [ctypes.c_char_p]
        dpy = lib.XOpenDisplay(None)
        if not dpy:
            raise RenderError("cannot connect to the X server at DISPLAY=%s" % os.environ["DISPLAY"])
        _DISPLAY = (lib, dpy)


def offscreen_window(size):
    """An offscreen RGBA8 window with one renderer on black, alpha 0: what the
    audit reads back (premultiplied colour and alpha)."""
    from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL render window)
    ren = vtkRenderer()
    ren.SetBackground(0.0, 0.0, 0.0)
    ren.SetBackgroundAlpha(0.0)
    win = vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetAlphaBitPlanes(1)
    win.SetMultiSamples(0)
    win.SetSize(size[0], size[1])
    win.AddRenderer(ren)
    return ren, win


def opengl_info(win):
    """(renderer string, version string) of the window's OpenGL, or raise."""
    if not win.SupportsOpenGL():
        # VTK's message, without the object's address and the driver advice.
        message = win.GetOpenGLSupportMessage().strip()
        message = message.split("): ", 1)[-1].split(". ")[0]
        raise RenderError("no usable OpenGL here: VTK's renderers need OpenGL 3.2 (VTK says: %s)" % message)
    win.Render()  # the capabilities are known once a context exists
    caps = win.ReportCapabilities() or ""
    info = {}
    for line in caps.splitlines():
        if ":" in line:
            key, value = line.split(":", 1)
            info[key.strip()] = value.strip()
    return info.get("OpenGL renderer string", "unknown"), info.get("OpenGL version string", "unknown")


def _read_back(win, size):
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    from vtkmodules.util.numpy_support import vtk_to_numpy
    w2i = vtkWindowToImageFilter()
    w2i.SetInput(win)
    w2i.SetInputBufferTypeToRGBA()
    w2i.ReadFrontBufferOff()
    w2i.Update()
    a = vtk_to_numpy(w2i.GetOutput().GetPointData().GetScalars())
    return a.reshape(size[1], size[0], 4).astype(np.float64) / 255.0


def _mapper(renderer, jitter=False):
    if renderer == "vtk-gpu":
        from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper
        m = vtkOpenGLGPUVolumeRayCastMapper()
        m.SetUseJittering(1 if jitter else 0)
        return m
    if jitter:
        raise RenderError("%s has no ray jitter (only VTK's GPU ray caster has)" % renderer)
    if renderer == "vtk-fixed-point":
        from vtkmodules.vtkRenderingVolume import vtkFixedPointVolumeRayCastMapper
        import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401 (its OpenGL image display)
        m = vtkFixedPointVolumeRayCastMapper()
        m.SetNumberOfThreads(1)
        return m
    raise RenderError("unknown real renderer '%s' (known: vtk-gpu, vtk-fixed-point)" % renderer)


def render_real(renderer, image, prop, camera, size, sample_distance, max_frames=4, jitter=False, blend_mode=0,
                light_kit=False):
    """The real mapper's image (H x W x 4 floats in [0, 1]) and a record of
    how it was made (OpenGL strings, frames rendered). blend_mode: VTK's
    vtkVolumeMapper blend mode number (0 Composite); light_kit: VTK's
    vtkLightKit (ParaView's default lights) instead of the headlight a
    renderer makes (what a shaded property is lit by)."""
    hold_display(required=False)
    ren, win = offscreen_window(size)
    if light_kit:
        from vtkmodules.vtkRenderingCore import vtkLightKit
        vtkLightKit().AddLightsToRenderer(ren)
    try:
        return _render_in(win, ren, renderer, image, prop, camera, size, sample_distance, max_frames, jitter,
                          blend_mode)
    finally:
        # Each window holds an X connection and a GL context: release them
        # now, not when Python collects the objects (an audit renders many).
        ren.RemoveAllViewProps()
        win.Finalize()


def _render_in(win, ren, renderer, image, prop, camera, size, sample_distance, max_frames, jitter, blend_mode):
    from vtkmodules.vtkRenderingCore import vtkVolume
    gl_renderer, gl_version = opengl_info(win)
    mapper = _mapper(renderer, jitter)
    mapper.SetInputData(image)
    mapper.SetBlendMode(blend_mode)
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetSampleDistance(sample_distance)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    ren.AddVolume(volume)
    ren.GetActiveCamera().DeepCopy(camera)
    ren.ResetCameraClippingRange()
    previous = None
    for frame in range(1, max_frames + 1):
        win.Render()
        current = _read_back(win, size)
        if previous is not None and np.array_equal(current, previous):
            break
        previous = current
    else:
        raise RenderError("%s: %d frames of the same scene still differ (an unstable renderer)"
                          % (renderer, max_frames))
    return current, {"renderer": renderer, "opengl_renderer": gl_renderer, "opengl_version": gl_version,
                     "frames": frame, "sample_distance": sample_distance, "jitter": bool(jitter),
                     "blend_mode": blend_mode, "lights": ren.GetLights().GetNumberOfItems()}
