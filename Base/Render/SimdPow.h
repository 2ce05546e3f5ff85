// Private to the vector integrator: only RayIntegratorSimd*.cxx include this
// (through SimdFormat.h). x^e on four double lanes, correctly rounded to a
// p-bit format (p <= 53) by Ziv's test: an approximation y with a proven
// relative error bound b; where every number within the bound of y rounds to
// the same p-bit number, so does the exact power, and that number is
// mpfr_pow's. Lanes that fail the test (a p-bit rounding boundary within the
// bound, or anything outside the covered range) are left to the scalar
// kernel. The opacity correction 1 - (1 - a)^(d/d_r) calls this once per
// sample; glibc's pow per lane was most of a p = 24 frame, and powl with
// MPFR behind it most of an fp64 one. Two approximations: binary64 with
// b ~ 2^-48 for p <= 40, and double-double with b ~ 2^-66 for 41 <= p <= 53
// (a binary64 y cannot decide a 53-bit rounding). docs/numerics.md 5.6 has
// the error analyses the bounds rest on; TestSimdPow checks them.
#pragma once

#include "FastArithmetic.h"
#include "RayIntegratorSimd.h"
#include "SimdLanes.h"

#include <cmath>
#include <cstdint>
#include <mpfr.h>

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

// The inputs both approximations cover: 2^-1000 <= x < 2^1000 (positive,
// normal, far from the ends), on the bits of x.
PDVR_AVX2_INLINE __m256d CoveredInputs(__m256i xb)
{
  const __m256i lowest = _mm256_set1_epi64x(static_cast<long long>(23ull << 52) - 1); // below 2^-1000
  const __m256i highest = _mm256_set1_epi64x(static_cast<long long>(2023ull << 52));  // 2^1000
  return _mm256_castsi256_pd(_mm256_and_si256(_mm256_cmpgt_epi64(xb, lowest), _mm256_cmpgt_epi64(highest, xb)));
}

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
  __m256d valid = CoveredInputs(xb);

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

// The double-double pow's constants, computed once with MPFR at 200 bits
// rather than typed in: for the log, the reciprocals r_i of the centres of
// [1 + i/128, 1 + (i+1)/128), each a multiple of 2^-8 (so that z = m r_i - 1
// is exact: m r_i is a multiple of 2^-60 within 2^-7.48 of 1), and -ln r_i
// as hi + lo; for the exp, 2^(j/64) as hi + lo; and ln 2 and ln 2 / 64 as
// hi + lo with short high parts (k Ln2Hi exact for |k| < 2^11, N StepHi for
// |N| < 2^17).
struct WidePowTables
{
  alignas(32) double Reciprocal[128];
  alignas(32) double MinusLogHi[128];
  alignas(32) double MinusLogLo[128];
  alignas(32) double Exp2Hi[64];
  alignas(32) double Exp2Lo[64];
  double Ln2Hi = 0, Ln2Lo = 0;   // Ln2Hi has 42 bits
  double StepHi = 0, StepLo = 0; // ln 2 / 64; StepHi has 36 bits
  double InverseStep = 0;        // RN(64 / ln 2), only to pick N

