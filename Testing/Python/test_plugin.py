"""pvpython: the plugin loads, its sources and filters work, and the
"Precision Volume" representation renders with p, q, s as properties."""
import math

from paraview import simple
from paraview import servermanager as sm

from precisiondvr import paraview_support

from harness import check, finish


plugin_file = paraview_support.load_plugin()

# The plugin finds the installation it belongs to (here the build tree) from
# its own file: the launcher and the packages beside it
# (Plugin/PrecisionDVRInstallation.h; Install.relocated checks an install).
import ctypes  # noqa: E402
import os  # noqa: E402
from precisiondvr import installation  # noqa: E402
lookup = ctypes.CDLL(plugin_file).PrecisionDVRInstallationPath
lookup.restype = ctypes.c_char_p
lookup.argtypes = [ctypes.c_char_p]
check(lookup(b"prefix").decode() == os.path.realpath(installation.PREFIX), "the plugin's prefix is the package's: %s" % lookup(b"prefix"))
check(os.access(lookup(b"command-line").decode(), os.X_OK), "the plugin finds the launcher: %s" % lookup(b"command-line"))
check(os.path.isfile(os.path.join(lookup(b"python").decode(), "precisiondvr", "__init__.py")),
      "the plugin finds the Python package: %s" % lookup(b"python"))
ml = simple.MarschnerLobb(Resolution=24)
ml.UpdatePipeline()
info = ml.GetDataInformation()
check(info.GetNumberOfPoints() == 24 ** 3, "MarschnerLobb source gives 24^3 points")
rng = ml.PointData["MarschnerLobb"].GetRange()
check(0.0 <= rng[0] < 0.1 and 0.9 < rng[1] <= 1.0, "Marschner-Lobb values span [0, 1] (%g, %g)" % rng)

sl = simple.SheppLogan(Resolution=32)
sl.UpdatePipeline()
check(sl.PointData["SheppLogan"].GetRange()[1] == 1.0, "Shepp-Logan maximum density is 1")

qz = simple.FixedPointQuantizer(Input=ml, Bits=3)
qz.UpdatePipeline()
values = sm.Fetch(qz).GetPointData().GetScalars()
distinct = {round(values.GetValue(i), 12) for i in range(values.GetNumberOfTuples())}
check(len(distinct) <= 8, "3-bit quantization leaves at most 8 levels (%d)" % len(distinct))

view = simple.CreateRenderView()
view.ViewSize = [120, 120]
view.OrientationAxesVisibility = 0
rep = paraview_support.show_precision_volume(ml, view, Precision=10, SamplesPerVoxel=1.5)
check(rep.Representation == "Precision Volume", "representation type is 'Precision Volume'")
check(rep.ColorArrayName[1] == "MarschnerLobb", "colour array chosen: %s" % (rep.ColorArrayName,))
bar = simple.GetScalarBar(rep.LookupTable, view)
check(bar.Visibility == 1, "scalar bar shown")
check(rep.Precision == 10 and rep.SamplesPerVoxel == 1.5, "p and s exposed as properties")
simple.ResetCamera(view)
simple.Render(view)

# The representation's mapper really is the precision mapper and rendered.
vtkrep = rep.GetClientSideObject()
import precisiondvr_vtk.PrecisionDVRRendering  # noqa: F401 (wraps the mapper class)
active = rep.GetClientSideObject().GetActiveRepresentation()
check(active.GetClassName() == "vtkPrecisionVolumeRepresentation", "active representation %s" % active.GetClassName())
mapper = active.GetActor().GetMapper()
check(mapper.GetClassName() == "vtkPrecisionVolumeMapper", "mapper class %s" % mapper.GetClassName())
check(mapper.GetRenderSettings().GetPrecision() == 10, "precision forwarded to the mapper")
img = mapper.GetOutputImage()
dims = img.GetDimensions()
check(dims[0] == 120 and dims[1] == 120, "mapper image matches the view size %s" % (dims,))
alpha = img.GetPointData().GetScalars().GetRange(3)
check(alpha[1] > 0.1, "something was rendered (max alpha %g)" % alpha[1])
check(mapper.GetLastError() == "", "no render error")

# Changing p re-renders with different bits.
rep.Precision = 4
simple.Render(view)
alpha4 = mapper.GetOutputImage().GetPointData().GetScalars().GetRange(3)
check(mapper.GetRenderSettings().GetPrecision() == 4 and alpha4 != alpha, "p = 4 renders differently (%s vs %s)" % (alpha4, alpha))

# A renderer profile on the representation: the view shows the profile's
# image, exactly what vtkPipelineProfileRenderer makes of the same scene.
from precisiondvr_vtk.PrecisionDVRRendering import vtkPipelineProfileRenderer
from vtkmodules.util.numpy_support import vtk_to_numpy
rep.RendererProfile = "vtk-gpu"
rep.RendererProfileSettings = "table=2048"
simple.Render(view)
check(mapper.GetRenderSettings().GetRendererProfile() == "vtk-gpu" and mapper.GetLastError() == "",
      "RendererProfile reaches the mapper (%s)" % mapper.GetLastError())
