// Verification in the manner of Etiene et al. 2014 ("Verifying Volume
// Rendering Using Discretization Error Analysis"): a constant-density slab
// has the closed form I = c (1 - exp(-tau L)) with exp(-tau) = 1 - a per
// voxel. The renderer's error must fall at first order in the step size
// 1/s, at p = 53 and at p = 100.
#include "RayCastRenderer.h"
#include "TestHarness.h"

#include <cmath>
#include <cstdio>
#include <vector>

using namespace pdvr;

static double RenderCentre(int p, double s, const std::vector<double>& values, int nz)
{
  GridGeometry g;
  g.Dimensions[0] = 2;
  g.Dimensions[1] = 2;
  g.Dimensions[2] = nz;
  g.StepWorld = 1.0 / s;
  CameraModel cam;
  cam.Parallel = true;
  cam.ParallelScale = 0.25;
  cam.Position[0] = cam.FocalPoint[0] = 0.5;
  cam.Position[1] = cam.FocalPoint[1] = 0.5;
  cam.Position[2] = nz + 10.0;
  cam.FocalPoint[2] = 0.0;
  RayGenerator rays(cam, g, 1, 1);
  TransferFunctions tf;
  tf.Opacity.X = { 0.0, 1.0 };
  tf.Opacity.Y = { 0.1, 0.1 };
  tf.Colour.resize(1);
  tf.Colour[0].X = { 0.0 };
  tf.Colour[0].Y = { 1.0 };
  RenderJob job;
  job.Rays = &rays;
  job.Volume.View(values.data());
  job.Volume.Dimensions[0] = 2;
  job.Volume.Dimensions[1] = 2;
  job.Volume.Dimensions[2] = nz;
  job.Functions = &tf;
  NumberFormat f;
  f.Precision = p;
  job.Settings.Formats = StageFormats::Uniform(f);
  job.Settings.CorrectionNumerator = 1.0;
  job.Settings.CorrectionDenominator = s;
  job.Width = job.Height = 1;
  job.Threads = 1;
  double rgba[4];
  const std::string err = RenderImage(job, rgba, nullptr);
  if (!err.empty())
  {
    std::printf("render error: %s\n", err.c_str());
    return -1.0;
  }
  return rgba[0];
}

int main()
{
  const int nz = 9; // L = 8 voxels
  std::vector<double> values(2 * 2 * nz, 0.5);
  const double exact = 1.0 - std::pow(0.9, nz - 1);
  const double rates[] = { 4, 8, 16, 32, 64, 128 };
  for (int p : { 53, 100 })
  {
    // Least-squares slope of log(error) against log(step).
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const int m = sizeof(rates) / sizeof(rates[0]);
    for (double s : rates)
    {
      const double e = std::fabs(RenderCentre(p, s, values, nz) - exact);
      const double lx = std::log(1.0 / s), ly = std::log(e);
      std::printf("p=%d s=%g error=%.6e\n", p, s, e);
      sx += lx;
      sy += ly;
      sxx += lx * lx;
      sxy += lx * ly;
    }
    const double order = (m * sxy - sx * sy) / (m * sxx - sx * sx);
    std::printf("p=%d observed order of accuracy: %.4f\n", p, order);
    PDVR_CHECK(order > 0.9 && order < 1.1);
  }
  return PDVR_TEST_RESULT();
}
