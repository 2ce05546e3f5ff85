#include "ImageFidelity.h"
#include "NumberText.h"

#include <cmath>
#include <limits>
#include <sstream>

namespace pdvr
{

Fidelity CompareImages(const double* x, const double* y, size_t n)
{
  Fidelity f;
  if (n == 0)
  {
    f.Defined = false;
    f.Message = "images are empty";
    f.SNRdB = std::numeric_limits<double>::quiet_NaN();
    return f;
  }
  // Sums of squares in long double: the reference and error norms are summed
  // separately, so no cancellation; the wider type keeps large images exact
  // to well below the SNRs we resolve.
  long double xx = 0.0L, ee = 0.0L;
  double maxAbs = 0.0;
  for (size_t i = 0; i < n; ++i)
  {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
    {
      TextStream msg;
      msg << "value " << i << " is not finite (reference " << x[i] << ", test " << y[i] << ")";
      f.Defined = false;
      f.Message = msg.str();
      f.SNRdB = std::numeric_limits<double>::quiet_NaN();
      return f;
    }
    const long double d = static_cast<long double>(x[i]) - static_cast<long double>(y[i]);
    xx += static_cast<long double>(x[i]) * x[i];
    ee += d * d;
    maxAbs = std::max(maxAbs, static_cast<double>(std::fabs(d)));
  }
  f.ReferenceNorm = static_cast<double>(std::sqrt(xx));
  f.ErrorNorm = static_cast<double>(std::sqrt(ee));
  f.RMSE = static_cast<double>(std::sqrt(ee / n));
  f.MaxAbs = maxAbs;
  if (ee == 0.0L)
  {
    f.Identical = true;
    f.SNRdB = std::numeric_limits<double>::infinity();
    return f;
  }
  if (xx == 0.0L)
  {
    f.Defined = false;
    f.Message = "the reference image is all zero, so the SNR is undefined";
    f.SNRdB = std::numeric_limits<double>::quiet_NaN();
    return f;
  }
  f.SNRdB = static_cast<double>(10.0L * std::log10(xx / ee));
  return f;
}

} // namespace pdvr
