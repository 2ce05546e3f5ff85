"""pvpython: the vtk-gpu renderer profile lights a shaded volume as VTK's
GPU ray caster does (issue 27 item 8: "the same shading as VTK").

For each scene, light set (the headlight a renderer makes when it has no
light; VTK's light kit, ParaView's default lights, placed for the camera)
and lit blend mode (Composite, Isosurface), the real mapper
(vtkOpenGLGPUVolumeRayCastMapper on this machine's OpenGL through
vtkRealMapperImage, the audit's real renderer; jitter off, the sample
distance a voxel over S) and the profile (vtkPipelineProfileRenderer
"vtk-gpu" with the same lights) render the scene; both are measured
against the exact image (our mapper at fp64, s = 16, the same lights), as
the audit measures them. Printed per case: the real and the simulated SNR,
their difference, the fraction of pixels whose four 8-bit values agree, the
largest difference, and the SNR of the simulation against the real image.
Targets: the simulated SNR within 1 dB of the real one (the issue's gate),
at least 99.9% of the pixels identical. So that an ignored Shade cannot
pass, the real lit image must differ from the real unlit one by more than
the simulation differs from the real lit image, and the profile's exact
shading (shading=exact, the audit's shading stage) must change the image.

Scenes: Marschner-Lobb 40^3 (built in; a cube) and the held-out MRI head-mr
(48 x 62 x 42: VTK's light-kit normals are distorted there, docs/audit.md)
from shared/data; without that folder the built-in scene still runs and the
test exits 77 (skipped, never passed)."""

import numpy as np

from precisiondvr import render as R

import harness
from harness import blend_scene_property, check, real_image, snr_db

SIZE = (128, 128)
S = 2.0
REFERENCE_S = 16.0
LEAST_IDENTICAL = 0.999
MOST_DIFFERENCE_DB = 1.0
LIGHTS = [("headlight", False), ("light kit", True)]
BLENDS = [(0, "composite"), (5, "isosurface")]


def lit_property(lo, hi, shade=True):
    prop = blend_scene_property(lo, hi)
    prop.SetShade(1 if shade else 0)
    prop.SetAmbient(0.2)
    prop.SetDiffuse(0.7)
    prop.SetSpecular(0.3)
    prop.SetSpecularPower(20.0)
    return prop


def simulate(image, prop, camera, blend, sample_distance, lights, settings=""):
    from precisiondvr_vtk.PrecisionDVRRendering import vtkPipelineProfileRenderer
    r = vtkPipelineProfileRenderer()
    r.SetProfile("vtk-gpu")
    r.SetProfileSettings(settings)
    r.SetSampleDistance(sample_distance)
    r.SetBlendMode(blend)
    r.SetLights(lights)
    ok = r.ComputeImage(image, prop, camera, SIZE[0], SIZE[1])
    check(ok, "the vtk-gpu profile lights the scene (%s)" % r.GetLastError())
    return R.to_numpy(r.GetOutputImage()).copy()


def exact(image, prop, camera, blend, lights):
    from precisiondvr_vtk.PrecisionDVRRendering import vtkPrecisionVolumeMapper
    from vtkmodules.vtkRenderingCore import vtkVolume
    mapper = vtkPrecisionVolumeMapper()
    mapper.SetInputData(image)
    R.set_values(mapper, {"Format": "fp64", "SamplesPerVoxel": REFERENCE_S, "VoxelOpacityUnitDistance": 0})
    mapper.SetBlendMode(blend)
    mapper.SetComputeImageLights(lights)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    check(mapper.ComputeImage(volume, camera, SIZE[0], SIZE[1]), "the exact image renders (%s)" % mapper.GetLastError())
    return R.to_numpy(mapper.GetOutputImage()).copy()


def identical(a, b):
    diff = np.abs(np.round(a * 255.0) - np.round(b * 255.0)).max(axis=2)
    return float((diff == 0).mean()), int(diff.max())


rows = []


def measure(label, image):
    lo, hi = image.GetPointData().GetScalars().GetFiniteRange(0)
    camera = R.clip_camera(image, R.default_camera(image))
    d = harness.smallest_spacing(image) / S
    for light_name, kit in LIGHTS:
        lights = R.scene_lights(camera, kit)
        for blend, blend_name in BLENDS:
            case = "%s %s %s" % (label, light_name, blend_name)
            prop = lit_property(lo, hi)
            real, record = real_image("vtk-gpu", image, prop, camera, SIZE, d, blend_mode=blend, light_kit=kit)
            check(record["lights"] == (5 if kit else 1), "%s: the real renderer has the scene's lights (%d)"
                  % (case, record["lights"]))
            unlit, _ = real_image("vtk-gpu", image, lit_property(lo, hi, False), camera, SIZE, d, blend_mode=blend,
                                  light_kit=kit)
            simulated = simulate(image, prop, camera, blend, d, lights)
            reference = exact(image, prop, camera, blend, lights)[:, :, :3]
            real_db = snr_db(reference, real[:, :, :3])
            sim_db = snr_db(reference, simulated[:, :, :3])
            difference = 0.0 if sim_db == real_db else sim_db - real_db
            same, largest = identical(real, simulated)
            against_real = snr_db(real[:, :, :3], simulated[:, :, :3])
            lit_vs_unlit = snr_db(real[:, :, :3], unlit[:, :, :3])
            print("%s: real %.2f dB, simulated %.2f dB (difference %+.2f dB), %.2f%% of pixels identical "
                  "(largest %d/255), simulated against real %.2f dB; the real lit image against the unlit one "
                  "%.2f dB (%s)" % (case, real_db, sim_db, difference, 100 * same, largest, against_real,
                                    lit_vs_unlit, record["opengl_renderer"]))
            rows.append((case, real_db, sim_db, difference, same))
            check(real[:, :, :3].mean() > 0.005, "%s: the real mapper draws something" % case)
            check(abs(difference) <= MOST_DIFFERENCE_DB, "%s: simulated within %.0f dB of real (%+.2f dB)"
                  % (case, MOST_DIFFERENCE_DB, difference))
            check(same >= LEAST_IDENTICAL, "%s: %.2f%% of pixels identical (at least %.1f%%)"
                  % (case, 100 * same, 100 * LEAST_IDENTICAL))
            check(lit_vs_unlit < against_real - 10.0, "%s: lighting changes the real image (%.2f dB to the unlit "
                  "one) far more than the simulation differs from it (%.2f dB)" % (case, lit_vs_unlit, against_real))
            exact_shading = simulate(image, prop, camera, blend, d, lights, "shading=exact")
            check(not np.array_equal(exact_shading, simulated), "%s: shading=exact changes the image" % case)


def summary():
    worst = max(abs(r[3]) for r in rows)
    least = min(r[4] for r in rows)
    print("%d lit cases; largest |simulated - real| %.2f dB (target %.0f dB), least identical %.2f%%"
          % (len(rows), worst, MOST_DIFFERENCE_DB, 100 * least))


harness.on_builtin_and_real_volume("test_profile_shading", measure, after=summary)
