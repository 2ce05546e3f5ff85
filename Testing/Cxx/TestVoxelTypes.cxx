// Voxels read in their own type (VolumeSamples is a view, issue 29): for
// each type a VTK array can hand over, a volume spanning the type's range
// renders with the bits of the same values handed over as doubles and of
// the MPFR back-end, at formats that hold the voxels (loaded as they are)
// and formats that round them (rounded as they are loaded), on the vector
// integrator (bricks in the narrowest storage that holds the loaded values
// exactly) and the scalar one; and the storage chosen is that narrowest one.
#include "AnalyticVolumes.h"
#include "RayCastRenderer.h"
#include "RayIntegratorSimd.h"
#include "TestHarness.h"
#include "TestScenes.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

using namespace pdvr;

namespace
{
const int Dims[3] = { 19, 10, 33 }; // 2-5 bricks per axis, none full at the end

// Marschner-Lobb in [0, 1] on the lattice, mapped onto [lo, hi] and
// converted to T (rounded to an integer for integer types).
template <class T>
std::vector<T> Lattice(double lo, double hi)
{
  std::vector<T> v;
  for (int z = 0; z < Dims[2]; ++z)
  {
    for (int y = 0; y < Dims[1]; ++y)
    {
      for (int x = 0; x < Dims[0]; ++x)
      {
        const double m = MarschnerLobb(2.0 * x / (Dims[0] - 1) - 1, 2.0 * y / (Dims[1] - 1) - 1,
          2.0 * z / (Dims[2] - 1) - 1);
        const double u = std::min(std::max(m, 0.0), 1.0);
        const double value = lo + u * (hi - lo);
        v.push_back(static_cast<T>(std::numeric_limits<T>::is_integer ? std::nearbyint(value) : value));
      }
    }
  }
  // The type's extremes appear: the rounding of the largest is what fp16
  // and p = 8 change most (65535 rounds to infinity and to 65536).
  v[0] = static_cast<T>(lo);
  v[1] = static_cast<T>(hi);
  return v;
}

using Result = RenderedImage;

// A 40 x 40 view of the volume from (1, 1, 2); the transparent preset and
// a colour ramp on [lo, hi].
Result Render(const VolumeSamples& volume, double lo, double hi, const StageFormats& formats, Backend backend,
  bool vectorized, bool skipping)
{
  GridGeometry g;
  CameraModel cam;
  const double d[3] = { 1, 1, 2 }, len = std::sqrt(6.0);
  for (int k = 0; k < 3; ++k)
  {
    g.Dimensions[k] = Dims[k];
    cam.FocalPoint[k] = 0.5 * (Dims[k] - 1);
    cam.Position[k] = cam.FocalPoint[k] + 90.0 * d[k] / len;
  }
  g.StepWorld = 0.5;
  TransferFunctions tf;
  tf.Opacity = TransparentOpacity();
  for (double& x : tf.Opacity.X)
  {
    x = lo + x * (hi - lo);
  }
  tf.Colour.resize(1);
  tf.Colour[0].X = { lo, hi };
  tf.Colour[0].Y = { 0.2, 1.0 };
  const int size = 40;
  RayGenerator rays(cam, g, size, size);
  RenderJob job;
  job.Rays = &rays;
  job.Volume = volume;
  job.Functions = &tf;
  job.Settings.Formats = formats;
  job.Settings.CorrectionNumerator = 1.0;
  job.Settings.CorrectionDenominator = 2.0;
  job.Settings.Arithmetic = backend;
  job.Settings.Vectorized = vectorized;
  job.Settings.EmptySpaceSkipping = skipping;
  job.Width = job.Height = size;
  job.Threads = 2;
  return RenderJobImage(job);
}

// The storage PrepareScene picks for the vector integrator, and whether it
// rounds on load.
struct Preparation
{
  BrickStorage Storage = BrickStorage::Float64;
  bool Bricked = false, RoundOnLoad = false;
};
Preparation Prepare(const VolumeSamples& volume, const StageFormats& formats)
{
  TransferFunctions tf;
  tf.Opacity.X = { 0, 1 };
  tf.Opacity.Y = { 0, 1 };
  tf.Colour.resize(1);
  tf.Colour[0] = tf.Opacity;
  IntegrationSettings settings;
  settings.Formats = formats;
  PreparedScene scene;
  const std::string err = PrepareScene(volume, tf, settings, &scene, 2);
  PDVR_CHECK(err.empty());
  return { scene.BrickType, !scene.BrickBytes.empty(), scene.RoundOnLoad };
}

const char* StorageName(BrickStorage s)
{
  const char* names[] = { "uint8", "int8", "uint16", "int16", "binary16", "bfloat16", "float32", "int32", "float64" };
  return names[static_cast<int>(s)];
}

NumberFormat Named(const char* name)
{
  NumberFormat f;
  FormatByName(name, &f);
  return f;
}

struct Case
{
  const char* Name;
  StageFormats Formats;
};

// The typed volume against the same values as doubles and against MPFR,
// at every case's formats; the storage where expected is given (a storage
// per case, or nullptr not to check).
template <class T>
void CheckType(const char* type, double lo, double hi, const std::vector<Case>& cases,
  const std::vector<const char*>& expected)
{
  const std::vector<T> values = Lattice<T>(lo, hi);
  const std::vector<double> doubles(values.begin(), values.end());
  VolumeSamples typed, asDoubles;
  typed.View(values.data());
  asDoubles.View(doubles.data());
  for (int k = 0; k < 3; ++k)
  {
    typed.Dimensions[k] = asDoubles.Dimensions[k] = Dims[k];
  }
  for (size_t c = 0; c < cases.size(); ++c)
  {
    const StageFormats& f = cases[c].Formats;
    const Result ref = Render(asDoubles, lo, hi, f, Backend::Mpfr, false, false);
    PDVR_CHECK(ref.Ok);
    struct Variant
    {
      const VolumeSamples* Volume;
      Backend Arithmetic;
      bool Vectorized, Skipping;
      const char* What;
    };
    for (const Variant v : { Variant{ &typed, Backend::Mpfr, false, true, "mpfr" },
           Variant{ &typed, Backend::Automatic, true, true, "vector" },
           Variant{ &typed, Backend::Automatic, true, false, "vector, no skipping" },
           Variant{ &typed, Backend::Automatic, false, true, "scalar" },
           Variant{ &asDoubles, Backend::Automatic, true, true, "vector from doubles" } })
    {
      const Result r = Render(*v.Volume, lo, hi, f, v.Arithmetic, v.Vectorized, v.Skipping);
      PDVR_CHECK(r.Ok);
      const bool same = PdvrSameBits(ref.Image, r.Image);
      if (!same)
      {
        std::printf("MISMATCH %s at %s: %s\n", type, cases[c].Name, v.What);
      }
      PDVR_CHECK(same);
      // Composite blending, one lane kind: the vector integrator runs.
      PDVR_CHECK(r.Stats.Vectorized == (v.Vectorized && SimdIntegratorAvailable()));
    }
    const Preparation p = Prepare(typed, f);
    std::printf("%-8s %-14s bricks %-9s %s\n", type, cases[c].Name, p.Bricked ? StorageName(p.Storage) : "(none)",
      p.RoundOnLoad ? "rounded on load" : "loaded as they are");
    if (c < expected.size() && expected[c] && SimdIntegratorAvailable())
    {
      PDVR_CHECK(p.Bricked);
      PDVR_CHECK(std::string(StorageName(p.Storage)) == expected[c]);
    }
  }
}
} // namespace

