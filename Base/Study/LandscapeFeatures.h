// The features of an error landscape (Sec. 4), extracted by least squares,
// each with the rms residual of its fit:
//   per column (a fixed q or s): the flat 0 dB region, the linear rise of
//   feature II (p-q) or V (p-s) as k p + m, its plateau and the ridge where
//   the two meet (a hinge fit: the split between rise and plateau that
//   minimizes the squared error);
//   across columns: III (plateau against q, linear), VI (plateau against s,
//   quadratic), ridge I as p = k q + m, ridge IV as a quadratic in s, and the
//   co-dependency of V on s*l (k2 and m2 linear in s*l, Table 3's rows).
#pragma once

#include <string>
#include <vector>

namespace pdvr
{

struct LineFit
{
  std::vector<double> Coefficients; // highest power first: {k, m} or {a, b, c}
  double Residual = 0.0;            // rms of (data - fit)
  int Points = 0;
  bool Valid = false;
};

// Least squares polynomial of the given degree through (x, y), via the
// normal equations in long double (degree <= 2, well-conditioned here).
LineFit FitPolynomial(const std::vector<double>& x, const std::vector<double>& y, int degree);

struct ColumnFeatures
{
  double X = 0.0;           // the fixed q or s
  double FlatEnd = 0.0;     // last p of the leading 0 dB region (NaN if none)
  LineFit Rise;             // SNR = k p + m over the rising points
  double Start = 0.0;       // where the rise leaves 0 dB: -m / k
  double Plateau = 0.0;     // mean SNR past the ridge (NaN: no plateau in range)
  double Ridge = 0.0;       // (Plateau - m) / k (NaN: no plateau in range)
  int PlateauPoints = 0;
  std::string Note;         // why a feature of this column is missing (empty: all found)
};

struct LandscapeFeatures
{
  bool PQ = true; // columns are q (p-q) or s (p-s)
  std::vector<ColumnFeatures> Columns;
  double MeanRiseSlope = 0.0; // mean k over the columns with a rise (q >= 8 for p-q)
  double RiseSlopeStd = 0.0;
  LineFit III;                // plateau = k1 q + m1          (p-q)
  LineFit RidgeI;             // ridge p = k q + m            (p-q)
  LineFit VI;                 // plateau = k3 s^2 + k4 s + m3 (p-s)
  LineFit RidgeIV;            // ridge p = a s^2 + b s + c    (p-s)
  LineFit K2;                 // rise slope k2 = k_k2 s l + k_m2   (p-s, l > 0)
  LineFit M2;                 // rise intercept m2 = m_k2 s l + m_m2
  double RayLength = 0.0;     // l used for K2, M2 (voxels)
  std::vector<std::string> Notes; // why a feature could not be fitted
};

// snr: p fastest, dims {p.size(), x.size()}, clamped at 0, +inf allowed
// (identical images; left out of fits). flatTolerance: SNR at or below it
// counts as 0 dB. rayLength l: the lattice resolution along the rays.
LandscapeFeatures ExtractFeatures(const std::vector<double>& snr, const std::vector<double>& p,
  const std::vector<double>& x, bool pq, double rayLength = 0.0, double flatTolerance = 0.5);

std::string FeaturesToJson(const LandscapeFeatures& f);

} // namespace pdvr
