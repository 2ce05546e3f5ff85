// Exact fast rounding: emulates round-to-nearest-even in a format F(p, emin,
// emax, subnormals) with p <= 53 on binary64 hardware, bit for bit equal to
// the MPFR path (MpfrArithmetic.h) with the same settings. Each operation is
// done in double; the double result is then rounded to p bits using, where
// double rounding could matter, the sign of the exact error from an
// error-free transformation as the sticky bit. Anything outside the range the
// proofs cover is redone in MPFR. docs/numerics.md gives the argument.
#pragma once

#include "MpfrArithmetic.h"
#include "NumberFormat.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace pdvr
{

// How a stage's arithmetic is carried out.
enum class Kernel : int
{
  NativeDouble,    // p = 53 over a range that covers every value we keep: plain double
  NativeFloat,     // exactly IEEE binary32 (p 24, subnormals): plain float
  RoundedDouble,   // p <= 25: double result rounded to p (double rounding innocuous)
  ErrorFreeDouble, // 26 <= p <= 53: double result plus the sign of its exact error
  Mpfr             // everything else: one MPFR call per operation
};
const char* KernelName(Kernel k);

// For FastFormat's operations: "the kernel of this format, read at run time".
constexpr Kernel AnyKernel = Kernel::Mpfr;

// The kernel a format gets (the cheapest one that is provably exact).
Kernel ChooseKernel(const NumberFormat& f);

// Arithmetic on doubles that hold numbers of one format. Not thread-safe
// (owns MPFR temporaries for the fallback); construct one per thread, inside
// that thread's MpfrExponentScope. Requires ChooseKernel(f) != Mpfr.
class FastFormat
{
public:
  explicit FastFormat(const NumberFormat& f);

  Kernel Kind() const { return this->K; }
  const NumberFormat& Format() const { return this->F; }

  // The operations; KK fixes the kernel at compile time (it must equal
  // Kind()), AnyKernel reads it at run time.
  // RN of a double into the format (a conversion, one rounding).
  template <Kernel KK = AnyKernel>
  double Set(double x);
  template <Kernel KK = AnyKernel>
  double Add(double a, double b);
  template <Kernel KK = AnyKernel>
  double Sub(double a, double b);
  template <Kernel KK = AnyKernel>
  double Mul(double a, double b);
  template <Kernel KK = AnyKernel>
  double Div(double a, double b);
  template <Kernel KK = AnyKernel>
  double Sqrt(double a);
  template <Kernel KK = AnyKernel>
  double SubInt(double a, long i);
  // RN(x^e) with MPFR's special cases (mpfr_pow), for x, e in the format.
  template <Kernel KK = AnyKernel>
  double Pow(double x, double e);

  // RN_p of the exact value v, given r = RN_53(v) and t = sign(v - r).
  // r must be finite, nonzero and within [2^-960, 2^960].
  double RoundNear(double r, int t) const;
  // The same for any r in the guard range (subnormal, underflow, overflow).
  double RoundNearGeneral(double r, int t) const;

  // Operations that fell outside the fast kernel's proven range.
  long long Fallbacks() const { return this->FallbackCount; }

  // The bit patterns the inline rounding uses, for kernels that apply the
  // same rounding to several values at once (RayIntegratorSimd.cxx).
  struct RoundingBits
  {
    std::uint64_t Mask, Half, HalfMinusOne, KeepMask; // as in RoundBits
    std::uint64_t LoBits, HiBits; // the fast range [LoBits, HiBits) of magnitudes
    int Shift;                    // 53 - p: the kept lsb is bit Shift
  };
  RoundingBits RoundingConstants() const
  {
    return { this->Mask, this->Half, this->HalfMinusOne, this->KeepMask, this->LoBits,
      this->HiBits, 53 - this->P };
  }

private:
  enum class Op
  {
    Set,
    Add,
    Sub,
    Mul,
    Div,
    Sqrt,
    Pow
  };
  bool InFastRange(std::uint64_t bits) const;
  double RoundBits(std::uint64_t bits, int t) const;
  template <Kernel KK, class ErrorSign>
  double RoundBitsLazy(std::uint64_t bits, ErrorSign&& sign) const;
  // Everything the inline paths do not cover: zeros, values outside the
  // fast range but inside the guard range (rounded by RoundNearGeneral),
  // and the rest (redone in MPFR). r is the binary64 result.
  double Outside(Op op, double a, double b, double r);
  double OutsideSubInt(double a, long i);
  double Slow(Op op, double a, double b);
  double PowUncached(double x, double e);
  double RoundLong(long double v) const;

  NumberFormat F;
  Kernel K;
  int P;
  double OverflowAt;  // 2^emax: results at or above overflow to infinity
  double UnderflowAt; // 2^(emin-1): the smallest positive format number
  double NormalMin;   // from here up, rounding drops 53 - p bits
  std::uint64_t One, Mask, Half; // 2^(53-p), its mask and half, for the normal range
  std::uint64_t HalfMinusOne, KeepMask; // Half - 1 and ~Mask
  // The fast range [Lo, Hi): the format's normal range up to its largest
  // finite number, inside the guard range, as bit patterns of magnitudes.
  std::uint64_t HiBits, LoBits, RangeBits; // RangeBits = HiBits - LoBits
  MpfrReal A, B, R;
  Rounding Rnd;
  long long FallbackCount = 0;

  struct PowEntry
  {
    std::uint64_t X = ~0ull, E = ~0ull;
    double Result = 0.0;
  };
  std::array<PowEntry, 4096> PowMemo;
};

// Hot paths inline: one call per rounded operation would cost more than
// the operation.
#if defined(__GNUC__)
#define PDVR_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define PDVR_ALWAYS_INLINE inline
#endif
namespace fast_detail
{
// Inside this range every double operation we use is exact-rounded binary64
// with no underflow in its error term, so the error-free transformations are
// exact. Outside it (and for zeros where a product or quotient would hide an
// underflow, infinities, NaN) the operation is redone in MPFR.
constexpr double GuardLow = 0x1p-960;
constexpr double GuardHigh = 0x1p960;

// |x| in [2^-960, 2^961), read from the biased exponent in one unsigned
// comparison: false for 0, subnormals, inf and NaN.
inline bool Moderate(double x)
{
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return ((b >> 52) & 0x7FF) - 63u <= 1920u;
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
} // namespace fast_detail

PDVR_ALWAYS_INLINE bool FastFormat::InFastRange(std::uint64_t b) const
{
  return (b & 0x7FFFFFFFFFFFFFFFull) - this->LoBits < this->RangeBits;
}

PDVR_ALWAYS_INLINE double FastFormat::RoundBits(std::uint64_t b, int t) const
{
  // In the normal range the number of binary64 bits to drop is the constant
  // 53 - p. Everything is done on the bit pattern without data-dependent
  // branches (rounding directions would defeat the branch predictor): adding
  // half - 1 + d and truncating rounds to nearest, d = 1 taking a midpoint up
  // in magnitude. At a true tie d is the kept lsb (to even); otherwise the
  // exact value's side of r decides. A carry out of the significand moves
  // into the exponent field, which is the next binade's correct encoding;
  // the sign bit is never reached.
  // The fast range ends at the largest format number, so rounding cannot
  // carry to 2^emax (overflow is left to the general path).
  // p = 53 drops nothing: One = Mask = 0, Half - 1 = 0, so y = b (d is 0
  // since no midpoint is ever seen; see the constructor).
  const std::uint64_t lsb = (b & this->One) != 0;
  const std::uint64_t up = static_cast<std::uint64_t>((t > 0) == ((b >> 63) == 0));
  const std::uint64_t d = t == 0 ? lsb : up;
  return fast_detail::FromBits((b + this->HalfMinusOne + d) & this->KeepMask);
}

// Rounds with the exact error's sign evaluated only when it can matter: when
// the binary64 result lies exactly on a p-bit midpoint (probability about
// 2^(p-53)), which a predictable branch detects.
template <Kernel KK, class ErrorSign>
PDVR_ALWAYS_INLINE double FastFormat::RoundBitsLazy(std::uint64_t b, ErrorSign&& sign) const
{
  const Kernel k = KK == AnyKernel ? this->K : KK;
  int t = 0;
  if (k != Kernel::RoundedDouble && (b & this->Mask) == this->Half)
  {
    t = sign();
  }
  return this->RoundBits(b, t);
}

PDVR_ALWAYS_INLINE double FastFormat::RoundNear(double r, int t) const
{
  const std::uint64_t b = fast_detail::Bits(r);
  // t only matters at a midpoint (and never at p = 53, where nothing is dropped).
  const int tm = (b & this->Mask) == this->Half ? t : 0;
  return this->InFastRange(b) ? this->RoundBits(b, tm)
                              : this->RoundNearGeneral(r, t);
}

// Each operation takes the kernel as a template argument so that a render
// whose stages share one kernel compiles to straight-line code; AnyKernel
// decides at run time. The rounding kernels test one range (the format's
// normal range inside the guard range) and leave everything else to the
// out-of-line Outside().
#define PDVR_KERNEL const Kernel k = KK == AnyKernel ? this->K : KK

template <Kernel KK>
PDVR_ALWAYS_INLINE double FastFormat::Set(double x)
{
  PDVR_KERNEL;
  if (k == Kernel::NativeFloat)
  {
    return static_cast<double>(static_cast<float>(x));
  }
  if (k == Kernel::NativeDouble)
  {
    return fast_detail::Moderate(x) ? x : this->Outside(Op::Set, x, 0.0, x);
  }
  const std::uint64_t b = fast_detail::Bits(x);
  if (this->InFastRange(b))
  {
    return this->RoundBits(b, 0);
  }
  return x == 0.0 ? x : this->Outside(Op::Set, x, 0.0, x);
}

template <Kernel KK>
PDVR_ALWAYS_INLINE double FastFormat::Add(double a, double b)
{
  PDVR_KERNEL;
  if (k == Kernel::NativeFloat)
  {
    return static_cast<double>(static_cast<float>(a) + static_cast<float>(b));
  }
  const double s = a + b;
  if (k == Kernel::NativeDouble)
  {
    return fast_detail::Moderate(s) ? s : this->Outside(Op::Add, a, b, s);
  }
  const std::uint64_t bits = fast_detail::Bits(s);
  if (this->InFastRange(bits))
  {
    return this->template RoundBitsLazy<KK>(bits, [&] { return fast_detail::SumErrorSign(a, b, s); });
  }
  if (s == 0.0)
  {
    return s; // a sum of doubles that is zero is exact
  }
  return this->Outside(Op::Add, a, b, s);
}

template <Kernel KK>
PDVR_ALWAYS_INLINE double FastFormat::Sub(double a, double b)
{
  PDVR_KERNEL;
  if (k == Kernel::NativeFloat)
  {
    return static_cast<double>(static_cast<float>(a) - static_cast<float>(b));
  }
  const double s = a - b;
  if (k == Kernel::NativeDouble)
  {
    return fast_detail::Moderate(s) ? s : this->Outside(Op::Sub, a, b, s);
  }
  const std::uint64_t bits = fast_detail::Bits(s);
  if (this->InFastRange(bits))
  {
    return this->template RoundBitsLazy<KK>(bits, [&] { return fast_detail::SumErrorSign(a, -b, s); });
  }
  if (s == 0.0)
  {
    return s; // x - x = +0 exactly
  }
  return this->Outside(Op::Sub, a, b, s);
}

template <Kernel KK>
PDVR_ALWAYS_INLINE double FastFormat::Mul(double a, double b)
{
  PDVR_KERNEL;
  if (k == Kernel::NativeFloat)
  {
    return static_cast<double>(static_cast<float>(a) * static_cast<float>(b));
  }
  const double m = a * b;
  if (k == Kernel::NativeDouble)
  {
    return fast_detail::Moderate(m) ? m : this->Outside(Op::Mul, a, b, m);
  }
  const std::uint64_t bits = fast_detail::Bits(m);
  if (this->InFastRange(bits))
  {
    // A product of two p <= 26 bit numbers is exact in binary64; above, the
    // fma gives the exact error (no underflow at this magnitude).
    return this->template RoundBitsLazy<KK>(bits, [&] { return fast_detail::Sign(std::fma(a, b, -m)); });
  }
  if (m == 0.0 && (a == 0.0 || b == 0.0))
  {
    return m; // an exact zero (m would be NaN for 0 * inf) with IEEE's and MPFR's sign
  }
  return this->Outside(Op::Mul, a, b, m);
}

template <Kernel KK>
PDVR_ALWAYS_INLINE double FastFormat::Div(double a, double b)
{
  PDVR_KERNEL;
  if (k == Kernel::NativeFloat)
  {
    return static_cast<double>(static_cast<float>(a) / static_cast<float>(b));
  }
  const double q = a / b;
  if (k == Kernel::NativeDouble)
  {
    return fast_detail::Moderate(q) && fast_detail::Moderate(a) && fast_detail::Moderate(b)
      ? q
      : this->Outside(Op::Div, a, b, q);
  }
  const std::uint64_t bits = fast_detail::Bits(q);
  if (this->InFastRange(bits))
  {
    if (k == Kernel::RoundedDouble)
    {
      return this->RoundBits(bits, 0);
    }
    // a - q*b is exact in one fma when nothing underflows; the quotient's
    // error has its sign times b's.
    if (fast_detail::Moderate(a) && fast_detail::Moderate(b))
    {
      return this->template RoundBitsLazy<KK>(
        bits, [&] { return fast_detail::Sign(std::fma(-q, b, a)) * fast_detail::Sign(b); });
    }
  }
  return this->Outside(Op::Div, a, b, q);
}

template <Kernel KK>
PDVR_ALWAYS_INLINE double FastFormat::Sqrt(double a)
{
  PDVR_KERNEL;
  if (k == Kernel::NativeFloat)
  {
    return static_cast<double>(std::sqrt(static_cast<float>(a)));
  }
  if (fast_detail::Moderate(a) && a > 0.0)
  {
    const double r = std::sqrt(a);
    if (k == Kernel::NativeDouble)
    {
      return r;
    }
    const std::uint64_t bits = fast_detail::Bits(r);
    if (this->InFastRange(bits))
    {
      return this->template RoundBitsLazy<KK>(bits, [&] { return fast_detail::Sign(std::fma(-r, r, a)); });
    }
  }
  return this->Outside(Op::Sqrt, a, 0.0, 0.0);
}

template <Kernel KK>
PDVR_ALWAYS_INLINE double FastFormat::SubInt(double a, long i)
{
  PDVR_KERNEL;
  const double c = static_cast<double>(i); // exact: |i| is far below 2^53 here
  const double s = a - c;
  if (k == Kernel::NativeDouble)
  {
    if (fast_detail::Moderate(s))
    {
      return s;
    }
  }
  else
  {
    const std::uint64_t bits = fast_detail::Bits(s);
    if (this->InFastRange(bits))
    {
      // The integer need not be a p-bit number, so always take the exact error.
      return this->template RoundBitsLazy<Kernel::ErrorFreeDouble>(
        bits, [&] { return fast_detail::SumErrorSign(a, -c, s); });
    }
  }
  if (s == 0.0)
  {
    return s;
  }
  return this->OutsideSubInt(a, i);
}

template <Kernel KK>
PDVR_ALWAYS_INLINE double FastFormat::Pow(double x, double e)
{
  // Cases that need no work: x^1 = x (x is a format number), 1^e = 1, and
  // +-0^e = +0 for e > 0 that is not an odd integer (opacity exponents are
  // positive; odd integers other than 1 go to the general path).
  // The exponent is fixed for a render, so these tests predict well; tests on
  // x would not (at low p, 1 - a is often exactly 1).
  if (e == 1.0)
  {
    return x;
  }
  if (e == 0.5)
  {
    // sqrt is the power for x > 0 (sqrt(1) = 1 needs no test); pow's own
    // rules for +-0 (+0), negative x (NaN) and -inf (+inf) differ from sqrt's.
    if (x > 0.0)
    {
      return this->Sqrt<KK>(x);
    }
    return x == 0.0 ? 0.0 : this->PowUncached(x, e);
  }
  if (x == 1.0)
  {
    return 1.0;
  }
  if (x == 0.0 && e > 0.0 && std::isfinite(e) && (std::fmod(e, 2.0) != 1.0))
  {
    return 0.0;
  }
  // Opacity correction evaluates one exponent on values that repeat often at
  // low p: a small direct-mapped memo keyed by the exact bits.
  const std::uint64_t xb = fast_detail::Bits(x), eb = fast_detail::Bits(e);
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

#undef PDVR_KERNEL

} // namespace pdvr