  static const WidePowTables& Get()
  {
    static const WidePowTables tables;
    return tables;
  }

private:
  WidePowTables()
  {
    // MPFR's exponent range is per thread, and may be a narrow format's here.
    const mpfr_exp_t emin = mpfr_get_emin(), emax = mpfr_get_emax();
    mpfr_set_emin(mpfr_get_emin_min());
    mpfr_set_emax(mpfr_get_emax_max());
    mpfr_t v, rest, high;
    mpfr_inits2(200, v, rest, static_cast<mpfr_ptr>(nullptr));
    mpfr_init2(high, 53);
    // v = hi + lo: hi is v rounded to `bits` bits, lo the rest rounded to 53.
    auto split = [&](int bits, double& hi, double& lo) {
      mpfr_set_prec(high, bits);
      mpfr_set(high, v, MPFR_RNDN);
      hi = mpfr_get_d(high, MPFR_RNDN);
      mpfr_sub_d(rest, v, hi, MPFR_RNDN);
      lo = mpfr_get_d(rest, MPFR_RNDN);
    };
    for (int i = 0; i < 128; ++i)
    {
      const double centre = 1.0 + (i + 0.5) / 128.0;
      this->Reciprocal[i] = std::nearbyint(256.0 / centre) / 256.0;
      mpfr_set_d(v, this->Reciprocal[i], MPFR_RNDN);
      mpfr_log(v, v, MPFR_RNDN);
      mpfr_neg(v, v, MPFR_RNDN);
      split(53, this->MinusLogHi[i], this->MinusLogLo[i]);
    }
    for (int j = 0; j < 64; ++j)
    {
      mpfr_set_ui(v, static_cast<unsigned long>(j), MPFR_RNDN);
      mpfr_div_ui(v, v, 64, MPFR_RNDN);
      mpfr_exp2(v, v, MPFR_RNDN);
      split(53, this->Exp2Hi[j], this->Exp2Lo[j]);
    }
    mpfr_const_log2(v, MPFR_RNDN);
    split(42, this->Ln2Hi, this->Ln2Lo);
    mpfr_div_ui(v, v, 64, MPFR_RNDN);
    split(36, this->StepHi, this->StepLo);
    mpfr_ui_div(v, 1, v, MPFR_RNDN);
    this->InverseStep = mpfr_get_d(v, MPFR_RNDN);
    mpfr_clears(v, rest, high, static_cast<mpfr_ptr>(nullptr));
    mpfr_set_emin(emin);
    mpfr_set_emax(emax);
  }
};

// x^e ~ Hi + Lo (|Lo| <= ulp(Hi)/2) with |Hi + Lo - x^e| <= Bound x^e on the
// lanes in Valid (x as ApproximatePow covers it, -655 <= e ln x <= 700).
// docs/numerics.md 5.6:
//   x = 2^k m, m in [1, 2); ln x = k ln2 - ln r_i + ln(1 + z), z = m r_i - 1;
//   u = e ln x as u_hi + u_lo; x^e = 2^M 2^(j/64) exp(r), u = (64M + j) ln2/64 + r.
struct WidePowApproximation
{
  __m256d Hi, Lo, Bound, Valid;
};

// a + b = s + err exactly when |a| >= |b| or a = 0 (Dekker's Fast2Sum).
PDVR_AVX2_INLINE __m256d FastTwoSum(__m256d a, __m256d b, __m256d& err)
{
  const __m256d s = _mm256_add_pd(a, b);
  err = _mm256_sub_pd(b, _mm256_sub_pd(s, a));
  return s;
}

