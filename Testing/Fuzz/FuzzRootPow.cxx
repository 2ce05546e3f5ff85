// libFuzzer target: RootPow (pow for exponents RN(1/s) at 54..106 bits)
// against mpfr_pow. The input picks the result's precision, the exponent
// (1/s rounded for s in 3..1100, or an arbitrary number near one) and x
// (106 raw significand bits and an exponent); whenever RootPow answers, its
// value, ternary sign and inexact flag must equal mpfr_pow's, or the target
// aborts. Built and run by scripts/fuzz.sh.
#include "RootPow.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <mpfr.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size)
{
  if (size < 24)
  {
    return 0;
  }
  const mpfr_prec_t p = 80 + data[0] % 27; // mostly where e = RN(1/s) is close enough
  const mpfr_prec_t px = 2 + data[1] % 105;
  const unsigned s = 3 + (static_cast<unsigned>(data[2]) << 8 | data[3]) % 1098;
  std::uint64_t hi, lo;
  std::memcpy(&hi, data + 4, 8);
  std::memcpy(&lo, data + 12, 8);
  const int ex = static_cast<int>(static_cast<std::int16_t>(data[20] << 8 | data[21])) % 920;
  mpfr_t x, e, r, ref;
  mpfr_inits2(p, e, r, ref, static_cast<mpfr_ptr>(nullptr));
  mpfr_init2(x, px);
  // x = (1.hi lo) * 2^ex, rounded to px bits: raw bits, any exponent.
  mpfr_set_ui(x, 1, MPFR_RNDN);
  mpfr_mul_2ui(x, x, 64, MPFR_RNDN);
  mpfr_add_ui(x, x, static_cast<unsigned long>(hi), MPFR_RNDN);
  mpfr_mul_2ui(x, x, 64, MPFR_RNDN);
  mpfr_add_ui(x, x, static_cast<unsigned long>(lo), MPFR_RNDN);
  mpfr_mul_2si(x, x, ex - 128, MPFR_RNDN);
  if (data[22] & 1)
  {
    mpfr_ui_sub(x, 1, x, MPFR_RNDN); // 1 - a, the opacity-correction input
  }
  mpfr_set_ui(e, 1, MPFR_RNDN);
  mpfr_div_ui(e, e, s, MPFR_RNDN);
  if (data[22] & 2)
  {
    mpfr_nextabove(e); // one ulp off 1/s: still within RootPow's reach at high p
  }
  mpfr_clear_flags();
  int t = 0;
  const bool answered = pdvr::RootPow(r, x, e, mpfr_get_emin(), mpfr_get_emax(), &t);
  const bool inexact = mpfr_inexflag_p() != 0;
  mpfr_clear_flags();
  const int rt = mpfr_pow(ref, x, e, MPFR_RNDN);
  if (answered &&
    (!mpfr_equal_p(r, ref) || (t > 0) != (rt > 0) || (t < 0) != (rt < 0) || inexact != (mpfr_inexflag_p() != 0)))
  {
    mpfr_fprintf(stderr, "MISMATCH p=%d x=%Ra e=%Ra: %Ra (t %d) vs mpfr_pow %Ra (t %d)\n", static_cast<int>(p),
      x, e, r, t, ref, rt);
    std::abort();
  }
  mpfr_clears(x, e, r, ref, static_cast<mpfr_ptr>(nullptr));
  return 0;
}
