// Private to the vector integrator: only RayIntegratorSimd*.cxx include this
// (through SimdFormat.h). x^e on four double lanes, correctly rounded to a
// p-bit format (p <= 40) by Ziv's test: an approximation y with a proven
// relative error bound b; where y(1 - 2b) and y(1 + 2b) round to the same
// p-bit number, so does the exact power (rounding is monotonic), and that
// number is mpfr_pow's. Lanes that fail the test (a p-bit midpoint within the
// bound, or anything outside the covered range) are left to the scalar
// kernel. The opacity correction 1 - (1 - a)^(d/d_r) calls this once per
// sample; glibc's pow per lane was most of a p = 24 frame. docs/numerics.md
// 5.6 has the error analysis the bound rests on; TestSimdPow checks it.
#pragma once

#include "FastArithmetic.h"
#include "RayIntegratorSimd.h"
#include "SimdLanes.h"

#include <cmath>
#include <cstdint>

#if PDVR_HAVE_AVX2_INTEGRATOR
namespace pdvr
{
namespace
{
// y ~ x^e with |y - x^e| <= bound * x^e on the lanes in valid (x > 0 normal
// in [2^-1000, 2^1000], |e ln x| <= 700). e must be finite, nonzero and at
// most 2^20 in magnitude (the caller checks once per call).
//   ln x = k ln2 + ln m, m in [sqrt(1/2), sqrt(2)),
//   ln m = 2 atanh(f), f = (m - 1)/(m + 1) carried as q + f_lo,
//   u = e ln x carried as u_hi + u_lo, x^e = 2^n exp(r), r = u - n ln2.
struct PowApproximation
{
  __m256d Value, Bound, Valid;
};

// a + b = s + err exactly (Knuth's TwoSum, any order of magnitudes).
PDVR_AVX2_INLINE __m256d TwoSum(__m256d a, __m256d b, __m256d& err)
{
  const __m256d s = _mm256_add_pd(a, b);
  const __m256d bv = _mm256_sub_pd(s, a);
  err = _mm256_add_pd(_mm256_sub_pd(a, _mm256_sub_pd(s, bv)), _mm256_sub_pd(b, bv));
  return s;
}

PDVR_AVX2_INLINE PowApproximation ApproximatePow(__m256d x, double exponent)
{
  const __m256d one = _mm256_set1_pd(1.0);
  const __m256d e = _mm256_set1_pd(exponent);
  const __m256i xb = _mm256_castpd_si256(x);
  // Covered: 2^-1000 <= x < 2^1000 (positive, normal, far from the ends).
  const __m256i lowest = _mm256_set1_epi64x(static_cast<long long>(23ull << 52) - 1); // below 2^-1000
  const __m256i highest = _mm256_set1_epi64x(static_cast<long long>(2023ull << 52));  // 2^1000
  __m256d valid = _mm256_castsi256_pd(_mm256_and_si256(
    _mm256_cmpgt_epi64(xb, lowest), _mm256_cmpgt_epi64(highest, xb)));

  // x = 2^k m, exactly: m from the significand, k from the exponent field.
  const __m256i significand = _mm256_set1_epi64x(0x000FFFFFFFFFFFFFll);
  __m256d m = _mm256_castsi256_pd(
    _mm256_or_si256(_mm256_and_si256(xb, significand), _mm256_set1_epi64x(0x3FF0000000000000ll)));
  const __m256d big = _mm256_cmp_pd(m, _mm256_set1_pd(0x1.6a09e667f3bcdp0), _CMP_GT_OQ);
  m = _mm256_blendv_pd(m, _mm256_mul_pd(m, _mm256_set1_pd(0.5)), big);
  const __m256d magic = _mm256_set1_pd(0x1p52);
  const __m256d field = _mm256_sub_pd(
    _mm256_castsi256_pd(_mm256_or_si256(_mm256_srli_epi64(xb, 52), _mm256_castpd_si256(magic))), magic);
  const __m256d k =
    _mm256_add_pd(_mm256_sub_pd(field, _mm256_set1_pd(1023.0)), _mm256_and_pd(big, one));

  // f = (m - 1)/(m + 1) = q + f_lo: m - 1 is exact (Sterbenz), s + s_err =
  // m + 1 exactly (Fast2Sum, 1 >= m/2), and fma gives the exact residual of
  // the division.
  const __m256d num = _mm256_sub_pd(m, one);
  const __m256d s = _mm256_add_pd(m, one);
  const __m256d sErr = _mm256_add_pd(_mm256_sub_pd(one, s), m);
  const __m256d q = _mm256_div_pd(num, s);
  const __m256d residual = _mm256_fnmadd_pd(q, s, num);
  const __m256d fLo = _mm256_div_pd(_mm256_fnmadd_pd(q, sErr, residual), s);
  // atanh(f) = f + f^3/3 + ... + f^21/21 + O(f^23): |f| <= 0.1716, so the
  // rest is below 2^-60 |f|.
  const __m256d w = _mm256_mul_pd(q, q);
  __m256d series = _mm256_set1_pd(1.0 / 21.0);
  for (int j = 19; j >= 3; j -= 2)
  {
    series = _mm256_fmadd_pd(series, w, _mm256_set1_pd(1.0 / j));
  }
  // ln m = H + L: H = 2q exactly, L = 2 (f_lo (1 + w) + q w series).
  const __m256d h = _mm256_add_pd(q, q);
  const __m256d l = _mm256_mul_pd(_mm256_set1_pd(2.0),
    _mm256_fmadd_pd(_mm256_mul_pd(q, w), series, _mm256_fmadd_pd(fLo, w, fLo)));

  // ln x = S_hi + S_lo with |S_lo| <= 2^-52 |S_hi|: k ln2_hi is exact
  // (ln2_hi has 32 bits, |k| < 2^11); two TwoSums add H, then L (about 1% of
  // H, so not yet a low part), keeping both errors.
  const __m256d ln2Hi = _mm256_set1_pd(0x1.62e42feep-1);
  const __m256d ln2Lo = _mm256_set1_pd(0x1.a39ef35793c76p-33);
  const __m256d a = _mm256_mul_pd(k, ln2Hi);
  __m256d err1, err2;
  const __m256d s1 = TwoSum(a, h, err1);
  const __m256d sHi = TwoSum(s1, l, err2);
  const __m256d sLo = _mm256_fmadd_pd(k, ln2Lo, _mm256_add_pd(err1, err2));
  // u = e ln x = u_hi + u_lo (the product's error exactly, by fma).
  const __m256d uHi = _mm256_mul_pd(e, sHi);
  const __m256d uLo = _mm256_fmadd_pd(e, sLo, _mm256_fmsub_pd(e, sHi, uHi));
  const __m256d absMask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7FFFFFFFFFFFFFFFll));
  const __m256d uAbs = _mm256_and_pd(uHi, absMask);
  valid = _mm256_and_pd(valid, _mm256_cmp_pd(uAbs, _mm256_set1_pd(700.0), _CMP_LE_OQ));

