"""The command line's argument types and the render options every imaging
command shares. Each type turns one argument into a value or into an
argparse error that says what was expected."""
import argparse
import math

from .. import transfer_function as TF


class UsageError(ValueError):
    """The command line asks for something that cannot be done (exit code 2)."""
    pass


def _precision(text):
    try:
        p = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError("precision %r is not an integer number of bits" % text)
    if not 2 <= p <= 4096:
        raise argparse.ArgumentTypeError("precision p=%d is outside the supported 2..4096 bits" % p)
    return p


def _rate(text):
    try:
        s = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError("sampling rate %r is not a number" % text)
    if not (math.isfinite(s) and s > 0):
        raise argparse.ArgumentTypeError("sampling rate s=%s must be a positive number of samples per voxel" % text)
    return s


def _numbers3(text):
    """Three finite numbers x,y,z, or None."""
    try:
        v = [float(x) for x in text.split(",")]
    except ValueError:
        return None
    return v if len(v) == 3 and all(math.isfinite(x) for x in v) else None


def _point3(text):
    """A point x,y,z (zero is fine)."""
    v = _numbers3(text)
    if v is None:
        raise argparse.ArgumentTypeError("%r must be three numbers x,y,z" % text)
    return v


def _vector3(text):
    v = _numbers3(text)
    if v is None or not any(v):
        raise argparse.ArgumentTypeError("camera direction %r must be three numbers x,y,z, not all zero" % text)
    return v


def _settings_class():
    from precisiondvr_vtk.PrecisionDVRRendering import vtkPrecisionRenderSettings
    return vtkPrecisionRenderSettings


def render_setting_table():
    """The render settings as Base/Settings/RenderSettings.h declares them:
    (name, kind, flag, meaning, default text) per setting, in order."""
    S = _settings_class()
    return [(S.GetSettingName(i), S.GetSettingKind(i), S.GetSettingFlag(i), S.GetSettingMeaning(i),
             S.GetSettingDefault(i)) for i in range(S.GetNumberOfSettings())]


def format_names():
    """The named formats, in the order of NumberFormat's table (fp64 first)."""
    S = _settings_class()
    return tuple(S.GetFormatNameOfIndex(i) for i in range(1, S.GetNumberOfFormats() + 1))


def pipeline_preset_names():
    """The pipeline presets Format also takes (fp16-fp32-addressing, ...),
    after the formats in the settings' enumeration."""
    S = _settings_class()
    n = S.GetNumberOfFormats()
    return tuple(S.GetFormatNameOfIndex(i) for i in range(n + 1, n + S.GetNumberOfPipelinePresets() + 1))


FORMATS = format_names()
PRESETS = pipeline_preset_names()
BACKENDS = {"automatic": 0, "mpfr": 1, "fast": 2}
# The settings of a renderer profile: only the commands that render
# through one take them (add_profile_options).
PROFILE_SETTINGS = ("RendererProfile", "RendererProfileSettings")


def _format(text):
    if text not in FORMATS:
        raise argparse.ArgumentTypeError("unknown format %r (known: %s)" % (text, ", ".join(FORMATS)))
    return text


def _format_or_preset(text):
    if text not in FORMATS + PRESETS:
        raise argparse.ArgumentTypeError("unknown format or preset %r (known: %s)" % (text, ", ".join(FORMATS + PRESETS)))
    return text


def _typed(kind, text):
    """A setting's text (already checked by the settings) as a Python value."""
    if kind in ("int", "long"):
        return int(text)
    if kind == "real":
        return float(text)
    if kind == "bool":
        return text == "1"
    return text


def _setting_type(name, kind):
    """An argparse type that the render settings themselves check (their
    message names the setting and the problem)."""
    def parse(text):
        settings = _settings_class()()
        if not settings.SetSettingFromText(name, text):
            raise argparse.ArgumentTypeError(settings.GetLastError())
        return _typed(kind, settings.GetSettingText(name))
    parse.__name__ = name  # argparse names the type in its messages
    return parse


