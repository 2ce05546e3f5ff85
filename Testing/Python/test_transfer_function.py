"""One transfer-function path (issue 17, defect 4): a colour map and opacity
function as ParaView itself exports them (vtkSMTransferFunctionProxy, the
code behind the colour-map editor's Save and the advisor dock's
GetStateAsPreset) go through vtkPrecisionTransferFunction and come out as
the very functions ParaView shows, in the map's real colour space; the CLI
(precisiondvr.transfer_function) and the landscape filter accept and refuse
the same inputs with the same C++ messages; and all of it reads the same
under a comma-decimal locale (defect 1, Python side: the locale is built
here with localedef)."""
import json
import locale
import os
import subprocess
import tempfile

from paraview import servermanager as sm
from paraview.simple import GetColorTransferFunction, GetOpacityTransferFunction
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import vtkColorTransferFunction

from precisiondvr import transfer_function as TF
from precisiondvr_vtk.PrecisionDVRLandscape import vtkSNRLandscape
from precisiondvr_vtk.PrecisionDVRRendering import vtkPrecisionTransferFunction
from harness import check, finish

tmp = tempfile.mkdtemp()
SAMPLES = [-3.0 + 9.0 * i / 200 for i in range(201)]  # beyond both ends too


def export(preset, opacity_points, name):
    """The colour map and opacity function as ParaView writes them."""
    lut = GetColorTransferFunction(name)
    lut.ApplyPreset(preset, True)
    lut.RescaleTransferFunction(-1.0, 4.5)
    lut.Discretize = 0  # volumes are coloured by the continuous function
    op = GetOpacityTransferFunction(name)
    op.Points = opacity_points
    path = os.path.join(tmp, name + ".json")
    ok = sm.vtkSMTransferFunctionProxy.ExportTransferFunction(lut.SMProxy, op.SMProxy, name, path)
    check(ok, "ParaView exported %s" % preset)
    return lut, op, path


def same_as_paraview(lut, op, path, what):
    """Our functions equal ParaView's own client-side objects at every sample."""
    preset = TF.load(path)
    opacity, colour = TF.build(preset, (0.0, 1.0), grey=False, source=path)
    pv_colour = lut.GetClientSideObject()
    pv_opacity = op.GetClientSideObject()
    worst = 0.0
    for x in SAMPLES:
        a, b = [0.0] * 3, [0.0] * 3
        colour.GetColor(x, a)
        pv_colour.GetColor(x, b)
        worst = max(worst, max(abs(a[k] - b[k]) for k in range(3)), abs(opacity.GetValue(x) - pv_opacity.GetValue(x)))
    check(worst == 0.0, "%s: colour and opacity equal ParaView's at %d points (largest difference %g)"
          % (what, len(SAMPLES), worst))
    hsv = pv_colour.GetColorSpace() == 1  # the wrap flag means something in HSV only
    check(colour.GetColorSpace() == pv_colour.GetColorSpace() and (not hsv or colour.GetHSVWrap() == pv_colour.GetHSVWrap()),
          "%s: colour space %d (wrap %d) kept" % (what, colour.GetColorSpace(), colour.GetHSVWrap()))
    return preset


