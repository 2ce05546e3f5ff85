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

std::vector<std::pair<int, int>> RadixKrRounds(int n, int magicK)
{
  std::vector<std::pair<int, int>> rounds;
  int left = n;
  while (left > 1)
  {
    int k = left > magicK ? magicK : left;
    int r = left > magicK ? left % magicK : 0;
    if (r > 0)
    {
      for (int t = magicK - 1; t > 1; --t)
      {
        if (left % t < r)
        {
          k = t;
          r = left % t;
          if (r == 0)
          {
            break;
          }
        }
      }
    }
    rounds.emplace_back(k, r);
    left /= k;
  }
  return rounds;
}

namespace
{
template <typename Pixel, typename Over>
std::vector<Pixel> RadixKr(const std::vector<std::vector<Pixel>>& images, std::string* error, int magicK, Over over)
{
  if (images.empty())
  {
    return {};
  }
  std::vector<std::vector<Pixel>> level = images;
  for (const auto& round : RadixKrRounds(static_cast<int>(images.size()), magicK))
  {
    const int k = round.first;
    if (round.second != 0)
    {
      if (error)
      {
        *error = std::to_string(images.size()) + " ranks: radix-kr with a remainder (k=" + std::to_string(k) +
          ", r=" + std::to_string(round.second) + ") is not simulated";
      }
      return {};
    }
    // Round 0's partners are consecutive in composite order, a later
    // round's hold the composites of consecutive blocks: either way
    // consecutive images of this level group.
    std::vector<std::vector<Pixel>> next;
    for (size_t g = 0; g < level.size(); g += static_cast<size_t>(k))
    {
      std::vector<std::vector<Pixel>> group(level.begin() + static_cast<std::ptrdiff_t>(g),
        level.begin() + static_cast<std::ptrdiff_t>(std::min(level.size(), g + static_cast<size_t>(k))));
      while (group.size() > 1)
      {
        std::vector<std::vector<Pixel>> paired;
        for (size_t i = 0; i < group.size(); i += 2)
        {
          if (i + 1 < group.size())
          {
            std::vector<Pixel> back = group[i + 1];
            over(group[i], back);
            paired.push_back(std::move(back));
          }
          else
          {
            paired.push_back(std::move(group[i]));
          }
        }
        group = std::move(paired);
      }
      next.push_back(std::move(group[0]));
    }
    level = std::move(next);
  }
  return level[0];
}
} // namespace

std::vector<std::uint8_t> CompositeRadixKr(const std::vector<std::vector<std::uint8_t>>& frontToBack,
  std::string* error, int magicK)
{
  return RadixKr(frontToBack, error, magicK, [](const std::vector<std::uint8_t>& front, std::vector<std::uint8_t>& back) {
    for (size_t i = 0; i + 3 < back.size() && i + 3 < front.size(); i += 4)
    {
      BlendOverUbyte(&front[i], &back[i]);
    }
  });
}

std::vector<float> CompositeRadixKrFloat(const std::vector<std::vector<float>>& frontToBack,
  std::string* error, int magicK)
{
  return RadixKr(frontToBack, error, magicK, [](const std::vector<float>& front, std::vector<float>& back) {
    for (size_t i = 0; i + 3 < back.size() && i + 3 < front.size(); i += 4)
    {
      const float transmitted = 1.0f - front[i + 3];
      for (size_t c = 0; c < 4; ++c)
      {
        const float kept = back[i + c] * transmitted; // two roundings, never fused (-ffp-contract=off)
        back[i + c] = kept + front[i + c];
      }
    }
  });
}

} // namespace pipeline
} // namespace pdvr
