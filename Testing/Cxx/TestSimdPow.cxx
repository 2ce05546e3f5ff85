// The vector pow of the opacity correction (Base/Render/SimdPow.h) against
// mpfr_pow. First its approximation: on every input it claims to cover, the
// actual relative error must stay below an eighth of the bound it states
// (the bound claims a factor 16 over the error analysis of docs/numerics.md
// 5.6), and it must cover what it promises. Then the rounded powers as the
// vector integrator's correction stage computes them, on double and float
// lanes: MPFR's bits for every input, and most inputs answered by the vector
// code itself (so that the comparison is not the scalar kernel's alone).
//   TestSimdPow [inputs per group] [seed]
#include "MpfrArithmetic.h"
#include "NumberFormat.h"
#include "RayIntegratorSimd.h"
#include "TestHarness.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace pdvr;

namespace
{
std::uint64_t State = 0x9E3779B97F4A7C15ull;
std::uint64_t Next()
{
  State ^= State << 13;
  State ^= State >> 7;
  State ^= State << 17;
  return State;
}
double Uniform() // [0, 1)
{
  return static_cast<double>(Next() >> 11) * 0x1p-53;
}
// 2^u, u uniform in [lo, hi): a random double spread over binades.
double LogUniform(double lo, double hi)
{
  return std::exp2(lo + (hi - lo) * Uniform()) * (1.0 + 0x1p-30 * Uniform());
}

double RoundTo(const NumberFormat& f, double x)
{
  MpfrExponentScope scope(f);
  MpfrReal r(f.Precision);
  Rounding(f).SetDouble(r, x);
  return r.ToDouble();
}

// Opacity-correction inputs in f: 1 - a for opacities a spread from 2^-40
// to 1 (uniform and per binade), as the correction stage rounds them, plus
// 0, 1 and a few values above 1.
std::vector<double> CorrectionInputs(const NumberFormat& f, int count)
{
  std::vector<double> x = { 0.0, 1.0, 0.5, 0.25, 0.125, 2.0, 1.5 };
  while (static_cast<int>(x.size()) < count)
  {
    const double a = (Next() & 1) ? Uniform() : LogUniform(-40, 0);
    x.push_back(RoundTo(f, RoundTo(f, 1.0) - RoundTo(f, a)));
  }
  return x;
}

// Exponents d/d_r as the integrator rounds them: the samples-per-voxel
// rates, typical ParaView unit distances, and random ones.
std::vector<double> Exponents(const NumberFormat& f)
{
  std::vector<double> e = { 1.0 / 3, 1.0 / 7, 2.0 / 3, 0.25, 1.0 / 1.745, 1.745, 3.0, 0.01, 100.5, 137.1, 222.0, -0.5,
    -2.25, -90.3 };
  for (int i = 0; i < 4; ++i)
  {
    e.push_back(LogUniform(-8, 8));
  }
  for (double& v : e)
  {
    v = RoundTo(f, v);
  }
  return e;
}

// doubleDouble: the approximation of 41 <= p <= 53.
void CheckApproximation(int count, bool doubleDouble)
{
  double worstUse = 0.0, worstError = 0.0;
  long long covered = 0, promised = 0, checked = 0;
  MpfrReal x(53), e(53), t(200), y(200), err(200);
  for (int group = 0; group < 3; ++group)
  {
    NumberFormat wide;
    for (double ev : Exponents(wide))
    {
      std::vector<double> in(count);
      for (double& v : in)
      {
        v = group == 0 ? 1.0 - LogUniform(-50, 0) * 0.999 // near 1 (small opacities)
          : group == 1 ? LogUniform(-30, 0)               // the rest of (0, 1]
                       : LogUniform(-1000, 1000);         // everything covered
      }
      std::vector<double> out(count), outLo(count), bound(count);
      std::vector<char> ok(count);
      bool* okp = reinterpret_cast<bool*>(ok.data());
      if (!ApproximatePowOnLanes(in.data(), count, ev, doubleDouble, out.data(), outLo.data(), bound.data(), okp))
      {
        std::printf("no AVX2 here: nothing to check\n");
        return;
      }
      for (int i = 0; i < count; ++i)
      {
        const double u = ev * std::log(in[i]);
        const bool promisedHere = doubleDouble ? u > -654.0 && u < 699.0 : std::fabs(u) < 699.0;
        promised += promisedHere;
        if (promisedHere && !ok[i])
        {
          std::printf("not covered: x = %a, e = %a\n", in[i], ev);
          PDVR_CHECK(ok[i]);
        }
        if (!ok[i])
        {
          continue;
        }
        ++covered;
        mpfr_set_d(x.get(), in[i], MPFR_RNDN);
        mpfr_set_d(e.get(), ev, MPFR_RNDN);
        mpfr_pow(t.get(), x.get(), e.get(), MPFR_RNDN);
        mpfr_set_d(y.get(), out[i], MPFR_RNDN);
        mpfr_add_d(y.get(), y.get(), outLo[i], MPFR_RNDN); // exact at 200 bits
        mpfr_sub(err.get(), y.get(), t.get(), MPFR_RNDN);
        mpfr_div(err.get(), err.get(), t.get(), MPFR_RNDN);
        const double rel = std::fabs(mpfr_get_d(err.get(), MPFR_RNDN));
        ++checked;
        worstError = std::max(worstError, rel);
        worstUse = std::max(worstUse, rel / bound[i]);
        if (!(rel <= bound[i] / 8))
        {
          std::printf("bound: x = %a, e = %a: error %g, bound %g\n", in[i], ev, rel, bound[i]);
          PDVR_CHECK(rel <= bound[i] / 8);
        }
      }
    }
  }
  std::printf("%s approximation: %lld checked (%lld promised), worst error %.3g = 2^%.1f, worst use of the "
              "bound %.4f\n",
    doubleDouble ? "double-double" : "binary64", checked, promised, worstError, std::log2(worstError), worstUse);
  PDVR_CHECK(checked >= promised && promised > 0);
}

struct LaneCase
{
  const char* Name;
  NumberFormat Format;
  bool Floats;
  double LeastAnswered; // the share of inputs the vector pow must answer
};

void CheckRounded(int count)
{
  std::vector<LaneCase> cases;
  auto custom = [](int p) {
    NumberFormat f;
    f.Precision = p;
    return f;
  };
  for (int p : { 2, 3, 5, 8, 11, 16, 24, 25 })
  {
    cases.push_back({ "doubles, rounded", custom(p), false, p < 5 ? 0.5 : 0.99 });
  }
  for (int p : { 26, 30, 36, 40 })
  {
    cases.push_back({ "doubles, error-free", custom(p), false, p <= 30 ? 0.99 : p <= 36 ? 0.95 : 0.8 });
  }
  // The double-double approximation: the rounding boundaries are 2^-41 to
  // 2^-54 apart, the bound about 2^-66.
  // Near 1 with exponents of few bits (1/4, -1/2, 3, 222) 1 - ea is often a
  // p-bit midpoint, and x^e lies about (ea)^2/2 ~ 2^-80 from it: beyond any
  // double-double bound, so those go to the scalar kernel, most at p = 52.
  for (int p : { 41, 45, 48, 52, 53 })
  {
    cases.push_back({ "doubles, double-double", custom(p), false, p == 52 ? 0.7 : 0.95 });
  }
  for (int p : { 4, 8, 11, 24 })
  {
    cases.push_back({ "floats", custom(p), true, p < 5 ? 0.5 : 0.99 });
  }
  for (const char* name : { "fp16", "bf16", "fp32", "tf32", "fp8-e4m3", "fp64" })
  {
    NumberFormat f;
    FormatByName(name, &f);
    cases.push_back({ name, f, false, 0.5 });
    if (f.Precision <= 11 || f.Precision == 24)
    {
      cases.push_back({ name, f, true, 0.5 });
    }
  }
  for (const LaneCase& c : cases)
  {
    const NumberFormat& f = c.Format;
    long long total = 0, wrong = 0, typical = 0, typicalAnswered = 0;
    for (double ev : Exponents(f))
    {
      const std::vector<double> in = CorrectionInputs(f, count);
      std::vector<double> out(in.size());
      std::vector<char> ok(in.size());
      if (!PowOnLanes(f, c.Floats, in.data(), static_cast<int>(in.size()), ev, out.data(),
            reinterpret_cast<bool*>(ok.data())))
      {
        continue; // this lane kind does not run f (or no AVX2)
      }
      MpfrExponentScope scope(f);
      const Rounding rnd(f);
      MpfrReal x(f.Precision), e(f.Precision), r(f.Precision);
      for (std::size_t i = 0; i < in.size(); ++i)
      {
        mpfr_set_d(x.get(), in[i], MPFR_RNDN);
        mpfr_set_d(e.get(), ev, MPFR_RNDN);
        rnd.Pow(r, x, e);
        const double want = r.ToDouble();
        if (c.Floats && static_cast<double>(static_cast<float>(want)) != want)
        {
          continue; // not a float: the integrator hands such rays to double lanes
        }
        ++total;
        // The share that must be answered: powers inside the float range,
        // of positive inputs (zero has its own constant).
        if (in[i] > 0.0 && want >= 0x1p-100 && want <= 0x1p100)
        {
          ++typical;
          typicalAnswered += ok[i] != 0;
        }
        if (std::memcmp(&want, &out[i], sizeof want) != 0)
        {
          if (++wrong <= 5)
          {
            std::printf("%s p = %d: %a^%a = %a, lanes gave %a (%s)\n", c.Name, f.Precision, in[i], ev, want,
              out[i], ok[i] ? "vector" : "scalar");
          }
        }
      }
    }
    if (total == 0)
    {
      std::printf("%-26s p = %2d: not run on these lanes\n", c.Name, f.Precision);
      continue;
    }
    const double share = static_cast<double>(typicalAnswered) / static_cast<double>(std::max(typical, 1ll));
    std::printf("%-26s p = %2d: %lld powers, %lld wrong, %.4f of those in range answered by the vector pow\n",
      c.Name, f.Precision, total, wrong, share);
    PDVR_CHECK(wrong == 0);
    PDVR_CHECK(share >= c.LeastAnswered);
  }
}
// The hard cases of 41 <= p <= 53 (issue 28's list), at every such p and
// fp64: exact powers (y^2, y^3 of a short y, (y^4)^(1/4)), squares of odd
// integers M of (p + 2)/2 bits (M^2 has p or p + 1 bits, ending in 1: a
// p-bit number or an exact midpoint, which the strict test must always
// decline), x next to 1 (1 - j 2^-p and 1 + j 2^(1-p)), the exponents 1/s
// and ParaView-like unit distances. Every result must be mpfr_pow's; the
// share answered by the vector pow is printed.
void CheckHardCases()
{
  std::vector<NumberFormat> formats;
  for (int p = 41; p <= 53; ++p)
  {
    NumberFormat f;
    f.Precision = p;
    formats.push_back(f);
  }
  NumberFormat fp64;
  FormatByName("fp64", &fp64);
  formats.push_back(fp64);
  long long total = 0, wrong = 0, answered = 0, midpoints = 0, midpointsAnswered = 0;
  for (const NumberFormat& f : formats)
  {
    const int p = f.Precision;
    std::vector<std::pair<double, double>> cases; // (x, e)
    std::vector<char> midpoint;
    for (int i = 0; i < 300; ++i)
    {
      // y with 17 bits: y^2, y^3 exact in binary64; (y^4)^(1/4) = y exactly.
      const double y = (1.0 + static_cast<double>(Next() >> 48) * 0x1p-16) * std::ldexp(1.0, static_cast<int>(Next() % 9) - 6);
      cases.push_back({ y, 2.0 });
      cases.push_back({ y, 3.0 });
      cases.push_back({ y * y * y * y, 0.25 });
      cases.push_back({ y * y, -0.5 });
      // M odd with k bits; M^2 has 2k - 1 or 2k bits.
      const int k = (p + 2) / 2;
      const std::uint64_t M = (1ull << (k - 1)) | (Next() >> (65 - k)) | 1ull;
      const unsigned __int128 square = static_cast<unsigned __int128>(M) * M;
      int bits = 0;
      for (unsigned __int128 s = square; s != 0; s >>= 1)
      {
        ++bits;
      }
      midpoint.resize(cases.size());
      midpoint.push_back(bits == p + 1);
      cases.push_back({ std::ldexp(static_cast<double>(M), -(k - 1)), 2.0 });
      // Next to 1, with the exponents of the correction.
      const double j = static_cast<double>(1 + Next() % 8);
      const double e = (Next() & 1) ? 1.0 / static_cast<double>(1 + Next() % 20)
                                     : 0.5 * LogUniform(-7, 3) / LogUniform(-3, 3); // step / unit distance
      cases.push_back({ 1.0 - j * std::ldexp(1.0, -p), e });
      cases.push_back({ 1.0 + j * std::ldexp(1.0, 1 - p), e });
      cases.push_back({ 1.0 - LogUniform(-50, -1), e });
    }
    MpfrExponentScope scope(f);
    const Rounding rnd(f);
    MpfrReal mx(p), me(p), r(p);
    midpoint.resize(cases.size());
    for (size_t i = 0; i < cases.size(); ++i)
    {
      const double x = RoundTo(f, cases[i].first), e = RoundTo(f, cases[i].second);
      double y = 0.0;
      bool ok = false;
      if (!PowOnLanes(f, false, &x, 1, e, &y, &ok))
      {
        return; // no AVX2: CheckRounded said so
      }
      mpfr_set_d(mx.get(), x, MPFR_RNDN);
      mpfr_set_d(me.get(), e, MPFR_RNDN);
      rnd.Pow(r, mx, me);
      const double want = r.ToDouble();
      ++total;
      answered += ok;
      midpoints += midpoint[i];
      midpointsAnswered += midpoint[i] && ok;
      if (std::memcmp(&want, &y, sizeof want) != 0 && ++wrong <= 5)
      {
        std::printf("hard case p = %d: %a^%a = %a, lanes gave %a (%s)\n", p, x, e, want, y, ok ? "vector" : "scalar");
      }
    }
  }
  std::printf("hard cases, p = 41..53 and fp64: %lld powers, %lld wrong, %.4f answered by the vector pow; "
              "%lld exact midpoints, %lld of them answered by it\n",
    total, wrong, static_cast<double>(answered) / static_cast<double>(std::max(total, 1ll)), midpoints,
    midpointsAnswered);
  PDVR_CHECK(wrong == 0);
  PDVR_CHECK(total > 0);
  PDVR_CHECK(midpoints > 1000 && midpointsAnswered == 0);
}
} // namespace

int main(int argc, char** argv)
{
  const int count = argc > 1 ? std::atoi(argv[1]) : 4000;
  if (argc > 2)
  {
    State = std::strtoull(argv[2], nullptr, 10) | 1;
  }
  CheckApproximation(count, false);
  CheckApproximation(count, true);
  CheckRounded(count);
  CheckHardCases();
  return PDVR_TEST_RESULT();
}
