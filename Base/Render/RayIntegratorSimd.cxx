#include "RayIntegratorSimd.h"

#include "SimdIntegrator.h"

#include <algorithm>
#include <array>
#include <memory>

namespace pdvr
{
#if PDVR_HAVE_AVX2_INTEGRATOR
bool SimdIntegratorAvailable()
{
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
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
  if (scene.Chosen != Backend::Fast || !SimdIntegratorAvailable())
  {
    return nullptr;
  }
  // Voxel offsets in 32-bit gathers (and cells exact in floats); functions
  // with nodes to clamp to.
  double voxels = 1.0;
  int largest = 1;
  for (int k = 0; k < 3; ++k)
  {
    voxels *= std::max(scene.Volume.Dimensions[k], 1);
    largest = std::max(largest, scene.Volume.Dimensions[k]);
  }
  if (voxels >= 0x1p31 || tf.Opacity.X.empty() || (!scene.Voxels && !scene.VoxelsFloat))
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
  if (scene.VoxelsFloat && largest < (1 << 24))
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

bool SimdIntegratorCovers(const std::array<Kernel, NumberOfStages>& kernels, const StageFormats& formats)
{
  const StageLanes lanes(kernels, formats);
  return SimdIntegratorAvailable() && (lanes.Native || lanes.Rounded || lanes.ErrorFree || lanes.Double);
}
#else
bool SimdIntegratorAvailable()
{
  return false;
}

bool SimdIntegratorCovers(const std::array<Kernel, NumberOfStages>&, const StageFormats&)
{
  return false;
}

std::unique_ptr<RayIntegrator> MakeSimdRayIntegrator(
  const PreparedScene&, const TransferFunctions&, const IntegrationSettings&)
{
  return nullptr;
}
#endif
} // namespace pdvr