shown = vtk_to_numpy(mapper.GetOutputImage().GetPointData().GetScalars()).copy()
direct = vtkPipelineProfileRenderer()
direct.SetProfile("vtk-gpu")
direct.SetProfileSettings("table=2048")
spacing = sm.Fetch(ml).GetSpacing()
direct.SetSampleDistance(min(spacing) / rep.SamplesPerVoxel)
check(direct.ComputeImage(sm.Fetch(ml), active.GetActor().GetProperty(), view.GetClientSideObject().GetActiveCamera(), 120, 120),
      "the profile renderer renders the same scene (%s)" % direct.GetLastError())
expected = vtk_to_numpy(direct.GetOutputImage().GetPointData().GetScalars())
check(shown.shape == expected.shape and (shown == expected).all() and (shown * 255 % 1 == 0).all(),
      "the view's image is the vtk-gpu profile's, 8-bit values (max %.3f)" % shown.max())
rep.RendererProfileSettings = "table=1"
simple.Render(view)
check("table '1'" in mapper.GetLastError(), "a bad profile setting is reported (%s)" % mapper.GetLastError())
rep.RendererProfile = "idealized (the formats below)"
rep.RendererProfileSettings = ""
simple.Render(view)
check(mapper.GetRenderSettings().GetRendererProfile() == "" and mapper.GetLastError() == "", "back to the idealized pipeline")

# By default (Samples Per Voxel 0) a still frame samples where the stock
# Volume does (issue 28 item 4): VTK's SpacingAdjustedSampleDistance as VTK's
# GPU mapper takes it, float((sx + sy + sz) / 6 f), f = 0.01 + 0.99 N / 100
# below N = (cells_x cells_y cells_z)^0.333 = 100, computed here on its own.
import numpy as np  # noqa: E402
from vtkmodules.util.numpy_support import numpy_to_vtk as to_vtk  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkImageData  # noqa: E402
for n_side, spacing in ((24, (1.0, 1.0, 1.0)), (120, (1.0, 1.0, 1.0)), (40, (1.0, 0.5, 2.0))):
    image = vtkImageData()
    image.SetDimensions(n_side, n_side, n_side)
    image.SetSpacing(*spacing)
    values = to_vtk(np.random.default_rng(n_side).random(n_side ** 3), deep=True)
    values.SetName("values")
    image.GetPointData().SetScalars(values)
    producer = simple.TrivialProducer()
    producer.GetClientSideObject().SetOutput(image)
    producer.UpdatePipeline()
    default_rep = paraview_support.show_precision_volume(producer, view, Precision=24)
    check(default_rep.SamplesPerVoxel == 0.0, "the representation's default s is 0 (the stock's distance)")
    simple.ResetCamera(view)
    simple.Render(view)
    active_rep = default_rep.GetClientSideObject().GetActiveRepresentation()
    default_mapper = active_rep.GetActor().GetMapper()
    cells = float((n_side - 1) ** 3) ** 0.333
    d = sum(spacing) / 6.0 * (0.01 + 0.99 * cells / 100 if cells < 100 else 1.0)
    want = float(np.float32(d))
    check(default_mapper.GetLastSampleDistance() == want and default_mapper.GetLastError() == "",
          "%d^3, spacing %s: a still frame samples at the stock distance %.6g (%.6g, %.3g per voxel; %s)"
          % (n_side, spacing, want, default_mapper.GetLastSampleDistance(), default_mapper.GetLastSamplesPerVoxel(),
             default_mapper.GetLastError()))
    # What the advisor dock reads: the representation's information property.
    default_rep.SMProxy.UpdatePropertyInformation()
    still_s = default_rep.SMProxy.GetProperty("StillSamplesPerVoxel").GetElement(0)
    check(abs(still_s - min(spacing) / want) < 1e-12 and still_s == default_mapper.GetStillSamplesPerVoxel(),
          "and says so in samples per voxel (%.6g)" % still_s)
    default_rep.SamplesPerVoxel = 3.0
    simple.Render(view)
    check(default_mapper.GetLastSampleDistance() == min(spacing) / 3.0,
          "Samples Per Voxel 3 takes the smallest spacing / 3 (%.6g)" % default_mapper.GetLastSampleDistance())
    simple.Hide(producer, view)

# Fidelity filter through the proxy layer: identical inputs give +inf.
fid = simple.ImageFidelity(Input=ml, Test=ml)
fid.UpdatePipeline()
snr = sm.Fetch(fid).GetColumnByName("SNR_dB").GetValue(0)
check(math.isinf(snr) and snr > 0, "ImageFidelity of identical inputs is +inf (%s)" % snr)

# The shipped transfer-function presets (Data/TransferFunctions) import into
# ParaView's colour-map editor and give the opacity nodes the CLI uses.
import json
import os
from precisiondvr import transfer_function as TF
for name, preset in sorted(TF.PRESETS.items()):
    path = os.path.join(os.path.dirname(TF.__file__), "presets", name + ".json")
    check(simple.ImportPresets(path) is not False, "ParaView imports preset file %s" % path)
    lut = simple.GetColorTransferFunction("preset_check_" + name)
    pwf = simple.GetOpacityTransferFunction("preset_check_" + name)
    lut.ApplyPreset(preset["Name"], True)
    pwf.ApplyPreset(preset["Name"], True)
    check(list(pwf.Points) == [float(v) for v in preset["Points"]],
          "preset %s: ParaView's opacity nodes equal the file's (%s)" % (name, list(pwf.Points)[:8]))
    check(list(lut.RGBPoints) == [float(v) for v in preset["RGBPoints"]],
          "preset %s: ParaView's colour nodes equal the file's" % name)

finish("test_plugin")
