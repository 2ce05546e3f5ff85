"""Transfer functions: ParaView's own colour-map JSON and built-in presets.

ParaView's colour-map editor saves a JSON list of presets; each has
"RGBPoints" (x, r, g, b quadruples), optionally "Points" (opacity: x, a,
midpoint, sharpness quadruples) and "ColorSpace". A user can bring a transfer
function from the GUI with no conversion.
"""
import json
import os

# Presets on a normalized [0, 1] data range, scaled to the data on use. The
# paper's two kinds: a wide low-opacity envelope ("transparent") and a narrow
# high-opacity one ("iso-surface-like"), plus a coloured one. They live in
# Data/TransferFunctions as ParaView preset files (the colour-map editor's
# "Import Presets" reads them), copied next to this module by the build.
_PRESET_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "presets")


def _load_presets():
    out = {}
    for name in sorted(os.listdir(_PRESET_DIR)) if os.path.isdir(_PRESET_DIR) else []:
        if name.endswith(".json"):
            with open(os.path.join(_PRESET_DIR, name)) as f:
                out[name[:-5]] = json.load(f)[0]
    if not out:
        raise ImportError("precisiondvr: no transfer-function presets in %s (a broken build tree?)" % _PRESET_DIR)
    return out


PRESETS = _load_presets()


class TransferFunctionError(ValueError):
    """A transfer function that cannot be used, with the reason."""


def _checked(text, source):
    """The C++ reader of ParaView colour-map JSON (vtkPrecisionTransferFunction,
    over Base/IO/ColourMapJson): the one parser and validator the CLI, the
    landscape filter and the advisor share."""
    from precisiondvr_vtk.PrecisionDVRRendering import vtkPrecisionTransferFunction
    tf = vtkPrecisionTransferFunction()
    if not tf.SetFromJSON(text):
        raise TransferFunctionError("%s: %s" % (source, tf.GetLastError()))
    return tf


def _text_of(preset, source):
    if not isinstance(preset, dict):
        raise TransferFunctionError("%s: a preset must be a JSON object" % source)
    # allow_nan=False: the C++ reader refuses NaN and infinities by name
    # instead of Python writing tokens that are not JSON.
    try:
        return json.dumps({k: v for k, v in preset.items() if not k.startswith("_")}, allow_nan=False)
    except ValueError:
        raise TransferFunctionError("%s: a node has a non-finite value" % source)


def json_of(preset, source="transfer function"):
    """(ParaView colour-map JSON text, normalized) of a preset dict as load()
    gives it: built-in presets are on [0, 1] of the data range, a user's
    file in data units."""
    return _text_of(preset, source), not preset.get("_absolute", False)


def parse(preset, source="transfer function"):
    """Validate one preset dict; returns (rgb_nodes, opacity_nodes, colour_space)."""
    _checked(_text_of(preset, source), source)
    rgb = [list(map(float, preset["RGBPoints"][i:i + 4])) for i in range(0, len(preset["RGBPoints"]), 4)]
    opacity = None
    if "Points" in preset:
        opacity = [list(map(float, preset["Points"][i:i + 4])) for i in range(0, len(preset["Points"]), 4)]
    return rgb, opacity, preset.get("ColorSpace", "RGB")


def load(path_or_name):
    """A preset by built-in name, or the first preset of a ParaView TF JSON file."""
    if path_or_name in PRESETS:
        return dict(PRESETS[path_or_name])
    try:
        with open(path_or_name, "rb") as f:
            raw = f.read()
    except FileNotFoundError:
        raise TransferFunctionError("transfer function '%s' is neither a preset (%s) nor an existing file"
                                    % (path_or_name, ", ".join(sorted(PRESETS))))
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise TransferFunctionError("%s: not UTF-8 text (%s)" % (path_or_name, e))
    _checked(text, path_or_name)  # every message comes from the C++ reader
    doc = json.loads(text)
    doc = dict(doc[0] if isinstance(doc, list) else doc)
    doc["_absolute"] = True  # saved by ParaView in data units
    return doc


def build(preset, data_range, grey=True, source="transfer function"):
    """vtkPiecewiseFunction opacity and grey or RGB colour function.

    Built-in presets (absolute=False) are on [0, 1] and scaled to data_range;
    a user's JSON is taken in data units as saved by ParaView. Built by
    vtkPrecisionTransferFunction, exactly as the landscape filter builds it.
    """
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    from vtkmodules.vtkRenderingCore import vtkDiscretizableColorTransferFunction

    tf = _checked(_text_of(preset, source), source)
    lo, hi = data_range
    op = vtkPiecewiseFunction()
    colour = vtkPiecewiseFunction() if grey else vtkDiscretizableColorTransferFunction()
    ok = tf.Build(float(lo), float(hi), not preset.get("_absolute", False), bool(grey), op,
                  colour if grey else None, None if grey else colour)
    if not ok:
        raise TransferFunctionError("%s: %s" % (source, tf.GetLastError()))
    return op, colour
