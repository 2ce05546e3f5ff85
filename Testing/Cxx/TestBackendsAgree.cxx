// Differential test of whole renders: random small scenes (volumes, transfer
// functions, cameras, s, precisions per stage, exponent ranges) rendered by
// the MPFR back-end with no skipping (the reference) and by the fast
// back-end, with empty-space skipping on and off and with 1 and 2 threads.
// Every image must be equal bit for bit.
//
// Usage: TestBackendsAgree [scenes] [seed]   (the seed is printed)
#include "RayCastRenderer.h"
#include "TestHarness.h"
#include "TestScenes.h"

#include <array>
#include <cinttypes>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

using namespace pdvr;

namespace
{
double Uniform(std::mt19937_64& rng, double lo, double hi)
{
  return lo + (hi - lo) * std::ldexp(static_cast<double>(rng() >> 11), -53);
}

NumberFormat RandomFormat(std::mt19937_64& rng, int maxP)
{
  static const char* names[] = { "fp64", "fp32", "tf32", "fp16", "bf16", "fp8-e4m3", "fp8-e5m2" };
  NumberFormat f;
  const int kind = static_cast<int>(rng() % 10);
  if (kind < 6)
  {
    f.Precision = 2 + static_cast<int>(rng() % (maxP - 1));
  }
  else if (kind < 8)
  {
    FormatByName(names[rng() % 7], &f);
  }
  else
  {
    f.Precision = 2 + static_cast<int>(rng() % 30);
    f.EMin = -static_cast<long>(4 + rng() % 30);
    f.EMax = static_cast<long>(3 + rng() % 20);
    // Gradual underflow needs a normal binade (Validate refuses it otherwise).
    f.Subnormals = (rng() & 1) != 0 && f.EMax >= f.EMin + f.Precision - 1;
  }
  return f;
}

PiecewiseLinear RandomFunction(std::mt19937_64& rng, double lo, double hi, bool opacity)
{
  PiecewiseLinear f;
  const int n = 2 + static_cast<int>(rng() % 5);
  double x = lo - 0.1 * (hi - lo);
  for (int j = 0; j < n; ++j)
  {
    x += Uniform(rng, 0.0, 1.4 * (hi - lo) / n);
    f.X.push_back(x);
    double y = Uniform(rng, 0.0, 1.0);
    if (opacity)
    {
      const int k = static_cast<int>(rng() % 6);
      y = k == 0 ? 0.0 : k == 1 ? 1.0 : k == 2 ? 1e-7 : k == 3 ? 0.0 : y;
    }
    f.Y.push_back(y);
  }
  return f;
}

Scene RandomScene(std::mt19937_64& rng)
{
  Scene s;
  s.Width = 7;
  s.Height = 6;
  int* d = s.Grid.Dimensions;
  for (int k = 0; k < 3; ++k)
  {
    d[k] = 1 + static_cast<int>(rng() % 9);
  }
  if (rng() % 4 == 0)
  {
    d[rng() % 3] = 1; // a slab
  }
  const size_t n = static_cast<size_t>(d[0]) * d[1] * d[2];
  const double lo = (rng() & 1) ? 0.0 : -50.0, hi = (rng() & 1) ? 1.0 : 255.0;
  const bool integers = (rng() & 1) != 0;
  s.Values.resize(n);
  for (size_t i = 0; i < n; ++i)
  {
    double v = Uniform(rng, lo, hi);
    if (rng() % 3 == 0)
    {
      v = lo; // runs of empty space
    }
    s.Values[i] = integers ? std::floor(v) : v;
  }
  // Index space = world space with a random anisotropic scale; step by s.
  double spacing[3];
  for (int k = 0; k < 3; ++k)
  {
    spacing[k] = Uniform(rng, 0.3, 2.0);
    s.Grid.WorldToIndex[k][k] = 1.0 / spacing[k];
  }
  const double samplesPerVoxel[] = { 0.5, 1.0, 1.7, 2.0, 3.0, 5.0 };
  const double sv = samplesPerVoxel[rng() % 6];
  s.Grid.StepWorld = std::min(spacing[0], std::min(spacing[1], spacing[2])) / sv;
  // A camera around the box, parallel or perspective, sometimes inside it.
  double centre[3];
  for (int k = 0; k < 3; ++k)
  {
    centre[k] = 0.5 * (d[k] - 1) * spacing[k];
    s.Camera.FocalPoint[k] = centre[k] + Uniform(rng, -0.3, 0.3);
  }
  const double size = (d[0] * spacing[0] + d[1] * spacing[1] + d[2] * spacing[2]) / 3.0;
  const double dist = (rng() % 5 == 0) ? 0.2 : Uniform(rng, 1.5, 3.0) * size + 1.0;
  const double th = Uniform(rng, 0, 6.283), ph = Uniform(rng, -1.2, 1.2);
  s.Camera.Position[0] = centre[0] + dist * std::cos(th) * std::cos(ph);
  s.Camera.Position[1] = centre[1] + dist * std::sin(ph);
  s.Camera.Position[2] = centre[2] + dist * std::sin(th) * std::cos(ph);
  s.Camera.ViewUp[0] = 0.1;
  s.Camera.ViewUp[1] = 1.0;
  s.Camera.ViewUp[2] = 0.05;
  s.Camera.Parallel = (rng() & 1) != 0;
  s.Camera.ParallelScale = 0.7 * size + 0.5;
  s.Camera.ViewAngleDegrees = 40.0;
  s.Functions.Opacity = RandomFunction(rng, lo, hi, true);
  const int channels = (rng() & 1) ? 1 : 3;
  for (int c = 0; c < channels; ++c)
  {
    s.Functions.Colour.push_back(RandomFunction(rng, lo, hi, false));
  }
  // Formats: uniform or a per-stage mix; up to 64 bits.
  const NumberFormat base = RandomFormat(rng, 64);
  s.Settings.Formats = StageFormats::Uniform(base);
  if (rng() % 3 == 0)
  {
    for (auto& f : s.Settings.Formats.Formats)
    {
      f = RandomFormat(rng, 64);
    }
  }
  s.Settings.CorrectionNumerator = 1.0;
  s.Settings.CorrectionDenominator = sv;
  s.Settings.EarlyTermination = (rng() % 4) != 0;
  if (rng() % 4 == 0)
  {
    s.Settings.Interpolation = SampleInterpolation::Nearest;
  }
  // Half the scenes blend otherwise (VTK's numbering: 1..5 after Composite).
  if (rng() & 1)
  {
    s.Settings.Blend = static_cast<BlendMode>(1 + rng() % 5);
    const int isoValues = static_cast<int>(rng() % 4);
    for (int i = 0; i < isoValues; ++i)
    {
      s.Settings.IsoValues.push_back(Uniform(rng, lo, hi));
    }
    s.Settings.NormalizationRange[0] = lo;
    s.Settings.NormalizationRange[1] = (rng() % 8 == 0) ? lo : hi;
    if (rng() & 1)
    {
      s.Settings.AverageRange[0] = Uniform(rng, lo, hi);
      s.Settings.AverageRange[1] = Uniform(rng, s.Settings.AverageRange[0], hi);
    }
  }
  // A third of the scenes lit: VTK's headlight model or 1-5 coloured
  // directional lights, a random material.
  if (rng() % 3 == 0)
  {
    LightingSettings& l = s.Settings.Lighting;
    l.Shade = true;
    l.Ambient = Uniform(rng, 0.0, 0.5);
    l.Diffuse = Uniform(rng, 0.0, 1.0);
    l.Specular = Uniform(rng, 0.0, 1.0);
    const double powers[] = { 0.0, 1.0, 10.0, 20.0, 37.5, 128.0 };
    l.SpecularPower = powers[rng() % 6];
    l.TwoSided = (rng() & 1) != 0;
    l.Headlight = rng() % 3 == 0;
    const int lights = l.Headlight ? 1 : 1 + static_cast<int>(rng() % 5);
    for (int j = 0; j < lights; ++j)
    {
      SceneLight light;
      double n = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        light.Direction[k] = Uniform(rng, -1.0, 1.0);
        n += light.Direction[k] * light.Direction[k];
        light.Ambient[k] = (rng() & 1) ? 0.0 : Uniform(rng, 0.0, 0.3);
        light.Diffuse[k] = Uniform(rng, 0.0, 1.0);
        light.Specular[k] = Uniform(rng, 0.0, 1.0);
      }
      for (double& x : light.Direction)
      {
        x /= std::sqrt(n);
      }
      l.Lights.push_back(light);
    }
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        l.GradientToWorld[r][c] = s.Grid.WorldToIndex[c][r];
      }
    }
  }
  // A quarter of the scenes with a sample region: 1-3 clipping planes
  // through the volume (index space), cropping planes and flags, or both.
  if (rng() % 4 == 0)
  {
    SampleRegion& r = s.Settings.Region;
    const int kind = static_cast<int>(rng() % 3);
    if (kind != 1)
    {
      const int planes = 1 + static_cast<int>(rng() % 3);
      for (int j = 0; j < planes; ++j)
      {
        std::array<double, 4> p;
        double dot = 0.0;
        for (int k = 0; k < 3; ++k)
        {
          p[k] = Uniform(rng, -1.0, 1.0);
          dot += p[k] * Uniform(rng, 0.2, 0.8) * (d[k] - 1);
        }
        p[3] = -dot;
        r.Planes.push_back(p);
      }
    }
    if (kind != 0)
    {
      r.Cropping = true;
      for (int k = 0; k < 3; ++k)
      {
        r.CropLo[k] = Uniform(rng, -0.5, 0.5 * d[k]);
        r.CropHi[k] = Uniform(rng, r.CropLo[k], d[k]);
      }
      r.CropFlags = static_cast<int>(rng() & 0x7ffffff);
    }
  }
  char buf[256];
  std::snprintf(buf, sizeof buf, "dims %dx%dx%d s=%g p=%d..%d channels=%d %s %s %s%s%s", d[0], d[1], d[2],
    sv, s.Settings.Formats.Formats[0].Precision, s.Settings.Formats.Formats[4].Precision,
    channels, s.Camera.Parallel ? "parallel" : "perspective", SampleInterpolationName(s.Settings.Interpolation),
    BlendModeName(s.Settings.Blend), s.Settings.Lighting.Shade ? " lit" : "",
    s.Settings.Region.Active() ? " region" : "");
  s.Description = buf;
  return s;
}

