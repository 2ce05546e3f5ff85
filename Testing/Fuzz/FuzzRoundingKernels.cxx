// libFuzzer target: the fast rounding kernels against MPFR. The input picks a
// format (p 2..53 with the default, a narrow or a named exponent range), an
// operation and two operands (raw binary64 bits, rounded into the format as
// the integrator would); any difference from MPFR, bit for bit and sign of
// zero included, aborts. Built and run by scripts/fuzz.sh.
#include "FastArithmetic.h"
#include "MpfrArithmetic.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

using namespace pdvr;

namespace
{
bool Same(double a, double b)
{
  return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b));
}

void Fail(const char* op, const NumberFormat& f, double a, double b, double got, double want)
{
  std::fprintf(stderr, "MISMATCH %s p=%d emin=%ld emax=%ld sub=%d a=%a b=%a fast=%a mpfr=%a\n", op,
    f.Precision, f.EMin, f.EMax, f.Subnormals ? 1 : 0, a, b, got, want);
  std::abort();
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size)
{
  if (size < 19)
  {
    return 0;
  }
  NumberFormat f;
  f.Precision = 2 + data[0] % 52;
  static const char* names[] = { "fp64", "fp32", "tf32", "fp16", "bf16", "fp8-e4m3", "fp8-e5m2" };
  switch (data[1] % 4)
  {
    case 0:
      f.EMin = -1000;
      f.EMax = 1000;
      f.Subnormals = false;
      break;
    case 1:
      f.EMin = -static_cast<long>(2 + data[1] / 4 % 40);
      f.EMax = static_cast<long>(2 + data[2] % 40);
      f.Subnormals = (data[2] & 0x80) != 0;
      break;
    default:
      FormatByName(names[data[1] / 4 % 7], &f);
      break;
  }
  if (!Validate(f).empty() || ChooseKernel(f) == Kernel::Mpfr)
  {
    return 0;
  }
  double a, b;
  std::memcpy(&a, data + 3, 8);
  std::memcpy(&b, data + 11, 8);
  MpfrExponentScope scope(f);
  FastFormat fast(f);
  Rounding rnd(f);
  MpfrReal A(f.Precision), B(f.Precision), R(f.Precision);
  // Operands are numbers of the format, as every operand in the integrator is.
  rnd.SetDouble(A, a);
  rnd.SetDouble(B, b);
  const double fa = A.ToDouble();
  double fb = B.ToDouble();
  const double setGot = fast.Set(a);
  if (!Same(setGot, fa))
  {
    Fail("set", f, a, 0.0, setGot, fa);
  }
  double got = 0.0;
  const char* op = "";
  switch (data[2] % 8)
  {
    case 0:
      op = "add";
      rnd.Add(R, A, B);
      got = fast.Add(fa, fb);
      break;
    case 1:
      op = "sub";
      rnd.Sub(R, A, B);
      got = fast.Sub(fa, fb);
      break;
    case 2:
      op = "mul";
      rnd.Mul(R, A, B);
      got = fast.Mul(fa, fb);
      break;
    case 3:
      op = "div";
      rnd.Div(R, A, B);
      got = fast.Div(fa, fb);
      break;
    case 4:
      op = "sqrt";
      rnd.Sqrt(R, A);
      got = fast.Sqrt(fa);
      break;
    case 5:
    {
      op = "subint";
      const long i = static_cast<long>(data[2] / 8);
      rnd.SubInt(R, A, i);
      got = fast.SubInt(fa, i);
      break;
    }
    default:
    {
      op = "pow";
      // Opacity correction's shape: (1 - alpha)^e with e = RN(1/s).
      MpfrReal one(f.Precision), E(f.Precision), Num(53), Den(53);
      mpfr_set_d(Num.get(), 1.0, MPFR_RNDN);
      mpfr_set_d(Den.get(), 0.05 + std::fabs(std::fmod(fb, 200.0)), MPFR_RNDN);
      rnd.Div(E, Num, Den);
      const double e = E.ToDouble();
      rnd.Pow(R, A, E);
      got = fast.Pow(fa, e);
      fb = e;
      break;
    }
  }
  if (!Same(got, R.ToDouble()))
  {
    Fail(op, f, fa, fb, got, R.ToDouble());
  }
  return 0;
}
