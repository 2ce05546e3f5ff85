"""The audit of paraview-icet-N: N ranks of VTK's GPU ray caster in
ParaView's stock "Volume" representation, composited by IceT.

  noise_table()        VTK's 64 x 64 jitter noise, measured from the real
                       renderer at run time (ParaView's Volume representation
                       always turns jitter on)
  (icet_real.render_real_icet(): the real thing, `mpiexec -np N pvbatch
                       --symmetric` on the scene, read back on rank 0)
  simulate_icet()      the same image from the emulation: the extent split as
                       vtkExtentTranslator splits it, each piece rendered by
                       vtkPipelineProfileRenderer with its own sample distance
                       and tables, converted to bytes, ordered front to back
                       and composited with IceT's truncating over

What a rank of ParaView 5.11 does (docs/audit.md, from VTK 9.2's and
ParaView 5.11's source): its piece is the extent translator's block (pieces share a
plane of points); the GPU mapper's still-render sample distance is
vtkVolumeMapper::SpacingAdjustedSampleDistance of the piece's own extent;
the volume texture's scalar range, and so the transfer-function tables' range
and width, are the piece's own; jitter is the blue noise indexed by window
pixel; the piece's premultiplied RGBA8 framebuffer goes to IceT, which
blends the ranks in visibility order with
back = back * (255 - front_alpha) / 255 + front (integer, truncating),
pairing partial images in a binary tree (radix-kr: one round of k = N for
N <= 8, ICET_MAGIC_K's default).
"""
import math
import time

import numpy as np

from . import real_renderers
from . import render as R

# ICET_MAGIC_K's default (IceTConfig.h): up to this many ranks radix-kr
# composites in one round, pairing images as a binary tree.
ICET_MAGIC_K = 8

_NOISE = None


# --------------------------------------------------------------------------
# 1. The jitter noise, measured

def _measure_noise():
    """Renders the calibration scene and returns the 64 x 64 noise (rows from
    the bottom) as the 8-bit numerators k of k / 255.

    The scene: a float volume two points thick along z with scalar = z,
    seen along -z by a parallel camera whose view lies inside the volume's
    x-y footprint, one ray per pixel of a 64 x 64 window, sample distance one
    voxel, opacity 1, colour = the scalar. Each ray enters at z = 1 and takes
    its first sample at z = 1 - jitter, where the scalar (float texture,
    float filter weights on llvmpipe) is 1 - jitter; opacity 1 ends the ray
    there, so red = 1 - jitter, stored as 255 - k exactly."""
    from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
    from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkVolume, vtkVolumeProperty,
                                             vtkWindowToImageFilter)
    from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    from .real_renderers import opengl_info
    real_renderers.hold_display(required=False)
    n = 68
    img = vtkImageData()
    img.SetDimensions(n, n, 2)
    img.SetOrigin(-2.0, -2.0, 0.0)
    img.SetSpacing(1.0, 1.0, 1.0)
    ramp = np.zeros((2, n, n), np.float32)
    ramp[1] = 1.0
    arr = numpy_to_vtk(ramp.reshape(-1), deep=True)
    arr.SetName("ramp")
    img.GetPointData().SetScalars(arr)
    opacity = vtkPiecewiseFunction()
    opacity.AddPoint(0.0, 1.0)
    opacity.AddPoint(1.0, 1.0)
    colour = vtkColorTransferFunction()
    colour.AddRGBPoint(0.0, 0.0, 0.0, 0.0)
    colour.AddRGBPoint(1.0, 1.0, 1.0, 1.0)
    prop = vtkVolumeProperty()
    prop.SetScalarOpacity(opacity)
    prop.SetColor(colour)
    prop.SetInterpolationTypeToLinear()
    ren, win = real_renderers.offscreen_window((64, 64))
    try:
        opengl_info(win)
        mapper = vtkOpenGLGPUVolumeRayCastMapper()
        mapper.SetInputData(img)
        mapper.SetUseJittering(1)
        mapper.SetAutoAdjustSampleDistances(0)
        mapper.SetLockSampleDistanceToInputSpacing(0)
        mapper.SetSampleDistance(1.0)
        volume = vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(prop)
        ren.AddVolume(volume)
        cam = ren.GetActiveCamera()
        cam.ParallelProjectionOn()
        cam.SetFocalPoint(32.0, 32.0, 0.5)
        cam.SetPosition(32.0, 32.0, 10.0)
        cam.SetViewUp(0.0, 1.0, 0.0)
        cam.SetParallelScale(32.0)
        ren.ResetCameraClippingRange()
        win.Render()
        win.Render()
        w2i = vtkWindowToImageFilter()
        w2i.SetInput(win)
        w2i.SetInputBufferTypeToRGBA()
        w2i.ReadFrontBufferOff()
        w2i.Update()
        px = vtk_to_numpy(w2i.GetOutput().GetPointData().GetScalars()).reshape(64, 64, 4).astype(np.int32)
    finally:
        ren.RemoveAllViewProps()
        win.Finalize()
    if not ((px[..., 3] == 255).all() and (px[..., 0] == px[..., 1]).all() and (px[..., 0] == px[..., 2]).all()):
        raise R.RenderError("the jitter calibration render is not opaque grey: this OpenGL does not render "
                            "the calibration scene as VTK's GPU mapper on llvmpipe does")
    return 255 - px[..., 0]


