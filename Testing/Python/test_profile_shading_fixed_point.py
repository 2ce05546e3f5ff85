"""pvpython: the vtk-fixed-point profile shades as VTK's fixed-point ray
caster does (issue 27 item 8): its encoded normals, vtkEncodedGradientShader's
tables and its composite shade helper's per-sample shading.

For each scene, interpolation type (Linear, Nearest) and lighting (the
headlight a renderer makes itself, VTK's light kit as ParaView lights a view)
the real vtkFixedPointVolumeRayCastMapper (vtkRealMapperImage, the audit's
real renderer: one thread, jitter none, sample distance a voxel over S) and
the profile (vtkPipelineProfileRenderer "vtk-fixed-point" with the same
lights) render the lit scene; both are measured against the exact lit image
(our mapper at fp64, s = 16, the same lights), as the audit measures them.
Printed per case: the real and the simulated SNR, their difference, the
fraction of pixels whose four 8-bit values agree, the SNR of the simulation
against the real image, and how many of the mapper's 16-bit values before
its display (vtkRealMapperImage's ray image against the profile with
output=float) differ, lit and unlit. Targets: the simulated SNR within 1 dB
of the real one (issue 27's gate for "the same shading as VTK"), at least
99.9% of the pixels identical, and the 16-bit image bit for bit, lit and
unlit (what differs on screen is the display quad's filtering). So that lighting ignored cannot pass, the real lit
image must differ from the unlit one (by more than 1 dB against it), and the
light kit's image from the headlight's. Maximum Intensity with Shade on is
rendered unlit by the mapper's MIP helper: the profile must give the unlit
MIP image then.

Scenes: Marschner-Lobb 40^3 (built in, doubles: the mapper's generic
gradient estimator) and the held-out MRI head-mr from shared/data (unsigned
char: its threaded integer estimator); without that folder the built-in
scene still runs and the test exits 77 (skipped, never passed)."""

import math
import sys

import numpy as np

from precisiondvr import render as R

import harness
from harness import blend_scene_property, check, precision_image, real_image, snr_db

SIZE = (128, 128)
S = 2.0
REFERENCE_S = 16.0
LEAST_IDENTICAL = 0.999
MOST_DIFFERENCE_DB = 1.0


def simulate(image, prop, camera, blend, sample_distance, lights, settings=""):
    """The profile's image, or (None, its error)."""
    from precisiondvr_vtk.PrecisionDVRRendering import vtkPipelineProfileRenderer
    r = vtkPipelineProfileRenderer()
    r.SetProfile("vtk-fixed-point")
    r.SetProfileSettings(settings)
    r.SetSampleDistance(sample_distance)
    r.SetBlendMode(blend)
    r.SetLights(lights)
    if not r.ComputeImage(image, prop, camera, SIZE[0], SIZE[1]):
        return None, r.GetLastError()
    return R.to_numpy(r.GetOutputImage()).copy(), ""


def ray_differences(simulated_rays, real_rays):
    """How many of the 16-bit image's values differ, and by how much at most
    (-1, -1 when either image is missing)."""
    if simulated_rays is None or real_rays is None:
        return -1, -1
    d = np.abs(np.round(simulated_rays * 32767.0) - np.round(real_rays * 32767.0))
    return int((d != 0).sum()), int(d.max())


def identical_fraction(a, b):
    return float((np.abs(np.round(a * 255.0) - np.round(b * 255.0)).max(axis=2) == 0).mean())


def lit_property(lo, hi, nearest):
    prop = blend_scene_property(lo, hi, nearest)
    prop.ShadeOn()
    prop.SetAmbient(0.2)
    prop.SetDiffuse(0.7)
    prop.SetSpecular(0.3)
    prop.SetSpecularPower(20.0)
    return prop


rows = []
ray_rows = []


