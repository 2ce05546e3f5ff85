#include "AnalyticVolumes.h"

#include <cmath>

namespace pdvr
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

struct Ellipsoid
{
  double Density, A, B, C, X0, Y0, Z0, PhiDegrees; // rotation about z
};
// Semi-axes, centres and rotations of the 3-D phantom; densities with the
// higher contrast of the "modified" phantom so the inner structures show.
const Ellipsoid Phantom[10] = {
  { 1.0, 0.6900, 0.920, 0.810, 0.00, 0.0000, 0.00, 0.0 },
  { -0.8, 0.6624, 0.874, 0.780, 0.00, -0.0184, 0.00, 0.0 },
  { -0.2, 0.1100, 0.310, 0.220, 0.22, 0.0000, 0.00, -18.0 },
  { -0.2, 0.1600, 0.410, 0.280, -0.22, 0.0000, 0.00, 18.0 },
  { 0.1, 0.2100, 0.250, 0.410, 0.00, 0.3500, -0.15, 0.0 },
  { 0.1, 0.0460, 0.046, 0.050, 0.00, 0.1000, 0.25, 0.0 },
  { 0.1, 0.0460, 0.046, 0.050, 0.00, -0.1000, 0.25, 0.0 },
  { 0.1, 0.0460, 0.023, 0.050, -0.08, -0.6050, 0.00, 0.0 },
  { 0.1, 0.0230, 0.023, 0.020, 0.00, -0.6060, 0.00, 0.0 },
  { 0.1, 0.0230, 0.046, 0.020, 0.06, -0.6050, 0.00, 0.0 },
};

} // namespace

double MarschnerLobb(double x, double y, double z, double fm, double alpha)
{
  const double r = std::sqrt(x * x + y * y);
  const double rhoR = std::cos(2.0 * Pi * fm * std::cos(Pi * r / 2.0));
  return (1.0 - std::sin(Pi * z / 2.0) + alpha * (1.0 + rhoR)) / (2.0 * (1.0 + alpha));
}

double SheppLogan(double x, double y, double z)
{
  double v = 0.0;
  for (const Ellipsoid& e : Phantom)
  {
    const double phi = e.PhiDegrees * Pi / 180.0;
    const double dx = x - e.X0, dy = y - e.Y0, dz = z - e.Z0;
    const double u = std::cos(phi) * dx + std::sin(phi) * dy;
    const double w = -std::sin(phi) * dx + std::cos(phi) * dy;
    const double q = (u * u) / (e.A * e.A) + (w * w) / (e.B * e.B) + (dz * dz) / (e.C * e.C);
    if (q <= 1.0)
    {
      v += e.Density;
    }
  }
  // Overlapping negative ellipsoids cannot push below zero in this table,
  // but guard against rounding at the boundaries.
  return v < 0.0 ? 0.0 : (v > 1.0 ? 1.0 : v);
}

} // namespace pdvr
