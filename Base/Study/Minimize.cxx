#include "Minimize.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace pdvr
{

namespace
{
struct Vertex
{
  std::vector<double> X;
  double F;
};

// One Nelder-Mead run (standard coefficients: reflection 1, expansion 2,
// contraction 1/2, shrink 1/2); stops when the simplex's values agree to
// tolerance or the evaluations run out.
Vertex Run(const std::function<double(const std::vector<double>&)>& f, const std::vector<double>& x0,
  const std::vector<double>& steps, int& evaluations, double tolerance)
{
  const size_t n = x0.size();
  auto eval = [&](const std::vector<double>& x) {
    --evaluations;
    const double v = f(x);
    return std::isfinite(v) ? v : HUGE_VAL;
  };
  std::vector<Vertex> s;
  s.push_back({ x0, eval(x0) });
  for (size_t i = 0; i < n; ++i)
  {
    std::vector<double> x = x0;
    x[i] += steps[i] != 0 ? steps[i] : 1e-3;
    s.push_back({ x, eval(x) });
  }
  auto point = [&](const std::vector<double>& c, const std::vector<double>& w, double t) {
    std::vector<double> x(n);
    for (size_t i = 0; i < n; ++i)
    {
      x[i] = c[i] + t * (w[i] - c[i]);
    }
    return x;
  };
  while (evaluations > 0)
  {
    std::sort(s.begin(), s.end(), [](const Vertex& a, const Vertex& b) { return a.F < b.F; });
    if (std::fabs(s.back().F - s.front().F) <= tolerance * (1.0 + std::fabs(s.front().F)))
    {
      break;
    }
    std::vector<double> c(n, 0.0);
    for (size_t v = 0; v < n; ++v)
    {
      for (size_t i = 0; i < n; ++i)
      {
        c[i] += s[v].X[i] / n;
      }
    }
    Vertex& worst = s.back();
    const std::vector<double> xr = point(c, worst.X, -1.0);
    const double fr = eval(xr);
    if (fr < s.front().F)
    {
      const std::vector<double> xe = point(c, worst.X, -2.0);
      const double fe = eval(xe);
      worst = fe < fr ? Vertex{ xe, fe } : Vertex{ xr, fr };
    }
    else if (fr < s[n - 1].F)
    {
      worst = { xr, fr };
    }
    else
    {
      const std::vector<double> xc = fr < worst.F ? point(c, xr, 0.5) : point(c, worst.X, 0.5);
      const double fc = eval(xc);
      if (fc < std::min(fr, worst.F))
      {
        worst = { xc, fc };
      }
      else
      {
        for (size_t v = 1; v <= n; ++v)
        {
          s[v].X = point(s[0].X, s[v].X, 0.5);
          s[v].F = eval(s[v].X);
        }
      }
    }
  }
  return *std::min_element(s.begin(), s.end(), [](const Vertex& a, const Vertex& b) { return a.F < b.F; });
}
}

double MinimizeNelderMead(const std::function<double(const std::vector<double>&)>& f, std::vector<double>& x,
  const std::vector<double>& steps, int maxEvaluations, double tolerance)
{
  int evaluations = maxEvaluations;
  Vertex best{ x, HUGE_VAL };
  std::vector<double> scale = steps;
  // Restarts with a fresh simplex around the best point: one run can stall
  // on a kink of the objective.
  for (int restart = 0; restart < 8 && evaluations > 0; ++restart)
  {
    const Vertex v = Run(f, best.X, scale, evaluations, tolerance);
    const bool improved = v.F < best.F - tolerance * (1.0 + std::fabs(v.F));
    if (v.F < best.F)
    {
      best = v;
    }
    if (!improved && restart > 0)
    {
      break;
    }
    for (double& d : scale)
    {
      d *= 0.5;
    }
  }
  x = best.X;
  return best.F;
}

} // namespace pdvr
