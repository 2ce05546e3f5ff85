// The arbitrary-precision ray integrator: emission-absorption, post-classified,
// trilinear, front-to-back, with opacity correction (Kronander et al. 2010,
// eqs. 2-3). Every arithmetic operation is one MPFR call rounded to its
// stage's format; docs/numerics.md lists them in order.
#pragma once

#include "MpfrArithmetic.h"
#include "NumberFormat.h"
#include "RayGeometry.h"
#include "TransferFunction.h"

#include <memory>
#include <vector>

namespace pdvr
{

// Voxel values in data units (already quantized), x fastest.
struct VolumeSamples
{
  const double* Values = nullptr;
  int Dimensions[3] = { 0, 0, 0 };
};

struct IntegrationSettings
{
  StageFormats Formats = StageFormats::Uniform(NumberFormat());
  // Opacity-correction exponent d / d_r, given as a quotient of two doubles and
  // rounded once to the correction format: (1, s) when d_r is one voxel.
  double CorrectionNumerator = 1.0;
  double CorrectionDenominator = 1.0;
  // Stop a ray once accumulated opacity is exactly 1: every later update adds
  // RN(0 * x) = +0, so the bits cannot change.
  bool EarlyTermination = true;
};

// One per thread: owns its MPFR temporaries. Construct it inside that thread's
// MpfrExponentScope.
class MpfrRayIntegrator
{
public:
  MpfrRayIntegrator(
    const VolumeSamples& volume, const TransferFunctions& tf, const IntegrationSettings& settings);
  ~MpfrRayIntegrator();

  // Integrates one ray; rgba receives premultiplied colour and opacity (the
  // compositing-format values converted to double, round to nearest).
  void Integrate(const RaySetup& ray, double rgba[4]);

  // Samples composited since construction (for statistics).
  long long SamplesTaken() const { return this->Samples; }

private:
  struct Impl;
  std::unique_ptr<Impl> P;
  long long Samples = 0;
};

} // namespace pdvr
