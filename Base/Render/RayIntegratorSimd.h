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

// Whether it runs for a scene whose stages have these kernels and formats
// (the factory may still decline: nodes that are not floats, huge volumes);
// PrepareScene builds its bricks only then.
bool SimdIntegratorCovers(const std::array<Kernel, NumberOfStages>& kernels, const StageFormats& formats);

std::unique_ptr<RayIntegrator> MakeSimdRayIntegrator(
  const PreparedScene& scene, const TransferFunctions& tf, const IntegrationSettings& settings);
} // namespace pdvr