def _add_setting_options(p, names):
    """One --flag per render setting in `names`, with the table's meaning and
    default: a setting added to the table is an option here without a line."""
    for name, kind, flag, meaning, default in render_setting_table():
        if name not in names:
            continue
        if kind == "bool":
            p.add_argument("--" + flag, dest=flag.replace("-", "_"), action=argparse.BooleanOptionalAction,
                           default=default == "1", help="%s (default %s)" % (meaning, "on" if default == "1" else "off"))
            continue
        shown = (" (default %s)" % default) if default else ""
        p.add_argument("--" + flag, dest=flag.replace("-", "_"), type=_setting_type(name, kind),
                       default=_typed(kind, default), help=meaning + shown)


def _size(text):
    try:
        parts = [int(x) for x in text.lower().split("x")]
    except ValueError:
        parts = []
    if len(parts) == 1:
        parts = parts * 2
    if len(parts) != 2 or not all(1 <= x <= 16384 for x in parts):
        raise argparse.ArgumentTypeError("image size %r must be N or WxH with 1..16384 pixels" % text)
    return parts


def _int_range(text):
    parts = text.split(":")
    try:
        v = [int(x) for x in parts]
    except ValueError:
        v = []
    if len(v) not in (2, 3) or (len(v) == 3 and v[2] < 1) or v[0] > v[1]:
        raise argparse.ArgumentTypeError("range %r must be FIRST:LAST or FIRST:LAST:STEP with FIRST <= LAST "
                                         "and STEP >= 1" % text)
    return v if len(v) == 3 else v + [1]


def _real_range(text):
    parts = text.split(":")
    try:
        v = [float(x) for x in parts]
    except ValueError:
        v = []
    if len(v) not in (2, 3) or not all(math.isfinite(x) for x in v) or v[0] > v[1] or v[0] <= 0 \
            or (len(v) == 3 and v[2] <= 0):
        raise argparse.ArgumentTypeError("sampling-rate range %r must be FIRST:LAST[:STEP] with 0 < FIRST <= LAST "
                                         "and STEP > 0" % text)
    return v if len(v) == 3 else v + [1.0]


def add_render_options(p):
    p.add_argument("--data", default="marschner-lobb",
                   help="catalogue name (see 'precision-dvr data') or a .vti/.mhd/.vtk/.slc/.dat/.raw[.gz] file")
    p.add_argument("--tf", default="transparent",
                   help="transfer function: preset (%s) or a ParaView colour-map JSON file"
                        % ", ".join(sorted(TF.PRESETS)))
    p.add_argument("--tf-normalized", action="store_true",
                   help="the --tf file's nodes are on [0, 1], scaled to the data's range as the presets are "
                        "(default for a file: data units, as ParaView saves them)")
    p.add_argument("--rgb", action="store_true", help="colour (RGB) instead of the paper's greyscale")
    _add_setting_options(p, [row[0] for row in render_setting_table() if row[0] not in PROFILE_SETTINGS])
    p.add_argument("--backend", choices=("automatic", "mpfr", "fast"), default="automatic",
                   help="arithmetic back-end (default automatic: exact fast kernels where every stage has "
                        "one, else MPFR; all give the same bits)")
    p.add_argument("--no-skipping", action="store_true",
                   help="turn off empty-space skipping (the image is the same; for timing)")
    p.add_argument("--camera", type=_vector3, default=[1.0, 1.0, 2.0], help="view direction x,y,z (default 1,1,2)")
    p.add_argument("--parallel", action="store_true", help="orthographic instead of perspective projection")
    p.add_argument("--size", type=_size, default=[250, 250], help="image size N or WxH (default 250)")
    p.add_argument("--threads", type=int, default=0, help="worker threads (0: all cores)")


def _numbers(count, what):
    def parse(text):
        try:
            v = [float(x) for x in text.split(",")]
        except ValueError:
            v = []
        if (count and len(v) != count) or not v or not all(math.isfinite(x) for x in v):
            raise argparse.ArgumentTypeError("%s %r must be %s finite numbers separated by commas"
                                             % (what, text, count or "one or more"))
        return v
    return parse


