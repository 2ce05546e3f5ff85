// RN_p(x^e) for opacity-correction exponents e = RN(1/s), s an integer, at
// 54 <= p <= 106 bits, without mpfr_pow. The references of every landscape
// run at p = 100, where mpfr_pow costs several microseconds per sample (a
// log and an exp at about 120 bits, Ziv's loop, thread-local state) and
// dominated their render time.
//
// The method (docs/numerics.md section 5.4):
//  - x^e = x^(1/s) * x^(e - 1/s). The second factor is 1 + u with
//    u = (e*s - 1)/s * ln x, |u| < 2^-82, from a double log;
//  - x^(1/s) by two Newton steps for y^s = x, the first in double-double
//    from a double pow, the second in triple-double with the second-order
//    term of (1 + rho)^(1/s);
//  - a rounding test (Ziv's): the result is returned only when no p-bit
//    midpoint lies within the error bound of the approximation; otherwise
//    the caller uses mpfr_pow. The error bound is the sum of a static part
//    derived in the docs (2^-147 relative, taken as 2^-140) and a dynamic
//    part for u.
// The result is then the correctly rounded value: the same bits as
// mpfr_pow, never an approximation of them.
#pragma once

#include <mpfr.h>

namespace pdvr
{

// Computes r = RN(x^e) at r's precision and returns true, with *ternary the
// sign of r - x^e and MPFR's inexact flag raised (as mpfr_pow), when
//  - 54 <= prec(r) <= 106, prec(x) <= 106, prec(e) <= 106;
//  - x > 0 with |log2 x| < 900, e > 0 with |e*s - 1| <= 2^-90 for an
//    integer 3 <= s <= 1024 (e is 1/s rounded to 90 bits or more);
//  - the result's MPFR exponent lies in [minExp, maxExp];
//  - and the rounding can be decided and the result is inexact (all but
//    about 2^(p-138) of the inputs; exact powers are left to MPFR).
// Otherwise returns false and leaves r untouched (r may alias x or e).
bool RootPow(mpfr_ptr r, mpfr_srcptr x, mpfr_srcptr e, mpfr_exp_t minExp, mpfr_exp_t maxExp,
  int* ternary);

// Turns RootPow off (it then always declines), so that tests and the bench
// can compare renders and times against plain mpfr_pow in one run. On by
// default; process-wide.
void SetRootPowEnabled(bool enabled);
// How many calls RootPow answered on the calling thread (tests: to see that
// a render took this path).
long long RootPowAnsweredOnThisThread();

// The approximation behind RootPow, for tests of its error bound: for
// x = x0 + x1 and e = e0 + e1 (exact double-double splits, x0 and e0 the top
// 53 bits), Z[0] + Z[1] + Z[2] approximates x^e with relative error at most
// Bound. False when its preconditions (above) fail.
namespace root_pow_detail
{
struct Approximation
{
  double Z[3];
  double Bound;
};
bool Approximate(double x0, double x1, double e0, double e1, Approximation& out);
} // namespace root_pow_detail

} // namespace pdvr
