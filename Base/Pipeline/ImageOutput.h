// The last stages of a real renderer's pipeline: the pixel format it writes
// (an RGBA8 framebuffer) and the compositing of several ranks' images
// (IceT's RGBA_UBYTE blend). Integer arithmetic, exact by construction.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace pdvr
{
namespace pipeline
{

// A float in [0, 1] as an RGBA8 framebuffer stores it (clamped, x 255,
// rounded to nearest even in float, as llvmpipe converts a fragment).
std::uint8_t ToUnorm8(double v);
// Replaces every component of a premultiplied RGBA image (4 values per
// pixel) by the framebuffer's k / 255.
void QuantizeFramebuffer8(double* rgba, size_t pixels);

// IceT's premultiplied "over" of RGBA_UBYTE images, every channel alpha
// included: back = (back * (255 - front_alpha)) / 255 + front, the division
// truncating (ICET_OVER_UBYTE).
void BlendOverUbyte(const std::uint8_t front[4], std::uint8_t back[4]);

// The ranks' images (each 4 bytes per pixel, the same size), listed front
// to back, composited as IceT's ordered blend does with one tile: folded
// from the back, each image over the partial result of those behind it.
// (Radix-k groups pixels of partial images differently, and the truncating
// division makes grouping visible at the 1/255 level: docs/audit.md.)
std::vector<std::uint8_t> CompositeFrontToBack(const std::vector<std::vector<std::uint8_t>>& images);

// IceT's radix-kr rounds for n ranks (radixkrGetK with ICET_MAGIC_K = 8 by
// default): each round's k and remainder r (k images per group).
std::vector<std::pair<int, int>> RadixKrRounds(int n, int magicK = 8);

// The ranks' images listed front to back, composited as IceT's radix-kr
// does with one tile: in each round consecutive images form groups of k,
// and within a group partial images pair as a binary tree (0 over 1, 2
// over 3, then the pairs). A round with a remainder is not emulated:
// empty result and *error says so. The bytes blend with BlendOverUbyte;
// the float images (4 floats per pixel) with IceT's ICET_BLEND_FLOAT,
// back * (1 - front alpha) + front, each operation rounded to float.
std::vector<std::uint8_t> CompositeRadixKr(const std::vector<std::vector<std::uint8_t>>& frontToBack,
  std::string* error, int magicK = 8);
std::vector<float> CompositeRadixKrFloat(const std::vector<std::vector<float>>& frontToBack,
  std::string* error, int magicK = 8);

} // namespace pipeline
} // namespace pdvr
