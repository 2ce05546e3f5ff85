"""The scene descriptors in C++ (vtkPrecisionSceneDescriptors over
Base/Study/SceneDescriptors) against the Python that trained the
descriptor mean model (precisiondvr.descriptors), on several scenes: three
data types, the three presets and a ParaView colour-map file in data units,
a transfer function without opacity (opaque), a flat volume (no gradient)
and one the transfer function hides; then the descriptor mean model's
parameters (vtkPrecisionErrorModel::SetFromSceneDescriptors, the shipped
model compiled in) against descriptors.scene_parameters with the file."""
import json
import math
import os
import tempfile

import numpy as np

from precisiondvr import descriptors as D
from precisiondvr import transfer_function as TF
from precisiondvr_vtk.PrecisionDVRFilters import vtkMarschnerLobbSource, vtkSheppLoganSource
from precisiondvr_vtk.PrecisionDVRLandscape import vtkPrecisionErrorModel, vtkPrecisionSceneDescriptors
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkImagingCore import vtkImageShiftScale
from vtkmodules.util.numpy_support import numpy_to_vtk

from harness import check, finish


def source(kind, resolution):
    s = vtkMarschnerLobbSource() if kind == "ml" else vtkSheppLoganSource()
    s.SetResolution(resolution)
    s.Update()
    return s.GetOutput()


def as_type(image, vtk_type):
    lo, hi = image.GetPointData().GetScalars().GetRange()
    cast = vtkImageShiftScale()
    cast.SetInputData(image)
    cast.SetShift(-lo)
    cast.SetScale((255.0 if vtk_type == 3 else 65535.0) / (hi - lo))
    cast.SetOutputScalarType(vtk_type)
    cast.ClampOverflowOn()
    cast.Update()
    return cast.GetOutput()


def flat(n):
    image = vtkImageData()
    image.SetDimensions(n, n, 1)
    values = np.linspace(0.0, 1.0, n * n)
    array = numpy_to_vtk(values, deep=True)
    array.SetName("ramp")
    image.GetPointData().SetScalars(array)
    return image


def preset(name):
    text, normalized = TF.json_of(TF.load(name))
    return text, normalized


ml = source("ml", 40)
# A colour map as ParaView saves it (data units), around the Marschner-Lobb values.
user = json.dumps([{"ColorSpace": "RGB", "Name": "user", "RGBPoints": [0.0, 0, 0, 0, 0.6, 1, 0.5, 0, 1.0, 1, 1, 1],
                    "Points": [0.0, 0.0, 0.5, 0.0, 0.35, 0.0, 0.5, 0.0, 0.5, 0.8, 0.5, 0.0, 1.0, 0.1, 0.5, 0.0]}])
opaque = json.dumps([{"ColorSpace": "RGB", "Name": "no opacity", "RGBPoints": [0.0, 0, 0, 0, 1.0, 1, 1, 1]}])
hidden = json.dumps([{"ColorSpace": "RGB", "RGBPoints": [0.0, 0, 0, 0, 1.0, 1, 1, 1],
                      "Points": [0.0, 0.0, 0.5, 0.0, 1.0, 0.0, 0.5, 0.0]}])
scenes = [
    ("marschner-lobb double, transparent", ml) + preset("transparent"),
    ("marschner-lobb double, iso", ml) + preset("iso"),
    ("marschner-lobb double, colour", ml) + preset("colour"),
    ("marschner-lobb uint8, iso", as_type(ml, 3)) + preset("iso"),
    ("marschner-lobb uint16, transparent", as_type(ml, 5)) + preset("transparent"),
    ("shepp-logan, transparent", source("sl", 48)) + preset("transparent"),
    ("marschner-lobb, a colour map in data units", ml, user, False),
    ("marschner-lobb, no opacity function (opaque)", ml, opaque, False),
    ("flat 2-D ramp, iso (no gradient)", flat(33)) + preset("iso"),
    ("marschner-lobb, everything transparent", ml, hidden, False),
]
worst = 0.0
for label, image, tf_text, normalized in scenes:
    py = D.scene_descriptors(image, tf_text, normalized)
    text = vtkPrecisionSceneDescriptors.Compute(image, "", tf_text, normalized)
    check(text != "", "%s: C++ computed the descriptors (%s)"
          % (label, vtkPrecisionSceneDescriptors.GetLastComputeError() or "ok"))
    cpp = json.loads(text) if text else {}
    differences = {}
    for name in D.NAMES:
        a, b = py[name], cpp.get(name, float("nan"))
        # numpy sums pairwise, C++ in order: the last few bits may differ.
        rel = abs(a - b) / max(abs(a), 1e-300) if a != b else 0.0
        differences[name] = rel
        worst = max(worst, rel if math.isfinite(rel) else 1.0)
    check(all(d <= 1e-9 for d in differences.values()),
          "%s: C++ and Python agree (%s)" % (label, ", ".join("%s %.4g" % (n, py[n]) for n in D.NAMES)))
    # The descriptor mean model: the shipped model, compiled in, against the file.
    params, _ = D.scene_parameters(D.load(D.default_model_path()), image, tf_text, normalized)
    m = vtkPrecisionErrorModel()
    check(m.SetFromSceneDescriptors(text) and m.GetKind() == "descriptor" and m.GetForm() == "octave",
          "%s: the descriptor mean model is an octave model of kind descriptor" % label)
    off = max(abs(m.GetParameter(k) - v) / max(abs(v), 1e-12) for k, v in params.items())
    check(off <= 1e-9, "%s: its parameters are the Python model's (largest relative difference %.2g)" % (label, off))
print("largest relative difference of a descriptor: %.3g" % worst)
check(vtkPrecisionSceneDescriptors.Compute(ml, "no-such-array", preset("iso")[0], True) == "" and
      "no-such-array" in vtkPrecisionSceneDescriptors.GetLastComputeError(),
      "an unknown array is refused by name (%s)" % vtkPrecisionSceneDescriptors.GetLastComputeError())
m = vtkPrecisionErrorModel()
check(not m.SetFromSceneDescriptors('{"log2_l": 5}') and "log2_depth" in m.GetLastError(),
      "incomplete descriptors are refused (%s)" % m.GetLastError())
finish("test_descriptors")
