#include "RootPow.h"

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>

// Every operation below must round exactly once: a contracted a*b+c would
// break the error-free transformations (the build uses -ffp-contract=off).

namespace pdvr
{
namespace
{
// u = 2^-53 is the unit roundoff of binary64.

// a + b = s + e exactly (Knuth).
inline void TwoSum(double a, double b, double& s, double& e)
{
  s = a + b;
  const double bb = s - a;
  e = (a - (s - bb)) + (b - bb);
}

// a * b = p + e exactly (no underflow in the magnitudes used here).
inline void TwoProd(double a, double b, double& p, double& e)
{
  p = a * b;
  e = std::fma(a, b, -p);
}

struct DD
{
  double H, L;
};

// Relative error below 2^-102 ("sloppy" double-double product).
inline DD Mul(const DD& x, const DD& y)
{
  double p, e;
  TwoProd(x.H, y.H, p, e);
  e += x.H * y.L + x.L * y.H;
  DD r;
  TwoSum(p, e, r.H, r.L);
  return r;
}

// Triple-double: |A1| <= 2^-53 |A0| and |A2| <= 2^-53 |A1| (up to a factor
// 1 + 2^-48), the invariant Mul keeps.
struct TD
{
  double A0, A1, A2;
};

// Relative error below 2^-150: the terms of order u^0 and u^1 are summed
// exactly (TwoProd, TwoSum); the seven of order u^2 (about 2^-105 each) in
// plain double, six roundings of at most 2^-53 * 2^-101; the terms of order
// u^3 (a1*b2, a2*b1, below 2^-157 together) are dropped.
inline TD Mul(const TD& x, const TD& y)
{
  double p00, e00, p01, e01, p10, e10;
  TwoProd(x.A0, y.A0, p00, e00);
  TwoProd(x.A0, y.A1, p01, e01);
  TwoProd(x.A1, y.A0, p10, e10);
  double s1, t1, s2, t2;
  TwoSum(p01, p10, s1, t1);
  TwoSum(s1, e00, s2, t2);
  const double low = t1 + t2 + e01 + e10 + x.A0 * y.A2 + x.A1 * y.A1 + x.A2 * y.A0;
  TD r;
  double u;
  TwoSum(p00, s2, r.A0, u);
  TwoSum(u, low, r.A1, r.A2);
  return r;
}

// base^s by left-to-right binary powering, s >= 1. With a relative error
// delta per product, the result's is at most (s - 1) delta to first order.
template <class T>
T Power(const T& base, unsigned s)
{
  int top = 31;
  while (!(s >> top & 1u))
  {
    --top;
  }
  T r = base;
  for (int bit = top - 1; bit >= 0; --bit)
  {
    r = Mul(r, r);
    if (s >> bit & 1u)
    {
      r = Mul(r, base);
    }
  }
  return r;
}

// x (a regular MPFR number of at most 106 bits whose exponent keeps both
// parts normal) as hi + lo exactly: hi is the top 53 bits, lo the rest.
void Split(mpfr_srcptr x, double& hi, double& lo)
{
  const mpfr_prec_t p = mpfr_get_prec(x);
  const int n = static_cast<int>((p + 63) / 64);
  const auto* d = static_cast<const mp_limb_t*>(mpfr_custom_get_significand(x));
  const std::uint64_t top = d[n - 1];
  const std::uint64_t next = n >= 2 ? d[n - 2] : 0;
  const long ex = mpfr_get_exp(x); // x = 0.top next ... * 2^ex
  const std::uint64_t topHi = top & ~std::uint64_t(0x7FF);
  // The rest has at most p - 53 <= 53 significant bits: the conversion of
  // the 75-bit integer is exact.
  const unsigned __int128 rest = (static_cast<unsigned __int128>(top & 0x7FF) << 64) | next;
  hi = std::ldexp(static_cast<double>(topHi), static_cast<int>(ex - 64));
  lo = std::ldexp(static_cast<double>(rest), static_cast<int>(ex - 128));
  if (mpfr_signbit(x))
  {
    hi = -hi;
    lo = -lo;
  }
}

std::atomic<bool> Enabled{ true };

// The error-free products need a correctly rounded fma. Checked once, on
// values whose exact product is known (an emulator such as valgrind may
// compute fma in plain double precision); without one, RootPow declines.
bool FmaIsExact()
{
  volatile double a = 1.0 + 0x1p-30, c = -(1.0 + 0x1p-29);
  return std::fma(a, a, c) == 0x1p-60;
}
const bool FmaExact = FmaIsExact();
thread_local long long Answered = 0;

bool Usable(mpfr_srcptr v)
{
  return mpfr_regular_p(v) && mpfr_sgn(v) > 0 && mpfr_get_prec(v) <= 106 &&
    mpfr_get_exp(v) > -900 && mpfr_get_exp(v) < 900;
}

// Every e that can pass the s and sigma checks below (1/s for 3 <= s <= 1024,
// to 90 bits) lies in [2^-11, 2^-1): MPFR exponents -10..-1. The
// test rejects exponent 1 (s = 1) and 1/2 before any splitting.
bool PossibleRootExponent(mpfr_srcptr e)
{
  return mpfr_get_exp(e) >= -10 && mpfr_get_exp(e) <= -1;
}

// Error bounds, relative to the result (docs/numerics.md section 5.4).
constexpr double StaticBound = 0x1p-140; // derived: below 2^-147
constexpr double MaxRho = 0x1p-50;       // the second Newton step's residual
constexpr double MaxSigma = 0x1p-90;     // |e*s - 1|
} // namespace

void SetRootPowEnabled(bool enabled)
{
  Enabled.store(enabled);
}

long long RootPowAnsweredOnThisThread()
{
  return Answered;
}

namespace root_pow_detail
{
bool Approximate(double x0, double x1, double e0, double e1, Approximation& out)
{
  // The root index and sigma = e*s - 1 (a - 1 is exact, a lies in [1/2, 2]).
  const double sd = std::nearbyint(1.0 / e0);
  if (!(sd >= 3.0 && sd <= 1024.0))
  {
    return false;
  }
  const unsigned s = static_cast<unsigned>(sd);
  double a, ae, b, be;
  TwoProd(e0, sd, a, ae);
  TwoProd(e1, sd, b, be);
  const double sigma = (a - 1.0) + ae + b + be;
  if (!(std::fabs(sigma) <= MaxSigma))
  {
    return false;
  }

  // Step 1 (double-double): y1 = y0 (1 + rho0 / s), rho0 = x / y0^s - 1.
  const double y0 = std::pow(x0, 1.0 / sd);
  const DD p1 = Power(DD{ y0, 0.0 }, s);
  const double rho0 = ((x0 - p1.H) + (x1 - p1.L)) / p1.H;
  DD y1;
  TwoSum(y0, y0 * rho0 / sd, y1.H, y1.L);

  // Step 2 (triple-double): P = y1^s, rho1 = (x - P) / P, then
  // y2 = y1 (1 + rho1/s - (s-1)/(2 s^2) rho1^2); the series' remainder is
  // below |rho1|^3 / 2 <= 2^-151.
  const TD pw = Power(TD{ y1.H, y1.L, 0.0 }, s);
  if (!(pw.A0 > 0.5 * x0 && pw.A0 < 2.0 * x0))
  {
    return false; // step 1 did not converge (x0 - P0 would not be exact)
  }
  DD dd; // x - P: x0 - P0 is exact (Sterbenz), the rest is summed to 2^-156 |x|
  {
    const double d = x0 - pw.A0;
    double t, te;
    TwoSum(x1, -pw.A1, t, te);
    TwoSum(d, t, dd.H, dd.L);
    dd.L += te - pw.A2;
  }
  // rho1 = D / P in double-double (relative error about 2^-100).
  const double q0 = dd.H / pw.A0;
  const double rem = std::fma(-q0, pw.A0, dd.H) + dd.L - q0 * pw.A1;
  const double q1 = rem / pw.A0;
  if (!(std::fabs(q0) <= MaxRho))
  {
    return false;
  }
  // kappa = rho1 / s - (s - 1) / (2 s^2) rho1^2 in double-double.
  const double k0 = q0 / sd;
  const double c2 = (sd - 1.0) / (2.0 * sd * sd);
  const double k1 = (std::fma(-k0, sd, q0) + q1) / sd - c2 * (q0 * q0);
  // y1 * kappa (relative error about 2^-104 of a term below 2^-51 y).
  double m0, m0e;
  TwoProd(y1.H, k0, m0, m0e);
  const double m1 = m0e + y1.H * k1 + y1.L * k0;
  // y2 = y1 + y1 kappa as a triple-double.
  TD z;
  {
    double s0, t0, w, t1, t2;
    TwoSum(y1.H, m0, s0, t0);
    TwoSum(y1.L, t0, w, t1);
    TwoSum(s0, w, z.A0, t2);
    TwoSum(t2, t1 + m1, z.A1, z.A2);
  }

  // The factor x^(e - 1/s) = 1 + u + O(u^2), u = sigma / s * ln x with
  // ln x = log(x0) + x1/x0 (error below 2^-52 |ln x| + 2^-106).
  const double lnx = std::log(x0) + x1 / x0;
  const double uu = sigma / sd * lnx;
  {
    double n1, n2;
    TwoSum(z.A1, z.A0 * uu, n1, n2);
    z.A1 = n1;
    z.A2 += n2;
  }
  const double bound = StaticBound + std::fabs(uu) * 0x1p-48 + uu * uu + 0x1p-105 * std::fabs(sigma);

  out.Z[0] = z.A0;
  out.Z[1] = z.A1;
  out.Z[2] = z.A2;
  out.Bound = bound;
  return true;
}
} // namespace root_pow_detail

bool RootPow(mpfr_ptr r, mpfr_srcptr x, mpfr_srcptr e, mpfr_exp_t minExp, mpfr_exp_t maxExp,
  int* ternary)
{
  const mpfr_prec_t p = mpfr_get_prec(r);
  if (!FmaExact || !Enabled.load(std::memory_order_relaxed) || p < 54 || p > 106 || !Usable(e) ||
    !PossibleRootExponent(e) || !Usable(x))
  {
    return false;
  }
  double x0, x1, e0, e1;
  Split(x, x0, x1);
  Split(e, e0, e1);
  root_pow_detail::Approximation ap;
  if (!root_pow_detail::Approximate(x0, x1, e0, e1, ap))
  {
    return false;
  }
  const TD z{ ap.Z[0], ap.Z[1], ap.Z[2] };
  const double bound = ap.Bound;

  // Rounding test. The result's binade [2^k, 2^(k+1)) is z0's, except when
  // z0 is a power of two and the tail is negative: then it is the binade
  // below, whose grid z0 is on as well. (If the result is within the bound
  // of 2^k, f below is within the margin of 0 and the case is left to
  // MPFR.) A z0 just below 2^(k+1) keeps binade k: the tail is below half
  // its ulp, and a rounding up to 2^(k+1) is still a p-bit number.
  if (!(z.A0 > 0.0))
  {
    return false;
  }
  std::uint64_t zb;
  std::memcpy(&zb, &z.A0, sizeof zb);
  int k = std::ilogb(z.A0);
  if ((zb & 0xFFFFFFFFFFFFFull) == 0 && (z.A1 < 0.0 || (z.A1 == 0.0 && z.A2 < 0.0)))
  {
    --k;
  }
  const long mpfrExp = k + 1; // MPFR's exponent of a value in [2^k, 2^(k+1))
  if (mpfrExp < minExp || mpfrExp > maxExp)
  {
    return false;
  }
  // In units of the p-bit ulp q = 2^(k - p + 1): z0 is on the grid (its own
  // ulp is a multiple of q), the tail's integer part i1 and fraction f
  // (u1 - i1 is exact; f carries an error below 2^-52).
  const int qe = k - static_cast<int>(p) + 1;
  const double u1 = std::ldexp(z.A1, -qe), u2 = std::ldexp(z.A2, -qe);
  const double i1 = std::nearbyint(u1);
  const double f = (u1 - i1) + u2;
  // |y / q| < 2^p: the error bound in units of q, plus f's own error.
  const double margin = bound * std::ldexp(1.0, static_cast<int>(p)) + 0x1p-50;
  double n;
  int t;
  if (std::fabs(f) <= margin)
  {
    return false; // possibly exact (x = y^s): MPFR decides, with its ternary
  }
  if (std::fabs(f) < 0.5 - margin)
  {
    n = i1;
    t = f > 0 ? -1 : 1;
  }
  else if (f > 0.5 + margin && f < 1.0)
  {
    n = i1 + 1.0;
    t = 1;
  }
  else if (f < -0.5 - margin && f > -1.0)
  {
    n = i1 - 1.0;
    t = -1;
  }
  else
  {
    return false; // within the bound of a midpoint: undecidable here
  }
  // z0 + n q is a p-bit number: both MPFR operations are exact.
  mpfr_set_d(r, z.A0, MPFR_RNDN);
  const double tail = std::ldexp(n, qe);
  if (tail != 0.0)
  {
    mpfr_add_d(r, r, tail, MPFR_RNDN);
  }
  mpfr_set_inexflag(); // as mpfr_pow raises it for an inexact result
  *ternary = t;
  ++Answered;
  return true;
}

} // namespace pdvr
