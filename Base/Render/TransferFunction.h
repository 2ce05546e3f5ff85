// Piecewise-linear transfer functions in data units, as the ray caster
// classifies with them (post-classification, clamped outside the node range).
#pragma once

#include <string>
#include <vector>

namespace pdvr
{

struct PiecewiseLinear
{
  std::vector<double> X; // strictly increasing node positions (data units)
  std::vector<double> Y; // node values in [0, 1]

  // Evaluates in double; used for reference solutions and previews only.
  double Evaluate(double x) const;
};

// Opacity plus one (grey) or three (RGB) colour channels.
struct TransferFunctions
{
  PiecewiseLinear Opacity;
  std::vector<PiecewiseLinear> Colour; // size 1 (grey) or 3 (RGB)
};

// Empty string when valid, else a message naming the problem.
std::string Validate(const PiecewiseLinear& f, const char* what);
std::string Validate(const TransferFunctions& t);

} // namespace pdvr