def run_checks(label):
    lut, op, path = export("Cool to Warm", [-1.0, 0.0, 0.3, 0.2, 2.0, 0.05, 0.5, 0.0, 4.5, 0.8, 0.7, 1.0], "cw" + label)
    preset = same_as_paraview(lut, op, path, "Cool to Warm (Diverging)" + label)
    check(abs(preset["Points"][2] - 0.3) == 0 and preset["Points"][5] == 0.05,
          "midpoint 0.3 and opacity 0.05 read as themselves" + label)
    lut, op, path = export("Viridis (matplotlib)", [-1.0, 0.0, 0.5, 0.0, 4.5, 1.0, 0.5, 0.0], "vi" + label)
    same_as_paraview(lut, op, path, "Viridis" + label)
    lut, op, path = export("Rainbow Uniform", [-1.0, 0.1, 0.5, 0.0, 4.5, 0.2, 0.5, 0.0], "ru" + label)
    same_as_paraview(lut, op, path, "Rainbow Uniform" + label)
    lut.ColorSpace = "HSV"
    lut.HSVWrap = 1
    sm.vtkSMTransferFunctionProxy.ExportTransferFunction(lut.SMProxy, op.SMProxy, "hsv", path)
    same_as_paraview(lut, op, path, "HSV with wrap" + label)

    # The landscape filter takes the same text through the same class.
    f = vtkSNRLandscape()
    with open(path) as fh:
        f.SetTransferFunctionJSON(fh.read())
    tf = vtkPrecisionTransferFunction()
    check(tf.SetFromJSON(open(path).read()), "vtkPrecisionTransferFunction reads ParaView's file" + label)
    key = tf.NodesKeyText(0.0, 1.0, False, False)
    check("|space=HSV+wrap|opacity=-1:0.10000000000000001:0.5:0," in key and "," in key and ";" not in key,
          "key text names the space and the nodes with '.' decimals: %s..." % key[:60] + label)

    # Gray: Rec. 709 luminance of each colour node, clamped, computed once (C++).
    opacity, grey = TF.build({"RGBPoints": [0, 1, 0, 0, 1, 0, 0.5, 1]}, (10.0, 20.0))
    check(grey.GetValue(10.0) == 0.2126 and grey.GetValue(20.0) == 0.7152 * 0.5 + 0.0722,
          "gray nodes are the luminance, on the data range" + label)
    check(vtkPrecisionTransferFunction.GrayOf(1, 1, 1) == 1.0, "GrayOf(1, 1, 1) clamps to 1" + label)
    check(opacity.GetValue(10.0) == 0.0 and opacity.GetValue(20.0) == 1.0,
          "no opacity nodes: ParaView's default ramp" + label)


def run_refusals(label):
    bad = [({"RGBPoints": [0, 0, 0, 0, 1, 1, 1, 1], "ColorSpace": "Bogus"}, "colour space 'Bogus'"),
           ({"RGBPoints": [0, 0, 0, 0, 1, 1, 1, 1], "UseLogScale": 1}, "log scale"),
           ({"RGBPoints": [0, 0, 0, 0], "Points": [0, 0.5, 1.5, 0]}, "midpoint or sharpness"),
           ({"RGBPoints": [0, 0, 0, 0], "Points": [0, 2.0, 0.5, 0]}, "outside [0, 1]"),
           ({"RGBPoints": [1, 0, 0, 0, 0, 1, 1, 1]}, "sorted"),
           ({"Points": [0, 0, 0.5, 0]}, "RGBPoints")]
    for preset, needle in bad:
        messages = []
        try:
            TF.build(preset, (0.0, 1.0))
        except TF.TransferFunctionError as e:
            messages.append(str(e))
        tf = vtkPrecisionTransferFunction()
        if not tf.SetFromJSON(json.dumps(preset)):
            messages.append(tf.GetLastError())
        check(len(messages) == 2 and all(needle in m for m in messages) and messages[1] in messages[0],
              "refused with the same message by the CLI and the C++ class (%s): %s" % (needle, messages) + label)


def enter_comma_locale():
    locales = os.path.join(tmp, "locales")
    os.makedirs(locales)
    made = subprocess.run(["localedef", "-i", "de_DE", "-f", "UTF-8", os.path.join(locales, "de_DE.UTF-8")],
                          capture_output=True)
    os.environ["LOCPATH"] = locales
    try:
        locale.setlocale(locale.LC_ALL, "de_DE.UTF-8")
    except locale.Error as e:
        return "setlocale failed (%s; localedef exit %d)" % (e, made.returncode)
    return locale.localeconv()["decimal_point"]


run_checks("")
run_refusals("")
point = enter_comma_locale()
check(point == ",", "comma-decimal locale entered (decimal point %r)" % point)
run_checks(" [de_DE]")
run_refusals(" [de_DE]")
finish("test_transfer_function")
