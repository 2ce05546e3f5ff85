// Image fidelity between a reference X and a test image Y (Sec. 3.2):
// SNR_dB = 20 log10(||X||_2 / ||X - Y||_2), plus RMSE and max abs error.
#pragma once

#include <cstddef>
#include <string>

namespace pdvr
{

struct Fidelity
{
  double SNRdB = 0.0;   // +inf for identical images
  double RMSE = 0.0;
  double MaxAbs = 0.0;
  double ReferenceNorm = 0.0;
  double ErrorNorm = 0.0;
  bool Identical = false;
  // False when the SNR is undefined (empty images, non-finite values, or a
  // zero reference against a different image): Message says why and SNRdB
  // is NaN, so callers must check Defined before using the numbers.
  bool Defined = true;
  std::string Message;
};

// x and y have n values each. Non-finite values make the result undefined.
Fidelity CompareImages(const double* x, const double* y, size_t n);

} // namespace pdvr
