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


def _quant(text):
    try:
        q = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError("quantization %r is not an integer number of bits" % text)
    if q != 0 and not 2 <= q <= 53:
        raise argparse.ArgumentTypeError("quantization q=%d is outside 2..53 bits (0 keeps the data)" % q)
    return q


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


# The mapper's named formats (pdvr::FormatByName) and back-end codes.
FORMATS = ("fp64", "fp32", "tf32", "fp16", "bf16", "fp8-e4m3", "fp8-e5m2")
BACKENDS = {"automatic": 0, "mpfr": 1, "fast": 2}


def _format(text):
    if text not in FORMATS:
        raise argparse.ArgumentTypeError("unknown format %r (known: %s)" % (text, ", ".join(FORMATS)))
    return text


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


# The pipeline's stages, in order; each has a --STAGE-p and a --STAGE-format.
STAGES = ("position", "interpolation", "classification", "correction", "compositing")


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
    p.add_argument("--p", type=_precision, default=24, help="pipeline precision in bits (default 24)")
    for stage in STAGES:
        p.add_argument("--%s-p" % stage, type=_precision, default=None,
                       help="override the precision of the %s stage" % stage)
    p.add_argument("--format", type=_format, default=None,
                   help="named hardware format for every stage (%s); replaces --p/--emin/--emax/"
                        "--subnormals" % ", ".join(FORMATS))
    for stage in STAGES:
        p.add_argument("--%s-format" % stage, type=_format, default=None,
                       help="named format of the %s stage (overrides --%s-p)" % (stage, stage))
    p.add_argument("--backend", choices=("automatic", "mpfr", "fast"), default="automatic",
                   help="arithmetic back-end (default automatic: exact fast kernels where every stage has "
                        "one, else MPFR; all give the same bits)")
    p.add_argument("--no-skipping", action="store_true",
                   help="turn off empty-space skipping (the image is the same; for timing)")
    p.add_argument("--q", type=_quant, default=0, help="input quantization in bits (0: the data as is)")
    p.add_argument("--s", type=_rate, default=2.0, help="samples per voxel (default 2)")
    p.add_argument("--emin", type=int, default=-1000, help="minimum exponent, MPFR convention (default -1000)")
    p.add_argument("--emax", type=int, default=1000, help="maximum exponent, MPFR convention (default 1000)")
    p.add_argument("--subnormals", action="store_true", help="gradual underflow (mpfr_subnormalize)")
    p.add_argument("--camera", type=_vector3, default=[1.0, 1.0, 2.0], help="view direction x,y,z (default 1,1,2)")
    p.add_argument("--parallel", action="store_true", help="orthographic instead of perspective projection")
    p.add_argument("--size", type=_size, default=[250, 250], help="image size N or WxH (default 250)")
    p.add_argument("--threads", type=int, default=0, help="worker threads (0: all cores)")


def add_profile_options(p):
    """--profile and --profile-settings, for the commands that render through one."""
    p.add_argument("--profile", default=None,
                   help="a real renderer's pipeline instead of the idealized one: vtk-gpu (VTK's GPU ray "
                        "caster on Mesa llvmpipe) or vtk-fixed-point (docs/audit.md); the colour is RGB and "
                        "--s sets the sample distance. render ignores --p/--format; a landscape (p-s only) "
                        "sweeps p as the precision of the renderer's ray loop")
    p.add_argument("--profile-settings", default="",
                   help="per-stage overrides of --profile, key=value,...: storage, filter, table, "
                        "arithmetic, output (docs/audit.md)")