def noise_table():
    """VTK's 64 x 64 jitter noise as 4096 float32 values k / 255.0f, rows from
    the bottom (jitter(px, py) = table[(py % 64) * 64 + px % 64] for window
    pixel (px, py)), measured from the real renderer once per process."""
    global _NOISE
    if _NOISE is None:
        k = _measure_noise()
        _NOISE = (k.astype(np.float32) / np.float32(255.0)).reshape(-1)
    return _NOISE.copy()


def noise_array():
    """noise_table() as a vtkFloatArray (vtkPipelineProfileRenderer::SetJitterTable)."""
    from vtkmodules.vtkCommonCore import vtkFloatArray
    from vtkmodules.util.numpy_support import numpy_to_vtk
    arr = numpy_to_vtk(noise_table(), deep=True, array_type=vtkFloatArray().GetDataType())
    arr.SetName("jitter")
    return arr


# --------------------------------------------------------------------------
# The split, the sample distance and the order, as ParaView/VTK do them

def split_extent(whole, pieces):
    """vtkExtentTranslator::SplitExtent in block mode for every piece: a list
    of pieces' extents (neighbours share a plane of points). Raises
    RenderError when the extent cannot be split into that many pieces."""
    if int(pieces) != pieces or pieces < 1:
        raise R.RenderError("the number of ranks must be a whole number >= 1 (got %r)" % (pieces,))
    out = []
    for piece in range(pieces):
        ext, num, p = list(whole), pieces, piece
        while num > 1:
            size = [ext[1] - ext[0], ext[3] - ext[2], ext[5] - ext[4]]
            if size[2] >= size[1] and size[2] >= size[0] and size[2] // 2 >= 1:
                axis = 2
            elif size[1] >= size[0] and size[1] // 2 >= 1:
                axis = 1
            elif size[0] // 2 >= 1:
                axis = 0
            else:
                axis = -1
            if axis < 0:
                if p == 0:
                    num = 1
                    break
                raise R.RenderError(
                    "%d ranks: the extent %s cannot be split into %d pieces (vtkExtentTranslator leaves "
                    "piece %d empty); use fewer ranks" % (pieces, list(whole), pieces, piece))
            first = num // 2
            mid = size[axis] * first // num + ext[2 * axis]
            if p < first:
                ext[2 * axis + 1] = mid
                num = first
            else:
                ext[2 * axis] = mid
                num -= first
                p -= first
        for k in range(3):
            if ext[2 * k + 1] <= ext[2 * k] and whole[2 * k + 1] > whole[2 * k]:
                raise R.RenderError(
                    "%d ranks: the extent %s cannot be split into %d pieces of at least one cell "
                    "(vtkExtentTranslator makes piece %d flat: %s); use fewer ranks"
                    % (pieces, list(whole), pieces, piece, ext))
        out.append(ext)
    return out


