#include "MpfrArithmetic.h"

#include <algorithm>

namespace pdvr
{

void ReleaseThreadCaches()
{
  mpfr_free_cache2(MPFR_FREE_LOCAL_CACHE);
}

void SetExponentRange(long emin, long emax)
{
  mpfr_set_emax(mpfr_get_emax_max());
  mpfr_set_emin(emin);
  mpfr_set_emax(emax);
}

MpfrExponentScope::MpfrExponentScope(const NumberFormat& f)
  : SavedEMin(mpfr_get_emin())
  , SavedEMax(mpfr_get_emax())
{
  SetExponentRange(f.EMin, f.EMax);
}

MpfrExponentScope::MpfrExponentScope(const StageFormats& f)
  : SavedEMin(mpfr_get_emin())
  , SavedEMax(mpfr_get_emax())
{
  long emin = f.Formats[0].EMin, emax = f.Formats[0].EMax;
  for (const auto& s : f.Formats)
  {
    emin = std::min(emin, s.EMin);
    emax = std::max(emax, s.EMax);
  }
  SetExponentRange(emin, emax);
}

MpfrExponentScope::~MpfrExponentScope()
{
  SetExponentRange(this->SavedEMin, this->SavedEMax);
}

void Rounding::Narrow(MpfrReal& r, int ternary) const
{
  const mpfr_exp_t emin = mpfr_get_emin(), emax = mpfr_get_emax();
  SetExponentRange(this->EMin, this->EMax);
  ternary = mpfr_check_range(r.get(), ternary, MPFR_RNDN);
  if (this->Subnormals)
  {
    mpfr_subnormalize(r.get(), ternary, MPFR_RNDN);
  }
  SetExponentRange(emin, emax);
}

void Rounding::DivDoubles(MpfrReal& r, double n, double d) const
{
  // Doubles are held exactly at 53 bits (inside the validated exponent range
  // for the finite, moderate values the ray caster passes here).
  MpfrReal nn(53), dd(53);
  mpfr_set_d(nn.get(), n, MPFR_RNDN);
  mpfr_set_d(dd.get(), d, MPFR_RNDN);
  this->Div(r, nn, dd);
}

double RoundToFormat(double x, const NumberFormat& f)
{
  MpfrExponentScope scope(f);
  MpfrReal r(f.Precision);
  Rounding(f).SetDouble(r, x);
  return r.ToDouble();
}

} // namespace pdvr
