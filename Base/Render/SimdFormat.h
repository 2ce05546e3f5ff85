// Private to the vector integrator: only RayIntegratorSimd*.cxx include this
// (through SimdIntegrator.h). SimdFormat: one stage's number format on a lane
// type of SimdLanes.h, the rounding of FastFormat (FastArithmetic.h) on every
// lane at once, with each lane the scalar kernel would round differently
// redone by that kernel (docs/numerics.md 5.5).
#pragma once

#include "FastArithmetic.h"
#include "NumberFormat.h"
#include "SimdLanes.h"
#include "SimdPow.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#if PDVR_HAVE_AVX2_INTEGRATOR
namespace pdvr
{
namespace
{
// How a stage's lanes round. With lane precision q (53 for doubles, 24 for
// floats), each operation is done in the lanes' arithmetic and its result then
// rounded to p: innocuous double rounding (RN_p(RN_q(x)) = RN_p(x) for
// operands with p bits and q >= 2p + 2, Figueroa 1995) gives the scalar
// kernel's value wherever the lane result lies in the fast range.
enum class LaneRounding
{
  Rounded,   // RN_p of the lane result (doubles: p <= 25; floats: p <= 11)
  ErrorFree, // doubles, 26 <= p <= 52: the same except at p-bit midpoints
  Identity,  // floats, p = 24 over a wider exponent range: the float result itself
  Native,    // floats, exactly binary32: every float result, unchecked
  Double     // doubles, p = 53 (the native-double kernel): results in its guard range
};

// The smallest T at or above x: for a T value v, v < x exactly when v < it.
template <class T>
T LimitIn(double x)
{
  if constexpr (std::is_same<T, float>::value)
  {
    float f = static_cast<float>(x);
    if (static_cast<double>(f) < x)
    {
      f = std::nextafter(f, std::numeric_limits<float>::infinity());
    }
    return f;
  }
  return x;
}

// Whether a T holds x exactly (NaN: no).
template <class T>
bool Holds(double x)
{
  return static_cast<double>(static_cast<T>(x)) == x;
}

// One stage's format on V's lanes: the rounding of FastFormat::RoundBits with
// t = 0, on every lane at once. A lane is kept only where the scalar kernel
// would give the same value: its result inside the fast range (for floats also
// inside [2^-100, 2^100], so that the float operation neither underflowed nor
// overflowed) and, for the error-free kernel, not on a p-bit midpoint (there
// the scalar kernel needs the exact error's sign). Every other live lane is
// redone by the scalar kernel, which also counts its own fallbacks to MPFR. A
// result the lanes cannot hold (float lanes: not a float, or NaN) sets
// Escaped; the caller then redoes the rays another way. The constants live in
// the object so that the instructions read them from memory.
template <class V, LaneRounding Mode>
class SimdFormat
{
  using R = typename V::R;
  using I = typename V::I;
  using T = typename V::T;
  using Bits = typename V::Bits;
  static constexpr int W = V::W;
  static constexpr bool Checked = Mode != LaneRounding::Native;
  static constexpr bool Rounds = Mode == LaneRounding::Rounded || Mode == LaneRounding::ErrorFree;
  static_assert(Mode != LaneRounding::Double || V::Precision == 53, "native-double lanes are doubles");

public:
  explicit SimdFormat(const NumberFormat& f)
    : Scalar(f)
    , PowLanes(Scalar, V::Precision == 24)
  {
    const FastFormat::RoundingBits b = this->Scalar.RoundingConstants();
    const int bits = 8 * static_cast<int>(sizeof(Bits));
    const Bits sign = static_cast<Bits>(Bits(1) << (bits - 1));
    Bits lo = static_cast<Bits>(b.LoBits), hi = static_cast<Bits>(b.HiBits);
    int shift = b.Shift;
    if constexpr (Mode == LaneRounding::Double)
    {
      // The native-double kernel's range: fast_detail::Moderate.
      lo = 63ull << 52;
      hi = 1984ull << 52;
    }
    if constexpr (V::Precision == 24)
    {
      // The fast range in floats: [max(lo, 2^-100), min(hi, 2^100)), each
      // end the smallest float at or above it.
      const double dlo = std::max(fast_detail::FromBits(b.LoBits), 0x1p-100);
      const double dhi = std::min(fast_detail::FromBits(b.HiBits), 0x1p100);
      lo = FloatBits(LimitIn<float>(dlo));
      hi = std::max(lo, FloatBits(LimitIn<float>(dhi)));
      shift = 24 - f.Precision;
    }
    const Bits one = static_cast<Bits>(Bits(1) << shift);
    const Bits mask = one - 1, half = one >> 1;
    const Bits v[] = { static_cast<Bits>(sign - 1), static_cast<Bits>(sign - lo),
      static_cast<Bits>((hi - lo) ^ sign), mask, half, static_cast<Bits>(half - (half != 0)),
      static_cast<Bits>(~mask), 1 };
    Bits* dest[] = { this->AbsMask, this->RangeShift, this->RangeEnd, this->Mask, this->Half,
      this->HalfMinusOne, this->Keep, this->One };
    for (int j = 0; j < 8; ++j)
    {
      for (int i = 0; i < W; ++i)
      {
        dest[j][i] = v[j];
      }
    }
    for (int i = 0; i < W; ++i)
    {
      this->Shift[i] = static_cast<Bits>(shift); // per lane: one operand from memory
    }
  }

