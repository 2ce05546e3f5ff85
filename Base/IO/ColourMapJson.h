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
  std::string ColorSpace = "RGB"; // RGB, HSV, Lab, Lab/CIEDE2000, Diverging, Step
  bool HSVWrap = false;
  std::vector<std::array<double, 4>> RGBPoints; // x, r, g, b
  std::vector<std::array<double, 4>> Points;    // x, a, midpoint, sharpness (may be empty)
  // ParaView's colour maps are discretized by default (the lookup table's
  // Discretize, NumberOfTableValues): volumes are then coloured by 256
  // steps, not by the ramp. The keys are not in ParaView's presets; the
  // plugin writes them when it takes a representation's colour map.
  bool Discretize = false;
  int NumberOfTableValues = 256;
};

// The one validator of a transfer function, whatever it came from (a JSON
// file, ParaView's colour-map editor, nodes set one by one): at least one
// colour node; finite values; x strictly increasing; colours, opacities,
// midpoints and sharpnesses in [0, 1]; a colour space VTK knows. Returns an
// empty string or the first problem.
std::string ValidateColourMap(const ColourMapPreset& preset);

// Parses the first preset of text (a list of presets, or one preset object)
// and validates it. Returns an empty string or the problem: not JSON,
// missing "RGBPoints", counts not a multiple of 4, non-numeric values,
// "Discretize" not a flag, "NumberOfTableValues" not an integer in
// 1..65536, "UseLogScale" true (log-scale mapping is not emulated, so it would give
// other pixels than ParaView shows), nesting deeper than 64, or what
// ValidateColourMap finds.
std::string ParseColourMapJson(const std::string& text, ColourMapPreset* preset);

// The opacity nodes a preset stands for: its "Points", or, when it has
// none (ParaView saves colour maps without opacity), ParaView's default
// linear ramp from 0 at the first colour node to 1 at the last.
std::vector<std::array<double, 4>> OpacityNodesOf(const ColourMapPreset& preset);

// The grey value of a colour node when a greyscale image is rendered (as
// the paper does): Rec. 709 luminance 0.2126 r + 0.7152 g + 0.0722 b in
// double, clamped to [0, 1].
double GrayOf(double r, double g, double b);

} // namespace pdvr
