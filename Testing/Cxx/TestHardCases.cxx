// Hard cases with defined results (issue 6): the flat region at p = 2 and 3,
// fp16 overflow and underflow, nearly opaque and nearly transparent transfer
// functions at s = 1 and 100, rays of more than 12,000 samples, opacity
// correction at s = 0.1 and 1000, opacity exactly 0 and 1, degenerate and
// flipped volumes, a camera inside the volume, rays that miss, a 1x1 image,
// and determinism across runs and thread counts. Every case is rendered by
// the MPFR and the fast back-end, which must agree bit for bit; each image
// must be free of NaN; and where a closed form exists the image matches it.
#include "RayCastRenderer.h"
#include "TestHarness.h"
#include "TestScenes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace pdvr;

namespace
{
// A 1 x 1 x n column seen along -z in parallel projection: the centre ray
// crosses n - 1 voxel lengths, (n - 1) s + 1 samples.
Scene Column(int n, double value, double s)
{
  Scene sc;
  sc.Values.assign(static_cast<size_t>(n), value);
  sc.Grid.Dimensions[0] = sc.Grid.Dimensions[1] = 1;
  sc.Grid.Dimensions[2] = n;
  sc.Grid.StepWorld = 1.0 / s;
  sc.Camera.Parallel = true;
  sc.Camera.ParallelScale = 0.25;
  sc.Camera.Position[2] = n + 10.0;
  sc.Camera.FocalPoint[2] = 0.0;
  sc.Settings.CorrectionNumerator = 1.0;
  sc.Settings.CorrectionDenominator = s;
  return sc;
}

void Constant(Scene& sc, double alpha, double colour)
{
  sc.Functions.Opacity.X = { -1e9, 1e9 };
  sc.Functions.Opacity.Y = { alpha, alpha };
  sc.Functions.Colour.assign(1, PiecewiseLinear());
  sc.Functions.Colour[0].X = { -1e9, 1e9 };
  sc.Functions.Colour[0].Y = { colour, colour };
}

std::string Render(const Scene& sc, Backend b, int threads, std::vector<double>& out,
  RenderStatistics* st = nullptr)
{
  RayGenerator rays(sc.Camera, sc.Grid, sc.Width, sc.Height);
  RenderJob job = SceneJob(sc, rays);
  job.Settings.Arithmetic = b;
  job.Threads = threads;
  out.assign(4 * static_cast<size_t>(sc.Width) * sc.Height, -1.0);
  RenderStatistics local;
  return RenderImage(job, out.data(), st ? st : &local);
}


bool Finite(const std::vector<double>& a)
{
  for (double v : a)
  {
    if (!std::isfinite(v))
    {
      return false;
    }
  }
  return true;
}

// Renders on both back-ends (the fast one where the formats allow it) and
// with 1 and 3 threads; checks agreement and finiteness; returns the image.
std::vector<double> Both(const char* what, const Scene& sc, RenderStatistics* st = nullptr)
{
  std::vector<double> ref, fast, threads3, again;
  const std::string e1 = Render(sc, Backend::Mpfr, 1, ref, st);
  const std::string e2 = Render(sc, Backend::Automatic, 1, fast);
  const std::string e3 = Render(sc, Backend::Automatic, 3, threads3);
  const std::string e4 = Render(sc, Backend::Automatic, 1, again);
  if (!e1.empty() || !e2.empty() || !e3.empty())
  {
    std::printf("%s: render failed: %s %s %s\n", what, e1.c_str(), e2.c_str(), e3.c_str());
  }
  PDVR_CHECK(e1.empty() && e2.empty() && e3.empty() && e4.empty());
  const bool same = PdvrSameBits(ref, fast) && PdvrSameBits(fast, threads3) && PdvrSameBits(fast, again);
  if (!same)
  {
    std::printf("%s: back-ends, thread counts or runs differ\n", what);
  }
  PDVR_CHECK(same);
  if (!Finite(ref))
  {
    std::printf("%s: non-finite pixel\n", what);
  }
  PDVR_CHECK(Finite(ref));
  double amax = 0.0;
  for (size_t i = 3; i < ref.size(); i += 4)
  {
    amax = std::max(amax, ref[i]);
  }
  std::printf("%-58s pixel 0: C=%.17g A=%.17g; max A %.17g\n", what, ref[0], ref[3], amax);
  return ref;
}
} // namespace

