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
#include <cstdint>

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

  // RN of a double into the format (a conversion, one rounding).
  double Set(double x);
  double Add(double a, double b);
  double Sub(double a, double b);
  double Mul(double a, double b);
  double Div(double a, double b);
  double Sqrt(double a);
  double SubInt(double a, long i);
  // RN(x^e) with MPFR's special cases (mpfr_pow), for x, e in the format.
  double Pow(double x, double e);

  // RN_p of the exact value v, given r = RN_53(v) and t = sign(v - r).
  // r must be finite, nonzero and within [2^-960, 2^960].
  double RoundNear(double r, int t) const;

  // Operations that fell outside the fast kernel's proven range.
  long long Fallbacks() const { return this->FallbackCount; }

private:
  enum class Op
  {
    Add,
    Sub,
    Mul,
    Div,
    Sqrt,
    Pow
  };
  double Slow(Op op, double a, double b);
  double SlowSet(double x);
  double PowUncached(double x, double e);
  double RoundLong(long double v) const;

  NumberFormat F;
  Kernel K;
  int P;
  double OverflowAt;  // 2^emax: results at or above overflow to infinity
  double UnderflowAt; // 2^(emin-1): the smallest positive format number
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

} // namespace pdvr
