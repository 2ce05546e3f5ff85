#include "LandscapeFeatures.h"
#include "NumberText.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace pdvr
{

namespace
{
const double NaN = std::numeric_limits<double>::quiet_NaN();

// Solves the (degree+1)^2 normal equations by Gaussian elimination with
// partial pivoting.
bool Solve(long double a[3][4], int n)
{
  for (int c = 0; c < n; ++c)
  {
    int piv = c;
    for (int r = c + 1; r < n; ++r)
    {
      if (std::fabs(a[r][c]) > std::fabs(a[piv][c]))
      {
        piv = r;
      }
    }
    if (std::fabs(a[piv][c]) < 1e-300L)
    {
      return false;
    }
    for (int k = 0; k <= n; ++k)
    {
      std::swap(a[c][k], a[piv][k]);
    }
    for (int r = 0; r < n; ++r)
    {
      if (r != c)
      {
        const long double f = a[r][c] / a[c][c];
        for (int k = c; k <= n; ++k)
        {
          a[r][k] -= f * a[c][k];
        }
      }
    }
  }
  for (int r = 0; r < n; ++r)
  {
    a[r][n] /= a[r][r];
  }
  return true;
}

std::string Number(double v)
{
  if (!std::isfinite(v))
  {
    return std::isnan(v) ? "null" : (v > 0 ? "\"inf\"" : "\"-inf\"");
  }
  return FormatDouble(v, 10);
}

std::string FitJson(const LineFit& f)
{
  TextStream o;
  o << "{\"valid\": " << (f.Valid ? "true" : "false") << ", \"coefficients\": [";
  for (size_t i = 0; i < f.Coefficients.size(); ++i)
  {
    o << (i ? ", " : "") << Number(f.Coefficients[i]);
  }
  o << "], \"residual_db\": " << Number(f.Residual) << ", \"points\": " << f.Points << "}";
  return o.str();
}
}

LineFit FitPolynomial(const std::vector<double>& x, const std::vector<double>& y, int degree)
{
  LineFit fit;
  const int n = degree + 1;
  fit.Points = static_cast<int>(x.size());
  if (degree < 0 || degree > 2 || x.size() != y.size() || static_cast<int>(x.size()) < n)
  {
    return fit;
  }
  // Centre x: better conditioned sums for the quadratic.
  long double mean = 0;
  for (double v : x)
  {
    mean += v;
  }
  mean /= x.size();
  long double a[3][4] = {};
  for (size_t i = 0; i < x.size(); ++i)
  {
    long double pw[5];
    pw[0] = 1;
    for (int k = 1; k < 5; ++k)
    {
      pw[k] = pw[k - 1] * (x[i] - mean);
    }
    for (int r = 0; r < n; ++r)
    {
      for (int c = 0; c < n; ++c)
      {
        a[r][c] += pw[r + c];
      }
      a[r][n] += pw[r] * y[i];
    }
  }
  if (!Solve(a, n))
  {
    return fit;
  }
  // a[k][n]: coefficient of (x - mean)^k. Expand to powers of x.
  long double c0 = a[0][n], c1 = n > 1 ? a[1][n] : 0, c2 = n > 2 ? a[2][n] : 0;
  const long double e2 = c2, e1 = c1 - 2 * c2 * mean, e0 = c0 - c1 * mean + c2 * mean * mean;
  if (degree == 0)
  {
    fit.Coefficients = { static_cast<double>(e0) };
  }
  else if (degree == 1)
  {
    fit.Coefficients = { static_cast<double>(e1), static_cast<double>(e0) };
  }
  else
  {
    fit.Coefficients = { static_cast<double>(e2), static_cast<double>(e1), static_cast<double>(e0) };
  }
  long double ss = 0;
  for (size_t i = 0; i < x.size(); ++i)
  {
    const long double d = x[i] - mean;
    const long double r = y[i] - (c0 + c1 * d + c2 * d * d);
    ss += r * r;
  }
  fit.Residual = static_cast<double>(std::sqrt(ss / x.size()));
  fit.Valid = true;
  return fit;
}

namespace
{
// One column: leading flat region, then a hinge fit of rise + plateau.
ColumnFeatures Column(const std::vector<double>& y, const std::vector<double>& p, double x, double tol)
{
  ColumnFeatures c;
  c.X = x;
  c.FlatEnd = NaN;
  c.Start = NaN;
  c.Plateau = NaN;
  c.Ridge = NaN;
  const size_t n = y.size();
  size_t first = 0;
  while (first < n && std::isfinite(y[first]) && y[first] <= tol)
  {
    c.FlatEnd = p[first];
    ++first;
  }
  // Finite points after the flat region (identical images, +inf, end it).
  size_t end = first;
  while (end < n && std::isfinite(y[end]))
  {
    ++end;
  }
  if (end - first < 2)
  {
    c.Note = first == n ? "0 dB at every p: no rise, plateau or ridge in range (raise the last p)"
                        : "fewer than two finite SNRs after the 0 dB region (identical images give +inf): "
                          "no rise to fit (add precisions between the flat region and the exact ones)";
    return c;
  }
  // The pure rise over every point, then the best hinge (rise, then a
  // plateau of at least two points). The hinge has two more parameters
  // (split, level), so it must win by the Bayesian information criterion.
  auto fitRise = [&](size_t split) {
    std::vector<double> px(p.begin() + first, p.begin() + split), py(y.begin() + first, y.begin() + split);
    return FitPolynomial(px, py, 1);
  };
  const double count = static_cast<double>(end - first);
  auto bic = [count](double sse, int params) {
    return count * std::log(std::max(sse, 1e-12) / count) + params * std::log(count);
  };
  LineFit line = fitRise(end);
  if (line.Valid && line.Coefficients[0] > 0)
  {
    c.Rise = line;
  }
  double best = c.Rise.Valid ? bic(line.Residual * line.Residual * line.Points, 2) : HUGE_VAL;
  for (size_t split = first + 2; split + 2 <= end; ++split)
  {
    LineFit rise = fitRise(split);
    if (!rise.Valid || !(rise.Coefficients[0] > 0))
    {
      continue;
    }
    double sse = rise.Residual * rise.Residual * rise.Points;
    double sum = 0;
    for (size_t i = split; i < end; ++i)
    {
      sum += y[i];
    }
    const double plateau = sum / (end - split);
    for (size_t i = split; i < end; ++i)
    {
      sse += (y[i] - plateau) * (y[i] - plateau);
    }
    const double score = bic(sse, 4);
    if (score < best)
    {
      best = score;
      c.Rise = rise;
      c.Plateau = plateau;
      c.PlateauPoints = static_cast<int>(end - split);
    }
  }
  std::string why;
  if (std::isnan(c.FlatEnd))
  {
    why = "no 0 dB region: the SNR is above 0 dB already at the first p";
  }
  if (c.Rise.Valid)
  {
    const double k = c.Rise.Coefficients[0], m = c.Rise.Coefficients[1];
    c.Start = -m / k;
    if (std::isfinite(c.Plateau))
    {
      c.Ridge = (c.Plateau - m) / k;
    }
    else
    {
      why += std::string(why.empty() ? "" : "; ") +
        "no plateau: the SNR still rises at the last p (a plateau needs two points past the ridge; raise the last p)";
    }
  }
  else
  {
    why += std::string(why.empty() ? "" : "; ") + "the SNR does not rise with p: no rise, plateau or ridge";
  }
  c.Note = why;
  return c;
}
}

LandscapeFeatures ExtractFeatures(const std::vector<double>& snr, const std::vector<double>& p,
  const std::vector<double>& x, bool pq, double rayLength, double flatTolerance)
{
  LandscapeFeatures f;
  f.PQ = pq;
  f.RayLength = rayLength;
  if (snr.size() != p.size() * x.size() || p.size() < 2)
  {
    f.Notes.push_back("the landscape needs at least two precisions and one value per point");
    return f;
  }
  std::vector<double> slopes, px, plateau, rx, ridge, sl, k2, m2;
  for (size_t j = 0; j < x.size(); ++j)
  {
    std::vector<double> y(snr.begin() + j * p.size(), snr.begin() + (j + 1) * p.size());
    ColumnFeatures c = Column(y, p, x[j], flatTolerance);
    if (c.Rise.Valid && (!pq || x[j] >= 8))
    {
      slopes.push_back(c.Rise.Coefficients[0]);
    }
    if (c.Rise.Valid && !pq && rayLength > 0)
    {
      sl.push_back(x[j] * rayLength);
      k2.push_back(c.Rise.Coefficients[0]);
      m2.push_back(c.Rise.Coefficients[1]);
    }
    // The plateau of a column: past the ridge, else (no ridge in range)
    // nothing; the highest p's value is not a converged level.
    if (std::isfinite(c.Plateau))
    {
      px.push_back(x[j]);
      plateau.push_back(c.Plateau);
      rx.push_back(x[j]);
      ridge.push_back(c.Ridge);
    }
    f.Columns.push_back(c);
  }
  if (!slopes.empty())
  {
    double sum = 0, sq = 0;
    for (double v : slopes)
    {
      sum += v;
    }
    f.MeanRiseSlope = sum / slopes.size();
    for (double v : slopes)
    {
      sq += (v - f.MeanRiseSlope) * (v - f.MeanRiseSlope);
    }
    f.RiseSlopeStd = std::sqrt(sq / slopes.size());
  }
  else
  {
    f.MeanRiseSlope = NaN;
    f.RiseSlopeStd = NaN;
    f.Notes.push_back(pq ? "no column with q >= 8 rises above 0 dB" : "no column rises above 0 dB");
  }
  if (pq)
  {
    f.III = FitPolynomial(px, plateau, 1);
    f.RidgeI = FitPolynomial(rx, ridge, 1);
    if (!f.III.Valid)
    {
      f.Notes.push_back("feature III needs a plateau (a ridge inside the p range) in at least two q columns");
    }
  }
  else
  {
    f.VI = FitPolynomial(px, plateau, 2);
    f.RidgeIV = FitPolynomial(rx, ridge, 2);
    if (!f.VI.Valid)
    {
      f.Notes.push_back("feature VI needs a plateau in at least three s columns (a converged reference)");
    }
    f.K2 = FitPolynomial(sl, k2, 1);
    f.M2 = FitPolynomial(sl, m2, 1);
  }
  return f;
}

std::string FeaturesToJson(const LandscapeFeatures& f)
{
  TextStream o;
  o << "{\n  \"kind\": \"" << (f.PQ ? "p-q" : "p-s") << "\",\n";
  o << "  \"mean_rise_slope_db_per_bit\": " << Number(f.MeanRiseSlope) << ",\n";
  o << "  \"rise_slope_std\": " << Number(f.RiseSlopeStd) << ",\n";
  if (f.PQ)
  {
    o << "  \"III\": " << FitJson(f.III) << ",\n";
    o << "  \"ridge_I\": " << FitJson(f.RidgeI) << ",\n";
  }
  else
  {
    o << "  \"VI\": " << FitJson(f.VI) << ",\n";
    o << "  \"ridge_IV\": " << FitJson(f.RidgeIV) << ",\n";
    o << "  \"ray_length\": " << Number(f.RayLength) << ",\n";
    o << "  \"k2_of_sl\": " << FitJson(f.K2) << ",\n";
    o << "  \"m2_of_sl\": " << FitJson(f.M2) << ",\n";
  }
  o << "  \"columns\": [";
  for (size_t i = 0; i < f.Columns.size(); ++i)
  {
    const ColumnFeatures& c = f.Columns[i];
    o << (i ? ",\n" : "\n") << "    {\"" << (f.PQ ? "q" : "s") << "\": " << Number(c.X)
      << ", \"flat_end_p\": " << Number(c.FlatEnd) << ", \"start_p\": " << Number(c.Start)
      << ", \"rise\": " << FitJson(c.Rise) << ", \"plateau_db\": " << Number(c.Plateau)
      << ", \"plateau_points\": " << c.PlateauPoints << ", \"ridge_p\": " << Number(c.Ridge)
      << ", \"note\": \"" << c.Note << "\"}";
  }
  o << "\n  ],\n  \"notes\": [";
  for (size_t i = 0; i < f.Notes.size(); ++i)
  {
    o << (i ? ", " : "") << "\"" << f.Notes[i] << "\"";
  }
  o << "]\n}\n";
  return o.str();
}

} // namespace pdvr
