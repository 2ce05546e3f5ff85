"""pvpython: the vtk-gpu renderer profile crops as VTK's GPU ray caster does
(issue 27 item 8): a test per sample of its texture position against the
planes carried into texture space as (p - b0) / (b1 - b0), half a texel
from where its samples sit ((index + 0.5) / n), a cropped sample neither
fetched nor blended nor counted (g_skip).

For each scene, VTK cropping preset (sub-volume, fence, cross) and blend
mode (Composite, Maximum Intensity, Isosurface), the real mapper (VTK's GPU
ray caster through vtkRealMapperImage; jitter off, the sample distance a
voxel over S) and the profile (vtkPipelineProfileRenderer "vtk-gpu", the
same planes and flags) render the scene; both are measured against the
exact image of the same cropping (our mapper at fp64, s = 16). Printed per
case: the real and the simulated SNR, their difference, the pixels whose
four 8-bit values agree, the simulation against the real image, and the
real image against the uncropped one. Targets: simulated within 1 dB of
real, at least 99.9% of the pixels identical; cropping must change the
real image far more than the simulation differs from it. The
vtk-fixed-point profile refuses cropping by name.

Scenes: Marschner-Lobb 40^3 (built in) and the held-out MRI head-mr from
shared/data; without that folder the built-in scene still runs and the test
exits 77 (skipped, never passed)."""

import numpy as np

from precisiondvr import render as R

import harness
from harness import blend_scene, check, precision_image, real_image, snr_db

SIZE = (128, 128)
S = 2.0
REFERENCE_S = 16.0
LEAST_IDENTICAL = 0.999
MOST_DIFFERENCE_DB = 1.0
BLENDS = [(0, "composite"), (1, "maximum"), (5, "isosurface")]


def presets(image):
    """vtkVolumeMapper.h's VTK_CROP_SUBVOLUME, VTK_CROP_FENCE and
    VTK_CROP_CROSS on boxes inside the volume."""
    b = image.GetBounds()
    box = lambda lo, hi: [b[2 * k] + (b[2 * k + 1] - b[2 * k]) * f for k in range(3) for f in (lo, hi)]
    inner, third = box(0.12, 0.88), box(1.0 / 3.0, 2.0 / 3.0)
    return [("sub-volume", 0x0002000, inner), ("fence", 0x2EBFEBA, third), ("cross", 0x0417410, third)]


def simulate(profile, image, prop, camera, blend, d, flags, planes):
    from precisiondvr_vtk.PrecisionDVRRendering import vtkPipelineProfileRenderer
    r = vtkPipelineProfileRenderer()
    r.SetProfile(profile)
    r.SetSampleDistance(d)
    r.SetBlendMode(blend)
    r.SetCropping(True)
    r.SetCroppingRegionPlanes(planes)
    r.SetCroppingRegionFlags(flags)
    ok = r.ComputeImage(image, prop, camera, SIZE[0], SIZE[1])
    return (R.to_numpy(r.GetOutputImage()).copy() if ok else None), r.GetLastError()


def identical(a, b):
    diff = np.abs(np.round(a * 255.0) - np.round(b * 255.0)).max(axis=2)
    return float((diff == 0).mean()), int(diff.max())


rows = []


def measure(label, image):
    prop, camera, voxel = blend_scene(image)
    camera = R.clip_camera(image, camera)
    d = voxel / S
    for blend, mode in BLENDS:
        whole, _ = real_image("vtk-gpu", image, prop, camera, SIZE, d, blend_mode=blend)
        for name, flags, planes in presets(image):
            case = "%s %s cropped to a %s" % (label, mode, name)

            def real_setup(r):
                r.SetCropping(True)
                r.SetCroppingRegionPlanes(planes)
                r.SetCroppingRegionFlags(flags)

            def our_setup(m):
                m.SetCropping(1)
                m.SetCroppingRegionPlanes(planes)
                m.SetCroppingRegionFlags(flags)

            real, record = real_image("vtk-gpu", image, prop, camera, SIZE, d, blend_mode=blend, setup=real_setup)
            simulated, error = simulate("vtk-gpu", image, prop, camera, blend, d, flags, planes)
            check(simulated is not None, "%s: the vtk-gpu profile crops (%s)" % (case, error))
            if simulated is None:
                continue
            reference = precision_image(image, prop, camera, SIZE, REFERENCE_S, blend, setup=our_setup)[:, :, :3]
            real_db = snr_db(reference, real[:, :, :3])
            sim_db = snr_db(reference, simulated[:, :, :3])
            difference = 0.0 if sim_db == real_db else sim_db - real_db
            same, largest = identical(real, simulated)
            against_real = snr_db(real[:, :, :3], simulated[:, :, :3])
            changed = snr_db(real[:, :, :3], whole[:, :, :3])
            print("%s: real %.2f dB, simulated %.2f dB (difference %+.2f dB), %.2f%% of pixels identical "
                  "(largest %d/255), simulated against real %.2f dB; the real image against the uncropped one "
                  "%.2f dB (%s)" % (case, real_db, sim_db, difference, 100 * same, largest, against_real, changed,
                                    record["opengl_renderer"]))
            rows.append((case, difference, same))
            check(abs(difference) <= MOST_DIFFERENCE_DB, "%s: simulated within %.0f dB of real (%+.2f dB)"
                  % (case, MOST_DIFFERENCE_DB, difference))
            check(same >= LEAST_IDENTICAL, "%s: %.2f%% of pixels identical (at least %.1f%%)"
                  % (case, 100 * same, 100 * LEAST_IDENTICAL))
            check(changed < against_real - 10.0, "%s: cropping changes the real image (%.2f dB to the uncropped "
                  "one) far more than the simulation differs from it (%.2f dB)" % (case, changed, against_real))
    name, flags, planes = presets(image)[0]
    refused, error = simulate("vtk-fixed-point", image, prop, camera, 0, d, flags, planes)
    check(refused is None and "Use Cropping" in error,
          "%s: the vtk-fixed-point profile refuses cropping by name (%s)" % (label, error))


def summary():
    print("%d cropped cases; largest |simulated - real| %.2f dB (target %.0f dB), least identical %.2f%%"
          % (len(rows), max(abs(r[1]) for r in rows), MOST_DIFFERENCE_DB, 100 * min(r[2] for r in rows)))


harness.on_builtin_and_real_volume("test_profile_cropping", measure, after=summary)