bool Render(const Scene& s, Backend b, bool skipping, int threads, std::vector<double>& out,
  RenderStatistics* stats, bool vectorized = true)
{
  RayGenerator rays(s.Camera, s.Grid, s.Width, s.Height);
  RenderJob job = SceneJob(s, rays);
  job.Settings.Arithmetic = b;
  job.Settings.EmptySpaceSkipping = skipping;
  job.Settings.Vectorized = vectorized;
  job.Threads = threads;
  out.assign(4 * s.Width * s.Height, 0.0);
  const std::string err = RenderImage(job, out.data(), stats);
  if (!err.empty())
  {
    std::printf("render failed (%s): %s\n", s.Description.c_str(), err.c_str());
    return false;
  }
  return true;
}

} // namespace

int main(int argc, char** argv)
{
  const long scenes = argc > 1 ? std::atol(argv[1]) : 2000;
  // "random" draws a fresh seed; either way it is printed so a failure can be replayed.
  std::uint64_t seed = 42ull;
  if (argc > 2)
  {
    seed = std::strcmp(argv[2], "random") == 0 ? std::random_device()() * 2654435761ull + 1
                                                : std::strtoull(argv[2], nullptr, 10);
  }
  std::printf("TestBackendsAgree: %ld scenes, seed %" PRIu64 "\n", scenes, seed);
  // PDVR_DEBUG_SCENE=n renders only scene n of the sequence and prints it.
  const long debugScene = std::getenv("PDVR_DEBUG_SCENE") ? std::atol(std::getenv("PDVR_DEBUG_SCENE")) : -1;
  std::mt19937_64 rng(seed);
  long fastScenes = 0, skippedScenes = 0, mismatches = 0;
  long long samples = 0, skipped = 0, fallbacks = 0, vectorRenders = 0, litVectorRenders = 0;
  for (long n = 0; n < scenes; ++n)
  {
    const Scene s = RandomScene(rng);
    if (debugScene >= 0 && n != debugScene)
    {
      continue;
    }
    if (debugScene >= 0)
    {
      for (const auto& f : s.Settings.Formats.Formats)
      {
        std::printf("format p=%d emin=%ld emax=%ld sub=%d\n", f.Precision, f.EMin, f.EMax, f.Subnormals);
      }
      for (double v : s.Values)
      {
        std::printf("%g ", v);
      }
      const LightingSettings& l = s.Settings.Lighting;
      std::printf("\nlighting: shade %d headlight %d two-sided %d ka %a kd %a ks %a power %a lights %zu\n", l.Shade,
        l.Headlight, l.TwoSided, l.Ambient, l.Diffuse, l.Specular, l.SpecularPower, l.Lights.size());
      for (const SceneLight& light : l.Lights)
      {
        std::printf("  light dir %a %a %a diffuse %a %a %a specular %a %a %a ambient %a %a %a\n",
          light.Direction[0], light.Direction[1], light.Direction[2], light.Diffuse[0], light.Diffuse[1],
          light.Diffuse[2], light.Specular[0], light.Specular[1], light.Specular[2], light.Ambient[0],
          light.Ambient[1], light.Ambient[2]);
      }
      std::printf("colour:");
      for (const auto& c : s.Functions.Colour)
      {
        for (size_t j = 0; j < c.X.size(); ++j)
        {
          std::printf(" (%a, %a)", c.X[j], c.Y[j]);
        }
        std::printf(" |");
      }
      std::printf("\nopacity:");
      for (size_t j = 0; j < s.Functions.Opacity.X.size(); ++j)
      {
        std::printf(" (%a, %a)", s.Functions.Opacity.X[j], s.Functions.Opacity.Y[j]);
      }
      std::printf("\n");
    }
    std::vector<double> ref, img;
    RenderStatistics st;
    if (!Render(s, Backend::Mpfr, false, 1, ref, &st))
    {
      ++mismatches;
      continue;
    }
    samples += st.Samples;
    struct Variant
    {
      Backend B;
      bool Skip;
      int Threads;
      bool Vectorized;
    };
    // The fast back-end with the vector integrator where it applies and with
    // the scalar one.
    for (const Variant v : { Variant{ Backend::Mpfr, true, 2, true },
           Variant{ Backend::Automatic, false, 1, true }, Variant{ Backend::Automatic, true, 2, true },
           Variant{ Backend::Automatic, true, 1, false } })
    {
      if (!Render(s, v.B, v.Skip, v.Threads, img, &st, v.Vectorized))
      {
        ++mismatches;
        continue;
      }
      if (v.B == Backend::Automatic && st.Chosen == Backend::Fast)
      {
        ++fastScenes;
        fallbacks += st.Fallbacks;
        vectorRenders += st.Vectorized;
        litVectorRenders += st.Vectorized && s.Settings.Lighting.Shade;
      }
      if (v.Skip && st.SamplesSkipped > 0)
      {
        ++skippedScenes;
        skipped += st.SamplesSkipped;
      }
      if (!PdvrSameBits(ref, img))
      {
        ++mismatches;
        if (mismatches <= 10)
        {
          std::printf("MISMATCH scene %ld (%s) backend %s%s skip %d threads %d\n", n,
            s.Description.c_str(), BackendName(st.Chosen), st.Vectorized ? " (vector)" : "",
            v.Skip ? 1 : 0, v.Threads);
          for (size_t i = 0; i < ref.size(); ++i)
          {
            if (std::memcmp(&ref[i], &img[i], sizeof(double)) != 0)
            {
              std::printf("  first differing value %zu: %a vs %a\n", i, img[i], ref[i]);
              break;
            }
          }
        }
      }
    }
  }
  std::printf("%ld scenes (%lld reference samples), %ld renders on the fast back-end (%lld with "
              "the vector integrator, %lld of them lit), %ld with skipping active (%lld samples skipped), "
              "%lld fast operations redone in MPFR, %ld mismatches\n",
    scenes, samples, fastScenes, vectorRenders, litVectorRenders, skippedScenes, skipped, fallbacks, mismatches);
  PDVR_CHECK(mismatches == 0);
  if (debugScene < 0)
  {
    // The run must exercise what it claims to compare.
    PDVR_CHECK(fastScenes > 0);
    // Where the processor has AVX2 the vector integrator must have run.
#if defined(__x86_64__)
    PDVR_CHECK(!__builtin_cpu_supports("avx2") || vectorRenders > 0);
    PDVR_CHECK(!__builtin_cpu_supports("avx2") || scenes < 200 || litVectorRenders > 0);
#endif
    PDVR_CHECK(skippedScenes > 0);
  }
  return PDVR_TEST_RESULT();
}
