// Rounding at small p against values worked out by hand, the (1 - a) collapse
// behind the paper's flat 0 dB region, subnormals, and p = 53 equal to IEEE
// binary64 for a whole compositing recurrence.
#include "MpfrArithmetic.h"
#include "RayIntegrator.h"
#include "TestHarness.h"

#include <cmath>
#include <cstdio>

using namespace pdvr;

static NumberFormat Fmt(int p, long emin = -1000, long emax = 1000, bool sub = false)
{
  NumberFormat f;
  f.Precision = p;
  f.EMin = emin;
  f.EMax = emax;
  f.Subnormals = sub;
  return f;
}

int main()
{
  // p = 2 represents 1.0 and 1.5 between 1 and 2; ties go to the even
  // significand.
  PDVR_CHECK_EQ(RoundToFormat(1.5, Fmt(2)), 1.5);
  PDVR_CHECK_EQ(RoundToFormat(1.25, Fmt(2)), 1.0);  // tie -> 1.0 (10b)
  PDVR_CHECK_EQ(RoundToFormat(1.75, Fmt(2)), 2.0);  // tie -> 2.0
  PDVR_CHECK_EQ(RoundToFormat(1.3, Fmt(2)), 1.5);
  PDVR_CHECK_EQ(RoundToFormat(3.0, Fmt(2)), 3.0);
  PDVR_CHECK_EQ(RoundToFormat(5.0, Fmt(2)), 4.0);   // tie between 4 and 6 -> 4
  PDVR_CHECK_EQ(RoundToFormat(1.125, Fmt(3)), 1.0); // tie between 1 and 1.25
  PDVR_CHECK_EQ(RoundToFormat(1.375, Fmt(3)), 1.5); // tie between 1.25 and 1.5 -> 1.5 (110b)
  // 0.1 = 1.6 * 2^-4; at p = 4 the neighbours are 1.5 and 1.625 -> 1.625 * 2^-4.
  PDVR_CHECK_EQ(RoundToFormat(0.1, Fmt(4)), 0.1015625);
  PDVR_CHECK_EQ(RoundToFormat(0.1, Fmt(53)), 0.1);
  PDVR_CHECK_EQ(RoundToFormat(1.0 / 3.0, Fmt(24)), static_cast<double>(1.0f / 3.0f));

  {
    // 1 - a for small a: at p = 3 the numbers below 1 are 0.875, 0.9375 is not
    // one of them, so 1 - 0.01 rounds back to exactly 1 (no absorption at all).
    MpfrExponentScope scope(Fmt(3));
    Rounding r(Fmt(3));
    MpfrReal a(3), om(3);
    r.SetDouble(a, 0.01);
    r.OneMinus(om, a);
    PDVR_CHECK_EQ(om.ToDouble(), 1.0);
    r.SetDouble(a, 0.1);
    r.OneMinus(om, a);
    PDVR_CHECK_EQ(om.ToDouble(), 0.875); // 0.9 -> 0.875 at p = 3
  }
  {
    // IEEE half: p = 11, MPFR emin = -23, emax = 16 with subnormals.
    const NumberFormat half = Fmt(11, -23, 16, true);
    PDVR_CHECK_EQ(RoundToFormat(std::ldexp(1.25, -24), half), std::ldexp(1.0, -24));
    PDVR_CHECK_EQ(RoundToFormat(std::ldexp(1.5, -24), half), std::ldexp(1.0, -23)); // tie to even
    PDVR_CHECK_EQ(RoundToFormat(std::ldexp(1.0, -25), half), 0.0);                  // tie to 0
    PDVR_CHECK_EQ(RoundToFormat(65504.0, half), 65504.0);
    PDVR_CHECK(std::isinf(RoundToFormat(65520.0, half))); // rounds past the largest half
    // Without subnormals the same number keeps 11 bits.
    PDVR_CHECK_EQ(RoundToFormat(std::ldexp(1.25, -24), Fmt(11, -23, 16, false)),
      std::ldexp(1.25, -24));
  }
  {
    // Exponent range violations are reported, not silently accepted.
    PDVR_CHECK(!Validate(Fmt(1)).empty());
    PDVR_CHECK(!Validate(Fmt(5000)).empty());
    PDVR_CHECK(!Validate(Fmt(24, 10, 5)).empty());
    PDVR_CHECK(Validate(Fmt(256)).empty());
  }
  {
    // A ray through a constant 1x1xN volume at p = 53 (emin large enough that
    // nothing is subnormal) must equal the same recurrence in binary64:
    // s = 2, so the correction is pow(x, 0.5), which is correctly rounded
    // sqrt in IEEE arithmetic.
    const int n = 50;
    std::vector<double> values(n, 0.7);
    VolumeSamples vol;
    vol.View(values.data());
    vol.Dimensions[0] = 1;
    vol.Dimensions[1] = 1;
    vol.Dimensions[2] = n;
    TransferFunctions tf;
    tf.Opacity.X = { 0.0, 1.0 };
    tf.Opacity.Y = { 0.0, 0.3 };
    tf.Colour.resize(1);
    tf.Colour[0].X = { 0.0, 1.0 };
    tf.Colour[0].Y = { 0.2, 0.9 };
    IntegrationSettings s;
    s.Formats = StageFormats::Uniform(Fmt(53, -1021, 1024));
    s.CorrectionNumerator = 1.0;
    s.CorrectionDenominator = 2.0;
    RaySetup ray;
    ray.Entry[2] = 0.0;
    ray.Step[2] = 0.5;
    ray.Samples = 2 * (n - 1) + 1;
    // The same recurrence in native float and native double (classification:
    // 0 + ((0.7-0)/(1-0))*(0.3-0)); every value is first rounded to T, as the
    // emulation rounds its constants.
    auto native = [&](auto zero, double out[2]) {
      using T = decltype(zero);
      const T v = T(0.7), x0 = T(0.0), x1 = T(1.0), y0 = T(0.0), y1 = T(0.3), c0 = T(0.2), c1 = T(0.9);
      const T a = y0 + ((v - x0) / (x1 - x0)) * (y1 - y0);
      const T c = c0 + ((v - x0) / (x1 - x0)) * (c1 - c0);
      const T ad = T(1) - std::sqrt(T(1) - a);
      T C = T(0), A = T(0);
      for (long long k = 0; k < ray.Samples; ++k)
      {
        const T t = T(1) - A;
        C = C + t * (c * ad);
        A = A + t * ad;
      }
      out[0] = C;
      out[1] = A;
    };
    double asDouble[2], asFloat[2];
    native(0.0, asDouble);
    native(0.0f, asFloat);
    struct Case
    {
      NumberFormat Format;
      const double* Expected;
    };
    NumberFormat fp32, fp64;
    PDVR_CHECK(FormatByName("fp32", &fp32));
    PDVR_CHECK(FormatByName("fp64", &fp64));
    // Both back-ends, at a p = 53 range without subnormal effects, at IEEE
    // binary64 and at IEEE binary32: the emulation equals native arithmetic.
    for (const Case& k : { Case{ Fmt(53, -1021, 1024), asDouble }, Case{ fp64, asDouble },
           Case{ fp32, asFloat } })
    {
      s.Formats = StageFormats::Uniform(k.Format);
      for (Backend b : { Backend::Mpfr, Backend::Fast })
      {
        s.Arithmetic = b;
        PreparedScene scene;
        PDVR_CHECK(PrepareScene(vol, tf, s, &scene).empty());
        PDVR_CHECK(scene.Chosen == b);
        MpfrExponentScope scope(s.Formats);
        std::unique_ptr<RayIntegrator> integ = MakeRayIntegrator(scene, tf, s);
        double rgba[4];
        integ->Integrate(ray, rgba);
        PDVR_CHECK_EQ(rgba[0], k.Expected[0]);
        PDVR_CHECK_EQ(rgba[3], k.Expected[1]);
        PDVR_CHECK_EQ(integ->SamplesTaken(), ray.Samples);
      }
    }
    PDVR_CHECK(ChooseKernel(fp32) == Kernel::NativeFloat);
    PDVR_CHECK(ChooseKernel(fp64) == Kernel::NativeDouble);
  }
  {
    // Pow with exponent 1/2 takes mpfr_sqrt for positive regular x: the same
    // value and flags as mpfr_pow, at every p, with and without narrow
    // ranges and subnormals; zeros, infinities and negatives keep pow's rules.
    const NumberFormat formats[] = { Fmt(2), Fmt(11, -23, 16, true), Fmt(24, -148, 128, true), Fmt(53),
      Fmt(100), Fmt(100, -40, 40, true), Fmt(160), Fmt(5, -6, 3, true) };
    unsigned long long state = 88172645463325252ULL;
    auto next = [&state]() {
      state ^= state << 13;
      state ^= state >> 7;
      state ^= state << 17;
      return state;
    };
    long mismatches = 0, cases = 0;
    for (const NumberFormat& f : formats)
    {
      MpfrExponentScope scope(f);
      Rounding rnd(f);
      MpfrReal a(f.Precision), half(f.Precision), got(f.Precision), ref(f.Precision);
      mpfr_set_d(half.get(), 0.5, MPFR_RNDN);
      for (int i = 0; i < 4000; ++i)
      {
        // Random significands over a wide exponent span (subnormal and
        // overflowing results included), then the special values.
        const double m = 0.5 + static_cast<double>(next() >> 11) * 0x1.0p-54;
        const long e = static_cast<long>(next() % 160) - 100;
        double x = std::ldexp(m, static_cast<int>(e));
        if (i < 6)
        {
          const double special[6] = { 0.0, -0.0, INFINITY, -INFINITY, -0.25, NAN };
          x = special[i];
        }
        rnd.SetDouble(a, x);
        mpfr_clear_flags();
        rnd.Pow(got, a, half);
        const unsigned gotFlags = mpfr_flags_save();
        mpfr_clear_flags();
        const int t = mpfr_pow(ref.get(), a.get(), half.get(), MPFR_RNDN);
        const int t2 = mpfr_check_range(ref.get(), t, MPFR_RNDN);
        if (f.Subnormals)
        {
          mpfr_subnormalize(ref.get(), t2, MPFR_RNDN);
        }
        const unsigned refFlags = mpfr_flags_save();
        ++cases;
        const bool same = (mpfr_nan_p(got.get()) && mpfr_nan_p(ref.get())) ||
          (mpfr_equal_p(got.get(), ref.get()) && mpfr_signbit(got.get()) == mpfr_signbit(ref.get()));
        if (!same || (gotFlags & MPFR_FLAGS_INEXACT) != (refFlags & MPFR_FLAGS_INEXACT))
        {
          if (++mismatches <= 5)
          {
            std::printf("pow(x, 1/2) p=%d x=%a: %a vs mpfr_pow %a\n", f.Precision, x, mpfr_get_d(got.get(), MPFR_RNDN),
              mpfr_get_d(ref.get(), MPFR_RNDN));
          }
        }
      }
    }
    std::printf("pow(x, 1/2) via sqrt against mpfr_pow: %ld cases, %ld mismatches\n", cases, mismatches);
    PDVR_CHECK_EQ(mismatches, 0);
  }
  return PDVR_TEST_RESULT();
}
