#include "ImageOutput.h"

#include <algorithm>
#include <cmath>

namespace pdvr
{
namespace pipeline
{

std::uint8_t ToUnorm8(double v)
{
  const float x = std::min(1.0f, std::max(0.0f, static_cast<float>(v)));
  return static_cast<std::uint8_t>(std::nearbyint(x * 255.0f));
}

void QuantizeFramebuffer8(double* rgba, size_t pixels)
{
  for (size_t i = 0; i < 4 * pixels; ++i)
  {
    rgba[i] = ToUnorm8(rgba[i]) / 255.0;
  }
}

void BlendOverUbyte(const std::uint8_t front[4], std::uint8_t back[4])
{
  const unsigned transmitted = 255u - front[3];
  for (int c = 0; c < 4; ++c)
  {
    back[c] = static_cast<std::uint8_t>((back[c] * transmitted) / 255u + front[c]);
  }
}

std::vector<std::uint8_t> CompositeFrontToBack(const std::vector<std::vector<std::uint8_t>>& images)
{
  if (images.empty())
  {
    return {};
  }
  std::vector<std::uint8_t> out = images.back();
  for (size_t r = images.size() - 1; r-- > 0;)
  {
    const std::vector<std::uint8_t>& front = images[r];
    for (size_t i = 0; i + 3 < out.size() && i + 3 < front.size(); i += 4)
    {
      BlendOverUbyte(&front[i], &out[i]);
    }
  }
  return out;
}

} // namespace pipeline
} // namespace pdvr
