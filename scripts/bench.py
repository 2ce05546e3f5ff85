"""Benchmark: the paper's timing configuration (a 256^3 volume, s = 2,
250x250 pixels, p = 24) through our MPFR path, beside VTK's
vtkFixedPointVolumeRayCastMapper on the same scene and sampling, in the same
run. Prints figures and the ratio; it is not a test.

  scripts/bench.sh [--resolution N] [--size PIXELS] [--p P] [--s S]
"""
import argparse
import time

from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkRenderer, vtkVolume, vtkVolumeProperty
from vtkmodules.vtkRenderingVolume import vtkFixedPointVolumeRayCastMapper
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401

from precisiondvr import data
from precisiondvr import render as R
from precisiondvr import transfer_function as TF

ap = argparse.ArgumentParser()
ap.add_argument("--resolution", type=int, default=256, help="Marschner-Lobb lattice points per axis")
ap.add_argument("--size", type=int, default=250)
ap.add_argument("--p", type=int, default=24)
ap.add_argument("--s", type=float, default=2.0)
ap.add_argument("--threads", type=int, default=0)
args = ap.parse_args()

image = data.marschner_lobb(args.resolution)
op, col = TF.build(TF.load("transparent"), image.GetPointData().GetScalars().GetRange(0))
cam = R.default_camera(image)
settings = {"Precision": args.p, "SamplesPerVoxel": args.s, "NumberOfThreads": args.threads}
_, mpfr_seconds, samples = R.render(image, op, col, cam, (args.size, args.size), settings)

# VTK's fixed-point CPU ray caster on the same volume, camera and sample distance.
voxel = min(abs(x) for x in image.GetSpacing())
fp = vtkFixedPointVolumeRayCastMapper()
fp.SetInputData(image)
fp.SetSampleDistance(voxel / args.s)
fp.SetInteractiveSampleDistance(voxel / args.s)
fp.AutoAdjustSampleDistancesOff()
fp.SetImageSampleDistance(1.0)
if args.threads:
    fp.SetNumberOfThreads(args.threads)
vol = vtkVolume()
vol.SetMapper(fp)
prop = vtkVolumeProperty()
prop.SetScalarOpacity(op)
prop.SetColor(col)
prop.SetInterpolationTypeToLinear()
vol.SetProperty(prop)
ren = vtkRenderer()
ren.AddVolume(vol)
ren.SetActiveCamera(cam)
win = vtkRenderWindow()
win.SetOffScreenRendering(1)
win.SetSize(args.size, args.size)
win.AddRenderer(ren)
win.Render()  # warm-up (builds fixed-point tables)
t0 = time.perf_counter()
win.Render()
fixed_seconds = time.perf_counter() - t0

print("scene: Marschner-Lobb %d^3, s=%g, %dx%d pixels, camera (1,1,2)" % (args.resolution, args.s, args.size, args.size))
print("%-44s %10s" % ("renderer", "seconds"))
print("%-44s %10.3f   (%d samples, %.1f ns/sample)" % ("PrecisionDVR MPFR path, p=%d" % args.p, mpfr_seconds, samples,
                                                     1e9 * mpfr_seconds / max(samples, 1)))
print("%-44s %10.3f" % ("vtkFixedPointVolumeRayCastMapper", fixed_seconds))
print("ratio MPFR / fixed-point: %.1fx" % (mpfr_seconds / fixed_seconds))
print("paper (GMP 4.2.4 + MPFR 2.4.0, 2.4 GHz Core 2 Duo): 120-180 s for this configuration")
