// ParaView's colour-map JSON (what its colour-map editor saves): a list of
// presets, each with "RGBPoints" (x, r, g, b quadruples), optionally "Points"
// (opacity: x, a, midpoint, sharpness) and "ColorSpace". Parsed strictly,
// with a message naming the first problem, so the landscape filter and the
// fuzzer share one parser that never trusts its input.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace pdvr
{

struct ColourMapPreset
{
  std::string Name;
  std::string ColorSpace = "RGB";
  std::vector<std::array<double, 4>> RGBPoints; // x, r, g, b
  std::vector<std::array<double, 4>> Points;    // x, a, midpoint, sharpness (may be empty)
};

// Parses the first preset of text (a list of presets, or one preset object).
// Returns an empty string or the problem: not JSON, missing "RGBPoints",
// counts not a multiple of 4, non-numeric or non-finite values, unsorted x,
// colours or opacities outside [0, 1], nesting deeper than 64.
std::string ParseColourMapJson(const std::string& text, ColourMapPreset* preset);

} // namespace pdvr