int main()
{
  NumberFormat fp16;
  FormatByName("fp16", &fp16);

  // The flat 0 dB region: at p = 2 and 3, RN(1 - 0.01) = 1, so nothing is
  // absorbed or emitted and the image is exactly 0.
  for (int p : { 2, 3 })
  {
    Scene sc = Column(20, 0.5, 2.0);
    Constant(sc, 0.01, 1.0);
    sc.Settings.Formats = StageFormats::Uniform({ p, -1000, 1000, false });
    const std::vector<double> img = Both(p == 2 ? "p=2, a=0.01: flat region" : "p=3, a=0.01: flat region", sc);
    PDVR_CHECK_EQ(img[0], 0.0);
    PDVR_CHECK_EQ(img[3], 0.0);
  }
  {
    // fp16 underflow: a = 1e-7 is an fp16 subnormal and 1 - a rounds to 1.
    Scene sc = Column(20, 0.5, 1.0);
    Constant(sc, 1e-7, 1.0);
    sc.Functions.Opacity.X = sc.Functions.Colour[0].X = { 0.0, 1.0 }; // inside fp16's range
    sc.Settings.Formats = StageFormats::Uniform(fp16);
    const std::vector<double> img = Both("fp16, a=1e-7: underflow to nothing", sc);
    PDVR_CHECK_EQ(img[3], 0.0);
  }
  {
    // fp16 overflow: data of 1e5 overflow to infinity when loaded, the lerps
    // give inf - inf = NaN, and a NaN sample compares equal to nothing
    // (mpfr_cmp gives 0), so classification takes the first node's value:
    // opacity 0. Defined and finite; the same on both back-ends.
    Scene sc = Column(8, 1e5, 1.0);
    sc.Functions.Opacity.X = { 0.0, 1.0 };
    sc.Functions.Opacity.Y = { 0.0, 0.5 };
    sc.Functions.Colour.assign(1, PiecewiseLinear());
    sc.Functions.Colour[0].X = { 0.0, 1.0 };
    sc.Functions.Colour[0].Y = { 0.0, 1.0 };
    sc.Settings.Formats = StageFormats::Uniform(fp16);
    const std::vector<double> img = Both("fp16, data 1e5: overflow in interpolation", sc);
    PDVR_CHECK_EQ(img[3], 0.0);
    // Transfer-function nodes beyond fp16's range make the classification
    // itself overflow (inf / inf): NaN pixels, which are counted and reported.
    Scene wide = Column(20, 0.5, 1.0);
    Constant(wide, 0.3, 1.0); // nodes at +-1e9
    wide.Settings.Formats = StageFormats::Uniform(fp16);
    std::vector<double> out;
    RenderStatistics st;
    PDVR_CHECK(Render(wide, Backend::Automatic, 1, out, &st).empty());
    PDVR_CHECK_EQ(st.NonFinitePixels, 1);
    std::printf("%-58s %lld non-finite pixel(s), reported\n", "fp16, TF nodes at +-1e9", st.NonFinitePixels);
  }
  for (double s : { 1.0, 100.0 })
  {
    // Nearly opaque, p = 24. At s = 1, A reaches exactly 1 and the ray stops.
    // At s = 100 each sample's a_d is 0.067, and once T a_d is below half an
    // ulp of A, A stagnates just below 1 (1 - A < 2^-20) and the ray runs to
    // its end: the accumulation saturates, it does not overshoot.
    Scene sc = Column(50, 0.5, s);
    Constant(sc, 0.999, 0.5);
    sc.Settings.Formats = StageFormats::Uniform({ 24, -1000, 1000, false });
    RenderStatistics st;
    const std::vector<double> img = Both(s == 1 ? "a=0.999, s=1: early termination" : "a=0.999, s=100: A stagnates below 1", sc, &st);
    if (s == 1)
    {
      PDVR_CHECK_EQ(img[3], 1.0);
      PDVR_CHECK(st.Samples < 50);
    }
    else
    {
      PDVR_CHECK(img[3] <= 1.0 && 1.0 - img[3] < std::ldexp(1.0, -20));
      PDVR_CHECK_EQ(st.Samples, (50 - 1) * 100 + 1);
    }
    // Nearly transparent, at p = 53: the closed form c (1 - (1 - a)^(L)),
    // L = samples / s voxel lengths. At s = 100 the correction
    // 1 - (1 - a)^(1/s) is about 1e-9 and loses 9 digits to cancellation, so
    // the bound is 2 ulp(1) / a_d relative (the pipeline's own error).
    Scene t = Column(50, 0.5, s);
    Constant(t, 1e-7, 0.5);
    t.Settings.Formats = StageFormats::Uniform({ 53, -1000, 1000, false });
    const std::vector<double> it = Both(s == 1 ? "a=1e-7, s=1, p=53: closed form" : "a=1e-7, s=100, p=53: closed form", t);
    const double samples = (50 - 1) * s + 1;
    const double exact = 1.0 - std::pow(1.0 - 1e-7, samples / s);
    const double rel = s == 1 ? 1e-9 : 2.0 * 0x1p-52 / (1e-7 / s);
    PDVR_CHECK_NEAR(it[3], exact, rel * exact);
    PDVR_CHECK_NEAR(it[0], 0.5 * exact, rel * exact);
  }
  {
    // A long ray: 625 voxels at s = 20, 12,481 samples. At p = 53 it meets
    // the closed form; at p = 24 the error stays of the order of
    // samples * 2^-24 relative (it follows the landscape, it does not blow up).
    for (int p : { 53, 24 })
    {
      Scene sc = Column(625, 0.5, 20.0);
      Constant(sc, 0.002, 1.0);
      sc.Settings.Formats = StageFormats::Uniform({ p, -1000, 1000, false });
      const std::vector<double> img = Both(p == 53 ? "625 voxels at s=20 (12,481 samples), p=53" : "625 voxels at s=20 (12,481 samples), p=24", sc);
      const double exact = 1.0 - std::pow(1.0 - 0.002, 624.0 + 1.0 / 20.0);
      const double tol = p == 53 ? 1e-10 : 12481.0 * std::ldexp(1.0, -24);
      PDVR_CHECK_NEAR(img[3], exact, tol);
    }
  }
  for (double s : { 0.1, 1000.0 })
  {
    // Opacity correction at exponents 10 and 0.001, against the closed form.
    Scene sc = Column(11, 0.5, s);
    Constant(sc, 0.3, 1.0);
    sc.Settings.Formats = StageFormats::Uniform({ 53, -1000, 1000, false });
    const std::vector<double> img = Both(s < 1 ? "s=0.1 (exponent 10), p=53" : "s=1000 (exponent 0.001), p=53", sc);
    const double samples = std::floor(10.0 * s + 1e-9) + 1;
    const double exact = 1.0 - std::pow(0.7, samples / s);
    PDVR_CHECK_NEAR(img[3], exact, 1e-9);
  }
  {
    // Opacity exactly 0: nothing; exactly 1: the first sample's colour.
    Scene zero = Column(10, 0.5, 2.0);
    Constant(zero, 0.0, 1.0);
    const std::vector<double> z = Both("a=0 exactly", zero);
    PDVR_CHECK_EQ(z[0], 0.0);
    PDVR_CHECK_EQ(z[3], 0.0);
    Scene one = Column(10, 0.5, 2.0);
    Constant(one, 1.0, 0.25);
    RenderStatistics st;
    const std::vector<double> o = Both("a=1 exactly", one, &st);
    PDVR_CHECK_EQ(o[0], 0.25);
    PDVR_CHECK_EQ(o[3], 1.0);
    PDVR_CHECK_EQ(st.Samples, 1);
  }
  {
    // Degenerate shapes: 1x1x1, 2x2x2, 1xNxM; a 1x1 image; perspective.
    const int shapes[][3] = { { 1, 1, 1 }, { 2, 2, 2 }, { 1, 7, 5 } };
    for (const auto& d : shapes)
    {
      Scene sc;
      const size_t n = static_cast<size_t>(d[0]) * d[1] * d[2];
      for (size_t i = 0; i < n; ++i)
      {
        sc.Values.push_back(static_cast<double>(i % 3) / 2.0);
      }
      for (int k = 0; k < 3; ++k)
      {
        sc.Grid.Dimensions[k] = d[k];
      }
      sc.Grid.StepWorld = 0.25;
      sc.Camera.Position[0] = 0.4;
      sc.Camera.Position[1] = 0.3;
      sc.Camera.Position[2] = 20.0;
      sc.Camera.FocalPoint[0] = 0.4 * (d[0] - 1);
      sc.Camera.FocalPoint[1] = 0.5 * (d[1] - 1);
      sc.Camera.FocalPoint[2] = 0.5 * (d[2] - 1);
      sc.Camera.ViewAngleDegrees = 20.0;
      Constant(sc, 0.2, 0.8);
      sc.Functions.Opacity.X = { 0.0, 1.0 };
      sc.Functions.Opacity.Y = { 0.05, 0.4 };
      sc.Settings.Formats = StageFormats::Uniform({ 11, -1000, 1000, false });
      sc.Settings.CorrectionDenominator = 4.0;
      sc.Width = 1;
      sc.Height = 1;
      char what[64];
      std::snprintf(what, sizeof what, "%dx%dx%d volume, 1x1 image", d[0], d[1], d[2]);
      Both(what, sc);
      sc.Width = 9;
      sc.Height = 7;
      std::snprintf(what, sizeof what, "%dx%dx%d volume, 9x7 image", d[0], d[1], d[2]);
      Both(what, sc);
    }
  }
  {
    // Anisotropic and negative spacing, an extent not starting at 0 (an
    // offset world-to-index map), a camera inside the volume, and a ray that
    // misses. The flipped volume seen from the flipped side equals the
    // original: the same samples in the same order.
    Scene base = Column(30, 0.0, 2.0);
    for (size_t i = 0; i < base.Values.size(); ++i)
    {
      base.Values[i] = static_cast<double>(i) / 29.0;
    }
    base.Functions.Opacity.X = { 0.0, 1.0 };
    base.Functions.Opacity.Y = { 0.0, 0.2 };
    base.Functions.Colour.assign(1, PiecewiseLinear());
    base.Functions.Colour[0].X = { 0.0, 1.0 };
    base.Functions.Colour[0].Y = { 1.0, 0.0 };
    base.Settings.Formats = StageFormats::Uniform({ 16, -1000, 1000, false });
    const std::vector<double> front = Both("gradient column, seen from +z", base);
    Scene flipped = base;
    flipped.Grid.WorldToIndex[2][2] = -1.0; // negative spacing: z runs the other way
    flipped.Grid.WorldToIndex[2][3] = 0.0;
    flipped.Camera.Position[2] = -40.0;
    const std::vector<double> back = Both("negative z spacing, seen from -z", flipped);
    PDVR_CHECK(PdvrSameBits(front, back));
    Scene aniso = base;
    aniso.Grid.WorldToIndex[2][2] = 1.0 / 7.5; // 7.5 world units per voxel in z
    aniso.Grid.StepWorld = 0.5;                // still s = 2 along the 0.5-unit x and y axes
    aniso.Camera.Position[2] = 400.0;
    Both("anisotropic spacing (z 15x coarser)", aniso);
    Scene offset = base;
    offset.Grid.WorldToIndex[2][3] = -100.0; // extent starting at 100
    offset.Camera.Position[2] = 250.0;
    const std::vector<double> off = Both("extent starting at z=100", offset);
    PDVR_CHECK(PdvrSameBits(front, off));
    Scene inside = base;
    inside.Camera.Parallel = false;
    inside.Camera.Position[2] = 15.0;
    Both("perspective camera inside the volume", inside);
    Scene miss = base;
    miss.Camera.Position[0] = miss.Camera.FocalPoint[0] = 50.0;
    const std::vector<double> m = Both("a ray that misses", miss);
    PDVR_CHECK_EQ(m[3], 0.0);
  }
  return PDVR_TEST_RESULT();
}
