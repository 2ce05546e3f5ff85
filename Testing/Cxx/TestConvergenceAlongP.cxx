// Convergence along p (issue 6, after Etiene et al. 2014 in step size): on
// every built-in scene, SNR against a p = 53 reference rises by about 6 dB
// per bit of pipeline precision (the paper's feature II: 5-7 dB/bit) once p
// has left the flat 0 dB region. The slope is fitted by least squares over
// the p whose SNR lies in [15, 120] dB and printed with its residual.
#include "AnalyticVolumes.h"
#include "ImageFidelity.h"
#include "RayCastRenderer.h"
#include "TestHarness.h"
#include "TestScenes.h"

#include <cmath>
#include <cstdio>
#include <vector>

using namespace pdvr;

namespace
{
std::vector<double> RenderAt(const std::vector<double>& values, int n, const TransferFunctions& tf,
  int p, int size)
{
  GridGeometry g;
  g.Dimensions[0] = g.Dimensions[1] = g.Dimensions[2] = n;
  g.StepWorld = 0.5; // s = 2
  CameraModel cam;
  const double c = 0.5 * (n - 1);
  for (int k = 0; k < 3; ++k)
  {
    cam.FocalPoint[k] = c;
  }
  // The CLI's default view direction (1, 1, 2), the whole volume in view.
  const double d[3] = { 1, 1, 2 }, len = std::sqrt(6.0);
  const double dist = 0.5 * std::sqrt(3.0) * (n - 1) / std::sin(15.0 * 3.14159265358979323846 / 180.0);
  for (int k = 0; k < 3; ++k)
  {
    cam.Position[k] = c + dist * d[k] / len;
  }
  RayGenerator rays(cam, g, size, size);
  RenderJob job = LatticeJob(rays, values, n, tf, StageFormats::Uniform({ p, -1000, 1000, false }), 2.0, size);
  std::vector<double> img(4 * static_cast<size_t>(size) * size);
  RenderStatistics st;
  const std::string err = RenderImage(job, img.data(), &st);
  PDVR_CHECK(err.empty());
  // SNR over the colour components, as the paper measures it.
  std::vector<double> rgb;
  for (size_t i = 0; i < img.size(); i += 4)
  {
    rgb.insert(rgb.end(), { img[i], img[i + 1], img[i + 2] });
  }
  return rgb;
}

void Check(const char* name, const std::vector<double>& values, int n, const TransferFunctions& tf)
{
  const int size = 64;
  const std::vector<double> ref = RenderAt(values, n, tf, 53, size);
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int m = 0;
  std::vector<std::pair<int, double>> used;
  for (int p = 2; p <= 30; ++p)
  {
    const std::vector<double> img = RenderAt(values, n, tf, p, size);
    const Fidelity f = CompareImages(ref.data(), img.data(), ref.size());
    PDVR_CHECK(f.Defined);
    std::printf("%s p=%2d SNR %7.2f dB\n", name, p, f.SNRdB);
    if (f.Defined && f.SNRdB >= 15.0 && f.SNRdB <= 120.0)
    {
      sx += p;
      sy += f.SNRdB;
      sxx += double(p) * p;
      sxy += p * f.SNRdB;
      ++m;
      used.emplace_back(p, f.SNRdB);
    }
  }
  PDVR_CHECK(m >= 8);
  const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
  const double offset = (sy - slope * sx) / m;
  double ss = 0;
  for (const auto& u : used)
  {
    const double r = u.second - (slope * u.first + offset);
    ss += r * r;
  }
  const double rms = std::sqrt(ss / m);
  std::printf("%s: SNR = %.3f dB/bit * p %+.2f dB over %d points (p %d..%d), rms residual %.2f dB\n",
    name, slope, offset, m, used.front().first, used.back().first, rms);
  PDVR_CHECK(slope > 5.0 && slope < 7.0);
  PDVR_CHECK(rms < 3.0);
}
} // namespace

int main()
{
  // The paper's wide low-opacity envelope, on the data range [0, 1].
  TransferFunctions tf;
  tf.Opacity = TransparentOpacity();
  tf.Colour.resize(1);
  tf.Colour[0].X = { 0.0, 1.0 };
  tf.Colour[0].Y = { 0.2, 1.0 };
  const int n = 40;
  Check("Marschner-Lobb 40^3", SampleLattice(n, [](double x, double y, double z) { return MarschnerLobb(x, y, z); }), n, tf);
  TransferFunctions tfs = tf;
  tfs.Opacity.X = { 0.0, 0.05, 0.3, 1.0 };
  tfs.Opacity.Y = { 0.0, 0.02, 0.2, 0.3 };
  Check("Shepp-Logan 40^3", SampleLattice(n, [](double x, double y, double z) { return SheppLogan(x, y, z); }), n, tfs);
  return PDVR_TEST_RESULT();
}
