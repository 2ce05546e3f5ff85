"""pvpython: in a ParaView render view, "Precision Volume" at fp64 (53 bits)
gives the stock "Volume" representation's image for the same colour map,
opacity function and ScalarOpacityUnitDistance (ParaView's convention is the
representation's default); the paper's per-voxel convention
(VoxelOpacityUnitDistance on) gives a visibly different one.

Then each property the Precision Volume honours beyond that scene
(PROPERTY_VARIANTS: Nearest interpolation, Isosurface blending) must change its image
and match the stock Volume's with the same property: SNR >= 25 dB (issue
27's target; the stock is fp32 on llvmpipe with jittered rays) for Nearest,
>= 18 dB for Isosurface (why: at PROPERTY_VARIANTS).

Scenes: the plugin's Marschner-Lobb source (always there) and the held-out
MRI head-mr from shared/data through precisiondvr.data. Without the shared
data folder the built-in scene still runs, and the test then exits 77 so that
ctest reports it as skipped, never as passed."""
import math
import os
import sys
import tempfile

from paraview import simple
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy

from precisiondvr import data, paraview_support
from precisiondvr_vtk.PrecisionDVRAudit import vtkRealMapperImage
import precisiondvr_vtk.PrecisionDVRRendering  # noqa: F401 (wraps the mapper class)

import harness
from harness import check, finish

UNIT_DISTANCE = 1.745  # not 1, so the two conventions differ
SIZE = [300, 300]

paraview_support.load_plugin()
view = simple.CreateRenderView()
view.ViewSize = SIZE
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.0, 0.0, 0.0]
tmp = tempfile.mkdtemp(prefix="pdvr-stock-")


def grab(name):
    """The view as 8-bit RGB (rows x columns x 3, float)."""
    path = os.path.join(tmp, name + ".png")
    simple.Render(view)
    simple.SaveScreenshot(path, view, ImageResolution=SIZE, TransparentBackground=0)
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars()).astype(float)
    return pixels[:, :3]


def snr_db(reference, test):
    noise = ((reference - test) ** 2).sum()
    return math.inf if noise == 0 else 10.0 * math.log10((reference ** 2).sum() / noise)


def compare_scene(label, source, array):
    rep = simple.Show(source, view)
    rep.SetRepresentationType("Volume")
    simple.ColorBy(rep, ("POINTS", array))
    lo, hi = source.PointData[array].GetRange()
    lut = simple.GetColorTransferFunction(array)
    lut.ColorSpace = "RGB"  # linear RGB: no resampling in the precision mapper
    lut.RGBPoints = [lo, 0.1, 0.2, 0.9, 0.5 * (lo + hi), 0.9, 0.9, 0.2, hi, 1.0, 0.3, 0.1]
    pwf = simple.GetOpacityTransferFunction(array)
    pwf.Points = [lo, 0.0, 0.5, 0.0, lo + 0.25 * (hi - lo), 0.0, 0.5, 0.0, hi, 0.35, 0.5, 0.0]
    rep.ScalarOpacityUnitDistance = UNIT_DISTANCE
    rep.SetScalarBarVisibility(view, False)
    simple.ResetCamera(view)
    cam = view.GetActiveCamera()
    cam.Azimuth(30)
    cam.Elevation(20)
    simple.ResetCamera(view)
    stock = grab(label + "-stock")

    rep.SetRepresentationType("Precision Volume")
    rep.Format = "fp64"
    # Samples Per Voxel 0, the representation's default: the stock Volume's
    # own still-frame distance (issue 28 item 4), checked against the audit's
    # independent statement of it.
    check(rep.SamplesPerVoxel == 0, "%s: the stock Volume's sample distance by default" % label)
    precision = grab(label + "-precision")
    active = rep.GetClientSideObject().GetActiveRepresentation()
    check(active.GetClassName() == "vtkPrecisionVolumeRepresentation", "%s: %s active" % (label, active.GetClassName()))
    mapper = active.GetActor().GetMapper()
    check(mapper.GetLastError() == "", "%s: Precision Volume rendered (%s)" % (label, mapper.GetLastError()))
    check(float(rep.ScalarOpacityUnitDistance) == UNIT_DISTANCE, "%s: unit distance shared with Volume" % label)
    data_object = rep.Input.GetClientSideObject().GetOutputDataObject(0)
    stock_step = vtkRealMapperImage.ParaViewStillSampleDistance(data_object.GetSpacing(), data_object.GetExtent())
    check(mapper.GetLastSampleDistance() == stock_step,
          "%s: it sampled at the stock Volume's step %.6g (%.6g, %.3f per voxel)"
          % (label, stock_step, mapper.GetLastSampleDistance(), mapper.GetLastSamplesPerVoxel()))

    mean_stock, mean_precision = stock.mean(), precision.mean()
    check(mean_stock > 3.0, "%s: the stock Volume shows something (mean %.2f of 255)" % (label, mean_stock))
    snr = snr_db(stock, precision)
    shift = (mean_precision - mean_stock) / mean_stock
    print("%s: Precision Volume fp64 against stock Volume: SNR %.2f dB, mean %.2f -> %.2f (%+.2f%%)"
          % (label, snr, mean_stock, mean_precision, 100.0 * shift))
    check(rep.VoxelOpacityUnitDistance == 0, "%s: ParaView's unit-distance convention by default" % label)
    check(snr >= 30.0, "%s: SNR against the stock Volume %.2f dB >= 30" % (label, snr))
    check(abs(shift) <= 0.02, "%s: mean brightness within 2%% (%+.2f%%)" % (label, 100.0 * shift))

    # The paper's per-voxel convention is one property away and changes the
    # image, so the comparison above can fail.
    rep.VoxelOpacityUnitDistance = 1
    voxel = grab(label + "-voxel")
    snr_voxel = snr_db(stock, voxel)
    shift_voxel = (voxel.mean() - mean_stock) / mean_stock
    print("%s: with VoxelOpacityUnitDistance on: SNR %.2f dB, mean %+.2f%%" % (label, snr_voxel, 100.0 * shift_voxel))
    check(snr_voxel < snr - 3.0 and abs(shift_voxel) > 0.02,
          "%s: the per-voxel convention renders differently (%.2f dB, %+.2f%%)"
          % (label, snr_voxel, 100.0 * shift_voxel))
    rep.VoxelOpacityUnitDistance = 0
    for name, settings, defaults, least in PROPERTY_VARIANTS:
        compare_variant(label, rep, name, settings, defaults, least, precision)
    simple.Hide(source, view)
    return snr


