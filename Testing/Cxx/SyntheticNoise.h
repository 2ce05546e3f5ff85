// What the model tests share about synthetic landscapes: deterministic
// noise (the same point always gets the same value, so a re-render gives
// the same SNR, spread evenly over [-amplitude, amplitude] dB), and the mean
// |model - truth| over a landscape's grid.
#pragma once

#include <cmath>
#include <cstdint>

// Mean |model(p, x) - truth(p, x)| over p = 2..40 and x = x0..x1 (s or q).
template <class Model, class Truth>
double MeanGridError(const Model& model, const Truth& truth, int x0, int x1)
{
  double sum = 0;
  int n = 0;
  for (int p = 2; p <= 40; ++p)
  {
    for (int x = x0; x <= x1; ++x, ++n)
    {
      sum += std::fabs(model(p, x) - truth(p, x));
    }
  }
  return sum / n;
}

inline double SyntheticNoise(int p, int q, double s, double amplitude)
{
  uint64_t h = static_cast<uint64_t>(p) * 0x9e3779b97f4a7c15ULL ^ static_cast<uint64_t>(q + 77) * 0xc2b2ae3d27d4eb4fULL ^
    static_cast<uint64_t>(s * 1000) * 0x165667b19e3779f9ULL;
  h ^= h >> 29;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 32;
  return (static_cast<double>(h % 10001) / 10000.0 - 0.5) * 2.0 * amplitude;
}
