#include "FixedPointQuantizer.h"
#include "NumberText.h"

#include <cmath>
#include <sstream>

namespace pdvr
{

int ResolutionBits(bool floatingPoint, int bytes)
{
  if (floatingPoint)
  {
    return bytes == 4 ? 24 : bytes == 8 ? 53 : 0;
  }
  return bytes == 1 || bytes == 2 || bytes == 4 ? 8 * bytes : bytes == 8 ? 53 : 0;
}

std::string QuantizeFixedPoint(
  const double* in, size_t n, double lo, double hi, int q, int dataBits, double* out)
{
  TextStream msg;
  if (q < MinQuantizationBits || q > MaxQuantizationBits)
  {
    msg << "quantization q=" << q << " is outside " << MinQuantizationBits << ".."
        << MaxQuantizationBits << " bits";
    return msg.str();
  }
  if (q > dataBits)
  {
    msg << "quantization q=" << q << " exceeds the data's own resolution of " << dataBits
        << " bits: more bits than the data has cannot be recovered";
    return msg.str();
  }
  if (!std::isfinite(lo) || !std::isfinite(hi) || hi < lo)
  {
    msg << "quantization range [" << lo << ", " << hi << "] is not a finite interval";
    return msg.str();
  }
  const double levels = std::ldexp(1.0, q) - 1.0; // exact for q <= 53
  const double range = hi - lo;
  const double step = range / levels;
  for (size_t i = 0; i < n; ++i)
  {
    const double v = in[i];
    if (!std::isfinite(v))
    {
      msg << "voxel " << i << " is not finite (" << v << ")";
      return msg.str();
    }
    if (range == 0.0)
    {
      out[i] = v;
      continue;
    }
    double u = (v - lo) / range;
    u = u < 0.0 ? 0.0 : (u > 1.0 ? 1.0 : u);
    const double k = std::nearbyint(u * levels);
    out[i] = lo + k * step;
  }
  return std::string();
}

} // namespace pdvr