  FastFormat Scalar;
  SimdPow PowLanes;
  bool Escaped = false;
  // Lanes that asked Pow for a power, and those handed to the scalar kernel.
  long long PowAsked = 0, PowDeclined = 0;

  PDVR_AVX2_INLINE R Set(R x, I live)
  {
    if constexpr (!Checked)
    {
      return x; // a float is a binary32 number
    }
    // A conversion takes t = 0 at a midpoint too (the value is exact).
    const I m = this->Mag(x);
    const I ok = _mm256_or_si256(this->InFast(m), Zero(m));
    return this->Patch(this->Round(x), ok, live, x, x, [this](double a, double) { return this->Scalar.Set(a); });
  }

  PDVR_AVX2_INLINE R Add(R a, R b, I live)
  {
    const R s = V::Add(a, b);
    const I m = this->Mag(s);
    const I in = this->InFast(m);
    return this->template Result<ErrorOf::Sum>(s, in, _mm256_or_si256(in, Zero(m)), live, a, b, a, b,
      [this](double x, double y) { return this->Scalar.Add(x, y); });
  }

  PDVR_AVX2_INLINE R Sub(R a, R b, I live)
  {
    const R s = V::Sub(a, b);
    const I m = this->Mag(s);
    const I in = this->InFast(m);
    return this->template Result<ErrorOf::Sum>(s, in, _mm256_or_si256(in, Zero(m)), live, a,
      V::Xor(b, V::Splat(-0.0f)), a, b, [this](double x, double y) { return this->Scalar.Sub(x, y); });
  }

  PDVR_AVX2_INLINE R Mul(R a, R b, I live)
  {
    const R m = V::Mul(a, b);
    if constexpr (!Checked)
    {
      return m;
    }
    const I mm = this->Mag(m);
    const I in = this->InFast(mm);
    // An exact zero (a or b zero) is the scalar kernel's result as is; a
    // zero from underflow is not.
    const R zero = V::Zero();
    const I exactZero =
      _mm256_and_si256(Zero(mm), V::AsI(V::Or(V::template Cmp<_CMP_EQ_OQ>(a, zero), V::template Cmp<_CMP_EQ_OQ>(b, zero))));
    return this->template Result<ErrorOf::Product>(m, in, _mm256_or_si256(in, exactZero), live, a, b, a, b,
      [this](double x, double y) { return this->Scalar.Mul(x, y); });
  }

  PDVR_AVX2_INLINE R Div(R a, R b, I live)
  {
    const R q = V::Div(a, b);
    if constexpr (!Checked)
    {
      return q;
    }
    I ok = this->InFast(this->Mag(q));
    if constexpr (Mode == LaneRounding::ErrorFree || Mode == LaneRounding::Double)
    {
      ok = _mm256_and_si256(ok, _mm256_and_si256(Moderate(a), Moderate(b)));
    }
    return this->template Result<ErrorOf::Quotient>(q, ok, ok, live, a, b, a, b,
      [this](double x, double y) { return this->Scalar.Div(x, y); });
  }

  PDVR_AVX2_INLINE R Sqrt(R a, I live)
  {
    const R r = V::Sqrt(a);
    if constexpr (!Checked)
    {
      return r;
    }
    // Float lanes hold only moderate numbers (every float is one).
    I ok = _mm256_and_si256(V::AsI(V::template Cmp<_CMP_GT_OQ>(a, V::Zero())), this->InFast(this->Mag(r)));
    if constexpr (V::Precision == 53)
    {
      ok = _mm256_and_si256(ok, Moderate(a));
    }
    return this->template Result<ErrorOf::Root>(r, ok, ok, live, a, a, a, a,
      [this](double x, double) { return this->Scalar.Sqrt(x); });
  }