int main()
{
  const NumberFormat wide8{ 8, -1000, 1000, false }, wide24{ 24, -1000, 1000, false };
  const NumberFormat wide40{ 40, -1000, 1000, false }, wide53{ 53, -1000, 1000, false };
  const std::vector<Case> cases = { { "p = 8", StageFormats::Uniform(wide8) },
    { "fp16", StageFormats::Uniform(Named("fp16")) }, { "p = 24", StageFormats::Uniform(wide24) },
    { "p = 40", StageFormats::Uniform(wide40) }, { "p = 53", StageFormats::Uniform(wide53) } };
  // The storages: the data's own type where the format holds it; where it
  // rounds, the narrowest that holds the rounded values (65535 rounds to
  // 65536 at p = 8, a bfloat16 number, and to infinity in fp16: binary16
  // holds every fp16 number; 8-bit roundings of 16-bit integers and of
  // small reals are binary16 numbers too; of 32-bit integers, bfloat16).
  CheckType<std::uint8_t>("uint8", 0, 255, cases, { "uint8", "uint8", "uint8", "uint8", "uint8" });
  CheckType<std::int8_t>("int8", -128, 127, cases, { "int8", "int8", "int8", "int8", "int8" });
  CheckType<std::uint16_t>("uint16", 0, 65535, cases, { "bfloat16", "binary16", "uint16", "uint16", "uint16" });
  CheckType<std::int16_t>("int16", -32768, 32767, cases, { "binary16", "binary16", "int16", "int16", "int16" });
  CheckType<std::uint32_t>("uint32", 0, 4294967295.0, cases, { "bfloat16", nullptr, "float32", "float64", "float64" });
  CheckType<std::int32_t>("int32", -2147483648.0, 2147483647.0, cases,
    { "bfloat16", nullptr, "float32", "int32", "int32" });
  CheckType<float>("float32", -300.0, 700.0, cases, { "binary16", "binary16", "float32", "float32", "float32" });
  CheckType<double>("float64", -0.3, 0.7, cases, { "binary16", "binary16", "float32", "float64", "float64" });
  return PDVR_TEST_RESULT();
}
