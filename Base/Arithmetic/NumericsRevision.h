// The revision of everything that decides a rendered image's bits (operation
// order, rounding points, ray setup, quantization). Render caches are keyed
// on it: bump it in any change that may alter a pixel, and the regression
// baselines (Testing/Data/Baseline) with it.
#pragma once

namespace pdvr
{
constexpr const char* NumericsRevision = "pdvr-numerics-3";
}
