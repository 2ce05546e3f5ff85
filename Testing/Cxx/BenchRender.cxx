// Not a test: times one render configuration of the C++ renderer directly
// (no VTK), for quick before/after figures of a kernel change. The scene is
// scripts/bench.sh's: Marschner-Lobb n^3, s = 2, 250x250, camera (1, 1, 2),
// the transparent preset's opacity, with one white colour channel.
//
// Usage: BenchRender [n=40] [p=8] [repeats=5] [backend=0 automatic|1 mpfr|2 fast]
//                    [threads=2] [vectorized=1] [correction s=2] [vector pow=1]
//                    [colour=0 white|1 a 1025-node RGB table] [guessed segments=1]
// (correction s: the opacity exponent is 1/s; s = 2 is a square root, any
// other s a pow, as with ParaView's ScalarOpacityUnitDistance. colour 1:
// three channels tabulated at 1025 even nodes, as the mapper tabulates
// ParaView's default map; guessed segments 0: their binary search.)
// Prints the best time of the repeats and the render's statistics.
#include "AnalyticVolumes.h"
#include "RayCastRenderer.h"
#include "RayIntegratorSimd.h"
#include "TestScenes.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace pdvr;

int main(int argc, char** argv)
{
  auto arg = [&](int i, int fallback) { return argc > i ? std::atoi(argv[i]) : fallback; };
  const int n = arg(1, 40), p = arg(2, 8), repeats = std::max(arg(3, 5), 1), backend = arg(4, 0);
  const int threads = arg(5, 2);
  const bool vectorized = arg(6, 1) != 0;
  const double correction = argc > 7 ? std::atof(argv[7]) : 2.0;
  SetVectorPowEnabled(arg(8, 1) != 0);
  const int colour = arg(9, 0);
  SetGuessedSegmentsEnabled(arg(10, 1) != 0);
  if (n < 2 || n > 1024 || p < 2 || p > 200 || backend < 0 || backend > 2 || threads < 1 || !(correction > 0.0))
  {
    std::fprintf(stderr, "usage: BenchRender [n 2..1024] [p 2..200] [repeats] [backend 0|1|2] [threads] [vectorized 0|1] "
                         "[correction s > 0] [vector pow 0|1]\n");
    return 2;
  }
  const std::vector<double> values = SampleLattice(n, [](double x, double y, double z) { return MarschnerLobb(x, y, z); });
  TransferFunctions tf;
  tf.Opacity = TransparentOpacity();
  if (colour == 1)
  {
    // Smooth channels over the data's range [0, 1], 1025 even nodes.
    tf.Colour.resize(3);
    for (int ch = 0; ch < 3; ++ch)
    {
      for (int i = 0; i <= 1024; ++i)
      {
        tf.Colour[ch].X.push_back(i / 1024.0);
        tf.Colour[ch].Y.push_back(0.5 + 0.45 * std::sin(3.0 * i / 1024.0 + 2.0 * ch));
      }
    }
  }
  else
  {
    tf.Colour.resize(1);
    tf.Colour[0].X = { 0, 1 };
    tf.Colour[0].Y = { 1, 1 };
  }
  GridGeometry g;
  g.Dimensions[0] = g.Dimensions[1] = g.Dimensions[2] = n;
  g.StepWorld = 0.5;
  CameraModel cam;
  const double c = 0.5 * (n - 1), d[3] = { 1, 1, 2 }, len = std::sqrt(6.0);
  const double dist = 0.5 * std::sqrt(3.0) * (n - 1) / std::sin(15.0 * 3.14159265358979323846 / 180.0);
  for (int k = 0; k < 3; ++k)
  {
    cam.FocalPoint[k] = c;
    cam.Position[k] = c + dist * d[k] / len;
  }
  const int size = 250;
  RayGenerator rays(cam, g, size, size);
  RenderJob job;
  job.Rays = &rays;
  job.Volume.View(values.data());
  job.Volume.Dimensions[0] = job.Volume.Dimensions[1] = job.Volume.Dimensions[2] = n;
  job.Functions = &tf;
  job.Settings.Formats = StageFormats::Uniform(p == 53 ? NumberFormat{ 53, -1021, 1024, true } : NumberFormat{ p, -1000, 1000, false });
  job.Settings.CorrectionNumerator = 1.0;
  job.Settings.CorrectionDenominator = correction;
  job.Settings.Arithmetic = static_cast<Backend>(backend);
  job.Settings.Vectorized = vectorized;
  job.Width = job.Height = size;
  job.Threads = threads;
  PreparedSceneCache cache;
  job.Cache = &cache;
  job.VolumeVersion = 1;
  std::vector<double> rgba(4 * static_cast<size_t>(size) * size);
  RenderStatistics st;
  double best = 1e300;
  for (int r = 0; r < repeats; ++r)
  {
    const auto t0 = std::chrono::steady_clock::now();
    const std::string err = RenderImage(job, rgba.data(), &st);
    if (!err.empty())
    {
      std::fprintf(stderr, "%s\n", err.c_str());
      return 1;
    }
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::printf("n=%d p=%d %s (%s, %s): best of %d %.4f s, %lld samples, %lld skipped, %lld fallbacks\n", n, p,
    BackendName(st.Chosen), KernelName(st.Kernels[0]), st.Lanes ? st.Lanes : "scalar", repeats, best, st.Samples,
    st.SamplesSkipped, st.Fallbacks);
  if (st.PowLanes > 0)
  {
    std::printf("vector pow: %lld lanes, %lld (%.4f%%) left to the scalar kernel\n", st.PowLanes, st.PowLanesDeclined,
      100.0 * static_cast<double>(st.PowLanesDeclined) / static_cast<double>(st.PowLanes));
  }
  return 0;
}
