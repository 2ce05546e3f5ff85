"""pvpython: VTK's blend modes on vtkPrecisionVolumeMapper at fp64 give the
image of VTK's GPU ray caster (vtkOpenGLGPUVolumeRayCastMapper on this
machine's OpenGL, jitter off, the same sample distance and opacity unit
distance) for the same scene: Maximum, Minimum and Average Intensity,
Additive and Isosurface, with Composite for scale. Target (issue 27): SNR
>= 25 dB for Maximum Intensity, the mode the issue names; every other mode
>= 20 dB (the stock is fp32 with 8-bit textures and an 8-bit framebuffer).
Each mode must also change the image against Composite, so that an ignored
blend mode cannot pass.

Scenes: Marschner-Lobb 40^3 (built in) and the held-out MRI head-mr from
shared/data; without that folder the built-in scene still runs and the test
exits 77 (skipped, never passed)."""

import harness
from harness import blend_scene, check, precision_image, real_image, snr_db

SIZE = (128, 128)
S = 2.0  # samples per voxel: the GPU mapper's sample distance is voxel / S
MODES = [  # (name, VTK blend mode, least SNR against the GPU mapper)
    ("composite", 0, 25.0),
    ("maximum", 1, 25.0),
    ("minimum", 2, 20.0),
    ("average", 3, 20.0),
    ("additive", 4, 20.0),
    # A crossing between the entry and VTK's first sample, one step past it,
    # is ours alone: pixels along the faces where rays enter (about 2% of
    # the drawn ones on Marschner-Lobb) make the difference.
    ("isosurface", 5, 20.0),
]


def compare(label, image):
    prop, camera, voxel = blend_scene(image)
    images = {}
    for name, blend, least in MODES:
        gpu, record = real_image("vtk-gpu", image, prop, camera, SIZE, voxel / S, blend_mode=blend)
        mine = precision_image(image, prop, camera, SIZE, S, blend)
        images[name] = mine
        # RGB of the premultiplied images (alpha is 1 for Average and Additive).
        snr = snr_db(gpu[:, :, :3], mine[:, :, :3])
        print("%s %s: against VTK's GPU mapper (%s) SNR %.2f dB, mean %.4f (GPU %.4f)"
              % (label, name, record["opengl_renderer"], snr, mine[:, :, :3].mean(), gpu[:, :, :3].mean()))
        check(gpu[:, :, :3].mean() > 0.002, "%s %s: the GPU mapper draws something" % (label, name))
        check(snr >= least, "%s %s: SNR %.2f dB >= %.0f" % (label, name, snr, least))
    for name, _, _ in MODES[1:]:
        changed = snr_db(images["composite"][:, :, :3], images[name][:, :, :3])
        check(changed < 15.0, "%s %s: another image than Composite's (%.2f dB to it)" % (label, name, changed))


harness.on_builtin_and_real_volume("test_blend_modes", compare)