  // exp(u) = 2^n exp(r): r_hi = u_hi - n ln2_hi is exact (Cody and Waite;
  // n ln2_hi is exact for |n| < 2^21), |r| <= ln2/2 + 2^-40.
  const __m256d n = _mm256_round_pd(
    _mm256_mul_pd(uHi, _mm256_set1_pd(0x1.71547652b82fep0)), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  const __m256d rHi = _mm256_fnmadd_pd(n, ln2Hi, uHi);
  const __m256d r = _mm256_add_pd(rHi, _mm256_fnmadd_pd(n, ln2Lo, uLo));
  // exp(r) to degree 13: the rest is below 2^-57 exp(r).
  // Coefficients 1/j!, j = 13 down to 0 (the factorials are exact doubles).
  double factorial = 6227020800.0; // 13!
  __m256d p = _mm256_set1_pd(1.0 / factorial);
  for (int j = 13; j >= 1; --j)
  {
    factorial /= j;
    p = _mm256_fmadd_pd(p, r, _mm256_set1_pd(1.0 / factorial));
  }
  // 2^n for |n| <= 1010 from its exponent field (n + 1023 held exactly in
  // the low bits of n + 1023 + 2^52).
  const __m256i biased = _mm256_sub_epi64(
    _mm256_castpd_si256(_mm256_add_pd(n, _mm256_set1_pd(0x1p52 + 1023.0))), _mm256_castpd_si256(magic));
  const __m256d scale = _mm256_castsi256_pd(_mm256_slli_epi64(biased, 52));

  PowApproximation out;
  out.Value = _mm256_mul_pd(p, scale);
  // The analysis (docs/numerics.md 5.6) gives 2^-51.3 + 2^-56 |e ln m| +
  // 2^-100 |u|; the bound is about ten times that (TestSimdPow sees at most
  // a thirtieth of it).
  const __m256d eh = _mm256_and_pd(_mm256_mul_pd(e, h), absMask);
  out.Bound = _mm256_mul_pd(_mm256_set1_pd(0x1p-48), _mm256_add_pd(_mm256_add_pd(one, eh), uAbs));
  out.Valid = valid;
  return out;
}

// RN_p(x^e) for one format on double lanes, by Ziv's test on
// ApproximatePow. Lanes outside Ok are to be redone by the scalar kernel.
class SimdPow
{
public:
  // floatLanes: results must also be floats (a result in [2^-100, 2^100]).
  SimdPow(const FastFormat& f, bool floatLanes)
  {
    const FastFormat::RoundingBits b = f.RoundingConstants();
    const std::uint64_t lo = floatLanes ? std::max<std::uint64_t>(b.LoBits, 923ull << 52) : b.LoBits;
    const std::uint64_t hi = floatLanes ? std::min<std::uint64_t>(b.HiBits, 1123ull << 52) : b.HiBits;
    this->Covers = f.Kind() != Kernel::NativeDouble && f.Kind() != Kernel::Mpfr && f.Format().Precision <= 40 &&
      VectorPowEnabled();
    for (int i = 0; i < 4; ++i)
    {
      this->HalfMinusOne[i] = b.HalfMinusOne;
      this->Keep[i] = b.KeepMask;
      this->LoMinusOne[i] = lo - 1;
      this->Hi[i] = hi;
    }
    this->Shift = b.Shift;
  }