  // a - c for an integer c (a cell index): the scalar kernel always takes the
  // exact error's sign there, since c need not be a p-bit number; lanes that
  // do not round (p equal to the lane precision) have no midpoints.
  PDVR_AVX2_INLINE R SubInt(R a, R c, I live)
  {
    const R s = V::Sub(a, c);
    const I m = this->Mag(s);
    I in = this->InFast(m);
    if constexpr (Rounds)
    {
      in = _mm256_andnot_si256(this->Midpoint(s), in);
    }
    return this->Patch(this->Round(s), _mm256_or_si256(in, Zero(m)), live, a, c,
      [this](double x, double y) { return this->Scalar.SubInt(x, static_cast<long>(y)); });
  }

  // FastFormat::Pow for one exponent on every lane.
  PDVR_AVX2_INLINE R Pow(R x, double e, I live)
  {
    if (e == 1.0)
    {
      return x;
    }
    if (e == 0.5)
    {
      // sqrt for x > 0, +0 for +-0, the scalar rules for the rest.
      const R zero = V::Zero();
      const I positive = V::AsI(V::template Cmp<_CMP_GT_OQ>(x, zero));
      const R zeros = V::template Cmp<_CMP_EQ_OQ>(x, zero);
      R r = V::Blend(this->Sqrt(x, _mm256_and_si256(live, positive)), zero, zeros);
      const int rest = V::LaneBits(_mm256_andnot_si256(_mm256_or_si256(positive, V::AsI(zeros)), live));
      if (rest != 0)
      {
        r = this->PatchLanes(r, rest, x, x, [this, e](double a, double) { return this->Scalar.Pow(a, e); });
      }
      return r;
    }
    const int lanes = V::LaneBits(live);
    this->PowAsked += __builtin_popcount(static_cast<unsigned>(lanes));
    if (!this->PowLanes.Answers(e))
    {
      this->PowDeclined += __builtin_popcount(static_cast<unsigned>(lanes));
      return this->PatchLanes(x, lanes, x, x, [this, e](double a, double) { return this->Scalar.Pow(a, e); });
    }
    // +0^e is one number for the render (the scalar rules); other lanes the
    // vector pow answers are RN_p(x^e) already.
    int ok = 0;
    R r = this->VectorPow(x, e, ok);
    const int zeros = V::LaneBits(V::ICmpEq(V::AsI(x), _mm256_setzero_si256())) & lanes & ~ok;
    if (zeros != 0)
    {
      r = V::Blend(r, V::Splat(static_cast<T>(this->ZeroPow(e))), V::AsR(V::LaneMask(zeros)));
      ok |= zeros;
    }
    const int rest = lanes & ~ok;
    this->PowDeclined += __builtin_popcount(static_cast<unsigned>(rest));
    return rest == 0 ? r : this->PatchLanes(r, rest, x, x, [this, e](double a, double) { return this->Scalar.Pow(a, e); });
  }

  // SimdPow on these lanes (floats through two halves of doubles): ok gets
  // the lanes it answered, the rest of the result is undefined.
  PDVR_AVX2_INLINE R VectorPow(R x, double e, int& ok) const
  {
    if constexpr (V::Precision == 24)
    {
      int okLow = 0, okHigh = 0;
      const __m256d low = this->PowLanes.Round(_mm256_cvtps_pd(_mm256_castps256_ps128(x)), e, okLow);
      const __m256d high = this->PowLanes.Round(_mm256_cvtps_pd(_mm256_extractf128_ps(x, 1)), e, okHigh);
      ok = okLow | (okHigh << 4);
      return _mm256_set_m128(_mm256_cvtpd_ps(high), _mm256_cvtpd_ps(low));
    }
    else
    {
      return this->PowLanes.Round(x, e, ok);
    }
  }

