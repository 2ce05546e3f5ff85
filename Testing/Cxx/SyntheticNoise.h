// Deterministic noise for the model tests' synthetic landscapes: the same
// point always gets the same value (a re-render gives the same SNR), spread
// evenly over [-amplitude, amplitude] dB.
#pragma once

#include <cstdint>

inline double SyntheticNoise(int p, int q, double s, double amplitude)
{
  uint64_t h = static_cast<uint64_t>(p) * 0x9e3779b97f4a7c15ULL ^ static_cast<uint64_t>(q + 77) * 0xc2b2ae3d27d4eb4fULL ^
    static_cast<uint64_t>(s * 1000) * 0x165667b19e3779f9ULL;
  h ^= h >> 29;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 32;
  return (static_cast<double>(h % 10001) / 10000.0 - 0.5) * 2.0 * amplitude;
}
