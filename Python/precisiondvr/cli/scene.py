"""What the imaging commands build from their render options: the mapper's
settings, the scene (data, transfer function, camera) and its record."""
import json

from .. import data as datasets
from .. import render as R
from .. import transfer_function as TF
from .arguments import BACKENDS, UsageError, render_setting_table


def mapper_settings(args, precision=None):
    """The render's Set<Name> values: every render setting of the table from
    its option (the renderer profile ones where the command takes them),
    and the mapper's own. An explicit precision (references, sweeps)
    replaces any named format. Settings a render would refuse are refused
    here, by the settings' own rules (UsageError)."""
    s = {}
    for name, kind, flag, meaning, default in render_setting_table():
        dest = flag.replace("-", "_")
        if hasattr(args, dest):
            s[name] = getattr(args, dest)
    if precision is not None:
        s["Precision"] = precision
        for name in [n for n in s if n == "Format" or n.endswith("Format")]:
            s[name] = ""
    check = R.make_volume_settings_check(s)
    if check:
        raise UsageError(check)
    s.update({"NumberOfThreads": args.threads, "Backend": BACKENDS[getattr(args, "backend", "automatic")],
              "EmptySpaceSkipping": not getattr(args, "no_skipping", False)})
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
    camera = R.default_camera(image, args.camera, parallel=args.parallel)
    return image, opacity, colour, camera


def scene_record(args):
    return {"data": args.data, "tf": args.tf, "tf_normalized": bool(getattr(args, "tf_normalized", False)), "rgb": bool(args.rgb), "camera_direction": args.camera,
            "parallel": bool(args.parallel), "size": args.size}


def tf_json(args):
    """(JSON text, normalized) of --tf for the landscape filter."""
    preset = load_tf(args)
    normalized = not preset.pop("_absolute", False)  # presets are on [0, 1]; a file in data units unless told
    return json.dumps(preset), normalized
