// Differential test of the fast rounding kernels against MPFR: every
// operation the ray caster uses, over random operands that are numbers of the
// format (with many midpoints, underflows and overflows), for every p in
// 2..53 and for default, named and narrow exponent ranges. Bit-for-bit
// equality (including the sign of zero) is required.
//
// Usage: TestFastArithmetic [cases-per-format-and-op] [seed]
#include "FastArithmetic.h"
#include "MpfrArithmetic.h"
#include "TestHarness.h"

#include <cinttypes>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace pdvr;

namespace
{
std::uint64_t Bits(double x)
{
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

bool Same(double a, double b)
{
  return Bits(a) == Bits(b) || (std::isnan(a) && std::isnan(b));
}

// A random number of the format: p random bits at a random exponent, biased
// towards the range volume rendering lives in, with the extremes included.
double RandomOperand(std::mt19937_64& rng, const NumberFormat& f, Rounding& rnd, MpfrReal& tmp)
{
  std::uniform_int_distribution<int> pick(0, 99);
  const int kind = pick(rng);
  long lo = std::max(f.EMin - 2, -1070L), hi = std::min(f.EMax + 1, 1023L);
  if (kind < 60)
  {
    lo = std::max(lo, -30L);
    hi = std::min(hi, 12L);
  }
  else if (kind < 70)
  {
    lo = std::max(lo, -1L);
    hi = std::min(hi, 1L);
  }
  else if (kind < 80)
  {
    hi = std::min(hi, lo + 8); // near underflow
  }
  else if (kind < 85)
  {
    lo = std::max(lo, hi - 4); // near overflow
  }
  std::uniform_int_distribution<long> ex(lo, hi);
  const std::uint64_t m = rng() | (1ull << 63);
  double x = std::ldexp(static_cast<double>(m >> 11), static_cast<int>(ex(rng)) - 53);
  if (kind >= 95)
  {
    const double specials[] = { 0.0, 1.0, 0.5, 2.0, 0.25, 3.0 };
    x = specials[rng() % 6];
  }
  if (rng() & 1)
  {
    x = -x;
  }
  rnd.SetDouble(tmp, x);
  return tmp.ToDouble();
}

struct Counts
{
  long long Cases = 0;
  long long Failures = 0;
};

void Report(const char* op, const NumberFormat& f, double a, double b, double got, double want,
  Counts& c)
{
  ++c.Failures;
  if (c.Failures <= 20)
  {
    std::printf("MISMATCH %s p=%d emin=%ld emax=%ld sub=%d: a=%a b=%a fast=%a mpfr=%a\n", op,
      f.Precision, f.EMin, f.EMax, f.Subnormals ? 1 : 0, a, b, got, want);
  }
}

void TestFormat(const NumberFormat& f, long long cases, std::mt19937_64& rng, Counts& counts)
{
  MpfrExponentScope scope(f);
  FastFormat fast(f);
  Rounding rnd(f);
  MpfrReal A(f.Precision), B(f.Precision), R(f.Precision), T(f.Precision), E(f.Precision);
  // Opacity-correction exponents: RN(1/s) for s from 0.1 to 1000.
  const double svals[] = { 0.1, 0.3, 1.0 / 3.0, 0.7, 1.5, 2.0, 3.0, 4.0, 7.0, 10.0, 20.0, 100.0, 1000.0 };
  for (long long n = 0; n < cases; ++n)
  {
    const double a = RandomOperand(rng, f, rnd, T);
    double b = RandomOperand(rng, f, rnd, T);
    // Push half of the sums towards midpoints: b just below a's last place.
    if ((n & 1) && a != 0.0 && std::isfinite(a))
    {
      const int e = std::ilogb(a) - f.Precision - static_cast<int>(rng() % 3);
      rnd.SetDouble(T, std::ldexp(static_cast<double>(1 + (rng() % 7)), e));
      b = (rng() & 1) ? T.ToDouble() : -T.ToDouble();
    }
    mpfr_set_d(A.get(), a, MPFR_RNDN);
    mpfr_set_d(B.get(), b, MPFR_RNDN);
    const double x = std::ldexp(static_cast<double>(rng() >> 11), -53) * 4.0 - 1.0;

    const double sx = x * std::ldexp(1.0, static_cast<int>(rng() % 40) - 20);
    rnd.SetDouble(R, sx);
    if (!Same(fast.Set(sx), R.ToDouble()))
      Report("set", f, sx, 0, fast.Set(sx), R.ToDouble(), counts);
    rnd.Add(R, A, B);
    if (!Same(fast.Add(a, b), R.ToDouble()))
      Report("add", f, a, b, fast.Add(a, b), R.ToDouble(), counts);
    rnd.Sub(R, A, B);
    if (!Same(fast.Sub(a, b), R.ToDouble()))
      Report("sub", f, a, b, fast.Sub(a, b), R.ToDouble(), counts);
    rnd.Mul(R, A, B);
    if (!Same(fast.Mul(a, b), R.ToDouble()))
      Report("mul", f, a, b, fast.Mul(a, b), R.ToDouble(), counts);
    if (b != 0.0)
    {
      rnd.Div(R, A, B);
      if (!Same(fast.Div(a, b), R.ToDouble()))
        Report("div", f, a, b, fast.Div(a, b), R.ToDouble(), counts);
    }
    const double aa = std::fabs(a);
    mpfr_set_d(A.get(), aa, MPFR_RNDN);
    rnd.Sqrt(R, A);
    if (!Same(fast.Sqrt(aa), R.ToDouble()))
      Report("sqrt", f, aa, 0, fast.Sqrt(aa), R.ToDouble(), counts);
    const long i = static_cast<long>(rng() % 64);
    mpfr_set_d(A.get(), a, MPFR_RNDN);
    rnd.SubInt(R, A, i);
    if (!Same(fast.SubInt(a, i), R.ToDouble()))
      Report("subint", f, a, static_cast<double>(i), fast.SubInt(a, i), R.ToDouble(), counts);
    // 1 - a for a in [0, 1], as opacity correction sees it, then the power.
    const double alpha = std::fabs(x) <= 1.0 ? std::fabs(x) : 0.5;
    rnd.SetDouble(T, alpha);
    const double onem = fast.Sub(1.0, T.ToDouble());
    rnd.SetDouble(B, 1.0);
    rnd.Sub(R, B, T);
    if (!Same(onem, R.ToDouble()))
      Report("oneminus", f, 1.0, T.ToDouble(), onem, R.ToDouble(), counts);
    MpfrReal Num(53), Den(53);
    mpfr_set_d(Num.get(), 1.0, MPFR_RNDN);
    mpfr_set_d(Den.get(), svals[rng() % (sizeof svals / sizeof svals[0])], MPFR_RNDN);
    rnd.Div(E, Num, Den);
    const double e = E.ToDouble();
    mpfr_set_d(A.get(), onem, MPFR_RNDN);
    rnd.Pow(R, A, E);
    const double pw = fast.Pow(onem, e);
    if (!Same(pw, R.ToDouble()))
      Report("pow", f, onem, e, pw, R.ToDouble(), counts);
    counts.Cases += 9;
  }
  // mpfr_pow's special cases against the shortcuts (exponent 1, 1/2, ...).
  const double inf = std::numeric_limits<double>::infinity();
  for (double x : { 0.0, -0.0, 1.0, -1.0, 0.25, inf, -inf, std::nan(""), 2.0, 1e-30 })
  {
    for (double e : { 1.0, 0.5, 0.25, 2.0, 3.0, 1.0 / 3.0 })
    {
      rnd.SetDouble(A, x);
      rnd.SetDouble(E, e);
      rnd.Pow(R, A, E);
      const double xf = A.ToDouble(), ef = E.ToDouble();
      const double got = fast.Pow(xf, ef);
      if (!Same(got, R.ToDouble()))
        Report("pow-special", f, xf, ef, got, R.ToDouble(), counts);
      ++counts.Cases;
    }
  }
}
} // namespace

int main(int argc, char** argv)
{
  const long long cases = argc > 1 ? std::atoll(argv[1]) : 4000;
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 20101101ull;
  std::printf("TestFastArithmetic: %lld cases per format, seed %" PRIu64 "\n", cases, seed);
  std::mt19937_64 rng(seed);
  Counts counts;
  std::vector<NumberFormat> formats;
  for (int p = 2; p <= 53; ++p)
  {
    formats.push_back({ p, -1000, 1000, false }); // the paper's default range
    formats.push_back({ p, -20, 20, false });     // narrow: underflow and overflow bite
    if (p <= 41)
    {
      formats.push_back({ p, -20, 20, true }); // narrow, gradual underflow (needs emax >= emin + p - 1)
    }
  }
  for (const char* name : { "fp64", "fp32", "tf32", "fp16", "bf16", "fp8-e4m3", "fp8-e5m2" })
  {
    NumberFormat f;
    PDVR_CHECK(FormatByName(name, &f));
    formats.push_back(f);
  }
  for (const NumberFormat& f : formats)
  {
    if (ChooseKernel(f) == Kernel::Mpfr)
    {
      continue;
    }
    TestFormat(f, cases, rng, counts);
  }
  std::printf("%lld operations compared over %zu formats, %lld mismatches\n", counts.Cases,
    formats.size(), counts.Failures);
  PDVR_CHECK(counts.Failures == 0);
  // The kernel chosen per format is the documented one.
  PDVR_CHECK(ChooseKernel({ 24, -148, 128, true }) == Kernel::NativeFloat);
  PDVR_CHECK(ChooseKernel({ 53, -1073, 1024, true }) == Kernel::NativeDouble);
  PDVR_CHECK(ChooseKernel({ 11, -23, 16, true }) == Kernel::RoundedDouble);
  PDVR_CHECK(ChooseKernel({ 40, -1000, 1000, false }) == Kernel::ErrorFreeDouble);
  PDVR_CHECK(ChooseKernel({ 64, -1000, 1000, false }) == Kernel::Mpfr);
  PDVR_CHECK(ChooseKernel({ 24, -5000, 1000, false }) == Kernel::Mpfr);
  // A subnormal format without a normal binade is refused, not emulated.
  PDVR_CHECK(!Validate(NumberFormat{ 18, -7, 3, true }).empty());
  PDVR_CHECK(Validate(NumberFormat{ 18, -7, 10, true }).empty());
  return PDVR_TEST_RESULT();
}
