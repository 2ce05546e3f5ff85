"""pvpython: in a ParaView render view, "Precision Volume" at fp64 (53 bits)
gives the stock "Volume" representation's image for the same colour map,
opacity function and ScalarOpacityUnitDistance (ParaView's convention is the
representation's default); the paper's per-voxel convention
(VoxelOpacityUnitDistance on) gives a visibly different one.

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
    rep.SamplesPerVoxel = 2.0
    precision = grab(label + "-precision")
    active = rep.GetClientSideObject().GetActiveRepresentation()
    check(active.GetClassName() == "vtkPrecisionVolumeRepresentation", "%s: %s active" % (label, active.GetClassName()))
    mapper = active.GetActor().GetMapper()
    check(mapper.GetLastError() == "", "%s: Precision Volume rendered (%s)" % (label, mapper.GetLastError()))
    check(float(rep.ScalarOpacityUnitDistance) == UNIT_DISTANCE, "%s: unit distance shared with Volume" % label)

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
    simple.Hide(source, view)
    return snr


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
