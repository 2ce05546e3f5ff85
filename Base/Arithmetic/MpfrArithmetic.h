// Rounded arithmetic on MPFR numbers: every operation is one correctly rounded
// (round-to-nearest-even) MPFR call at the destination's precision, followed by
// gradual underflow when the format asks for subnormals. This is the ground
// truth every faster back-end must reproduce bit for bit.
#pragma once

#include "NumberFormat.h"
#include "RootPow.h"

#include <mpfr.h>

namespace pdvr
{

// Sets MPFR's exponent range for the calling thread and restores it on exit.
// MPFR keeps emin/emax per thread, so every worker thread needs its own scope,
// opened before any number it uses is created.
class MpfrExponentScope
{
public:
  explicit MpfrExponentScope(const NumberFormat& f);
  // The union of all stages' ranges; narrower stages are then brought into
  // their own range after each operation (see Rounding).
  explicit MpfrExponentScope(const StageFormats& f);
  ~MpfrExponentScope();
  MpfrExponentScope(const MpfrExponentScope&) = delete;
  MpfrExponentScope& operator=(const MpfrExponentScope&) = delete;

private:
  void Set(long emin, long emax);
  mpfr_exp_t SavedEMin;
  mpfr_exp_t SavedEMax;
};

// Frees the calling thread's MPFR caches (constants such as log 2 that
// mpfr_pow computes once per thread). Worker threads call it before they
// end; otherwise each thread's cache would be lost when it exits.
void ReleaseThreadCaches();

// Sets the calling thread's exponent range (widening first, so that emin is
// never set above the current emax).
void SetExponentRange(long emin, long emax);

// An MPFR number that owns its storage (cleared on every path, RAII).
class MpfrReal
{
public:
  explicit MpfrReal(int precision = 53) { mpfr_init2(V, precision); }
  ~MpfrReal() { mpfr_clear(V); }
  MpfrReal(const MpfrReal&) = delete;
  MpfrReal& operator=(const MpfrReal&) = delete;
  MpfrReal(MpfrReal&& o) noexcept
  {
    mpfr_init2(V, mpfr_get_prec(o.V));
    mpfr_swap(V, o.V);
  }

  void SetPrecision(int p) { mpfr_set_prec(V, p); }
  int Precision() const { return static_cast<int>(mpfr_get_prec(V)); }
  double ToDouble() const { return mpfr_get_d(V, MPFR_RNDN); }

  mpfr_ptr get() { return V; }
  mpfr_srcptr get() const { return V; }

private:
  mpfr_t V;
};

// Applies the format's rounding rules after each MPFR call. When the thread's
// range is wider than the format's (stages with different ranges), the
// result is brought into the format's range with mpfr_check_range, which
// uses the ternary value so that no double rounding occurs. Construct it
// under the exponent scope it will be used in (that is when it compares the
// two ranges, so that each operation need not read MPFR's thread-local state).
class Rounding
{
public:
  explicit Rounding(const NumberFormat& f)
    : Subnormals(f.Subnormals)
    , EMin(f.EMin)
    , EMax(f.EMax)
    , NeedsNarrowing(mpfr_get_emin() != f.EMin || mpfr_get_emax() != f.EMax)
  {
  }

  // r = RN(a + b) etc.; r's precision is the stage's precision.
  void Add(MpfrReal& r, const MpfrReal& a, const MpfrReal& b) const
  {
    this->Fix(r, mpfr_add(r.get(), a.get(), b.get(), MPFR_RNDN));
  }
  void Sub(MpfrReal& r, const MpfrReal& a, const MpfrReal& b) const
  {
    this->Fix(r, mpfr_sub(r.get(), a.get(), b.get(), MPFR_RNDN));
  }
  void Mul(MpfrReal& r, const MpfrReal& a, const MpfrReal& b) const
  {
    this->Fix(r, mpfr_mul(r.get(), a.get(), b.get(), MPFR_RNDN));
  }
  void Div(MpfrReal& r, const MpfrReal& a, const MpfrReal& b) const
  {
    this->Fix(r, mpfr_div(r.get(), a.get(), b.get(), MPFR_RNDN));
  }
  void Sqrt(MpfrReal& r, const MpfrReal& a) const
  {
    this->Fix(r, mpfr_sqrt(r.get(), a.get(), MPFR_RNDN));
  }
  void Pow(MpfrReal& r, const MpfrReal& a, const MpfrReal& b) const
  {
    // x^(1/2) of a positive regular x is the correctly rounded sqrt(x), the
    // same value and ternary as mpfr_pow's, at a fraction of its cost (s = 2,
    // the CLI's default rate). Zeros, infinities, negatives and NaN keep
    // pow's own rules (pow(-0, 1/2) = +0 while sqrt(-0) = -0).
    if (mpfr_regular_p(a.get()) && mpfr_sgn(a.get()) > 0 && mpfr_cmp_ui_2exp(b.get(), 1, -1) == 0)
    {
      this->Fix(r, mpfr_sqrt(r.get(), a.get(), MPFR_RNDN));
      return;
    }
    // Exponents 1/s above 53 bits (the landscapes' p = 100 references):
    // RootPow gives mpfr_pow's value, ternary and inexact flag at a tenth of
    // its cost, or declines. It is called only where the result lies in the
    // format's normal range, so that Fix changes nothing.
    int t = 0;
    if (r.Precision() > 53 &&
      RootPow(r.get(), a.get(), b.get(), this->Subnormals ? this->EMin + r.Precision() : this->EMin,
        this->EMax, &t))
    {
      this->Fix(r, t);
      return;
    }
    this->Fix(r, mpfr_pow(r.get(), a.get(), b.get(), MPFR_RNDN));
  }
  // r = RN(1 - a): the operation behind the paper's flat 0 dB region.
  void OneMinus(MpfrReal& r, const MpfrReal& a) const
  {
    this->Fix(r, mpfr_ui_sub(r.get(), 1, a.get(), MPFR_RNDN));
  }
  // r = RN(a - i) for an integer i (the fractional part in interpolation).
  void SubInt(MpfrReal& r, const MpfrReal& a, long i) const
  {
    this->Fix(r, mpfr_sub_si(r.get(), a.get(), i, MPFR_RNDN));
  }
  // Conversions into r's precision (the rounding at stage boundaries).
  void Set(MpfrReal& r, const MpfrReal& a) const
  {
    this->Fix(r, mpfr_set(r.get(), a.get(), MPFR_RNDN));
  }
  void SetDouble(MpfrReal& r, double d) const
  {
    this->Fix(r, mpfr_set_d(r.get(), d, MPFR_RNDN));
  }
  // r = RN(n / d) of two doubles, one rounding.
  void DivDoubles(MpfrReal& r, double n, double d) const;

private:
  void Fix(MpfrReal& r, int ternary) const
  {
    if (this->NeedsNarrowing)
    {
      this->Narrow(r, ternary);
    }
    else if (this->Subnormals)
    {
      mpfr_subnormalize(r.get(), ternary, MPFR_RNDN);
    }
  }
  void Narrow(MpfrReal& r, int ternary) const;

  bool Subnormals;
  long EMin, EMax;
  bool NeedsNarrowing;
};

// Rounds a double to the given format through MPFR (for tests and docs).
double RoundToFormat(double x, const NumberFormat& f);

} // namespace pdvr