def measure(label, image):
    lo, hi = image.GetPointData().GetScalars().GetFiniteRange(0)
    camera = R.clip_camera(image, R.default_camera(image))
    spacing, dims = image.GetSpacing(), image.GetDimensions()
    sample_distance = min(abs(spacing[k]) for k in range(3) if dims[k] > 1) / S
    for nearest in (False, True):
        interpolation = "nearest" if nearest else "linear"
        unlit, unlit_record = real_image("vtk-fixed-point", image, blend_scene_property(lo, hi, nearest), camera,
                                         SIZE, sample_distance)
        unlit_rays, _ = simulate(image, blend_scene_property(lo, hi, nearest), camera, 0, sample_distance, None,
                                 "output=float")
        unlit_count, unlit_largest = ray_differences(unlit_rays, unlit_record["ray_image"])
        print("%s %s unlit: %d of the 16-bit image's values differ (largest %d)"
              % (label, interpolation, unlit_count, unlit_largest))
        reals = {}
        for kit in (False, True):
            lighting = "light kit" if kit else "headlight"
            case = "%s %s %s" % (label, interpolation, lighting)
            lights = R.scene_lights(camera, kit)

            def reference_setup(mapper):
                mapper.SetComputeImageLights(lights)
            reference = precision_image(image, lit_property(lo, hi, nearest), camera, SIZE, REFERENCE_S, 0,
                                        setup=reference_setup)[:, :, :3]
            simulated, error = simulate(image, lit_property(lo, hi, nearest), camera, 0, sample_distance, lights)
            if not check(simulated is not None, "%s: simulated (%s)" % (case, error)):
                continue
            real, record = real_image("vtk-fixed-point", image, lit_property(lo, hi, nearest), camera, SIZE,
                                      sample_distance, light_kit=kit)
            reals[kit] = real
            real_snr, sim_snr = snr_db(reference, real[:, :, :3]), snr_db(reference, simulated[:, :, :3])
            difference = 0.0 if sim_snr == real_snr else sim_snr - real_snr
            same = identical_fraction(real, simulated)
            against_real = snr_db(real[:, :, :3], simulated[:, :, :3])
            rays, _ = simulate(image, lit_property(lo, hi, nearest), camera, 0, sample_distance, lights,
                               "output=float")
            count, largest = ray_differences(rays, record["ray_image"])
            print("%s: real %.2f dB, simulated %.2f dB (%+.2f), %.2f%% of pixels identical, simulated against "
                  "real %.2f dB (%d lights); %d of the 16-bit image's values differ (largest %d)"
                  % (case, real_snr, sim_snr, difference, 100 * same, against_real, record["lights"], count,
                     largest))
            check(count == 0 and unlit_count == 0, "%s: the mapper's 16-bit image bit for bit, lit and unlit "
                  "(%d and %d values differ)" % (case, count, unlit_count))
            ray_rows.append((case, unlit_count, count, largest))
            sys.stdout.flush()
            rows.append((label, interpolation, lighting, real_snr, sim_snr, difference, same, against_real))
            check(record["lights"] == (5 if kit else 1), "%s: the real renderer lit by %d lights" % (case, record["lights"]))
            check(abs(difference) <= MOST_DIFFERENCE_DB,
                  "%s: simulated within %.1f dB of the real mapper" % (case, MOST_DIFFERENCE_DB))
            check(same >= LEAST_IDENTICAL, "%s: %.2f%% of pixels identical (at least %.1f%%)"
                  % (case, 100 * same, 100 * LEAST_IDENTICAL))
            change = snr_db(unlit[:, :, :3], real[:, :, :3])
            check(change < against_real - 1.0 and change < 30.0,
                  "%s: Shade changes the real image (%.2f dB to the unlit one)" % (case, change))
        if len(reals) == 2:
            check(not np.array_equal(reals[False], reals[True]),
                  "%s %s: the light kit's image is not the headlight's" % (label, interpolation))
        # The MIP helper never shades: the lit MIP is the unlit MIP.
        lit_mip, error = simulate(image, lit_property(lo, hi, nearest), camera, 1, sample_distance, None)
        unlit_mip, _ = simulate(image, blend_scene_property(lo, hi, nearest), camera, 1, sample_distance, None)
        real_mip, _ = real_image("vtk-fixed-point", image, lit_property(lo, hi, nearest), camera, SIZE,
                                 sample_distance, blend_mode=1)
        check(lit_mip is not None and np.array_equal(lit_mip, unlit_mip)
              and identical_fraction(real_mip, lit_mip) >= LEAST_IDENTICAL,
              "%s %s: Maximum Intensity with Shade on is the unlit MIP, as the real mapper draws it (%s)"
              % (label, interpolation, error))


def table():
    """The measured figures as docs/audit.md's table rows."""
    print("| scene | interpolation | lights | real | simulated | difference | identical pixels | "
          "simulated against real |")
    print("|---|---|---|---|---|---|---|---|")
    for label, interpolation, lighting, real_snr, sim_snr, difference, same, against_real in rows:
        print("| %s | %s | %s | %.2f dB | %.2f dB | %+.2f dB | %.2f%% | %s |"
              % (label, interpolation, lighting, real_snr, sim_snr, difference, 100 * same,
                 "identical" if math.isinf(against_real) else "%.2f dB" % against_real))
    print("\n| case | 16-bit values differing, unlit | lit | largest, lit |")
    print("|---|---|---|---|")
    for case, unlit_count, count, largest in ray_rows:
        print("| %s | %d | %d | %d |" % (case, unlit_count, count, largest))


harness.on_builtin_and_real_volume("test_profile_shading_fixed_point", measure, after=table)
