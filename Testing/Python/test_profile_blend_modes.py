"""pvpython: the renderer profiles give the real mappers' images in every
blend mode and interpolation type their mapper renders (issue 27 item 8).

For each scene, interpolation type (Linear, Nearest) and blend mode, the
real mapper (VTK's GPU ray caster on this machine's OpenGL, its fixed-point
ray caster; jitter off, sample distance a voxel over S) and its profile
(vtkPipelineProfileRenderer "vtk-gpu", "vtk-fixed-point") render the scene;
both are measured against the exact image (our mapper at fp64, s = 16, the
same blend mode, interpolation and opacity unit distance), as the audit
measures them. Printed per case: the real and the simulated SNR, their
difference, the fraction of pixels whose four 8-bit values agree, and the
SNR of the simulation against the real image. Targets: the simulated SNR
within 1 dB of the real one (issue 27's audit target), and at least 99.9%
of the pixels identical (Composite gives 99.96-100%, docs/audit.md). Each
real mode's image must differ from its Composite image and each Nearest
image from its Linear one, so that a mode ignored everywhere cannot pass.
The fixed-point mapper renders neither Average Intensity nor Isosurface:
its profile must refuse them by name.

Scenes: Marschner-Lobb 40^3 (built in) and the held-out MRI head-mr from
shared/data; without that folder the built-in scene still runs and the test
exits 77 (skipped, never passed)."""

import math
import sys

import numpy as np

from precisiondvr import render as R

import harness
from harness import blend_scene_property, check, precision_image, real_image, snr_db

SIZE = (128, 128)
S = 2.0  # the real mappers' samples per voxel
REFERENCE_S = 16.0
MODES = [(0, "composite"), (1, "maximum"), (2, "minimum"), (3, "average"), (4, "additive"), (5, "isosurface")]
RENDERED = {"vtk-gpu": (0, 1, 2, 3, 4, 5), "vtk-fixed-point": (0, 1, 2, 4)}
LEAST_IDENTICAL = 0.999
MOST_DIFFERENCE_DB = 1.0


def simulate(profile, image, prop, camera, blend, sample_distance):
    """The profile's image, or (None, its error)."""
    from precisiondvr_vtk.PrecisionDVRRendering import vtkPipelineProfileRenderer
    r = vtkPipelineProfileRenderer()
    r.SetProfile(profile)
    r.SetSampleDistance(sample_distance)
    r.SetBlendMode(blend)
    if not r.ComputeImage(image, prop, camera, SIZE[0], SIZE[1]):
        return None, r.GetLastError()
    return R.to_numpy(r.GetOutputImage()).copy(), ""


def identical_fraction(a, b):
    """The fraction of pixels whose four 8-bit values agree."""
    return float((np.abs(np.round(a * 255.0) - np.round(b * 255.0)).max(axis=2) == 0).mean())


def difference_db(simulated, real):
    return 0.0 if simulated == real else simulated - real


rows = []


def measure(label, image):
    lo, hi = image.GetPointData().GetScalars().GetFiniteRange(0)
    camera = R.clip_camera(image, R.default_camera(image))
    spacing, dims = image.GetSpacing(), image.GetDimensions()
    sample_distance = min(abs(spacing[k]) for k in range(3) if dims[k] > 1) / S
    reals = {}
    for nearest in (False, True):
        interpolation = "nearest" if nearest else "linear"
        prop = blend_scene_property(lo, hi, nearest)
        for blend, name in MODES:
            reference = precision_image(image, prop, camera, SIZE, REFERENCE_S, blend)[:, :, :3]
            for profile, rendered in RENDERED.items():
                simulated, error = simulate(profile, image, prop, camera, blend, sample_distance)
                if blend not in rendered:
                    check(simulated is None and "Blend Mode" in error and "not render" in error,
                          "%s %s %s %s: refused by name (%s)" % (label, profile, interpolation, name, error))
                    continue
                if not check(simulated is not None, "%s %s %s %s: simulated (%s)"
                             % (label, profile, interpolation, name, error)):
                    continue
                real, record = real_image(profile, image, prop, camera, SIZE, sample_distance,
                                          blend_mode=blend)
                reals[(profile, interpolation, blend)] = real
                real_snr, sim_snr = snr_db(reference, real[:, :, :3]), snr_db(reference, simulated[:, :, :3])
                same = identical_fraction(real, simulated)
                against_real = snr_db(real[:, :, :3], simulated[:, :, :3])
                case = "%s %s %s %s" % (label, profile, interpolation, name)
                print("%s: real %.2f dB, simulated %.2f dB (%+.2f), %.2f%% of pixels identical, simulated against "
                      "real %.2f dB (%s)" % (case, real_snr, sim_snr, difference_db(sim_snr, real_snr), 100 * same,
                                            against_real, record["opengl_renderer"]))
                sys.stdout.flush()
                rows.append((label, profile, interpolation, name, real_snr, sim_snr, same, against_real))
                check(real[:, :, :3].mean() > 0.002, "%s: the real mapper draws something" % case)
                check(abs(difference_db(sim_snr, real_snr)) <= MOST_DIFFERENCE_DB,
                      "%s: simulated within %.1f dB of the real mapper" % (case, MOST_DIFFERENCE_DB))
                check(same >= LEAST_IDENTICAL, "%s: %.2f%% of pixels identical (at least %.1f%%)"
                      % (case, 100 * same, 100 * LEAST_IDENTICAL))
    for (profile, interpolation, blend), real in reals.items():
        if blend != 0:
            # (The fixed-point mapper's Additive is its Composite loop with
            # uncorrected opacities: a related image, about 15 dB from it.)
            changed = snr_db(reals[(profile, interpolation, 0)][:, :, :3], real[:, :, :3])
            check(changed < 30.0, "%s %s %s %s: the real mapper draws another image than Composite's (%.2f dB to it)"
                  % (label, profile, interpolation, MODES[blend][1], changed))
        if interpolation == "nearest":
            check(not np.array_equal(real, reals[(profile, "linear", blend)]),
                  "%s %s %s: Nearest changes the real mapper's image" % (label, profile, MODES[blend][1]))


def table():
    """The measured figures as docs/audit.md's table rows."""
    print("| scene | profile | interpolation | mode | real | simulated | difference | identical pixels | "
          "simulated against real |")
    print("|---|---|---|---|---|---|---|---|---|")
    for label, profile, interpolation, name, real_snr, sim_snr, same, against_real in rows:
        print("| %s | %s | %s | %s | %.2f dB | %.2f dB | %+.2f dB | %.2f%% | %s |"
              % (label, profile, interpolation, name, real_snr, sim_snr, difference_db(sim_snr, real_snr),
                 100 * same, "identical" if math.isinf(against_real) else "%.2f dB" % against_real))


harness.on_builtin_and_real_volume("test_profile_blend_modes", measure, after=table)