def still_sample_distance(spacing, extent):
    """The sample distance VTK's GPU mapper uses in a ParaView still render of
    a piece (vtkSmartVolumeMapper + LockSampleDistanceToInputSpacing, auto
    adjust off): SpacingAdjustedSampleDistance of the piece's extent, as
    float, unless within 0.1% of the smart mapper's (sx+sy+sz)/6."""
    dist = (spacing[0] + spacing[1] + spacing[2]) / 6.0
    cells = (extent[1] - extent[0]) * (extent[3] - extent[2]) * (extent[5] - extent[4])
    avg = math.pow(float(cells), 0.333)
    if avg < 100:
        dist *= 0.01 + (1 - 0.01) * avg / 100
    d = np.float32(dist)
    sample = np.float32((spacing[0] + spacing[1] + spacing[2]) / 6.0)
    ratio = np.float32(sample / d)
    return float(d if (ratio < np.float32(0.999) or ratio > np.float32(1.001)) else sample)


def _piece_bounds(image, ext):
    o, s = image.GetOrigin(), image.GetSpacing()
    b = []
    for k in range(3):
        lo, hi = o[k] + ext[2 * k] * s[k], o[k] + ext[2 * k + 1] * s[k]
        b += [min(lo, hi), max(lo, hi)]
    return b