# (name, the properties set on both representations, their values after,
# the least SNR against the stock Volume).
PROPERTY_VARIANTS = [
    ("Nearest", {"InterpolationType": "Nearest"}, {"InterpolationType": "Cubic"}, 25.0),
    # A surface is found where a sample crosses its value, so the step
    # matters: the stock Volume's own still-render step (the default). What is
    # left are pixels at the faces where rays enter: the stock's first sample
    # lies a jittered fraction of a step past the entry, ours at it, so a
    # crossing between those two positions is seen by one and not the other
    # (Python.blend_modes shows the same faces against VTK's GPU mapper
    # without jitter): 21.7 dB on Marschner-Lobb, 19.8 dB on head-mr.
    ("Isosurface", {"BlendMode": "Isosurface", "IsosurfaceValues": "40%,70%"}, {"BlendMode": "Composite"}, 18.0),
    # ParaView's cropping box (CroppingOrigin + bounds x CroppingScale) with
    # VTK's default flags, the sub-volume. The stock Volume's GPU mapper
    # places its planes half a texel off (test_clipping_cropping), so its
    # faces cut a slightly other box than ours.
    ("Cropping", {"UseCropping": 1, "CroppingOrigin": [0.0, 0.0, 0.0], "CroppingScale": [0.8, 0.8, 0.8]},
     {"UseCropping": 0, "CroppingScale": [1.0, 1.0, 1.0]}, 18.0),
    # The material, lit by ParaView's default light kit.
    ("Shade", {"Shade": 1, "Ambient": 0.2, "Diffuse": 0.7, "Specular": 0.3, "SpecularPower": 20.0},
     {"Shade": 0}, 25.0),
]


def compare_variant(label, rep, name, settings, defaults, least, without):
    """With `settings` on the representation: the stock Volume and the
    Precision Volume at fp64 agree, and the setting changes the Precision
    Volume's image (`without`: its image before)."""
    for key, value in settings.items():
        if key == "IsosurfaceValues":  # percentages of the data range
            lo, hi = rep.Input.PointData[rep.ColorArrayName[1]].GetRange()
            value = [lo + float(p.strip("%")) / 100.0 * (hi - lo) for p in value.split(",")]
        setattr(rep, key, value)
    rep.SetRepresentationType("Volume")
    stock = grab("%s-%s-stock" % (label, name))
    rep.SetRepresentationType("Precision Volume")
    precision = grab("%s-%s-precision" % (label, name))
    mapper = rep.GetClientSideObject().GetActiveRepresentation().GetActor().GetMapper()
    check(mapper.GetLastError() == "", "%s %s: Precision Volume rendered (%s)" % (label, name, mapper.GetLastError()))
    snr = snr_db(stock, precision)
    changed = snr_db(without, precision)
    shift = (precision.mean() - stock.mean()) / stock.mean()
    print("%s %s: Precision Volume fp64 against stock Volume: SNR %.2f dB, mean %+.2f%%; "
          "against its own image without it: %.2f dB" % (label, name, snr, 100.0 * shift, changed))
    check(snr >= least, "%s %s: SNR against the stock Volume %.2f dB >= %.0f" % (label, name, snr, least))
    # Honoured, not ignored: the image is nearer the stock Volume's with the
    # setting than its own without it (an ignored setting gives infinity).
    check(changed < snr, "%s %s: the setting changes the image towards the stock Volume's "
          "(%.2f dB to its image without it, %.2f dB to the stock)" % (label, name, changed, snr))
    for key, value in defaults.items():
        setattr(rep, key, value)


# Built-in: Marschner-Lobb 40^3 on [-1, 1]^3 (voxel 2/39, far from 1.745).
compare_scene("marschner-lobb", simple.MarschnerLobb(Resolution=40), "MarschnerLobb")

# Real: the held-out MRI of issue 13 (48x62x42 uint8).
data_dir = data.shared_data_dir()
if not os.path.isdir(data_dir):
    print("SKIP: no shared data folder at %s (set PRECISIONDVR_DATA); the built-in scene ran" % data_dir)
    if not harness._failures:
        harness.leave(77)
else:
    image = data.load("head-mr")
    producer = simple.TrivialProducer()
    producer.GetClientSideObject().SetOutput(image)
    producer.UpdatePipeline()
    compare_scene("head-mr", producer, image.GetPointData().GetScalars().GetName())
finish("test_matches_stock_volume")
