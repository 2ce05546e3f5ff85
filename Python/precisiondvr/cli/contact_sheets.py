"""Sweeps shown as contact sheets (demo, formats, banding): each
configuration rendered against one high-precision reference, with its SNR
under its tile."""
import os

from .. import render as R
from .scene import mapper_settings, prepare_scene, scene_record


def contact_sheet(tiles, path, title, cols=5):
    """tiles: list of (rgb8 array, caption). Written with matplotlib (Agg)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    n = len(tiles)
    cols = min(n, cols)
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(2.6 * cols, 2.9 * rows + 0.4), squeeze=False)
    for ax in axes.flat:
        ax.axis("off")
    for ax, (rgb, caption) in zip(axes.flat, tiles):
        ax.imshow(rgb[::-1], interpolation="nearest")  # VTK rows start at the bottom
        ax.set_title(caption, fontsize=9, y=-0.16)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()

    R.write_figure(fig, path, dpi=100)
    plt.close(fig)


def difference_rgb8(reference, image):
    """|reference - image| over the colour channels, normalized by its maximum
    (black: equal; white: the largest difference in this image)."""
    import numpy as np
    d = np.abs(R.to_numpy(reference)[:, :, :3] - R.to_numpy(image)[:, :, :3]).max(axis=2)
    top = d.max()
    g = (d / top if top > 0 else d) * 255.0 + 0.5
    g = g.astype(np.uint8)
    return np.stack([g, g, g], axis=2), top


def _render_configs(args, scene, ref, configs, differences):
    """Renders each configuration, writes its float image and prints its
    fidelity; returns (tiles, difference tiles, record rows)."""
    image, opacity, colour, camera = scene
    tiles, rows, diffs = [], [], []
    width = max([10] + [len(c[0]) for c in configs])
    for label, stem, settings, key in configs:
        img, seconds, samples = R.render(image, opacity, colour, camera, args.size, settings)
        f = R.fidelity(ref, img)
        if differences:
            rgb, top = difference_rgb8(ref, img)
            diffs.append((rgb, "|ref - %s|, max %.2e" % (label, top)))
        R.write_vti(img, os.path.join(args.out, stem + ".vti"))
        tiles.append((R.display_rgb8(img), "%s: SNR %s" % (label, R.format_snr(f["snr_db"]))))
        rows.append({**key, "render_seconds": seconds, "samples": samples, **R.json_safe(f)})
        print("  %-*s SNR %-22s RMSE %.3e  max %.3e  (%.2f s)" % (width, label, R.format_snr(f["snr_db"]), f["rmse"],
                                                                f["max_abs_error"], seconds))
    return tiles, diffs, rows


def contact_sweep(args, configs, name, what, differences=False):
    """Renders each (label, file stem, mapper settings) of configs against the
    --reference-p image; writes the float images, NAME.png (a contact sheet
    with each SNR; with differences, a second row of normalized difference
    images) and NAME.json into --out."""
    os.makedirs(args.out, exist_ok=True)
    scene = prepare_scene(args)
    image, opacity, colour, camera = scene
    ref_settings = mapper_settings(args, precision=args.reference_p)
    print("%s: %s, %s TF, s=%g, %dx%d; reference p=%d" % (name, args.data, args.tf, args.s, args.size[0],
                                                         args.size[1], args.reference_p))
    ref, ref_seconds, _ = R.render(image, opacity, colour, camera, args.size, ref_settings)
    R.write_vti(ref, os.path.join(args.out, "reference_p%d.vti" % args.reference_p))
    tiles, diffs, rows = _render_configs(args, scene, ref, configs, differences)
    tiles.append((R.display_rgb8(ref), "reference p = %d" % args.reference_p))
    if differences:
        tiles += diffs
    sheet = os.path.join(args.out, name + ".png")
    contact_sheet(tiles, sheet, "%s: %s, SNR against p = %d (MPFR)" % (args.data, what, args.reference_p),
                  cols=len(configs) + 1 if differences else 5)
    record = {"command": name, "scene": scene_record(args), "reference_p": args.reference_p,
              "reference_seconds": ref_seconds, "rows": rows, "code_version": R.code_version(),
              "created": R.now()}
    R.write_json(R.json_safe(record), os.path.join(args.out, name + ".json"))
    print("wrote %s and %s.json" % (sheet, name))
    return 0