def _compare_with_uncertainty(a, b, eye):
    """vtkBlockSortHelper::BackToFront::CompareBoundsOrderWithUncertainty
    (VTK 9.2, perspective camera at eye): 1 if box b is in front of box a,
    -1 if behind, 0 if they share no face (no order needed or known)."""
    ap, bp = [0.0] * 6, [0.0] * 6
    for i in range(6):
        low = 2 * (i // 2)
        bp[i] = min(max(b[i], a[low]), a[low + 1])
        ap[i] = min(max(a[i], b[low]), b[low + 1])
    dims, degen, size = 0, [], []
    for i in range(0, 6, 2):
        if ap[i] != ap[i + 1]:
            size.append(int(ap[i + 1] - ap[i]))  # VTK keeps these in an int
            dims += 1
        else:
            degen.append(i // 2)
    if dims == 3:
        if size[0] < size[1]:
            degen = [0 if size[0] < size[2] else 2]
        else:
            degen = [1 if size[1] < size[2] else 2]
        dims = 2
    atob = [b[0] + b[1] - a[0] - a[1], b[2] + b[3] - a[2] - a[3], b[4] + b[5] - a[4] - a[5]]
    length = math.sqrt(sum(x * x for x in atob))
    if length != 0.0:
        atob = [x / length for x in atob]
    axis = degen[0]
    if abs(ap[2 * axis] - bp[2 * axis]) > 0.01 * length:
        return 0
    point = [0.25 * (ap[2 * k] + ap[2 * k + 1] + bp[2 * k] + bp[2 * k + 1]) for k in range(3)]
    direction = [point[k] - eye[k] for k in range(3)]
    if dims == 2:
        dot = direction[axis]  # the sign is all that counts: no need to normalise
        if dot == 0:
            return 0
        return 1 if dot * atob[axis] < 0 else -1
    return 0


def front_to_back(bounds, eye):
    """The pieces' indices front first, as ParaView hands them to IceT
    (vtkOrderedCompositingHelper::ComputeSortOrderFromPosition): VTK's
    vtkBlockSortHelper::Sort takes, in rank order, the first box that no
    face neighbour is in front of, again and again. Boxes that share only an
    edge get no order between them; which comes first still decides how
    radix-kr pairs the images, so this follows VTK exactly."""
    working = list(range(len(bounds)))
    result = []
    while working:
        for i in working:
            if not any(j != i and _compare_with_uncertainty(bounds[i], bounds[j], eye) > 0 for j in working):
                result.append(i)
                working.remove(i)
                break
        else:
            # VTK warns "sorting failed" and drops the rest; keep them in rank order.
            result += working
            break
    return result


def _radixkr_factors(n, magic_k=ICET_MAGIC_K):
    """IceT's radix-kr k per round (radixkrGetK) and the remainders."""
    rounds, left = [], n
    while left > 1:
        if left > magic_k:
            k, r = magic_k, left % magic_k
        else:
            k, r = left, 0
        if r > 0:
            for t in range(magic_k - 1, 1, -1):
                if left % t < r:
                    k, r = t, left % t
                    if r == 0:
                        break
        rounds.append((k, r))
        left //= k
    return rounds


def over_ubyte(front, back):
    """IceT's ICET_OVER_UBYTE on whole images (H x W x 4 uint8):
    back * (255 - front_alpha) / 255 + front, integer division (truncating),
    every channel alpha included; the result wraps to 8 bits as IceTUByte."""
    f = front.astype(np.uint32)
    b = back.astype(np.uint32)
    return ((b * (255 - f[..., 3:4])) // 255 + f).astype(np.uint8)


def over_float(front, back):
    """IceT's ICET_BLEND_FLOAT (float32): back * (1 - front_alpha) + front."""
    f = front.astype(np.float32)
    b = back.astype(np.float32)
    return b * (np.float32(1.0) - f[..., 3:4]) + f


def composite(images, over, grouping="radix-kr"):
    """The images, front first, composited as IceT's radix-kr does with one
    tile: within a round the partners' images are paired in a binary tree
    (0 over 1, 2 over 3, then the pairs); rounds of k images each.
    grouping="sequential": folded from the back (IceT's sequential/ordered
    one-by-one blend)."""
    if grouping == "sequential":
        out = images[-1]
        for img in reversed(images[:-1]):
            out = over(img, out)
        return out
    level = list(images)
    for k, r in _radixkr_factors(len(images)):
        if r:
            raise R.RenderError("%d ranks: radix-kr with a remainder (k=%d, r=%d) is not simulated"
                                % (len(images), k, r))
        # Round 0's partners are consecutive in composite order, a later
        # round's are k_0 * ... apart and hold the composites of consecutive
        # blocks: either way consecutive images of this level group. (More
        # than ICET_MAGIC_K ranks, i.e. several rounds, is untested here.)
        nxt = []
        for g in range(0, len(level), k):
            group = level[g:g + k]
            while len(group) > 1:
                group = [over(group[i], group[i + 1]) if i + 1 < len(group) else group[i]
                         for i in range(0, len(group), 2)]
            nxt.append(group[0])
        level = nxt
    return level[0]


def _to_bytes(img):
    return np.round(np.clip(img, 0.0, 1.0) * 255.0).astype(np.uint8)


# --------------------------------------------------------------------------
# 3. The emulation

def _piece_image(image, ext):
    """A vtkImageData holding only the points of extent ext (the piece a rank
    gets: its own scalars, so its own range)."""
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    whole = image.GetExtent()
    dims = image.GetDimensions()
    src = image.GetPointData().GetScalars()
    a = vtk_to_numpy(src).reshape(dims[2], dims[1], dims[0])
    sub = a[ext[4] - whole[4]:ext[5] - whole[4] + 1, ext[2] - whole[2]:ext[3] - whole[2] + 1,
            ext[0] - whole[0]:ext[1] - whole[0] + 1]
    piece = vtkImageData()
    piece.SetOrigin(image.GetOrigin())
    piece.SetSpacing(image.GetSpacing())
    piece.SetDirectionMatrix(image.GetDirectionMatrix())
    piece.SetExtent(ext)
    arr = numpy_to_vtk(np.ascontiguousarray(sub).reshape(-1), deep=True, array_type=src.GetDataType())
    arr.SetName(src.GetName() or "scalars")
    piece.GetPointData().SetScalars(arr)
    return piece


def _parse_settings(settings):
    keep, compositing, grouping = [], "ubyte", "radix-kr"
    for item in [x.strip() for x in (settings or "").split(",") if x.strip()]:
        key, _, value = item.partition("=")
        if key == "compositing":
            if value not in ("float", "ubyte"):
                raise R.RenderError("compositing=%s: known are ubyte (IceT's RGBA_UBYTE) and float" % value)
            compositing = value
        elif key == "grouping":
            if value not in ("radix-kr", "sequential"):
                raise R.RenderError("grouping=%s: known are radix-kr and sequential" % value)
            grouping = value
        elif key == "ranks":
            continue  # implied by the ranks argument
        else:
            keep.append(item)
    return ",".join(keep), compositing, grouping


def simulate_icet(scene, ranks, settings="", s=None):
    """The emulated image of `ranks` ranks composited by IceT (H x W x 4, k/255
    with 8-bit compositing) and its record. settings: the vtk-gpu profile's
    overrides for every piece, plus compositing=float (blend the pieces'
    float images in float, not IceT's bytes) and grouping=sequential; s: each
    piece samples at its smallest spacing / s instead of ParaView's rule."""
    from precisiondvr_vtk.PrecisionDVRRendering import vtkPipelineProfileRenderer
    from vtkmodules.vtkRenderingCore import vtkVolumeProperty
    t0 = time.time()
    profile_settings, compositing, grouping = _parse_settings(settings)
    extents = split_extent(list(scene.image.GetExtent()), ranks)
    spacing = scene.image.GetSpacing()
    jitter = noise_array()
    images, pieces = [], []
    for rank, ext in enumerate(extents):
        piece = _piece_image(scene.image, ext)
        if s is None:
            d = still_sample_distance(spacing, ext)
        else:
            d = min(abs(spacing[k]) for k in range(3)) / s
        prop = vtkVolumeProperty()
        prop.SetScalarOpacity(scene.opacity)
        prop.SetColor(scene.colour)
        prop.SetInterpolationTypeToLinear()
        prop.SetScalarOpacityUnitDistance(scene.unit_distance)
        r = vtkPipelineProfileRenderer()
        r.SetProfile("vtk-gpu")
        r.SetProfileSettings(profile_settings)
        r.SetSampleDistance(d)
        r.SetJitterTable(jitter)
        r.SetWindowOffset(0, 0)
        if not r.ComputeImage(piece, prop, scene.camera, scene.size[0], scene.size[1]):
            raise R.RenderError("simulation of rank %d of %d (%s): %s"
                                % (rank, ranks, profile_settings or "as is", r.GetLastError()))
        images.append(R.to_numpy(r.GetOutputImage()).copy())
        pieces.append({"rank": rank, "extent": ext, "bounds": _piece_bounds(scene.image, ext),
                       "sample_distance": r.GetLastSampleDistance(),
                       "scalar_range": list(piece.GetPointData().GetScalars().GetRange(0)),
                       "opacity_table": r.GetLastOpacityTableWidth(), "colour_table": r.GetLastColourTableWidth(),
                       "description": r.GetLastDescription()})
    order = front_to_back([p["bounds"] for p in pieces], scene.camera.GetPosition())
    if compositing == "float":
        out = composite([images[i].astype(np.float32) for i in order], over_float, grouping).astype(np.float64)
    else:
        out = composite([_to_bytes(images[i]) for i in order], over_ubyte, grouping).astype(np.float64) / 255.0
    return out, {"profile": "paraview-icet-%d" % ranks, "ranks": ranks, "settings": settings,
                 "compositing": compositing, "grouping": grouping if ranks > 1 else None,
                 "order_front_to_back": order, "pieces": pieces, "s": s,
                 "description": pieces[0]["description"],
                 "opacity_table": max(p["opacity_table"] for p in pieces),
                 "colour_table": max(p["colour_table"] for p in pieces),
                 "seconds": time.time() - t0}


# --------------------------------------------------------------------------
# 2. The real thing