def _crop_flags(text):
    try:
        v = int(text, 0)
    except ValueError:
        v = -1
    if not 0 <= v < 1 << 27:
        raise argparse.ArgumentTypeError("cropping region flags %r must be an integer of 27 bits (0x2000: the "
                                         "middle region)" % text)
    return v


def add_scene_options(p):
    """The scene beyond the transfer function, as VTK's volume property and
    mapper hold it (docs/numerics.md 3.10-3.12): lighting, blend mode,
    interpolation, cropping, clipping planes."""
    from ..render import BLEND_MODES
    g = p.add_argument_group("scene (as VTK's volume property and mapper hold it)")
    g.add_argument("--shade", action="store_true",
                   help="light the volume: gradients and the lights (docs/numerics.md 3.11)")
    g.add_argument("--light-kit", action="store_true",
                   help="with --shade: VTK's light kit (ParaView's default lights) instead of a headlight")
    for name, default in (("ambient", 0.1), ("diffuse", 0.7), ("specular", 0.2), ("specular-power", 10.0)):
        g.add_argument("--" + name, type=float, default=None,
                       help="with --shade: the material's %s (default VTK's %g)" % (name.replace("-", " "), default))
    g.add_argument("--blend", choices=sorted(BLEND_MODES, key=BLEND_MODES.get), default="composite",
                   help="blend mode (default composite; docs/numerics.md 3.10)")
    g.add_argument("--iso-values", type=_numbers(0, "iso-values"), default=None,
                   help="with --blend isosurface: the iso-values v1,v2,... in data units")
    g.add_argument("--interpolation", choices=("linear", "nearest"), default="linear",
                   help="sampling (default linear, trilinear)")
    g.add_argument("--crop", type=_numbers(6, "cropping planes"), default=None,
                   help="cropping region planes x0,x1,y0,y1,z0,z1 in data coordinates (docs/numerics.md 3.12; "
                        "--crop=-1,... when the first is negative)")
    g.add_argument("--crop-flags", type=_crop_flags, default=0x2000,
                   help="with --crop: VTK's cropping region flags (default 0x2000, the sub-volume)")
    g.add_argument("--clip", type=_numbers(6, "a clipping plane"), action="append", default=None,
                   help="a clipping plane ox,oy,oz,nx,ny,nz in world coordinates (the side the normal points to "
                        "is kept; repeat for more)")


def scene_options(args):
    """add_scene_options' values as render.apply_scene's dict, with its
    combinations checked (UsageError)."""
    scene = {"shade": args.shade, "light_kit": args.light_kit, "ambient": args.ambient, "diffuse": args.diffuse,
             "specular": args.specular, "specular_power": args.specular_power, "blend": args.blend,
             "iso_values": args.iso_values, "interpolation": args.interpolation, "crop": args.crop,
             "crop_flags": args.crop_flags, "clip": args.clip}
    if not args.shade and (args.light_kit or any(scene[k] is not None for k in
                                                 ("ambient", "diffuse", "specular", "specular_power"))):
        raise UsageError("--light-kit, --ambient, --diffuse, --specular and --specular-power light a shaded "
                         "volume: add --shade")
    if (args.blend == "isosurface") != bool(args.iso_values):
        raise UsageError("--blend isosurface needs --iso-values, and --iso-values needs --blend isosurface")
    if args.crop_flags != 0x2000 and not args.crop:
        raise UsageError("--crop-flags needs --crop (the planes)")
    for plane in args.clip or []:
        if plane[3] == plane[4] == plane[5] == 0.0:
            raise UsageError("a clipping plane's normal %s is zero" % plane[3:])
    return scene


def plain_scene(scene):
    """Whether the scene is the unlit composite trilinear one without a
    region (what the landscapes and renderer profiles render)."""
    return not (scene["shade"] or scene["blend"] != "composite" or scene["interpolation"] != "linear"
                or scene["crop"] or scene["clip"])


def add_profile_options(p):
    """--profile and --profile-settings, for the commands that render through
    one (render ignores --p/--format with a profile; a landscape, p-s only,
    sweeps p as the precision of the renderer's ray loop)."""
    _add_setting_options(p, PROFILE_SETTINGS)
