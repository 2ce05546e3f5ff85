// Fixed-point input quantization q (Sec. 3): data mapped to 2^q levels over
// its range, as the paper preprocesses its volumes.
#pragma once

#include <cstddef>
#include <string>

namespace pdvr
{

// Bits a scalar type of bytes bytes resolves, the most q may be for data of
// that type: its width for 8-, 16- and 32-bit integers, 53 for 64-bit ones
// (held as binary64), 24 for float, 53 for double; 0 for any other type.
int ResolutionBits(bool floatingPoint, int bytes);

constexpr int MinQuantizationBits = 2;
constexpr int MaxQuantizationBits = 53;

// out[i] = lo + k * ((hi - lo) / (2^q - 1)), k = nearbyint((in[i] - lo) / (hi - lo) * (2^q - 1)),
// evaluated in binary64 in that order (ties to even). A constant volume
// (hi == lo) maps to itself. Returns an empty string or an error naming the
// bad value (q outside 2..dataBits, non-finite data).
std::string QuantizeFixedPoint(
  const double* in, size_t n, double lo, double hi, int q, int dataBits, double* out);

} // namespace pdvr
