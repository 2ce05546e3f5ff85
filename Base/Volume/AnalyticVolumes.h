// The analytic test volumes, VTK-free: the Marschner-Lobb signal and a 3-D
// Shepp-Logan phantom on [-1, 1]^3, and their sampling on a lattice. The VTK
// sources (Filters/) and the C++ tests share these definitions.
#pragma once

#include <cstddef>
#include <vector>

namespace pdvr
{

// Marschner & Lobb 1994: rho(x, y, z) with frequency fm and modulation alpha
// (the paper: fm = 6, alpha = 0.25); values in [0, 1].
double MarschnerLobb(double x, double y, double z, double fm = 6.0, double alpha = 0.25);

// Ten ellipsoids (z rotations only), the "modified" densities; values in [0, 1].
double SheppLogan(double x, double y, double z);

// f at n^3 lattice points -1 + i * 2 / (n - 1), x fastest (n >= 2).
template <class F>
std::vector<double> SampleLattice(int n, F&& f)
{
  std::vector<double> v;
  v.reserve(static_cast<size_t>(n) * n * n);
  const double h = 2.0 / (n - 1);
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        v.push_back(f(-1.0 + i * h, -1.0 + j * h, -1.0 + k * h));
      }
    }
  }
  return v;
}

} // namespace pdvr
