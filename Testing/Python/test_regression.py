"""Regression images in VTK's idiom: (1) the float image of a fixed scene
against a stored float baseline (an SNR threshold: this is what the
precision study depends on); (2) a ParaView view screenshot against a PNG
baseline with vtkImageDifference, as vtkRegressionTestImage does (GL output
varies with drivers, so it gets VTK's usual tolerance).

  pvpython test_regression.py BASELINE_DIR [--generate]
"""
import os
import sys

from paraview import simple
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOXML import vtkXMLImageDataReader
from vtkmodules.vtkImagingCore import vtkImageDifference  # noqa: F401 (module may vary)

from precisiondvr import data, paraview_support
from precisiondvr import render as R
from precisiondvr import transfer_function as TF
from harness import check, finish, plain_view

baseline_dir = sys.argv[1]
generate = "--generate" in sys.argv

# (1) Float image: Marschner-Lobb, p = 8, q = 8, s = 2, 64x64.
image = data.marschner_lobb()
op, col = TF.build(TF.load("transparent"), image.GetPointData().GetScalars().GetRange(0))
cam = R.default_camera(image, (1.0, 1.0, 2.0))
settings = {"Precision": 8, "Quantization": 8, "SamplesPerVoxel": 2.0}
result, _, _ = R.render(image, op, col, cam, (64, 64), settings)
float_baseline = os.path.join(baseline_dir, "marschner_lobb_p8_q8_s2_64.vti")
if generate:
    R.write_vti(result, float_baseline)
reader = vtkXMLImageDataReader()
reader.SetFileName(float_baseline)
reader.Update()
f = R.fidelity(reader.GetOutput(), result)
check(f["snr_db"] >= 120.0, "float image vs baseline: SNR %s (threshold 120 dB), identical bits: %s"
      % (R.format_snr(f["snr_db"]), f["identical"]))
# The same scene at p = 9 must NOT pass: the check can fail.
other, _, _ = R.render(image, op, col, cam, (64, 64), dict(settings, Precision=9))
g = R.fidelity(reader.GetOutput(), other)
check(g["snr_db"] < 60.0, "a p = 9 image is told apart from the p = 8 baseline (SNR %s)" % R.format_snr(g["snr_db"]))

# (2) ParaView screenshot of the Precision Volume representation.
paraview_support.load_plugin()
src = simple.MarschnerLobb()
view = plain_view([200, 200])
rep = paraview_support.show_precision_volume(src, view, Precision=8, SamplesPerVoxel=2.0)
rep.SetScalarBarVisibility(view, False)
view.CameraPosition = [2.0, 2.0, 4.0]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraViewAngle = 30.0
simple.Render(view)
png = os.path.join(baseline_dir, "precision_volume_p8.png")
shot = os.path.join(os.environ.get("TMPDIR", "/tmp"), "precisiondvr_precision_volume_p8_%d.png" % os.getpid())
simple.SaveScreenshot(shot, view, ImageResolution=[200, 200])
if generate:
    os.replace(shot, png)
    shot = png


def read_png(path):
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


from vtkmodules.vtkImagingCore import vtkImageDifference as _Diff  # noqa: E402
diff = _Diff()
diff.SetInputData(read_png(shot))
diff.SetImageData(read_png(png))
diff.Update()
check(diff.GetThresholdedError() <= 10.0,
      "screenshot vs baseline: thresholded error %.3f (VTK's default limit 10)" % diff.GetThresholdedError())
if not generate:
    os.unlink(shot)
finish("test_regression")