  // Whether it answers for this exponent at all (else every lane is the
  // scalar kernel's).
  bool Answers(double e) const
  {
    return this->Covers && std::isfinite(e) && e != 0.0 && std::fabs(e) <= 0x1p20;
  }

  // The rounded powers; ok gets the lanes (bits 0-3) that are answered.
  PDVR_AVX2_INLINE __m256d Round(__m256d x, double e, int& ok) const
  {
    const PowApproximation y = ApproximatePow(x, e);
    const __m256d d = _mm256_mul_pd(_mm256_mul_pd(y.Value, y.Bound), _mm256_set1_pd(2.0));
    const __m256i lo = _mm256_castpd_si256(_mm256_sub_pd(y.Value, d));
    const __m256i hi = _mm256_castpd_si256(_mm256_add_pd(y.Value, d));
    const __m256i rl = this->RoundBits(lo), rh = this->RoundBits(hi);
    const __m256i inRange = _mm256_and_si256(_mm256_cmpgt_epi64(lo, Load(this->LoMinusOne)),
      _mm256_cmpgt_epi64(Load(this->Hi), hi));
    const __m256i same = _mm256_and_si256(_mm256_cmpeq_epi64(rl, rh), inRange);
    ok = _mm256_movemask_pd(_mm256_and_pd(_mm256_castsi256_pd(same), y.Valid));
    return _mm256_castsi256_pd(rl);
  }

private:
  static PDVR_AVX2_INLINE __m256i Load(const std::uint64_t* v)
  {
    return _mm256_load_si256(reinterpret_cast<const __m256i*>(v));
  }
  // RoundBits(bits, 0) of FastFormat: add half - 1 + lsb, clear the dropped bits.
  PDVR_AVX2_INLINE __m256i RoundBits(__m256i b) const
  {
    const __m128i count = _mm_cvtsi32_si128(this->Shift);
    const __m256i lsb = _mm256_and_si256(_mm256_srl_epi64(b, count), _mm256_set1_epi64x(1));
    return _mm256_and_si256(_mm256_add_epi64(_mm256_add_epi64(b, Load(this->HalfMinusOne)), lsb), Load(this->Keep));
  }

  alignas(32) std::uint64_t HalfMinusOne[4], Keep[4], LoMinusOne[4], Hi[4];
  int Shift = 0;
  bool Covers = false;
};
} // namespace
} // namespace pdvr
#endif
