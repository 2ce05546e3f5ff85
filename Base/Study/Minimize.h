// A small derivative-free minimizer (Nelder-Mead) for the octave form's
// fits: a few parameters, a piecewise objective (the start and the capped
// rise have kinks), so no gradients.
#pragma once

#include <functional>
#include <vector>

namespace pdvr
{

// Minimizes f from x (steps: the initial simplex's edge per parameter) and
// returns the best value; x receives its point. Restarts from the best point
// until a restart no longer improves it by more than tolerance.
double MinimizeNelderMead(const std::function<double(const std::vector<double>&)>& f, std::vector<double>& x,
  const std::vector<double>& steps, int maxEvaluations = 20000, double tolerance = 1e-9);

} // namespace pdvr
