// The texture unit's linear filter as Mesa's llvmpipe computes it on its
// float path (GL_LINEAR, GL_CLAMP_TO_EDGE; docs/audit.md): for the GPU emulation's volume and table textures and the
// fixed-point mapper's image display. IEEE binary32, in this order.
#pragma once

#include <algorithm>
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

} // namespace pipeline
} // namespace pdvr
