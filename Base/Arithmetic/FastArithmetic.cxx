#include "FastArithmetic.h"

#include <algorithm>

#include <cmath>
#include <cstring>
#include <limits>

namespace pdvr
{
namespace
{
using fast_detail::GuardHigh;
using fast_detail::Moderate;
using fast_detail::Bits;
using fast_detail::FromBits;

// The powl test below relies on x87 extended precision being real. Under an
// emulator that computes it in binary64 (valgrind does), powl is far less
// accurate than its margin: check a few powers against MPFR once per
// process and use MPFR instead if any misses by more than 2 ulps.
bool PowlIsAccurate()
{
  static const bool accurate = [] {
    const long emin = mpfr_get_emin(), emax = mpfr_get_emax();
    SetExponentRange(-1000, 1000);
    MpfrReal x(64), e(64), r(64);
    bool ok = true;
    const double cases[][2] = { { 0.7, 1.0 / 3.0 }, { 0.123456789, 0.1 }, { 0.999, 1e-3 },
      { 0.5, 1.0 / 7.0 }, { 0.31, 10.0 } };
    for (const auto& c : cases)
    {
      const long double y = powl(static_cast<long double>(c[0]), static_cast<long double>(c[1]));
      mpfr_set_d(x.get(), c[0], MPFR_RNDN);
      mpfr_set_d(e.get(), c[1], MPFR_RNDN);
      mpfr_pow(r.get(), x.get(), e.get(), MPFR_RNDN);
      const long double ref = mpfr_get_ld(r.get(), MPFR_RNDN);
      ok = ok && std::fabs(static_cast<double>((y - ref) / ref)) <= 0x1p-62;
    }
    SetExponentRange(emin, emax);
    return ok;
  }();
  return accurate;
}

bool IsBinary32(const NumberFormat& f)
{
  return f.Precision == 24 && f.EMin == -148 && f.EMax == 128 && f.Subnormals;
}
} // namespace

const char* KernelName(Kernel k)
{
  switch (k)
  {
    case Kernel::NativeDouble:
      return "native-double";
    case Kernel::NativeFloat:
      return "native-float";
    case Kernel::RoundedDouble:
      return "rounded-double";
    case Kernel::ErrorFreeDouble:
      return "error-free-double";
    case Kernel::Mpfr:
      return "mpfr";
  }
  return "unknown";
}

Kernel ChooseKernel(const NumberFormat& f)
{
  // Every format number must be a double: the finest spacing is 2^(emin-1)
  // with subnormals and 2^(emin-p) without; the largest is below 2^emax.
  const long finest = f.Subnormals ? f.EMin - 1 : f.EMin - f.Precision;
  if (f.Precision > 53 || f.EMax > 1024 || finest < -1074)
  {
    return Kernel::Mpfr;
  }
  if (IsBinary32(f))
  {
    return Kernel::NativeFloat;
  }
  // At p = 53 rounding is the identity inside the guard range when the
  // format's own range reaches beyond it.
  if (f.Precision == 53 && f.EMin <= -959 && f.EMax >= 961)
  {
    return Kernel::NativeDouble;
  }
  // Rounding the binary64 result again to p bits is innocuous for
  // 53 >= 2p + 2 (Figueroa 1995) when the operands are p-bit numbers.
  return f.Precision <= 25 ? Kernel::RoundedDouble : Kernel::ErrorFreeDouble;
}

FastFormat::FastFormat(const NumberFormat& f)
  : F(f)
  , K(ChooseKernel(f))
  , P(f.Precision)
  , OverflowAt(f.EMax >= 1024 ? std::numeric_limits<double>::infinity() : std::ldexp(1.0, static_cast<int>(f.EMax)))
  , UnderflowAt(std::ldexp(1.0, static_cast<int>(f.EMin - 1)))
  // Below 2^(emin+p-2) subnormals lose bits; without them the range simply
  // starts at 2^(emin-1).
  , NormalMin(std::ldexp(1.0, static_cast<int>(f.Subnormals ? f.EMin + f.Precision - 2 : f.EMin - 1)))
  , One(f.Precision >= 53 ? 0 : 1ull << (53 - f.Precision))
  , Mask(One == 0 ? 0 : One - 1)
  // At p = 53 nothing is dropped: Half = 1 can never equal a (zero)
  // remainder, so no midpoint is seen, and adding Half - 1 = 0 keeps r.
  , Half(One == 0 ? 1 : One >> 1)
  , HalfMinusOne(Half - 1)
  , KeepMask(~Mask)
  , HiBits(std::min(Bits(OverflowAt) - One + (One == 0 ? 0 : 1), Bits(2.0 * fast_detail::GuardHigh)))
  // A format whose subnormal range reaches 2^emax has no normal range: the
  // interval is then empty and everything takes the general path.
  , LoBits(std::min(std::max(Bits(NormalMin), Bits(fast_detail::GuardLow)), HiBits))
  , RangeBits(HiBits - LoBits)
  , A(53)
  , B(53)
  , R(f.Precision)
  , Rnd(f)
{
}

double FastFormat::RoundNearGeneral(double r, int t) const
{
  std::uint64_t b = Bits(r);
  const std::uint64_t sign = b & 0x8000000000000000ull;
  b ^= sign;
  const int tm = sign ? -t : t; // sign of |exact| - |r|
  const int e2 = static_cast<int>(b >> 52) - 1023; // |r| in [2^e2, 2^(e2+1))
  // The format's spacing at this binade, 2^u (fixed at 2^(emin-1) below the
  // normal range when subnormals are on).
  long u = (e2 + 1) - this->P;
  if (this->F.Subnormals && u < this->F.EMin - 1)
  {
    u = this->F.EMin - 1;
  }
  const long k = u - (e2 - 52); // low bits of the binary64 significand to drop
  std::uint64_t y;
  if (k <= 0)
  {
    y = b;
  }
  else if (k <= 52)
  {
    const std::uint64_t one = 1ull << k;
    const std::uint64_t mask = one - 1;
    const std::uint64_t rem = b & mask;
    const std::uint64_t half = one >> 1;
    const std::uint64_t base = b & ~mask;
    bool up;
    if (rem != half)
    {
      up = rem > half;
    }
    else if (tm != 0)
    {
      up = tm > 0; // r is a midpoint but the exact value is not
    }
    else
    {
      // A true tie: to even. At k = 52 only the implicit (odd) bit is kept.
      up = k < 52 ? ((b >> k) & 1) != 0 : true;
    }
    // A carry out of the significand moves into the exponent field, which is
    // the next binade's correct encoding.
    y = up ? base + one : base;
  }
  else if (k == 53)
  {
    // |r| in [2^(u-1), 2^u): the neighbours are 0 and 2^u, the tie goes to 0.
    const std::uint64_t halfBits = static_cast<std::uint64_t>(e2 + 1023) << 52;
    const bool up = b > halfBits || (b == halfBits && tm > 0);
    y = up ? static_cast<std::uint64_t>(e2 + 1 + 1023) << 52 : 0;
  }
  else
  {
    y = 0; // below half the smallest subnormal
  }
  double m = FromBits(y);
  if (m >= this->OverflowAt)
  {
    m = std::numeric_limits<double>::infinity();
  }
  else if (!this->F.Subnormals && m < this->UnderflowAt)
  {
    // MPFR's underflow in round-to-nearest: 0 or 2^(emin-1), whichever is
    // nearer to the exact value; the midpoint 2^(emin-2) goes to 0.
    const double mid = 0.5 * this->UnderflowAt;
    const double ar = FromBits(b);
    m = (ar > mid || (ar == mid && tm > 0)) ? this->UnderflowAt : 0.0;
  }
  return sign ? -m : m;
}

double FastFormat::RoundLong(long double v) const
{
  const double d = static_cast<double>(v);
  // v - d is exact in extended precision (it has at most 11 significant bits).
  const long double rest = v - static_cast<long double>(d);
  return this->RoundNear(d, (rest > 0) - (rest < 0));
}

double FastFormat::PowUncached(double x, double e)
{
  if (x > 0.0 && Moderate(x) && std::isfinite(e) && std::fabs(e) <= 0x1p20 && e != 0.0)
  {
    // glibc's pow (since 2.28) is documented to err by at most 0.52 ulp, so
    // the exact power lies strictly between y's neighbours; if both round to
    // the same p-bit number, so does the exact value (rounding is monotonic).
    if (this->P <= 40)
    {
      const double y = std::pow(x, e);
      if (Moderate(y))
      {
        const double lo = std::nextafter(y, 0.0);
        const double hi = std::nextafter(y, std::numeric_limits<double>::infinity());
        if (Moderate(lo) && Moderate(hi))
        {
          const double rl = this->RoundNear(lo, 0);
          if (rl == this->RoundNear(hi, 0))
          {
            return rl;
          }
        }
      }
    }
    // The same test with x87 powl (64-bit significand) and a margin of
    // 2^-58 relative, 16 units of its last place, for larger p.
    if (!PowlIsAccurate())
    {
      return this->Slow(Op::Pow, x, e);
    }
    const long double yl = powl(static_cast<long double>(x), static_cast<long double>(e));
    const double y = static_cast<double>(yl);
    if (Moderate(y) && Moderate(std::nextafter(y, 0.0)) && std::fabs(y) < GuardHigh / 2)
    {
      const long double lo = yl * (1.0L - 0x1p-58L);
      const long double hi = yl * (1.0L + 0x1p-58L);
      const double rl = this->RoundLong(lo);
      if (rl == this->RoundLong(hi))
      {
        return rl;
      }
    }
  }
  return this->Slow(Op::Pow, x, e);
}

double FastFormat::OutsideSubInt(double a, long i)
{
  const double c = static_cast<double>(i);
  const double s = a - c;
  if (s == 0.0)
  {
    return s;
  }
  if (Moderate(s) && std::isfinite(a))
  {
    return this->RoundNearGeneral(s, fast_detail::SumErrorSign(a, -c, s));
  }
  ++this->FallbackCount;
  mpfr_set_d(this->A.get(), a, MPFR_RNDN);
  this->Rnd.SubInt(this->R, this->A, i);
  return this->R.ToDouble();
}

double FastFormat::Outside(Op op, double a, double b, double r)
{
  // Inside the guard range the inline paths' reasoning holds; only the
  // rounding needs the general routine (subnormals, underflow, overflow).
  const bool native = this->K == Kernel::NativeDouble;
  const bool rounded = this->K == Kernel::RoundedDouble;
  switch (op)
  {
    case Op::Set:
      if (a == 0.0)
      {
        return a;
      }
      if (Moderate(a))
      {
        return native ? a : this->RoundNearGeneral(a, 0);
      }
      break;
    case Op::Add:
    case Op::Sub:
      if (r == 0.0) // a sum of doubles that is zero is exact
      {
        return r;
      }
      if (Moderate(r))
      {
        return native ? r
                      : this->RoundNearGeneral(r,
                          rounded ? 0 : fast_detail::SumErrorSign(a, op == Op::Add ? b : -b, r));
      }
      break;
    case Op::Mul:
      if (Moderate(r))
      {
        return native ? r : this->RoundNearGeneral(r, rounded ? 0 : fast_detail::Sign(std::fma(a, b, -r)));
      }
      if (r == 0.0 && (a == 0.0 || b == 0.0) && std::isfinite(a) && std::isfinite(b))
      {
        return r; // an exact zero with IEEE's (and MPFR's) sign rule
      }
      break;
    case Op::Div:
      if (Moderate(r) && Moderate(a) && Moderate(b))
      {
        return native ? r
                      : this->RoundNearGeneral(
                          r, rounded ? 0 : fast_detail::Sign(std::fma(-r, b, a)) * fast_detail::Sign(b));
      }
      if (a == 0.0 && Moderate(b))
      {
        return r; // +-0
      }
      break;
    case Op::Sqrt:
      if (Moderate(a) && a > 0.0)
      {
        const double s = std::sqrt(a);
        return native ? s : this->RoundNearGeneral(s, rounded ? 0 : fast_detail::Sign(std::fma(-s, s, a)));
      }
      if (a == 0.0)
      {
        return a; // sqrt(-0) = -0, as in MPFR
      }
      break;
    case Op::Pow:
      break;
  }
  return this->Slow(op, a, b);
}

double FastFormat::Slow(Op op, double a, double b)
{
  ++this->FallbackCount;
  if (op == Op::Set)
  {
    // Any double, rounded once into the format.
    this->Rnd.SetDouble(this->R, a);
    return this->R.ToDouble();
  }
  // Operands are format numbers, so 53 bits hold them exactly.
  mpfr_set_d(this->A.get(), a, MPFR_RNDN);
  mpfr_set_d(this->B.get(), b, MPFR_RNDN);
  switch (op)
  {
    case Op::Add:
      this->Rnd.Add(this->R, this->A, this->B);
      break;
    case Op::Sub:
      this->Rnd.Sub(this->R, this->A, this->B);
      break;
    case Op::Mul:
      this->Rnd.Mul(this->R, this->A, this->B);
      break;
    case Op::Div:
      this->Rnd.Div(this->R, this->A, this->B);
      break;
    case Op::Sqrt:
      this->Rnd.Sqrt(this->R, this->A);
      break;
    case Op::Pow:
      this->Rnd.Pow(this->R, this->A, this->B);
      break;
    case Op::Set:
      break;
  }
  return this->R.ToDouble();
}

} // namespace pdvr
