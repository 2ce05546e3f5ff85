// RootPow (the p = 54..106 pow for exponents RN(1/s)) against mpfr_pow: the
// same value, ternary sign and inexact flag whenever it answers; the cases
// it must leave to MPFR (exact powers, points next to a midpoint, exponents
// that are not 1/s, precisions outside its range) are left.
//   TestRootPow [cases per (p, s) group] [seed]
#include "AnalyticVolumes.h"
#include "MpfrArithmetic.h"
#include "RayCastRenderer.h"
#include "RootPow.h"
#include "TestHarness.h"
#include "TestScenes.h"

#include <cstdlib>
#include <string>

using namespace pdvr;

namespace
{
unsigned long long State = 88172645463325252ULL;
unsigned long long Next()
{
  State ^= State << 13;
  State ^= State >> 7;
  State ^= State << 17;
  return State;
}

// A random p-bit number in [2^lo, 2^hi), set bit by bit (all p bits random).
void RandomNumber(mpfr_ptr x, int lo, int hi)
{
  const mpfr_prec_t p = mpfr_get_prec(x);
  mpfr_set_ui(x, 1, MPFR_RNDN);
  for (mpfr_prec_t i = 1; i < p; i += 50)
  {
    const int bits = static_cast<int>(std::min<mpfr_prec_t>(50, p - i));
    const unsigned long long v = Next() >> (64 - bits);
    mpfr_mul_2ui(x, x, bits, MPFR_RNDN);
    mpfr_add_ui(x, x, static_cast<unsigned long>(v), MPFR_RNDN);
  }
  mpfr_div_2ui(x, x, static_cast<unsigned long>(p - 1), MPFR_RNDN); // [1, 2)
  const int span = hi - lo;
  const long ex = lo + static_cast<long>(Next() % static_cast<unsigned long long>(span));
  mpfr_mul_2si(x, x, ex, MPFR_RNDN);
}

// x as x0 + x1, x0 its top 53 bits (as RootPow splits it).
void SplitForTest(mpfr_srcptr x, double& x0, double& x1)
{
  x0 = mpfr_get_d(x, MPFR_RNDZ);
  MpfrReal rest(static_cast<int>(mpfr_get_prec(x)));
  mpfr_sub_d(rest.get(), x, x0, MPFR_RNDN); // exact
  x1 = mpfr_get_d(rest.get(), MPFR_RNDN);   // exact: at most 53 bits remain
}

// The approximation's actual relative error against x^e at 400 bits, as a
// fraction of its stated bound (must be <= 1); also the largest error seen.
double WorstBoundUse = 0.0, WorstError = 0.0;
void CheckBound(mpfr_srcptr x, mpfr_srcptr e, long& violations)
{
  double x0, x1, e0, e1;
  SplitForTest(x, x0, x1);
  SplitForTest(e, e0, e1);
  root_pow_detail::Approximation ap;
  if (!root_pow_detail::Approximate(x0, x1, e0, e1, ap))
  {
    return;
  }
  MpfrReal exact(400), approx(400), err(400);
  mpfr_pow(exact.get(), x, e, MPFR_RNDN);
  mpfr_set_d(approx.get(), ap.Z[0], MPFR_RNDN);
  mpfr_add_d(approx.get(), approx.get(), ap.Z[1], MPFR_RNDN);
  mpfr_add_d(approx.get(), approx.get(), ap.Z[2], MPFR_RNDN);
  mpfr_sub(err.get(), approx.get(), exact.get(), MPFR_RNDN);
  mpfr_div(err.get(), err.get(), exact.get(), MPFR_RNDN);
  const double rel = std::fabs(mpfr_get_d(err.get(), MPFR_RNDN));
  WorstError = std::max(WorstError, rel);
  WorstBoundUse = std::max(WorstBoundUse, rel / ap.Bound);
  if (!(rel <= ap.Bound) && ++violations <= 5)
  {
    mpfr_printf("bound violated: x=%Ra e=%Ra error %g > bound %g\n", x, e, rel, ap.Bound);
  }
}

struct Tally
{
  long Cases = 0, Answered = 0, Wrong = 0;
};

// Compares one case; returns whether RootPow answered.
bool Compare(mpfr_srcptr x, mpfr_srcptr e, mpfr_prec_t p, Tally& tally)
{
  MpfrReal got(static_cast<int>(p)), ref(static_cast<int>(p));
  mpfr_clear_flags();
  int t = 0;
  const bool answered = RootPow(got.get(), x, e, mpfr_get_emin(), mpfr_get_emax(), &t);
  const unsigned gotFlags = mpfr_flags_save();
  mpfr_clear_flags();
  const int rt = mpfr_pow(ref.get(), x, e, MPFR_RNDN);
  const unsigned refFlags = mpfr_flags_save();
  ++tally.Cases;
  if (!answered)
  {
    return false;
  }
  ++tally.Answered;
  const bool same = mpfr_equal_p(got.get(), ref.get()) && ((t > 0) - (t < 0)) == ((rt > 0) - (rt < 0)) &&
    (gotFlags & MPFR_FLAGS_INEXACT) == (refFlags & MPFR_FLAGS_INEXACT);
  if (!same && ++tally.Wrong <= 5)
  {
    mpfr_printf("p=%d x=%Ra e=%Ra: %Ra (t %d) vs mpfr_pow %Ra (t %d)\n", static_cast<int>(p), x, e,
      got.get(), t, ref.get(), rt);
  }
  return true;
}
} // namespace

