"""Transfer functions: ParaView's own colour-map JSON and built-in presets.

ParaView's colour-map editor saves a JSON list of presets; each has
"RGBPoints" (x, r, g, b quadruples), optionally "Points" (opacity: x, a,
midpoint, sharpness quadruples) and "ColorSpace". A user can bring a transfer
function from the GUI with no conversion.
"""
import json
import math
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


def _quads(values, width, key, source):
    if not isinstance(values, list) or len(values) == 0 or len(values) % width:
        raise TransferFunctionError(
            "%s: '%s' must be a non-empty list of %d-tuples (got %s values)"
            % (source, key, width, len(values) if isinstance(values, list) else type(values).__name__))
    out = []
    for i in range(0, len(values), width):
        row = values[i:i + width]
        for v in row:
            if not isinstance(v, (int, float)) or isinstance(v, bool) or not math.isfinite(v):
                raise TransferFunctionError("%s: '%s' node %d has a non-finite or non-numeric value %r"
                                            % (source, key, i // width, v))
        out.append([float(v) for v in row])
    for j in range(1, len(out)):
        if not out[j][0] > out[j - 1][0]:
            raise TransferFunctionError("%s: '%s' nodes must be sorted by increasing x: node %d at %g follows %g"
                                        % (source, key, j, out[j][0], out[j - 1][0]))
    return out


def parse(preset, source="transfer function"):
    """Validate one preset dict; returns (rgb_nodes, opacity_nodes, colour_space)."""
    if not isinstance(preset, dict):
        raise TransferFunctionError("%s: a preset must be a JSON object" % source)
    if "RGBPoints" not in preset:
        raise TransferFunctionError("%s: missing key 'RGBPoints' (ParaView colour-map JSON)" % source)
    rgb = _quads(preset["RGBPoints"], 4, "RGBPoints", source)
    for j, n in enumerate(rgb):
        if not all(0.0 <= c <= 1.0 for c in n[1:]):
            raise TransferFunctionError("%s: RGBPoints node %d has a colour outside [0, 1]" % (source, j))
    opacity = None
    if "Points" in preset:
        opacity = _quads(preset["Points"], 4, "Points", source)
        for j, n in enumerate(opacity):
            if not 0.0 <= n[1] <= 1.0:
                raise TransferFunctionError("%s: opacity node %d is %g, outside [0, 1]" % (source, j, n[1]))
    space = preset.get("ColorSpace", "RGB")
    return rgb, opacity, space


def load(path_or_name):
    """A preset by built-in name, or the first preset of a ParaView TF JSON file."""
    if path_or_name in PRESETS:
        return dict(PRESETS[path_or_name])
    try:
        with open(path_or_name) as f:
            doc = json.load(f)
    except FileNotFoundError:
        raise TransferFunctionError("transfer function '%s' is neither a preset (%s) nor an existing file"
                                    % (path_or_name, ", ".join(sorted(PRESETS))))
    except json.JSONDecodeError as e:
        raise TransferFunctionError("%s: not valid JSON (%s)" % (path_or_name, e))
    if isinstance(doc, list):
        if not doc:
            raise TransferFunctionError("%s: the preset list is empty" % path_or_name)
        doc = doc[0]
    parse(doc, path_or_name)
    doc = dict(doc)
    doc["_absolute"] = True  # saved by ParaView in data units
    return doc


def build(preset, data_range, grey=True, source="transfer function"):
    """vtkPiecewiseFunction opacity and grey or RGB colour function.

    Built-in presets (absolute=False) are on [0, 1] and scaled to data_range;
    a user's JSON is taken in data units as saved by ParaView.
    """
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    from vtkmodules.vtkRenderingCore import vtkColorTransferFunction

    rgb, opacity, space = parse(preset, source)
    absolute = preset.get("_absolute", False)
    lo, hi = data_range

    def x_of(v):
        return v if absolute else lo + v * (hi - lo)

    op = vtkPiecewiseFunction()
    if opacity is None:
        # ParaView saves colour maps without opacity: a linear ramp, as its default.
        op.AddPoint(x_of(rgb[0][0]), 0.0)
        op.AddPoint(x_of(rgb[-1][0]), 1.0)
    else:
        for x, a, mid, sharp in opacity:
            op.AddPoint(x_of(x), a, mid, sharp)
    if grey:
        colour = vtkPiecewiseFunction()
        for x, r, g, b in rgb:
            # Luminance of the colour: the paper renders greyscale.
            colour.AddPoint(x_of(x), min(1.0, max(0.0, 0.2126 * r + 0.7152 * g + 0.0722 * b)))
    else:
        colour = vtkColorTransferFunction()
        colour.SetColorSpaceToRGB()
        if space.lower() == "lab":
            colour.SetColorSpaceToLab()
        elif space.lower() == "diverging":
            colour.SetColorSpaceToDiverging()
        elif space.lower() == "hsv":
            colour.SetColorSpaceToHSV()
        for x, r, g, b in rgb:
            colour.AddRGBPoint(x_of(x), r, g, b)
    return op, colour
