// libFuzzer target: the vector integrator's pow (Base/Render/SimdPow.h, both
// approximations and their Ziv tests) against mpfr_pow at p bits. The input
// picks p (41..53 three times in four, the double-double approximation's
// range; else 2..40), the exponent (1/s, an integer, a ParaView-like unit
// distance ratio or raw bits) and x (raw bits, 1 - a for a small opacity, or
// an exact power y^n of a short y, whose powers land on p-bit numbers and
// midpoints); x and e are rounded into the format first, as the correction
// stage holds them. Every result of the lanes, answered by the vector pow or
// by the scalar kernel behind it, must be mpfr_pow's, or the target aborts.
// Built and run by scripts/fuzz.sh (it skips the check without AVX2).
#include "MpfrArithmetic.h"
#include "NumberFormat.h"
#include "RayIntegratorSimd.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

using namespace pdvr;

namespace
{
double RoundInto(const NumberFormat& f, double v)
{
  MpfrReal r(f.Precision);
  Rounding(f).SetDouble(r, v);
  return r.ToDouble();
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size)
{
  if (size < 20 || !SimdIntegratorAvailable())
  {
    return 0;
  }
  NumberFormat f;
  f.Precision = (data[0] & 3) != 0 ? 41 + data[0] % 13 : 2 + data[0] % 39;
  if (data[1] & 1)
  {
    FormatByName("fp64", &f);
  }
  std::uint64_t bits;
  std::memcpy(&bits, data + 2, 8);
  double raw;
  std::memcpy(&raw, &bits, 8);
  const unsigned small = static_cast<unsigned>(data[10]) << 8 | data[11];
  double e = 0.0;
  switch (data[12] % 4)
  {
    case 0:
      e = 1.0 / (1 + small % 64); // samples per voxel
      break;
    case 1:
      e = static_cast<double>(static_cast<int>(small % 9) - 3); // integers, negative ones too
      break;
    case 2:
      e = (0.25 + small / 4096.0) / (0.01 + (data[13] % 100) / 10.0); // step / unit distance
      break;
    default:
      std::memcpy(&e, data + 12, 8);
      break;
  }
  double x = 0.0;
  switch (data[1] >> 1 & 3)
  {
    case 0:
      x = raw;
      break;
    case 1:
      x = 1.0 - std::ldexp(1.0 + static_cast<double>(bits >> 12) * 0x1p-52, -1 - static_cast<int>(data[10] % 60));
      break;
    case 2:
    {
      // y with few bits, x = y^n exactly when it fits.
      const double y = (1.0 + static_cast<double>(bits >> 40) * 0x1p-24) * std::ldexp(1.0, static_cast<int>(data[11] % 8) - 4);
      x = std::pow(y, 1 + data[13] % 3);
      e = 1.0 / (1 + data[13] % 3);
      break;
    }
    default:
      x = static_cast<double>(bits >> 11) * 0x1p-53; // (0, 1)
      break;
  }
  MpfrExponentScope scope(f);
  x = RoundInto(f, x);
  e = RoundInto(f, e);
  if (!std::isfinite(x) || !std::isfinite(e))
  {
    return 0;
  }
  double y = 0.0;
  bool answered = false;
  if (!PowOnLanes(f, false, &x, 1, e, &y, &answered))
  {
    return 0; // the double lanes do not run this format
  }
  MpfrReal mx(f.Precision), me(f.Precision), r(f.Precision);
  mpfr_set_d(mx.get(), x, MPFR_RNDN);
  mpfr_set_d(me.get(), e, MPFR_RNDN);
  Rounding(f).Pow(r, mx, me);
  const double want = r.ToDouble();
  if (std::memcmp(&want, &y, sizeof want) != 0 && !(std::isnan(want) && std::isnan(y)))
  {
    std::fprintf(stderr, "MISMATCH p=%d x=%a e=%a: lanes %a (%s), mpfr_pow %a\n", f.Precision, x, e, y,
      answered ? "vector" : "scalar", want);
    std::abort();
  }
  return 0;
}
