#include "RayIntegratorSimd.h"

#include "SimdIntegrator.h"

#include <algorithm>
#include <array>
#if PDVR_HAVE_AVX2_INTEGRATOR
#include <cpuid.h>
#endif
#include <atomic>
#include <memory>

namespace pdvr
{
namespace
{
std::atomic<bool> VectorPow{ true };
std::atomic<bool> GuessedSegments{ true };
}

void SetGuessedSegmentsEnabled(bool enabled)
{
  GuessedSegments = enabled;
}

bool GuessedSegmentsEnabled()
{
  return GuessedSegments;
}

void SetVectorPowEnabled(bool enabled)
{
  VectorPow = enabled;
}

bool VectorPowEnabled()
{
  return VectorPow;
}

#if PDVR_HAVE_AVX2_INTEGRATOR
bool SimdIntegratorAvailable()
{
  // F16C (the binary16 bricks) by CPUID leaf 1, ECX bit 29: clang's
  // __builtin_cpu_supports does not know "f16c" (the fuzz build is clang's).
  unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
  const bool f16c = __get_cpuid(1, &eax, &ebx, &ecx, &edx) && (ecx & bit_F16C) != 0;
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && f16c;
}

namespace
{
// One lane kind for all stages (mixes take the scalar integrator). Floats
// where rounding through binary32 is innocuous (p <= 11), where p = 24, and
// for binary32 itself.
struct StageLanes
{
  StageLanes(const std::array<Kernel, NumberOfStages>& kernels, const StageFormats& formats)
  {
    for (int s = 0; s < NumberOfStages; ++s)
    {
      const Kernel k = kernels[s];
      const int p = formats.Formats[s].Precision;
      this->Native = this->Native && k == Kernel::NativeFloat;
      this->Rounded = this->Rounded && k == Kernel::RoundedDouble;
      this->ErrorFree = this->ErrorFree && k == Kernel::ErrorFreeDouble;
      this->Double = this->Double && k == Kernel::NativeDouble;
      this->Small = this->Small && p <= 11;
      this->All24 = this->All24 && p == 24;
    }
  }
  bool Native = true, Rounded = true, ErrorFree = true, Double = true, Small = true, All24 = true;
};

// Every number of f is a binary32 number: at most 24 bits, none above the
// floats' range, none with a bit below 2^-149 (MPFR's convention: the
// smallest normal is 2^(emin-1); with subnormals the smallest number too).
bool AllNumbersAreFloats(const NumberFormat& f)
{
  const long lowestBit = f.Subnormals ? f.EMin - 1 : f.EMin - f.Precision;
  return f.Precision <= 24 && f.EMax <= 128 && lowestBit >= -149;
}

// Float lanes need every transfer-function node value to be a float.
template <class Integrator>
std::unique_ptr<RayIntegrator> MakeIfNodesFit(
  const PreparedScene& scene, const TransferFunctions& tf, const IntegrationSettings& settings)
{
  std::unique_ptr<Integrator> p(new Integrator(scene, tf, settings));
  if (!p->NodesFit())
  {
    return nullptr;
  }
  return p;
}
} // namespace

std::unique_ptr<RayIntegrator> MakeSimdRayIntegrator(
  const PreparedScene& scene, const TransferFunctions& tf, const IntegrationSettings& settings)
{
  if (scene.Chosen != Backend::Fast || !SimdIntegratorCovers(scene.Kernels, settings))
  {
    return nullptr;
  }
  // Voxel offsets in 32-bit gathers (and cells exact in floats), the
  // bricks built (ScenePreparation.cxx); functions with nodes to clamp to.
  double voxels = 1.0;
  int largest = 1;
  for (int k = 0; k < 3; ++k)
  {
    voxels *= std::max(scene.Volume.Dimensions[k], 1);
    largest = std::max(largest, scene.Volume.Dimensions[k]);
  }
  if (voxels >= 0x1p31 || tf.Opacity.X.empty() || scene.BrickBytes.empty())
  {
    return nullptr;
  }
  for (const auto& c : tf.Colour)
  {
    if (c.X.empty())
    {
      return nullptr;
    }
  }
  const StageLanes lanes(scene.Kernels, settings.Formats);
  // Lighting makes numbers far below 1 often (r.v^power of a grazing
  // reflection): where the shading format reaches below the floats' normal
  // range (the paper's exponent range at p <= 24), float lanes could not
  // hold them and would hand most batches to the scalar integrator; double
  // lanes hold them. (A named format's numbers are all floats.)
  const bool litBelowFloats = settings.Lighting.Shade && !AllNumbersAreFloats(settings.Formats[Stage::Shading]);
  const bool floatBricks = scene.BrickType != BrickStorage::Float64 && scene.BrickType != BrickStorage::Int32;
  if (floatBricks && largest < (1 << 24) && !litBelowFloats)
  {
    std::unique_ptr<RayIntegrator> r;
    if (lanes.Native)
    {
      r = MakeIfNodesFit<SimdIntegrator<Float8, LaneRounding::Native>>(scene, tf, settings);
    }
    else if (lanes.Rounded && lanes.Small)
    {
      r = MakeIfNodesFit<SimdIntegrator<Float8, LaneRounding::Rounded>>(scene, tf, settings);
    }
    else if (lanes.Rounded && lanes.All24)
    {
      r = MakeIfNodesFit<SimdIntegrator<Float8, LaneRounding::Identity>>(scene, tf, settings);
    }
    if (r)
    {
      return r;
    }
  }
  if (lanes.Rounded)
  {
    return std::unique_ptr<RayIntegrator>(new SimdIntegrator<Double4, LaneRounding::Rounded>(scene, tf, settings));
  }
  if (lanes.ErrorFree)
  {
    return std::unique_ptr<RayIntegrator>(new SimdIntegrator<Double4, LaneRounding::ErrorFree>(scene, tf, settings));
  }
  if (lanes.Double)
  {
    return std::unique_ptr<RayIntegrator>(new SimdIntegrator<Double4, LaneRounding::Double>(scene, tf, settings));
  }
  return nullptr;
}

bool SimdIntegratorCovers(const std::array<Kernel, NumberOfStages>& kernels, const IntegrationSettings& settings)
{
  const StageLanes lanes(kernels, settings.Formats);
  return SimdIntegratorAvailable() && settings.Interpolation == SampleInterpolation::Linear &&
    settings.Blend == BlendMode::Composite && !settings.Region.Active() &&
    (lanes.Native || lanes.Rounded || lanes.ErrorFree || lanes.Double);
}

namespace
{
PDVR_AVX2 void ApproximateAll(
  const double* x, int n, double e, bool wide, double* y, double* yLo, double* bound, bool* covered)
{
  for (int i = 0; i < n; i += 4)
  {
    alignas(32) double in[4] = { 1.0, 1.0, 1.0, 1.0 }, v[4], w[4] = { 0, 0, 0, 0 }, b[4], c[4];
    std::copy(x + i, x + std::min(n, i + 4), in);
    if (wide)
    {
      const WidePowApproximation a = ApproximatePowWide(_mm256_load_pd(in), e, WidePowTables::Get());
      _mm256_store_pd(v, a.Hi);
      _mm256_store_pd(w, a.Lo);
      _mm256_store_pd(b, a.Bound);
      _mm256_store_pd(c, a.Valid);
    }
    else
    {
      const PowApproximation a = ApproximatePow(_mm256_load_pd(in), e);
      _mm256_store_pd(v, a.Value);
      _mm256_store_pd(b, a.Bound);
      _mm256_store_pd(c, a.Valid);
    }
    for (int j = 0; j < 4 && i + j < n; ++j)
    {
      y[i + j] = v[j];
      yLo[i + j] = w[j];
      bound[i + j] = b[j];
      covered[i + j] = c[j] != 0.0;
    }
  }
}
} // namespace

namespace
{
class OneLanePowOnAvx2 final : public OneLanePow
{
public:
  explicit OneLanePowOnAvx2(const FastFormat& f)
    : Lanes(f, false)
  {
  }
  PDVR_AVX2 bool Round(double x, double e, double* r) const override
  {
    if (!(x > 0.0) || !this->Lanes.Answers(e))
    {
      return false;
    }
    int ok = 0;
    const __m256d v = this->Lanes.Round(_mm256_set1_pd(x), e, ok);
    *r = _mm256_cvtsd_f64(v);
    return (ok & 1) != 0;
  }

private:
  SimdPow Lanes;
};
} // namespace

std::unique_ptr<const OneLanePow> MakeOneLanePow(const FastFormat& f)
{
  if (!SimdIntegratorAvailable() || !VectorPowEnabled() || f.Kind() == Kernel::Mpfr || f.Format().Precision <= 40 ||
    f.Format().Precision > 53)
  {
    return nullptr;
  }
  return std::unique_ptr<const OneLanePow>(new OneLanePowOnAvx2(f));
}

bool ApproximatePowOnLanes(
  const double* x, int n, double e, bool wide, double* y, double* yLo, double* bound, bool* covered)
{
  if (!SimdIntegratorAvailable())
  {
    return false;
  }
  ApproximateAll(x, n, e, wide, y, yLo, bound, covered);
  return true;
}

namespace
{
template <class V, LaneRounding Mode>
PDVR_AVX2 void PowThroughFormat(const NumberFormat& f, const double* x, int n, double e, double* y, bool* answered)
{
  MpfrExponentScope scope(f);
  SimdFormat<V, Mode> format(f);
  using T = typename V::T;
  for (int i = 0; i < n; i += V::W)
  {
    alignas(32) T in[V::W];
    const int count = std::min(V::W, n - i);
    for (int j = 0; j < V::W; ++j)
    {
      in[j] = static_cast<T>(j < count ? x[i + j] : 1.0);
    }
    // Which lanes the vector pow answers (the rest go to the scalar kernel in Pow).
    int ok = 0;
    if (format.PowLanes.Answers(e))
    {
      format.VectorPow(V::Load(in), e, ok);
    }
    alignas(32) T out[V::W];
    V::Store(out, format.Pow(V::Load(in), e, V::LaneMask(count == V::W ? (1 << V::W) - 1 : (1 << count) - 1)));
    for (int j = 0; j < count; ++j)
    {
      y[i + j] = static_cast<double>(out[j]);
      answered[i + j] = (ok >> j) & 1;
    }
  }
}
} // namespace

bool PowOnLanes(const NumberFormat& f, bool floatLanes, const double* x, int n, double e, double* y, bool* answered)
{
  if (!SimdIntegratorAvailable())
  {
    return false;
  }
  const Kernel k = ChooseKernel(f);
  if (floatLanes)
  {
    if (k == Kernel::NativeFloat)
    {
      PowThroughFormat<Float8, LaneRounding::Native>(f, x, n, e, y, answered);
    }
    else if (k == Kernel::RoundedDouble && f.Precision <= 11)
    {
      PowThroughFormat<Float8, LaneRounding::Rounded>(f, x, n, e, y, answered);
    }
    else if (k == Kernel::RoundedDouble && f.Precision == 24)
    {
      PowThroughFormat<Float8, LaneRounding::Identity>(f, x, n, e, y, answered);
    }
    else
    {
      return false;
    }
    return true;
  }
  if (k == Kernel::RoundedDouble)
  {
    PowThroughFormat<Double4, LaneRounding::Rounded>(f, x, n, e, y, answered);
  }
  else if (k == Kernel::ErrorFreeDouble)
  {
    PowThroughFormat<Double4, LaneRounding::ErrorFree>(f, x, n, e, y, answered);
  }
  else if (k == Kernel::NativeDouble)
  {
    PowThroughFormat<Double4, LaneRounding::Double>(f, x, n, e, y, answered);
  }
  else
  {
    return false;
  }
  return true;
}
#else
bool SimdIntegratorAvailable()
{
  return false;
}

bool SimdIntegratorCovers(const std::array<Kernel, NumberOfStages>&, const IntegrationSettings&)
{
  return false;
}

std::unique_ptr<RayIntegrator> MakeSimdRayIntegrator(
  const PreparedScene&, const TransferFunctions&, const IntegrationSettings&)
{
  return nullptr;
}

std::unique_ptr<const OneLanePow> MakeOneLanePow(const FastFormat&)
{
  return nullptr;
}

bool ApproximatePowOnLanes(const double*, int, double, bool, double*, double*, double*, bool*)
{
  return false;
}

bool PowOnLanes(const NumberFormat&, bool, const double*, int, double, double*, bool*)
{
  return false;
}
#endif
} // namespace pdvr