  // The same on NG registers.
  template <int NG>
  PDVR_AVX2_INLINE Pack<V, NG> Set(const Pack<V, NG>& x, const Masks<V, NG>& live)
  {
    Pack<V, NG> r;
    PDVR_EACH r[j] = this->Set(x[j], live[j]);
    return r;
  }
#define PDVR_BINARY_PACK(Op)                                                                        \
  template <int NG>                                                                                 \
  PDVR_AVX2_INLINE Pack<V, NG> Op(const Pack<V, NG>& a, const Pack<V, NG>& b, const Masks<V, NG>& live) \
  {                                                                                                 \
    Pack<V, NG> r;                                                                                  \
    PDVR_EACH r[j] = this->Op(a[j], b[j], live[j]);                                                 \
    return r;                                                                                       \
  }
  PDVR_BINARY_PACK(Add)
  PDVR_BINARY_PACK(Sub)
  PDVR_BINARY_PACK(Mul)
  PDVR_BINARY_PACK(Div)
#undef PDVR_BINARY_PACK
  template <int NG>
  PDVR_AVX2_INLINE Pack<V, NG> Pow(const Pack<V, NG>& x, double e, const Masks<V, NG>& live)
  {
    Pack<V, NG> r;
    PDVR_EACH r[j] = this->Pow(x[j], e, live[j]);
    return r;
  }

private:
  // The scalar kernel's +0^e, computed once per exponent.
  double ZeroPow(double e)
  {
    if (!(this->ZeroPowExponent == e))
    {
      this->ZeroPowExponent = e;
      this->ZeroPowValue = this->Scalar.Pow(0.0, e);
    }
    return this->ZeroPowValue;
  }
  double ZeroPowExponent = std::numeric_limits<double>::quiet_NaN(), ZeroPowValue = 0.0;

  alignas(32) Bits AbsMask[W], RangeShift[W], RangeEnd[W], Mask[W], Half[W], HalfMinusOne[W], Keep[W], One[W];
  alignas(32) Bits Shift[W];

  static Bits FloatBits(float f)
  {
    std::uint32_t b;
    std::memcpy(&b, &f, sizeof b);
    return static_cast<Bits>(b);
  }

  PDVR_AVX2_INLINE I Mag(R x) const { return _mm256_and_si256(V::AsI(x), V::ILoad(this->AbsMask)); }

  static PDVR_AVX2_INLINE I Zero(I magnitude) { return V::ICmpEq(magnitude, _mm256_setzero_si256()); }

  // fast_detail::Moderate, for double lanes: |x| in [2^-960, 2^961).
  static PDVR_AVX2_INLINE I Moderate(R x)
  {
    const I m = _mm256_and_si256(V::AsI(x), V::ISplat(static_cast<Bits>(~(Bits(1) << (8 * sizeof(Bits) - 1)))));
    return _mm256_and_si256(V::ICmpGt(m, V::ISplat(static_cast<Bits>((63ull << 52) - 1))),
      V::ICmpGt(V::ISplat(static_cast<Bits>(1984ull << 52)), m));
  }

  // [Lo, Hi) as one signed comparison: |x| + (2^(n-1) - Lo) < (Hi - Lo) - 2^(n-1).
  PDVR_AVX2_INLINE I InFast(I magnitude) const
  {
    return V::ICmpGt(V::ILoad(this->RangeEnd), V::IAdd(magnitude, V::ILoad(this->RangeShift)));
  }

  PDVR_AVX2_INLINE I Midpoint(R x) const
  {
    return V::ICmpEq(_mm256_and_si256(V::AsI(x), V::ILoad(this->Mask)), V::ILoad(this->Half));
  }

  enum class ErrorOf
  {
    Sum,      // a + b (Sub passes -b)
    Product,  // a * b
    Quotient, // a / b
    Root      // sqrt(a)
  };

