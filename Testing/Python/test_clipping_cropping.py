"""pvpython: clipping planes and cropping on vtkPrecisionVolumeMapper at
fp64 give the image of VTK's GPU ray caster (jitter off, the same sample
distance) for the same scene (issue 27 item 4), and each changes the image,
so that an ignored one cannot pass.

Both apply cropping as a test per sample. VTK's GPU mapper carries its
cropping planes into texture space as (p - b0) / (b1 - b0) while its
samples sit at (index + 0.5) / n, which moves each plane by
0.5 - u (voxels, u the plane's fraction of the box): the GPU mapper is given
planes moved back by that much, so that both crop at the same place (given
the user's planes, its image of the 76%-box sub-volume differs from ours by
22.6 dB on Marschner-Lobb, compensated by 44 dB). VTK's GPU mapper applies
a clipping plane by moving the ray's first sample onto the plane, where
ours keeps every ray's sample grid and tests each sample
(docs/numerics.md 3.12): near a plane the two take different samples,
which the thresholds below allow for. Composite and Maximum Intensity are
measured; every blend mode is checked against an independent reference in
TestPlainDoubleReference.

Scenes: Marschner-Lobb 40^3 (built in) and the held-out MRI head-mr from
shared/data; without that folder the built-in scene still runs and the test
exits 77 (skipped, never passed)."""


import harness
from harness import blend_scene, check, precision_image, real_image, snr_db

SIZE = (128, 128)
S = 2.0  # samples per voxel: the GPU mapper's sample distance is voxel / S


def regions(image):
    """(name, least SNR against the GPU mapper, setup of our mapper, setup
    of the real one): VTK's cropping presets on a box in the volume's middle
    third, and clipping planes through its centre."""
    b = image.GetBounds()
    box = lambda lo, hi: [b[2 * k] + (b[2 * k + 1] - b[2 * k]) * f for k in range(3) for f in (lo, hi)]
    # The sub-volume large enough that its image is not a few 8-bit levels
    # of the GPU's framebuffer; the fence and the cross on thirds.
    inner, third = box(0.12, 0.88), box(1.0 / 3.0, 2.0 / 3.0)
    centre = [0.5 * (b[2 * k] + b[2 * k + 1]) for k in range(3)]

    dims, spacing = image.GetDimensions(), image.GetSpacing()

    def gpu_planes(planes):
        # The planes VTK's GPU mapper crops at where we crop at `planes`:
        # its texture coordinate u' = ((p - b0) / h + 0.5) / n.
        out = []
        for k in range(3):
            for j in range(2):
                u = ((planes[2 * k + j] - b[2 * k]) / spacing[k] + 0.5) / dims[k]
                out.append(b[2 * k] + u * (b[2 * k + 1] - b[2 * k]))
        return out

    def cropping(flags, planes):
        def ours(m):
            m.SetCropping(1)
            m.SetCroppingRegionPlanes(planes)
            m.SetCroppingRegionFlags(flags)

        def real(r):
            r.SetCropping(True)
            r.SetCroppingRegionPlanes(gpu_planes(planes))
            r.SetCroppingRegionFlags(flags)
        return ours, real

    def clipping(planes):
        def ours(m):
            from vtkmodules.vtkCommonDataModel import vtkPlane
            for origin, normal in planes:
                p = vtkPlane()
                p.SetOrigin(origin)
                p.SetNormal(normal)
                m.AddClippingPlane(p)

        def real(r):
            for origin, normal in planes:
                r.AddClippingPlane(*(list(origin) + list(normal)))
        return ours, real

    one = [(centre, (1.0, 0.3, 0.2))]
    two = one + [(centre, (-0.2, 0.1, 1.0))]
    return [
        # vtkVolumeMapper.h's VTK_CROP_SUBVOLUME, VTK_CROP_FENCE, VTK_CROP_CROSS.
        ("cropped to the sub-volume", 25.0) + cropping(0x0002000, inner),
        ("cropped to a fence", 25.0) + cropping(0x2EBFEBA, third),
        ("cropped to a cross", 25.0) + cropping(0x0417410, third),
        ("clipped by one plane", 20.0) + clipping(one),
        ("clipped by two planes", 20.0) + clipping(two),
    ]


def compare(label, image):
    prop, camera, voxel = blend_scene(image)
    for blend, mode in ((0, "composite"), (1, "maximum")):
        plain = precision_image(image, prop, camera, SIZE, S, blend)
        for name, least, ours, real in regions(image):
            gpu, record = real_image("vtk-gpu", image, prop, camera, SIZE, voxel / S, blend_mode=blend, setup=real)
            mine = precision_image(image, prop, camera, SIZE, S, blend, setup=ours)
            snr = snr_db(gpu[:, :, :3], mine[:, :, :3])
            changed = snr_db(plain[:, :, :3], mine[:, :, :3])
            print("%s %s %s: against VTK's GPU mapper (%s) SNR %.2f dB; %.2f dB to the whole volume's image"
                  % (label, mode, name, record["opengl_renderer"], snr, changed))
            check(gpu[:, :, :3].mean() > 0.002, "%s %s %s: the GPU mapper draws something" % (label, mode, name))
            # Maximum Intensity: a ray meeting no kept sample draws the
            # transfer function at the range's low end (VTK's shader starts
            # its maximum there), which the GPU mapper's 8-bit tables and
            # framebuffer round; measured 24-43 dB against 20.
            least = min(least, 20.0) if blend == 1 else least
            check(snr >= least, "%s %s %s: SNR %.2f dB >= %.0f" % (label, mode, name, snr, least))
            # (A maximum may lie in what the region keeps: the change is
            # required of Composite only.)
            if blend == 0:
                check(changed < snr - 3.0, "%s %s %s: the region changes the image (%.2f dB to the whole "
                      "volume's)" % (label, mode, name, changed))


harness.on_builtin_and_real_volume("test_clipping_cropping", compare)
