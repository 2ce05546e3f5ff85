// The ray integrator of RayIntegrator.cxx on 8 float or 4 double lanes per
// AVX2 register, for scenes whose every stage has one lane kind (p <= 11 or
// p = 24 or fp32 in floats; other p <= 53 in doubles). Each lane gives the
// bits the scalar integrator gives: the vector code covers only the cases in
// which the lane result provably equals the scalar kernel's; every other lane
// of an operation is redone by the scalar kernel (docs/numerics.md 5.5).
#pragma once

#include "RayIntegrator.h"

#include <memory>

namespace pdvr
{
// nullptr when the processor lacks AVX2 or the scene lies outside what the
// vector integrator covers; the caller then uses the scalar integrator.
// Whether this processor runs the vector integrator (AVX2 and FMA).
bool SimdIntegratorAvailable();

// Whether it runs for a scene whose stages have these kernels and these
// settings (formats; trilinear interpolation and unlit composite blending only). The factory may still
// decline: nodes that are not floats, huge volumes. PrepareScene builds its
// bricks only then.
bool SimdIntegratorCovers(const std::array<Kernel, NumberOfStages>& kernels, const IntegrationSettings& settings);

std::unique_ptr<RayIntegrator> MakeSimdRayIntegrator(
  const PreparedScene& scene, const TransferFunctions& tf, const IntegrationSettings& settings);

// Turns the vector pow of the opacity correction (SimdPow.h) off or on for
// integrators made from now on (off: glibc's pow per lane, as before), so
// that BenchRender can show what it buys; on by default.
void SetVectorPowEnabled(bool enabled);
bool VectorPowEnabled();

// The same for the guessed segment search of evenly spaced nodes
// (SimdFunction::Even; off: the binary search, as before). On by default.
void SetGuessedSegmentsEnabled(bool enabled);
bool GuessedSegmentsEnabled();

// The vector pow (SimdPow.h) on one lane, for the scalar integrator's fast
// arithmetic at 41 <= p <= 53 (fp64 included): there the scalar kernel's
// powl cannot decide about one rounding in twenty and hands it to MPFR.
class OneLanePow
{
public:
  virtual ~OneLanePow() = default;
  // RN_p(x^e) into *r and true when the vector pow answers (x > 0 inside its
  // cover and Ziv's test passed); false leaves it to FastFormat::Pow.
  virtual bool Round(double x, double e, double* r) const = 0;
};
// nullptr without AVX2, with the vector pow off, or for p <= 40 (there the
// scalar kernel's glibc pow decides almost every rounding itself).
std::unique_ptr<const OneLanePow> MakeOneLanePow(const FastFormat& f);

// For tests of the vector pow (SimdPow.h), on n values; false without AVX2.
// The approximation: y + yLo ~ x^e (yLo = 0 unless wide: the double-double
// one of 41 <= p <= 53), its relative error bound, and the lanes it covers.
bool ApproximatePowOnLanes(
  const double* x, int n, double e, bool wide, double* y, double* yLo, double* bound, bool* covered);
// RN(x^e) in f as the vector integrator's correction stage computes it, on
// float lanes or double lanes as the integrator would pick for f (every
// stage in f); answered[i]: the vector pow gave it (else the scalar kernel).
bool PowOnLanes(const NumberFormat& f, bool floatLanes, const double* x, int n, double e, double* y, bool* answered);
} // namespace pdvr
