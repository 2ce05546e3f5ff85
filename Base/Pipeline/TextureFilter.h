// The texture unit's filters as Mesa's llvmpipe computes them (docs/audit.md):
// the linear filter's float path (GL_LINEAR, GL_CLAMP_TO_EDGE) for the GPU
// emulation's volume and table textures and the fixed-point mapper's image
// display, and the nearest filter (GL_NEAREST) for the GPU emulation's
// textures under Nearest interpolation. IEEE binary32, in this order.
#pragma once

#include <algorithm>
#include <climits>
#include <cmath>

namespace pdvr
{
namespace pipeline
{

// One axis: coordinate u in [0, 1] of a texture of `size` texels: the two
// texels and the weight of the second.
inline void LinearTexel(float u, int size, int* i0, int* i1, float* w)
{
  float c = u * static_cast<float>(size);
  c = std::min(c, static_cast<float>(size));
  c = c - 0.5f;
  c = std::max(c, 0.0f);
  const float f = std::floor(c);
  *i0 = static_cast<int>(f);
  *w = c - f;
  *i1 = std::min(*i0 + 1, size - 1);
}

// One lerp, fused as llvmpipe fuses it on processors with FMA.
inline float LerpTexel(float w, float a, float b)
{
  return std::fma(w, b - a, a);
}

// GL_NEAREST, GL_CLAMP_TO_EDGE on one axis (lp_bld_sample_soa.c and, for
// 8-bit textures, lp_bld_sample_aos.c): the texel under coordinate u, the
// float product u * size truncated to an integer (x86's cvttps2dq: NaN and
// values from 2^31 up give INT_MIN) and clamped to [0, size - 1]; truncation
// and floor differ only below 0, where both clamp to texel 0.
inline int NearestTexel(float u, int size)
{
  const float c = u * static_cast<float>(size);
  const int i = c >= -2147483648.0f && c < 2147483648.0f ? static_cast<int>(c) : INT_MIN;
  return std::min(std::max(i, 0), size - 1);
}

} // namespace pipeline
} // namespace pdvr