  // The operation's result r (binary64 or float), rounded: the live lanes
  // outside ok are redone by the scalar kernel. For the error-free kernel a
  // lane on a p-bit midpoint whose exact value is not r (x = ea op eb) takes
  // the exact error's sign as the sticky bit, computed as the scalar kernel
  // computes it (TwoSum, or one fma). At a midpoint that is exact (a true
  // tie, frequent for sums of nearby numbers) t = 0 and Round is already
  // right; the rest are rare, and share one branch with the range test.
  template <ErrorOf E, class F>
  PDVR_AVX2_INLINE R Result(R r, I in, I ok, I live, R ea, R eb, R a, R b, F&& scalar)
  {
    if constexpr (Mode != LaneRounding::ErrorFree)
    {
      return this->Patch(this->Round(r), ok, live, a, b, scalar);
    }
    else
    {
      R err;
      I inexact;
      if constexpr (E == ErrorOf::Sum)
      {
        // Exact iff r - a == b and r - b == a: the subtraction from the
        // larger operand is exact (Sterbenz) and shows any error.
        inexact = V::AsI(V::Or(V::template Cmp<_CMP_NEQ_UQ>(V::Sub(r, ea), eb), V::template Cmp<_CMP_NEQ_UQ>(V::Sub(r, eb), ea)));
      }
      else
      {
        if constexpr (E == ErrorOf::Product)
        {
          err = V::MulError(ea, eb, r);
        }
        else if constexpr (E == ErrorOf::Quotient)
        {
          err = V::Xor(V::DivError(r, eb, ea), V::And(eb, V::Splat(-0.0f)));
        }
        else
        {
          err = V::SqrtError(r, ea);
        }
        inexact = V::AsI(V::template Cmp<_CMP_NEQ_UQ>(err, V::Zero()));
      }
      const I mid = _mm256_and_si256(_mm256_and_si256(this->Midpoint(r), inexact), _mm256_and_si256(in, live));
      const I special = _mm256_or_si256(mid, _mm256_andnot_si256(ok, live));
      if (_mm256_testz_si256(special, special))
      {
        return this->Round(r);
      }
      R rounded;
      if (_mm256_testz_si256(mid, mid))
      {
        rounded = this->Round(r);
      }
      else
      {
        if constexpr (E == ErrorOf::Sum)
        {
          const R bb = V::Sub(r, ea);
          err = V::Add(V::Sub(ea, V::Sub(r, bb)), V::Sub(eb, bb));
        }
        rounded = this->RoundSigned(r, err, mid);
      }
      return this->Patch(rounded, ok, live, a, b, scalar);
    }
  }

  // RoundBits(bits, t) with t the sign of err on the lanes in mid, else 0.
  PDVR_AVX2_INLINE R RoundSigned(R r, R err, I mid) const
  {
    const I b = V::AsI(r);
    const I one = V::ILoad(this->One);
    const I lsb = this->KeptLsb(b);
    const R tpos = V::template Cmp<_CMP_GT_OQ>(err, V::Zero());
    const R tneg = V::template Cmp<_CMP_LT_OQ>(err, V::Zero());
    // Up in magnitude: t > 0 for a positive r, t < 0 for a negative one.
    const R up = V::Blend(tpos, tneg, V::AsR(V::ICmpGt(_mm256_setzero_si256(), b)));
    const I decided = _mm256_and_si256(mid, V::AsI(V::Or(tpos, tneg)));
    return this->Truncate(b, _mm256_blendv_epi8(lsb, _mm256_and_si256(V::AsI(up), one), decided));
  }

  // The kept lsb (0 or 1) of each lane's bits.
  PDVR_AVX2_INLINE I KeptLsb(I b) const
  {
    return _mm256_and_si256(V::ISrl(b, V::ILoad(this->Shift)), V::ILoad(this->One));
  }

  // RoundBits' last step: add half - 1 + d (d 0 or 1), clear the dropped bits.
  PDVR_AVX2_INLINE R Truncate(I b, I d) const
  {
    return V::AsR(_mm256_and_si256(V::IAdd(V::IAdd(b, V::ILoad(this->HalfMinusOne)), d), V::ILoad(this->Keep)));
  }

  // RoundBits(bits, 0): add half - 1 + lsb, truncate.
  PDVR_AVX2_INLINE R Round(R r) const
  {
    if constexpr (!Rounds)
    {
      return r;
    }
    const I b = V::AsI(r);
    return this->Truncate(b, this->KeptLsb(b));
  }

  template <class F>
  PDVR_AVX2_INLINE R Patch(R r, I ok, I live, R a, R b, F&& scalar)
  {
    // testc: every live lane ok.
    if constexpr (!Checked)
    {
      return r;
    }
    if (_mm256_testc_si256(ok, live))
    {
      return r;
    }
    return this->PatchLanes(r, V::LaneBits(_mm256_andnot_si256(ok, live)), a, b, scalar);
  }

  template <class F>
  PDVR_AVX2 R PatchLanes(R r, int lanes, R a, R b, F&& scalar)
  {
    LaneValues<V> out(r);
    const LaneValues<V> la(a), lb(b);
    for (int i = 0; i < W; ++i)
    {
      if (lanes & (1 << i))
      {
        const double x = scalar(static_cast<double>(la.X[i]), static_cast<double>(lb.X[i]));
        if constexpr (V::Precision == 24)
        {
          this->Escaped = this->Escaped || !Holds<T>(x);
        }
        out.X[i] = static_cast<T>(x);
      }
    }
    return V::Load(out.X);
  }
};
} // namespace
} // namespace pdvr
#endif
