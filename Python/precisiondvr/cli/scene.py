"""What the imaging commands build from their render options: the mapper's
settings, the scene (data, transfer function, camera) and its record."""
import json
import math

from .. import data as datasets
from .. import render as R
from .. import transfer_function as TF
from .arguments import BACKENDS, STAGES


def mapper_settings(args, precision=None):
    """The mapper's Set<Name> values. An explicit precision (references, sweeps)
    replaces any named format."""
    s = {"Precision": precision if precision is not None else args.p,
         "Quantization": args.q, "SamplesPerVoxel": args.s,
         "ExponentMin": args.emin, "ExponentMax": args.emax,
         "Subnormals": bool(args.subnormals), "NumberOfThreads": args.threads,
         "Backend": BACKENDS[getattr(args, "backend", "automatic")],
         "EmptySpaceSkipping": not getattr(args, "no_skipping", False)}
    if getattr(args, "format", None) and precision is None:
        s["Format"] = args.format
    for stage in STAGES:
        v = getattr(args, "%s_p" % stage)
        if v is not None:
            s[stage.capitalize() + "Precision"] = v
        f = getattr(args, "%s_format" % stage, None)
        if f and precision is None:
            s[stage.capitalize() + "Format"] = f
    return s


def load_tf(args):
    """--tf as a preset dict; --tf-normalized puts a file's nodes on [0, 1]."""
    preset = TF.load(args.tf)
    if getattr(args, "tf_normalized", False):
        preset.pop("_absolute", None)
    return preset


def prepare_scene(args):
    image = datasets.load(args.data)
    rng = image.GetPointData().GetScalars().GetRange(0)
    preset = load_tf(args)
    opacity, colour = TF.build(preset, rng, grey=not args.rgb, source=args.tf)
    camera = R.default_camera(image, args.camera)
    if args.parallel:
        camera.ParallelProjectionOn()
        b = image.GetBounds()
        camera.SetParallelScale(0.5 * math.sqrt((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2))
    return image, opacity, colour, camera


def scene_record(args):
    return {"data": args.data, "tf": args.tf, "tf_normalized": bool(getattr(args, "tf_normalized", False)), "rgb": bool(args.rgb), "camera_direction": args.camera,
            "parallel": bool(args.parallel), "size": args.size}


def tf_json(args):
    """(JSON text, normalized) of --tf for the landscape filter."""
    preset = load_tf(args)
    normalized = not preset.pop("_absolute", False)  # presets are on [0, 1]; a file in data units unless told
    return json.dumps(preset), normalized
