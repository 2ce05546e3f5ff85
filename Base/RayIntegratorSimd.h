// The ray integrator of RayIntegrator.cxx, four rays per AVX2 register, for
// scenes whose every stage rounds with the rounded-double or error-free-double
// kernel (p <= 52). Each lane gives the bits the scalar integrator gives: the
// vector code covers only the cases in which the scalar kernels round the
// binary64 result with the sticky bit 0 (docs/numerics.md section 5.6); every
// other lane of an operation is redone by the scalar kernel.
#pragma once

#include "RayIntegrator.h"

#include <memory>

namespace pdvr
{
// nullptr when the processor lacks AVX2 or the scene lies outside what the
// vector integrator covers; the caller then uses the scalar integrator.
// Whether this processor runs the vector integrator (AVX2 and FMA).
bool SimdIntegratorAvailable();

std::unique_ptr<RayIntegrator> MakeSimdRayIntegrator(
  const PreparedScene& scene, const TransferFunctions& tf, const IntegrationSettings& settings);
} // namespace pdvr