int main(int argc, char** argv)
{
  const long perGroup = argc > 1 ? std::atol(argv[1]) : 300;
  if (argc > 2)
  {
    State = std::strtoull(argv[2], nullptr, 10) | 1u;
  }
  std::printf("seed %llu, %ld cases per group\n", State, perGroup);
  Tally all;
  long violations = 0;
  {
    // Random x over the opacity range (0, 1), near 1 (1 - a for small a),
    // tiny and above 1; e = RN_p(1/s) for the landscapes' s and beyond.
    const int precisions[] = { 90, 96, 100, 106 };
    const unsigned rates[] = { 3, 5, 7, 10, 16, 20, 100, 1000, 1024 };
    for (int p : precisions)
    {
      for (unsigned s : rates)
      {
        MpfrReal x(p), e(p);
        mpfr_set_ui(e.get(), 1, MPFR_RNDN);
        mpfr_div_ui(e.get(), e.get(), s, MPFR_RNDN);
        for (long i = 0; i < perGroup; ++i)
        {
          switch (i % 4)
          {
            case 0:
              RandomNumber(x.get(), -12, 0); // (0, 1): 1 - opacity
              break;
            case 1:
              RandomNumber(x.get(), -60, -2); // small a: x = 1 - a near 1
              mpfr_ui_sub(x.get(), 1, x.get(), MPFR_RNDN);
              break;
            case 2:
              RandomNumber(x.get(), -880, -100);
              break;
            default:
              RandomNumber(x.get(), 0, 880);
              break;
          }
          Compare(x.get(), e.get(), p, all);
          CheckBound(x.get(), e.get(), violations);
        }
      }
    }
    std::printf("random: %ld cases, %ld answered, %ld wrong\n", all.Cases, all.Answered, all.Wrong);
    PDVR_CHECK_EQ(all.Wrong, 0);
    // The derived error bound holds with room to spare (docs/numerics.md 5.4).
    std::printf("approximation error: largest %.3g (2^%.1f), at most %.3g of its bound; %ld violations\n",
      WorstError, std::log2(WorstError), WorstBoundUse, violations);
    PDVR_CHECK_EQ(violations, 0);
    // All but a vanishing fraction are answered (the rest go to MPFR).
    PDVR_CHECK(all.Answered >= all.Cases - all.Cases / 1000 - 1);
  }
  {
    // Hard cases. x = c^s for a short c: the power is exact (must be left
    // to MPFR, which reports ternary 0). x = RN(m^s) for a p-bit midpoint m:
    // the power lies within about 2^-p ulp of the midpoint.
    Tally hard;
    long exactAnswered = 0;
    const int p = 100;
    for (unsigned s : { 3u, 4u, 5u, 8u, 16u, 20u })
    {
      MpfrReal e(p), x(p), c(p), m(p + 1);
      mpfr_set_ui(e.get(), 1, MPFR_RNDN);
      mpfr_div_ui(e.get(), e.get(), s, MPFR_RNDN);
      for (int i = 0; i < 200; ++i)
      {
        // A c of p/s bits: c^s fits in p bits.
        MpfrReal shortc(p / static_cast<int>(s));
        RandomNumber(shortc.get(), -3, 0);
        mpfr_pow_ui(x.get(), shortc.get(), s, MPFR_RNDN);
        const bool answered = Compare(x.get(), e.get(), p, hard);
        exactAnswered += answered && (s & (s - 1)) == 0; // e = 1/s exactly
        // m: a random p-bit number plus half its ulp.
        RandomNumber(c.get(), -3, 0);
        mpfr_set(m.get(), c.get(), MPFR_RNDN);
        mpfr_nextabove(m.get());
        mpfr_pow_ui(x.get(), m.get(), s, MPFR_RNDN);
        Compare(x.get(), e.get(), p, hard);
      }
    }
    std::printf("hard: %ld cases, %ld answered, %ld wrong, %ld exact roots answered\n", hard.Cases,
      hard.Answered, hard.Wrong, exactAnswered);
    PDVR_CHECK_EQ(hard.Wrong, 0);
    // e = 1/4, 1/8, 1/16 are exact, so c^s has the exact root c: left to MPFR.
    PDVR_CHECK_EQ(exactAnswered, 0);
  }
  {
    // Outside its preconditions it declines and leaves r untouched.
    MpfrReal x(100), e(100), r(100), x200(200);
    mpfr_set_d(x.get(), 0.75, MPFR_RNDN);
    mpfr_set_ui(r.get(), 7, MPFR_RNDN);
    int t = 0;
    auto declines = [&](mpfr_srcptr xx, mpfr_srcptr ee, mpfr_ptr rr) {
      const bool answered = RootPow(rr, xx, ee, mpfr_get_emin(), mpfr_get_emax(), &t);
      return !answered && mpfr_cmp_ui(r.get(), 7) == 0;
    };
    mpfr_set_d(e.get(), 0.3, MPFR_RNDN); // not 1/s
    PDVR_CHECK(declines(x.get(), e.get(), r.get()));
    mpfr_set_d(e.get(), 0.5, MPFR_RNDN); // s = 2 is the sqrt path's
    PDVR_CHECK(declines(x.get(), e.get(), r.get()));
    {
      MpfrReal e60(60); // 1/3 at 60 bits: |e*s - 1| is too large for the linear factor
      mpfr_set_ui(e60.get(), 1, MPFR_RNDN);
      mpfr_div_ui(e60.get(), e60.get(), 3, MPFR_RNDN);
      PDVR_CHECK(declines(x.get(), e60.get(), r.get()));
    }
    mpfr_set_ui(e.get(), 1, MPFR_RNDN);
    mpfr_div_ui(e.get(), e.get(), 3, MPFR_RNDN);
    mpfr_set_d(x200.get(), 0.75, MPFR_RNDN);
    PDVR_CHECK(declines(x200.get(), e.get(), r.get())); // x wider than a double-double
    mpfr_set_d(x.get(), -0.75, MPFR_RNDN);
    PDVR_CHECK(declines(x.get(), e.get(), r.get()));
    mpfr_set_zero(x.get(), 1);
    PDVR_CHECK(declines(x.get(), e.get(), r.get()));
    mpfr_set_d(x.get(), 0.75, MPFR_RNDN);
    PDVR_CHECK(!RootPow(r.get(), x.get(), e.get(), 1, 10, &t)); // result's exponent 0 < minExp
    {
      MpfrReal r53(53);
      PDVR_CHECK(!RootPow(r53.get(), x.get(), e.get(), mpfr_get_emin(), mpfr_get_emax(), &t));
    }
    // r may alias x.
    mpfr_set_d(x.get(), 0.75, MPFR_RNDN);
    MpfrReal ref(100);
    mpfr_pow(ref.get(), x.get(), e.get(), MPFR_RNDN);
    PDVR_CHECK(RootPow(x.get(), x.get(), e.get(), mpfr_get_emin(), mpfr_get_emax(), &t));
    PDVR_CHECK(mpfr_equal_p(x.get(), ref.get()));
  }
  {
    // Whole renders at p = 100 (the landscapes' references) give the same
    // image with RootPow as with plain mpfr_pow, and take the new path:
    // several rates, a format with subnormals and a narrow range, and a
    // mixed-stage pipeline (correction at 100 bits, the rest at 64).
    const int n = 10, size = 20;
    std::vector<double> values(n * n * n);
    for (int z = 0; z < n; ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
        {
          const double c = 1.0 / (n - 1);
          values[(z * n + y) * n + x] = MarschnerLobb(x * c, y * c, z * c);
        }
    TransferFunctions tf;
    tf.Opacity.X = { 0.0, 0.3, 0.5, 1.0 };
    tf.Opacity.Y = { 0.0, 0.02, 0.4, 0.9 };
    tf.Colour.resize(1);
    tf.Colour[0].X = { 0.0, 1.0 };
    tf.Colour[0].Y = { 0.2, 1.0 };
    GridGeometry g;
    g.Dimensions[0] = g.Dimensions[1] = g.Dimensions[2] = n;
    CameraModel cam;
    for (int k = 0; k < 3; ++k)
    {
      cam.FocalPoint[k] = 0.5 * (n - 1);
      cam.Position[k] = cam.FocalPoint[k] + (k == 2 ? 30.0 : 15.0);
    }
    struct Case
    {
      double S;
      StageFormats Formats;
    };
    StageFormats mixed = StageFormats::Uniform({ 64, -1000, 1000, false });
    mixed[Stage::Correction] = { 100, -1000, 1000, false };
    const Case cases[] = { { 3, StageFormats::Uniform({ 100, -1000, 1000, false }) },
      { 7, StageFormats::Uniform({ 100, -1000, 1000, false }) },
      { 20, StageFormats::Uniform({ 100, -1000, 1000, false }) },
      { 5, StageFormats::Uniform({ 100, -300, 300, true }) }, { 10, mixed } };
    for (const Case& c : cases)
    {
      g.StepWorld = 1.0 / c.S;
      RayGenerator rays(cam, g, size, size);
      RenderJob job = LatticeJob(rays, values, n, tf, c.Formats, c.S, size);
      job.Settings.Arithmetic = Backend::Mpfr;
      job.Threads = 1; // on this thread, so that its counter sees the calls
      std::vector<double> with(4 * size * size), without(4 * size * size);
      RenderStatistics st;
      const long long before = RootPowAnsweredOnThisThread();
      PDVR_CHECK(RenderImage(job, with.data(), &st).empty());
      const long long answered = RootPowAnsweredOnThisThread() - before;
      SetRootPowEnabled(false);
      PDVR_CHECK(RenderImage(job, without.data(), &st).empty());
      SetRootPowEnabled(true);
      std::printf("render s=%g p=%d: %lld samples, %lld powers by RootPow, %s\n", c.S,
        c.Formats[Stage::Correction].Precision, st.Samples, answered,
        PdvrSameBits(with, without) ? "same bits as mpfr_pow" : "DIFFERENT");
      PDVR_CHECK(PdvrSameBits(with, without));
      PDVR_CHECK(answered > st.Samples / 4);
    }
  }
  return PDVR_TEST_RESULT();
}
