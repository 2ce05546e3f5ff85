// The vector integrator (RayIntegratorSimd.cxx) against the MPFR path and the
// scalar fast integrator: for every lane kind, the formats that select it give
// MPFR's bits, on a volume whose dimensions cross the 8-cell bricks unevenly,
// with 1 and 2 threads and skipping on and off; a scene whose values leave the
// float range hands its tiles to the scalar integrator with the same bits; a
// stage mix takes the scalar integrator. TestBackendsAgree adds random scenes.
#include "AnalyticVolumes.h"
#include "RayCastRenderer.h"
#include "RayIntegratorSimd.h"
#include "TestHarness.h"
#include "TestScenes.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace pdvr;

namespace
{
// Marschner-Lobb on 19 x 10 x 33 points: 2-5 bricks per axis, none full at the end.
Scene MarschnerLobbScene()
{
  Scene s;
  const int* d = s.Grid.Dimensions;
  s.Grid.Dimensions[0] = 19;
  s.Grid.Dimensions[1] = 10;
  s.Grid.Dimensions[2] = 33;
  for (int z = 0; z < d[2]; ++z)
  {
    for (int y = 0; y < d[1]; ++y)
    {
      for (int x = 0; x < d[0]; ++x)
      {
        s.Values.push_back(MarschnerLobb(2.0 * x / (d[0] - 1) - 1, 2.0 * y / (d[1] - 1) - 1,
          2.0 * z / (d[2] - 1) - 1));
      }
    }
  }
  // The "transparent" preset's opacity (zero runs: skipping) and a colour
  // that is not constant (its classification is computed, and remembered).
  s.Functions.Opacity = TransparentOpacity();
  s.Functions.Colour.resize(3);
  s.Functions.Colour[0].X = { 0, 1 };
  s.Functions.Colour[0].Y = { 0.2, 1 };
  s.Functions.Colour[1].X = { 0, 0.5, 1 };
  s.Functions.Colour[1].Y = { 1, 0.3, 0.6 };
  s.Functions.Colour[2].X = { 0, 1 };
  s.Functions.Colour[2].Y = { 0.9, 0.9 };
  return s;
}

using Result = RenderedImage;

Result Render(const Scene& s, const StageFormats& formats, Backend backend, bool vectorized, bool skipping,
  int threads, double sv = 2.0)
{
  GridGeometry g = s.Grid;
  g.StepWorld = 1.0 / sv;
  CameraModel cam;
  const double d[3] = { 1, 1, 2 }, len = std::sqrt(6.0);
  for (int k = 0; k < 3; ++k)
  {
    cam.FocalPoint[k] = 0.5 * (s.Grid.Dimensions[k] - 1);
    cam.Position[k] = cam.FocalPoint[k] + 90.0 * d[k] / len;
  }
  const int size = 48;
  RayGenerator rays(cam, g, size, size);
  RenderJob job = SceneJob(s, rays);
  job.Settings.Formats = formats;
  job.Settings.CorrectionNumerator = 1.0;
  job.Settings.CorrectionDenominator = sv;
  job.Settings.Arithmetic = backend;
  job.Settings.Vectorized = vectorized;
  job.Settings.EmptySpaceSkipping = skipping;
  job.Width = job.Height = size;
  job.Threads = threads;
  return RenderJobImage(job);
}

NumberFormat Named(const char* name)
{
  NumberFormat f;
  FormatByName(name, &f);
  return f;
}

// Renders with MPFR (no skipping) as the reference, then the fast back-end
// vectorized (1 and 2 threads, skipping on and off) and scalar: every image
// equal; the vector renders on the expected lanes (when the processor has
// the instructions).
void CheckLanes(const Scene& s, const StageFormats& formats, const char* expected, const char* what,
  double sv = 2.0)
{
  const Result ref = Render(s, formats, Backend::Mpfr, false, false, 2, sv);
  PDVR_CHECK(ref.Ok);
  struct Variant
  {
    bool Vectorized, Skipping;
    int Threads;
  };
  for (const Variant v : { Variant{ true, true, 2 }, Variant{ true, true, 1 }, Variant{ true, false, 2 },
         Variant{ false, true, 2 } })
  {
    const Result r = Render(s, formats, Backend::Automatic, v.Vectorized, v.Skipping, v.Threads, sv);
    PDVR_CHECK(r.Ok);
    const bool same = PdvrSameBits(ref.Image, r.Image);
    if (!same)
    {
      std::printf("MISMATCH %s (vectorized %d, skipping %d, threads %d)\n", what, v.Vectorized, v.Skipping,
        v.Threads);
    }
    PDVR_CHECK(same);
    PDVR_CHECK(r.Stats.Chosen == Backend::Fast);
    const char* lanes = r.Stats.Lanes ? r.Stats.Lanes : "scalar";
    if (v.Vectorized && SimdIntegratorAvailable())
    {
      if (std::strcmp(lanes, expected) != 0)
      {
        std::printf("%s: lanes '%s', expected '%s'\n", what, lanes, expected);
      }
      PDVR_CHECK(std::strcmp(lanes, expected) == 0);
    }
    else
    {
      PDVR_CHECK(!r.Stats.Vectorized);
    }
    if (v.Skipping && v.Vectorized && v.Threads == 2)
    {
      std::printf("%-28s %-26s %lld samples, %lld skipped, identical\n", what, lanes, r.Stats.Samples,
        r.Stats.SamplesSkipped);
    }
  }
}
} // namespace

