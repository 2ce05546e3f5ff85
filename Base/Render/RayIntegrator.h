// The ray integrator: emission-absorption, post-classified, trilinear (or
// nearest-voxel), front-to-back, with opacity correction (Kronander et al. 2010, eqs. 2-3).
// One algorithm, written once over an arithmetic back-end: MPFR (the ground
// truth) or the exact fast kernels of FastArithmetic.h, which give the same
// bits. docs/numerics.md lists every operation in order. What its threads
// share (PreparedScene, PrepareScene) is in ScenePreparation.h.
#pragma once

#include "NumberFormat.h"
#include "RayGeometry.h"
#include "ScenePreparation.h"
#include "TransferFunction.h"

#include <memory>

namespace pdvr
{

// For the integrators: which conversions between stages are plain copies
// (the two stages' formats are equal), and whether x - floor(x) of a
// position inside the volume is exact in the interpolation format.
struct StageCopies
{
  explicit StageCopies(const StageFormats& f)
    : PosInt(f[Stage::Position] == f[Stage::Interpolation])
    , IntCls(f[Stage::Interpolation] == f[Stage::Classification])
    , ClsCor(f[Stage::Classification] == f[Stage::Correction])
    , CorCmp(f[Stage::Correction] == f[Stage::Compositing])
    , ClsCmp(f[Stage::Classification] == f[Stage::Compositing])
    , FracExact(f[Stage::Interpolation].EMin <= 2 - f[Stage::Interpolation].Precision)
  {
  }
  bool PosInt, IntCls, ClsCor, CorCmp, ClsCmp, FracExact;
};

// One per thread: owns its temporaries. Construct it inside that thread's
// MpfrExponentScope(settings.Formats).
class RayIntegrator
{
public:
  virtual ~RayIntegrator() = default;
  // Integrates one ray; rgba receives premultiplied colour and opacity (the
  // compositing-format values converted to double, round to nearest).
  void Integrate(const RaySetup& ray, double rgba[4]) { this->IntegrateRays(&ray, 1, rgba); }
  // The same for count rays (rgba: 4 values per ray; rays that miss get 0).
  // The fast back-end advances several rays at once; each gets the bits it
  // would get alone.
  virtual void IntegrateRays(const RaySetup* rays, int count, double* rgba) = 0;

  long long SamplesTaken() const { return this->Samples; }   // composited
  long long SamplesSkipped() const { return this->Skipped; } // provably without effect
  virtual long long Fallbacks() const { return 0; }           // fast ops redone in MPFR
  // The vector integrator's lanes (RayIntegratorSimd.h), nullptr for the
  // scalar one; batches of rays (IntegrateRays calls) it handed back to the
  // scalar integrator.
  virtual const char* Lanes() const { return nullptr; }
  virtual long long BatchesRedone() const { return 0; }
  // The vector integrator's pows (opacity correction, specular): lanes that
  // asked for one, and lanes the vector pow declined to the scalar kernel
  // (Ziv's test failed, or outside its cover; docs/numerics.md 5.6).
  virtual long long PowLanes() const { return 0; }
  virtual long long PowLanesDeclined() const { return 0; }

protected:
  long long Samples = 0;
  long long Skipped = 0;
};

// For the integrators' skips of lit scenes (docs/numerics.md 3.11): whether
// every lit colour is provably finite and far from overflow in the shading
// and compositing formats, |lit| <= ka |A| + kd D c + ks S with |n.l| and
// r.v at most f = 1 + 2^(4-p) after rounding (p the shading precision), D
// and S summed over the lights, c at most largestColour (the largest
// rounded colour node, at least 1) and A its lights' ambient colours.
bool LitColoursBounded(const IntegrationSettings& s, double largestColour);

std::unique_ptr<RayIntegrator> MakeRayIntegrator(
  const PreparedScene& scene, const TransferFunctions& tf, const IntegrationSettings& settings);

// For the integrators: the index of the next of count rays from next on that
// meets the volume, or -1; rays that miss on the way are left black in rgba.
inline int NextRayToIntegrate(const RaySetup* rays, int count, int& next, double* rgba)
{
  while (next < count)
  {
    const int i = next++;
    if (rays[i].Samples > 0)
    {
      return i;
    }
    for (int c = 0; c < 4; ++c)
    {
      rgba[4 * i + c] = 0.0;
    }
  }
  return -1;
}

} // namespace pdvr
