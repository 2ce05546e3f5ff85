#include "ImageFidelity.h"
#include "TestHarness.h"

#include <cmath>
#include <limits>

using namespace pdvr;

int main()
{
  const double x[4] = { 1, 1, 1, 1 };
  const double y[4] = { 1.01, 0.99, 1.01, 0.99 };
  // ||X|| = 2, ||X - Y|| = 0.02: 20 log10(100) = 40 dB.
  Fidelity f = CompareImages(x, y, 4);
  PDVR_CHECK(f.Defined);
  PDVR_CHECK_NEAR(f.SNRdB, 40.0, 1e-9);
  PDVR_CHECK_NEAR(f.RMSE, 0.01, 1e-12);
  PDVR_CHECK_NEAR(f.MaxAbs, 0.01, 1e-12);
  // One extra bit of accuracy halves the error: +6.02 dB.
  const double y2[4] = { 1.005, 0.995, 1.005, 0.995 };
  PDVR_CHECK_NEAR(CompareImages(x, y2, 4).SNRdB - f.SNRdB, 20.0 * std::log10(2.0), 1e-6);
  // Identical images: +inf, flagged.
  f = CompareImages(x, x, 4);
  PDVR_CHECK(f.Identical && std::isinf(f.SNRdB) && f.SNRdB > 0);
  // All-zero reference against a different image: undefined, with a message.
  const double z[4] = { 0, 0, 0, 0 };
  f = CompareImages(z, y, 4);
  PDVR_CHECK(!f.Defined && !f.Message.empty());
  // Zero against zero is identical, not undefined.
  PDVR_CHECK(CompareImages(z, z, 4).Identical);
  // Non-finite pixels are reported, never folded into a number.
  const double bad[4] = { 1, std::numeric_limits<double>::quiet_NaN(), 1, 1 };
  f = CompareImages(x, bad, 4);
  PDVR_CHECK(!f.Defined && f.Message.find("value 1") != std::string::npos);
  PDVR_CHECK(!CompareImages(x, y, 0).Defined);
  return PDVR_TEST_RESULT();
}