PDVR_AVX2_INLINE WidePowApproximation ApproximatePowWide(__m256d x, double exponent, const WidePowTables& t)
{
  const __m256d one = _mm256_set1_pd(1.0);
  const __m256d half = _mm256_set1_pd(0.5);
  const __m256d e = _mm256_set1_pd(exponent);
  const __m256i xb = _mm256_castpd_si256(x);
  __m256d valid = CoveredInputs(xb);

  // x = 2^k m exactly, m in [1, 2); the top 7 bits of m's fraction pick i.
  const __m256i fraction = _mm256_set1_epi64x(0x000FFFFFFFFFFFFFll);
  const __m256d m = _mm256_castsi256_pd(
    _mm256_or_si256(_mm256_and_si256(xb, fraction), _mm256_set1_epi64x(0x3FF0000000000000ll)));
  const __m256d magic = _mm256_set1_pd(0x1p52);
  const __m256d k = _mm256_sub_pd(_mm256_sub_pd(
    _mm256_castsi256_pd(_mm256_or_si256(_mm256_srli_epi64(xb, 52), _mm256_castpd_si256(magic))), magic),
    _mm256_set1_pd(1023.0));
  const __m256i i = _mm256_and_si256(_mm256_srli_epi64(xb, 45), _mm256_set1_epi64x(127));
  const __m256d r = _mm256_i64gather_pd(t.Reciprocal, i, 8);
  const __m256d th = _mm256_i64gather_pd(t.MinusLogHi, i, 8);
  const __m256d tl = _mm256_i64gather_pd(t.MinusLogLo, i, 8);
  const __m256d z = _mm256_fmsub_pd(m, r, one); // exact

  // ln(1 + z) = z - z^2/2 + z^3 Q(z), Q = 1/3 - z/4 + ... + z^6/9: the rest
  // is below |z|^10/10 <= 2^-78; z^2 = z2 + z2e exactly.
  const __m256d z2 = _mm256_mul_pd(z, z);
  const __m256d z2e = _mm256_fmsub_pd(z, z, z2);
  __m256d q = _mm256_set1_pd(1.0 / 9.0);
  for (int j = 8; j >= 3; --j)
  {
    q = _mm256_fmadd_pd(q, z, _mm256_set1_pd((j % 2 == 1 ? 1.0 : -1.0) / j));
  }
  const __m256d cubic = _mm256_mul_pd(_mm256_mul_pd(z2, z), q);

  // ln x = S_hi + S_lo: the four leading terms by TwoSums (every error
  // kept), the small ones and the errors summed in binary64.
  const __m256d a = _mm256_mul_pd(k, _mm256_set1_pd(t.Ln2Hi)); // exact
  __m256d e1, e2, e3, sLo;
  const __m256d s1 = TwoSum(a, th, e1);
  const __m256d s2 = TwoSum(s1, z, e2);
  const __m256d s3 = TwoSum(s2, _mm256_mul_pd(z2, _mm256_set1_pd(-0.5)), e3);
  const __m256d lows = _mm256_add_pd(
    _mm256_add_pd(_mm256_fmadd_pd(k, _mm256_set1_pd(t.Ln2Lo), tl), _mm256_add_pd(_mm256_add_pd(e1, e2), e3)),
    _mm256_fmadd_pd(z2e, _mm256_set1_pd(-0.5), cubic));
  const __m256d sHi = TwoSum(s3, lows, sLo);

  // u = e ln x = u_hi + u_lo.
  const __m256d uHi = _mm256_mul_pd(e, sHi);
  const __m256d uLo = _mm256_fmadd_pd(e, sLo, _mm256_fmsub_pd(e, sHi, uHi));
  const __m256d absMask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7FFFFFFFFFFFFFFFll));
  const __m256d uAbs = _mm256_and_pd(uHi, absMask);
  // -655 <= u_hi <= 700: y >= 2^-945, so Lo (2^-53 below) is still normal.
  valid = _mm256_and_pd(valid, _mm256_and_pd(_mm256_cmp_pd(uHi, _mm256_set1_pd(700.0), _CMP_LE_OQ),
                                 _mm256_cmp_pd(uHi, _mm256_set1_pd(-655.0), _CMP_GE_OQ)));

  // N = RN_int(u_hi 64/ln2); r_hi = u_hi - N StepHi is exact (a multiple of
  // 2^-60 below 2^-7 in magnitude), r = r_hi + (u_lo - N StepLo), |r| <= 2^-7.5.
  const __m256d n = _mm256_round_pd(
    _mm256_mul_pd(uHi, _mm256_set1_pd(t.InverseStep)), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  const __m256d rHi0 = _mm256_fnmadd_pd(n, _mm256_set1_pd(t.StepHi), uHi);
  const __m256d rLo0 = _mm256_fnmadd_pd(n, _mm256_set1_pd(t.StepLo), uLo);
  __m256d rLo;
  const __m256d rHi = TwoSum(rHi0, rLo0, rLo);

  // exp(r) = 1 + r + r^2/2 + r^3 P(r), P = 1/6 + r/24 + ... + r^4/5040: the
  // rest is below 2^-75 exp(r). r^2/2 = (q_hi + q_lo)/2 + r_hi r_lo (+ r_lo^2/2,
  // below 2^-120).
  const __m256d qHi = _mm256_mul_pd(rHi, rHi);
  const __m256d qLo = _mm256_fmsub_pd(rHi, rHi, qHi);
  __m256d poly = _mm256_set1_pd(1.0 / 5040.0);
  for (const double c : { 1.0 / 720.0, 1.0 / 120.0, 1.0 / 24.0, 1.0 / 6.0 })
  {
    poly = _mm256_fmadd_pd(poly, rHi, _mm256_set1_pd(c));
  }
  const __m256d cube = _mm256_mul_pd(_mm256_mul_pd(qHi, rHi), poly);
  __m256d l1, l2, eLo;
  const __m256d h1 = FastTwoSum(one, rHi, l1);
  const __m256d h2 = FastTwoSum(h1, _mm256_mul_pd(qHi, half), l2);
  const __m256d expLows = _mm256_add_pd(_mm256_add_pd(_mm256_add_pd(l1, l2),
    _mm256_add_pd(rLo, _mm256_fmadd_pd(rHi, rLo, _mm256_mul_pd(qLo, half)))), cube);
  const __m256d eHi = FastTwoSum(h2, expLows, eLo);

  // N = 64M + j as a 64-bit integer (|N| < 2^17): j picks 2^(j/64), and
  // (N + 1023 * 64) >> 6 = M + 1023 is 2^M's exponent field (|M| <= 1010).
  const __m256d shifter = _mm256_set1_pd(0x1.8p52);
  const __m256i ni = _mm256_sub_epi64(
    _mm256_castpd_si256(_mm256_add_pd(n, shifter)), _mm256_castpd_si256(shifter));
  const __m256i j = _mm256_and_si256(ni, _mm256_set1_epi64x(63));
  const __m256d scale = _mm256_castsi256_pd(_mm256_slli_epi64(
    _mm256_srli_epi64(_mm256_add_epi64(ni, _mm256_set1_epi64x(1023 * 64)), 6), 52));
  const __m256d jh = _mm256_i64gather_pd(t.Exp2Hi, j, 8);
  const __m256d jl = _mm256_i64gather_pd(t.Exp2Lo, j, 8);
  // (jh + jl)(eHi + eLo), jl eLo (below 2^-105) left out.
  const __m256d pHi = _mm256_mul_pd(jh, eHi);
  const __m256d pLo = _mm256_add_pd(_mm256_fmsub_pd(jh, eHi, pHi), _mm256_fmadd_pd(jh, eLo, _mm256_mul_pd(jl, eHi)));
  __m256d yLo;
  const __m256d yHi = FastTwoSum(pHi, pLo, yLo);

  WidePowApproximation out;
  out.Hi = _mm256_mul_pd(yHi, scale);
  out.Lo = _mm256_mul_pd(yLo, scale);
  // The analysis (docs/numerics.md 5.6) gives 2^-74 (1 + |e|) + 2^-89 |u|;
  // the bound is sixty-four times that.
  out.Bound = _mm256_mul_pd(_mm256_set1_pd(0x1p-68),
    _mm256_add_pd(_mm256_add_pd(one, _mm256_and_pd(e, absMask)), _mm256_mul_pd(uAbs, _mm256_set1_pd(0x1p-15))));
  out.Valid = valid;
  return out;
}