int main()
{
  if (!SimdIntegratorAvailable())
  {
    std::printf("no AVX2/FMA here: the vector integrator is not used (its checks below are skipped)\n");
  }
  const Scene ml = MarschnerLobbScene();
  const NumberFormat wide8{ 8, -1000, 1000, false }, wide11{ 11, -1000, 1000, false };
  const NumberFormat wide16{ 16, -1000, 1000, false }, wide24{ 24, -1000, 1000, false };
  const NumberFormat wide40{ 40, -1000, 1000, false }, wide53{ 53, -1000, 1000, false };
  CheckLanes(ml, StageFormats::Uniform(wide8), "8 x float, rounded to p", "p = 8");
  CheckLanes(ml, StageFormats::Uniform(wide11), "8 x float, rounded to p", "p = 11");
  CheckLanes(ml, StageFormats::Uniform(Named("fp16")), "8 x float, rounded to p", "fp16 (subnormals)");
  CheckLanes(ml, StageFormats::Uniform(Named("bf16")), "8 x float, rounded to p", "bf16");
  CheckLanes(ml, StageFormats::Uniform(Named("fp8-e4m3")), "8 x float, rounded to p", "fp8-e4m3");
  CheckLanes(ml, StageFormats::Uniform(wide24), "8 x float, p = 24", "p = 24");
  CheckLanes(ml, StageFormats::Uniform(Named("fp32")), "8 x binary32", "fp32");
  CheckLanes(ml, StageFormats::Uniform(wide16), "4 x double, rounded to p", "p = 16");
  CheckLanes(ml, StageFormats::Uniform(Named("tf32")), "8 x float, rounded to p", "tf32");
  CheckLanes(ml, StageFormats::Uniform(wide40), "4 x double, error-free", "p = 40");
  CheckLanes(ml, StageFormats::Uniform(wide53), "4 x double, native", "p = 53");
  CheckLanes(ml, StageFormats::Uniform(Named("fp64")), "4 x double, native", "fp64");
  // Other opacity exponents 1/s than 1/2 (a sqrt): the vector pow
  // (SimdPow.h) on every lane kind that has it, and 1/s = 2.
  CheckLanes(ml, StageFormats::Uniform(wide8), "8 x float, rounded to p", "p = 8, s = 1.745", 1.745);
  CheckLanes(ml, StageFormats::Uniform(Named("fp16")), "8 x float, rounded to p", "fp16, s = 3", 3.0);
  CheckLanes(ml, StageFormats::Uniform(wide24), "8 x float, p = 24", "p = 24, s = 1.745", 1.745);
  CheckLanes(ml, StageFormats::Uniform(Named("fp32")), "8 x binary32", "fp32, s = 0.5", 0.5);
  CheckLanes(ml, StageFormats::Uniform(wide16), "4 x double, rounded to p", "p = 16, s = 1.745", 1.745);
  CheckLanes(ml, StageFormats::Uniform(wide40), "4 x double, error-free", "p = 40, s = 1.745", 1.745);
  CheckLanes(ml, StageFormats::Uniform(wide53), "4 x double, native", "p = 53, s = 3", 3.0);
  // Per-stage formats of one lane kind share the lanes (conversions between
  // stages); a mix of kinds takes the scalar integrator.
  StageFormats small = StageFormats::Uniform(wide8);
  small.Formats[2] = wide11;
  small.Formats[4] = NumberFormat{ 5, -1000, 1000, false };
  CheckLanes(ml, small, "8 x float, rounded to p", "p = 8/11/5 by stage");
  StageFormats mixed = StageFormats::Uniform(wide24);
  mixed.Formats[3] = wide40;
  CheckLanes(ml, mixed, "scalar", "p = 24 with p = 40 correction");

  // At p = 4 the step is below half an ulp from coordinate 16 up: positions
  // stop moving, and rays end once their accumulators stop changing too.
  const NumberFormat wide4{ 4, -1000, 1000, false };
  CheckLanes(ml, StageFormats::Uniform(wide4), "8 x float, rounded to p", "p = 4");
  {
    const Result vector = Render(ml, StageFormats::Uniform(wide4), Backend::Automatic, true, true, 2);
    const Result scalar = Render(ml, StageFormats::Uniform(wide4), Backend::Automatic, false, true, 2);
    std::printf("p = 4: %lld samples shaded by the vector integrator, %lld by the scalar one, of %lld\n",
      vector.Stats.Samples, scalar.Stats.Samples, scalar.Stats.Samples + scalar.Stats.SamplesSkipped);
    PDVR_CHECK_EQ(vector.Stats.Samples + vector.Stats.SamplesSkipped, scalar.Stats.Samples + scalar.Stats.SamplesSkipped);
    PDVR_CHECK(!SimdIntegratorAvailable() || vector.Stats.Samples < scalar.Stats.Samples / 2);
  }

  // Lit (Shade on, docs/numerics.md 3.11): ParaView's light kit of four
  // coloured lights, and VTK's headlight model, on every lane kind; a grey
  // map lights three channels; a stage mix with the shading stage apart.
  // A shading format whose numbers are not all floats (the paper's wide
  // exponent range) takes double lanes: lighting's small numbers would hand
  // the float lanes' batches to the scalar integrator; named formats
  // (fp16, bf16, fp8: all floats) keep the float lanes.
  Scene lit = ml;
  {
    LightingSettings& l = lit.Settings.Lighting;
    l.Shade = true;
    l.Ambient = 0.2;
    l.Diffuse = 0.7;
    l.Specular = 0.3;
    l.SpecularPower = 20.0;
    const double directions[4][3] = { { 0.3, -0.5, -0.81 }, { -0.7, 0.2, -0.68 }, { 0.1, 0.9, 0.42 },
      { -0.2, -0.1, 0.97 } };
    const double warmth[4][3] = { { 1.0, 0.97, 0.9 }, { 0.8, 0.85, 1.0 }, { 0.9, 0.9, 0.9 }, { 0.6, 0.6, 0.65 } };
    for (int j = 0; j < 4; ++j)
    {
      SceneLight light;
      const double n = std::sqrt(directions[j][0] * directions[j][0] + directions[j][1] * directions[j][1] +
        directions[j][2] * directions[j][2]);
      for (int k = 0; k < 3; ++k)
      {
        light.Direction[k] = directions[j][k] / n;
        light.Diffuse[k] = light.Specular[k] = warmth[j][k];
        light.Ambient[k] = j == 0 ? 0.1 : 0.0;
      }
      l.Lights.push_back(light);
    }
    // A grid that is not a cube of unit voxels: the gradient matrix matters.
    const double g[3][3] = { { 1.0 / 0.9, 0, 0 }, { 0, 1.0 / 1.3, 0 }, { 0, 0, 1.0 / 0.7 } };
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        l.GradientToWorld[r][c] = g[r][c];
      }
    }
  }
  CheckLanes(lit, StageFormats::Uniform(wide8), "4 x double, rounded to p", "lit, light kit, p = 8");
  CheckLanes(lit, StageFormats::Uniform(Named("fp16")), "8 x float, rounded to p", "lit, light kit, fp16");
  CheckLanes(lit, StageFormats::Uniform(wide24), "4 x double, rounded to p", "lit, light kit, p = 24");
  CheckLanes(lit, StageFormats::Uniform(Named("fp32")), "8 x binary32", "lit, light kit, fp32");
  CheckLanes(lit, StageFormats::Uniform(wide16), "4 x double, rounded to p", "lit, light kit, p = 16");
  CheckLanes(lit, StageFormats::Uniform(wide40), "4 x double, error-free", "lit, light kit, p = 40");
  CheckLanes(lit, StageFormats::Uniform(Named("fp64")), "4 x double, native", "lit, light kit, fp64");
  CheckLanes(lit, StageFormats::Uniform(wide24), "4 x double, rounded to p", "lit, light kit, p = 24, s = 1.745", 1.745);
  StageFormats litMix = StageFormats::Uniform(wide8);
  litMix.Formats[5] = wide11;
  CheckLanes(lit, litMix, "4 x double, rounded to p", "lit, p = 8, shading p = 11");
  Scene headlight = lit;
  {
    LightingSettings& l = headlight.Settings.Lighting;
    l.Headlight = true;
    l.Lights.resize(1);
    l.SpecularPower = 10.0;
  }
  CheckLanes(headlight, StageFormats::Uniform(Named("fp16")), "8 x float, rounded to p", "lit, headlight, fp16");
  CheckLanes(headlight, StageFormats::Uniform(Named("fp32")), "8 x binary32", "lit, headlight, fp32");
  CheckLanes(headlight, StageFormats::Uniform(wide53), "4 x double, native", "lit, headlight, p = 53");
  Scene litGrey = lit;
  litGrey.Functions.Colour[1] = litGrey.Functions.Colour[0];
  litGrey.Functions.Colour[2] = litGrey.Functions.Colour[0];
  CheckLanes(litGrey, StageFormats::Uniform(wide11), "4 x double, rounded to p", "lit grey map, p = 11");
  litGrey.Functions.Colour.resize(1);
  CheckLanes(litGrey, StageFormats::Uniform(wide24), "4 x double, rounded to p", "lit one-channel map, p = 24");
  // At p = 4 positions stall and a ray ends once its accumulators stop
  // changing: all three lit channels, not the one classified channel.
  CheckLanes(litGrey, StageFormats::Uniform(NumberFormat{ 4, -1000, 1000, false }), "4 x double, rounded to p",
    "lit one-channel map, p = 4");
  CheckLanes(litGrey, StageFormats::Uniform(Named("fp8-e4m3")), "8 x float, rounded to p",
    "lit one-channel map, fp8-e4m3");

  // A grey map: three channels with one function (computed once, copied).
  Scene grey = ml;
  grey.Functions.Colour[1] = grey.Functions.Colour[0];
  grey.Functions.Colour[2] = grey.Functions.Colour[0];
  CheckLanes(grey, StageFormats::Uniform(wide8), "8 x float, rounded to p", "grey map, p = 8");
  CheckLanes(grey, StageFormats::Uniform(wide40), "4 x double, error-free", "grey map, p = 40");

  // A tabulated colour map, as the mapper makes of ParaView's default map
  // (1025 nodes per channel), and an opacity of 40 nodes: the vector
  // integrator searches its segments by bisection, and must land where the
  // scalar one does, also at p = 4, where rounding merges most nodes.
  Scene table = ml;
  for (int c = 0; c < 3; ++c)
  {
    PiecewiseLinear& f = table.Functions.Colour[c];
    f.X.clear();
    f.Y.clear();
    for (int i = 0; i <= 1024; ++i)
    {
      f.X.push_back(i / 1024.0);
      f.Y.push_back(0.5 + 0.5 * std::sin(7.0 * i / 1024.0 + c));
    }
  }
  table.Functions.Opacity.X.clear();
  table.Functions.Opacity.Y.clear();
  for (int i = 0; i < 40; ++i)
  {
    const double x = i / 39.0;
    table.Functions.Opacity.X.push_back(x);
    table.Functions.Opacity.Y.push_back(0.08 * std::sin(3.0 * x) * std::sin(3.0 * x));
  }
  CheckLanes(table, StageFormats::Uniform(wide8), "8 x float, rounded to p", "1025-node table, p = 8");
  CheckLanes(table, StageFormats::Uniform(wide4), "8 x float, rounded to p", "1025-node table, p = 4");
  CheckLanes(table, StageFormats::Uniform(wide24), "8 x float, p = 24", "1025-node table, p = 24");
  CheckLanes(table, StageFormats::Uniform(wide40), "4 x double, error-free", "1025-node table, p = 40");

  // The same table over nodes whose even places are not float numbers and
  // that rounding at p = 11 moves by up to a segment: the guessed segment
  // (SimdFunction::Even) is off and takes its correction steps.
  Scene shifted = table;
  for (int c = 0; c < 3; ++c)
  {
    for (int i = 0; i <= 1024; ++i)
    {
      shifted.Functions.Colour[c].X[i] = 0.0003 + 0.9991 * i / 1024.0;
    }
  }
  CheckLanes(shifted, StageFormats::Uniform(wide11), "8 x float, rounded to p", "shifted 1025-node table, p = 11");
  CheckLanes(shifted, StageFormats::Uniform(wide24), "8 x float, p = 24", "shifted 1025-node table, p = 24");

  // Colours of float subnormal size: c * a_d lies below the float lanes'
  // range, and the scalar kernel's 11-bit result there is not a float: those
  // tiles go to the scalar integrator, with the same bits.
  Scene tiny = ml;
  tiny.Functions.Opacity.X = { 0, 1 };
  tiny.Functions.Opacity.Y = { 0.999, 0.999 };
  for (auto& c : tiny.Functions.Colour)
  {
    c.X = { 0, 1 };
    c.Y = { 0x1p-140, 0x1.8p-140 };
  }
  const StageFormats tinyFormats = StageFormats::Uniform(wide11);
  const Result ref = Render(tiny, tinyFormats, Backend::Mpfr, false, false, 2, 1.0);
  const Result fast = Render(tiny, tinyFormats, Backend::Automatic, true, true, 2, 1.0);
  PDVR_CHECK(ref.Ok && fast.Ok);
  PDVR_CHECK(PdvrSameBits(ref.Image, fast.Image));
  std::printf("tiny colours at p = 11: %lld tiles redone by the scalar integrator, identical\n",
    fast.Stats.BatchesRedone);
  PDVR_CHECK(!SimdIntegratorAvailable() || fast.Stats.BatchesRedone > 0);
  // The samples a redone tile took are counted once.
  const Result scalar = Render(tiny, tinyFormats, Backend::Automatic, false, true, 2, 1.0);
  PDVR_CHECK_EQ(fast.Stats.Samples + fast.Stats.SamplesSkipped, scalar.Stats.Samples + scalar.Stats.SamplesSkipped);
  return PDVR_TEST_RESULT();
}
