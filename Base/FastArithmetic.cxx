#include "FastArithmetic.h"

#include <cmath>
#include <cstring>
#include <limits>

namespace pdvr
{
namespace
{
// Inside this range every double operation we use is exact-rounded binary64
// with no underflow in its error term, so the error-free transformations are
// exact. Outside it (and for zeros where a product or quotient would hide an
// underflow, infinities, NaN) the operation is redone in MPFR.
constexpr double GuardLow = 0x1p-960;
constexpr double GuardHigh = 0x1p960;

inline bool Moderate(double x)
{
  const double ax = std::fabs(x);
  return ax >= GuardLow && ax <= GuardHigh; // false for 0, inf and NaN
}

inline std::uint64_t Bits(double x)
{
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

inline double FromBits(std::uint64_t b)
{
  double x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

inline int Sign(double x)
{
  return (x > 0.0) - (x < 0.0);
}

// The sign of (a + b) - RN(a + b), by Knuth's TwoSum (exact, no branches).
inline int SumErrorSign(double a, double b, double s)
{
  const double bb = s - a;
  const double err = (a - (s - bb)) + (b - bb);
  return Sign(err);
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
  , A(53)
  , B(53)
  , R(f.Precision)
  , Rnd(f)
{
}

double FastFormat::RoundNear(double r, int t) const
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

double FastFormat::Set(double x)
{
  switch (this->K)
  {
    case Kernel::NativeFloat:
      return static_cast<double>(static_cast<float>(x));
    case Kernel::NativeDouble:
      if (x == 0.0 || Moderate(x))
      {
        return x;
      }
      break;
    default:
      if (x == 0.0)
      {
        return x;
      }
      if (Moderate(x))
      {
        return this->RoundNear(x, 0);
      }
      break;
  }
  return this->SlowSet(x);
}

double FastFormat::Add(double a, double b)
{
  const double s = a + b;
  switch (this->K)
  {
    case Kernel::NativeFloat:
      return static_cast<double>(static_cast<float>(a) + static_cast<float>(b));
    case Kernel::NativeDouble:
      if (s == 0.0 || Moderate(s))
      {
        return s;
      }
      break;
    case Kernel::RoundedDouble:
      if (s == 0.0) // a sum of doubles that is zero is exact
      {
        return s;
      }
      if (Moderate(s))
      {
        return this->RoundNear(s, 0);
      }
      break;
    default:
      if (s == 0.0)
      {
        return s;
      }
      if (Moderate(s))
      {
        return this->RoundNear(s, SumErrorSign(a, b, s));
      }
      break;
  }
  return this->Slow(Op::Add, a, b);
}

double FastFormat::Sub(double a, double b)
{
  const double s = a - b;
  switch (this->K)
  {
    case Kernel::NativeFloat:
      return static_cast<double>(static_cast<float>(a) - static_cast<float>(b));
    case Kernel::NativeDouble:
      if (s == 0.0 || Moderate(s))
      {
        return s;
      }
      break;
    case Kernel::RoundedDouble:
      if (s == 0.0)
      {
        return s;
      }
      if (Moderate(s))
      {
        return this->RoundNear(s, 0);
      }
      break;
    default:
      if (s == 0.0)
      {
        return s;
      }
      if (Moderate(s))
      {
        return this->RoundNear(s, SumErrorSign(a, -b, s));
      }
      break;
  }
  return this->Slow(Op::Sub, a, b);
}

double FastFormat::Mul(double a, double b)
{
  const double m = a * b;
  if (this->K == Kernel::NativeFloat)
  {
    return static_cast<double>(static_cast<float>(a) * static_cast<float>(b));
  }
  if (m == 0.0 && (a == 0.0 || b == 0.0) && std::isfinite(a) && std::isfinite(b))
  {
    return m; // an exact zero with IEEE's (and MPFR's) sign rule
  }
  if (Moderate(m))
  {
    switch (this->K)
    {
      case Kernel::NativeDouble:
        return m;
      case Kernel::RoundedDouble: // a product of two p <= 26 bit numbers is exact in binary64
        return this->RoundNear(m, 0);
      default:
        return this->RoundNear(m, Sign(std::fma(a, b, -m)));
    }
  }
  return this->Slow(Op::Mul, a, b);
}

double FastFormat::Div(double a, double b)
{
  if (this->K == Kernel::NativeFloat)
  {
    return static_cast<double>(static_cast<float>(a) / static_cast<float>(b));
  }
  const double q = a / b;
  if (a == 0.0 && Moderate(b))
  {
    return q; // +-0
  }
  if (Moderate(q) && Moderate(a) && Moderate(b))
  {
    switch (this->K)
    {
      case Kernel::NativeDouble:
        return q;
      case Kernel::RoundedDouble:
        return this->RoundNear(q, 0);
      default:
        // a - q*b is exact in one fma; the quotient's error has its sign
        // times b's.
        return this->RoundNear(q, Sign(std::fma(-q, b, a)) * Sign(b));
    }
  }
  return this->Slow(Op::Div, a, b);
}

double FastFormat::Sqrt(double a)
{
  if (this->K == Kernel::NativeFloat)
  {
    return static_cast<double>(std::sqrt(static_cast<float>(a)));
  }
  if (Moderate(a) && a > 0.0)
  {
    const double r = std::sqrt(a);
    switch (this->K)
    {
      case Kernel::NativeDouble:
        return r;
      case Kernel::RoundedDouble:
        return this->RoundNear(r, 0);
      default:
        return this->RoundNear(r, Sign(std::fma(-r, r, a)));
    }
  }
  if (a == 0.0)
  {
    return a; // sqrt(-0) = -0, as in MPFR
  }
  return this->Slow(Op::Sqrt, a, 0.0);
}

double FastFormat::SubInt(double a, long i)
{
  const double c = static_cast<double>(i); // exact: |i| is far below 2^53 here
  const double s = a - c;
  if (this->K == Kernel::NativeDouble && (s == 0.0 || Moderate(s)))
  {
    return s;
  }
  // The integer need not be a p-bit number, so always take the exact error.
  if (s == 0.0)
  {
    return s;
  }
  if (Moderate(s) && std::isfinite(a))
  {
    return this->RoundNear(s, SumErrorSign(a, -c, s));
  }
  ++this->FallbackCount;
  mpfr_set_d(this->A.get(), a, MPFR_RNDN);
  this->Rnd.SubInt(this->R, this->A, i);
  return this->R.ToDouble();
}

double FastFormat::Pow(double x, double e)
{
  // Cases that need no work: x^1 = x (x is a format number), 1^e = 1, and
  // +-0^e = +0 for e > 0 that is not an odd integer (opacity exponents are
  // positive; odd integers other than 1 go to the general path).
  if (e == 1.0)
  {
    return x;
  }
  if (x == 1.0)
  {
    return 1.0;
  }
  if (x == 0.0 && e > 0.0 && std::isfinite(e) && (std::fmod(e, 2.0) != 1.0))
  {
    return 0.0;
  }
  if (e == 0.5 && x > 0.0)
  {
    return this->Sqrt(x);
  }
  // Opacity correction evaluates one exponent on values that repeat often at
  // low p: a small direct-mapped memo keyed by the exact bits.
  const std::uint64_t xb = Bits(x), eb = Bits(e);
  PowEntry& slot = this->PowMemo[(xb ^ (xb >> 29) ^ (xb >> 47)) & (this->PowMemo.size() - 1)];
  if (slot.X == xb && slot.E == eb)
  {
    return slot.Result;
  }
  const double r = this->PowUncached(x, e);
  slot.X = xb;
  slot.E = eb;
  slot.Result = r;
  return r;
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

double FastFormat::SlowSet(double x)
{
  ++this->FallbackCount;
  this->Rnd.SetDouble(this->R, x);
  return this->R.ToDouble();
}

double FastFormat::Slow(Op op, double a, double b)
{
  ++this->FallbackCount;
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
  }
  return this->R.ToDouble();
}

} // namespace pdvr