// RN_p(x^e) for one format on double lanes, by Ziv's test on
// ApproximatePow (p <= 40) or ApproximatePowWide (41 <= p <= 53, fp64
// included). Lanes outside Ok are to be redone by the scalar kernel.
class SimdPow
{
public:
  // floatLanes: results must also be floats (a result in [2^-100, 2^100]).
  SimdPow(const FastFormat& f, bool floatLanes)
  {
    const FastFormat::RoundingBits b = f.RoundingConstants();
    const std::uint64_t lo = floatLanes ? std::max<std::uint64_t>(b.LoBits, 923ull << 52) : b.LoBits;
    const std::uint64_t hi = floatLanes ? std::min<std::uint64_t>(b.HiBits, 1123ull << 52) : b.HiBits;
    const int p = f.Format().Precision;
    this->Covers = f.Kind() != Kernel::Mpfr && p <= 53 && VectorPowEnabled();
    if (this->Covers && p > 40)
    {
      this->Tables = &WidePowTables::Get();
    }
    for (int i = 0; i < 4; ++i)
    {
      this->HalfMinusOne[i] = b.Shift == 0 ? 0 : (1ull << (b.Shift - 1)) - 1;
      this->Lsb[i] = b.Shift == 0 ? 0 : 1;
      this->Keep[i] = b.KeepMask;
      this->LoMinusOne[i] = lo - 1;
      this->Hi[i] = hi;
      this->Precision[i] = static_cast<std::uint64_t>(p);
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
    if (this->Tables)
    {
      return this->RoundWide(x, e, ok);
    }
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
  // y = Hi + Lo within b y of x^e. R = RN_p(Hi) is RN_p(x^e) when every
  // number within b of y is nearer to R than half the gap to R's
  // neighbours: |Hi - R + Lo| + 2b Hi < 2^(E(R) - p), a quarter of R's
  // p-bit ulp below a power of two (the gap below is half as wide there).
  // Hi - R is exact (Sterbenz); the factor 1 + 2^-50 covers the rounding of
  // the test's own three operations. Strict, so a tie always fails.
  PDVR_AVX2_INLINE __m256d RoundWide(__m256d x, double e, int& ok) const
  {
    const WidePowApproximation y = ApproximatePowWide(x, e, *this->Tables);
    const __m256i hb = _mm256_castpd_si256(y.Hi);
    const __m256i rb = this->RoundBits(hb);
    const __m256d r = _mm256_castsi256_pd(rb);
    const __m256d absMask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7FFFFFFFFFFFFFFFll));
    const __m256d deviation = _mm256_and_pd(_mm256_add_pd(_mm256_sub_pd(y.Hi, r), y.Lo), absMask);
    const __m256d slack = _mm256_mul_pd(_mm256_mul_pd(y.Hi, y.Bound), _mm256_set1_pd(2.0));
    const __m256d reach = _mm256_mul_pd(_mm256_add_pd(deviation, slack), _mm256_set1_pd(1.0 + 0x1p-50));
    const __m256i field = _mm256_srli_epi64(rb, 52);
    const __m256i powerOfTwo = _mm256_cmpeq_epi64(
      _mm256_and_si256(rb, _mm256_set1_epi64x(0x000FFFFFFFFFFFFFll)), _mm256_setzero_si256());
    // field - p, one less at a power of two (powerOfTwo is -1 there).
    const __m256i gapField = _mm256_add_epi64(_mm256_sub_epi64(field, Load(this->Precision)), powerOfTwo);
    const __m256d halfGap = _mm256_castsi256_pd(_mm256_slli_epi64(gapField, 52));
    const __m256d near = _mm256_cmp_pd(reach, halfGap, _CMP_LT_OQ);
    const __m256i inRange = _mm256_and_si256(_mm256_cmpgt_epi64(rb, Load(this->LoMinusOne)),
      _mm256_cmpgt_epi64(Load(this->Hi), rb));
    ok = _mm256_movemask_pd(_mm256_and_pd(_mm256_and_pd(near, _mm256_castsi256_pd(inRange)), y.Valid));
    return r;
  }

  static PDVR_AVX2_INLINE __m256i Load(const std::uint64_t* v)
  {
    return _mm256_load_si256(reinterpret_cast<const __m256i*>(v));
  }
  // RN_p on the bits of a positive double: add half - 1 + lsb, clear the
  // dropped bits (at p = 53 nothing is dropped and nothing added).
  PDVR_AVX2_INLINE __m256i RoundBits(__m256i b) const
  {
    const __m128i count = _mm_cvtsi32_si128(this->Shift);
    const __m256i lsb = _mm256_and_si256(_mm256_srl_epi64(b, count), Load(this->Lsb));
    return _mm256_and_si256(_mm256_add_epi64(_mm256_add_epi64(b, Load(this->HalfMinusOne)), lsb), Load(this->Keep));
  }

  alignas(32) std::uint64_t HalfMinusOne[4], Lsb[4], Keep[4], LoMinusOne[4], Hi[4], Precision[4];
  const WidePowTables* Tables = nullptr; // set for 41 <= p <= 53
  int Shift = 0;
  bool Covers = false;
};
} // namespace
} // namespace pdvr
#endif
