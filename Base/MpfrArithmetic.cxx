#include "MpfrArithmetic.h"

namespace pdvr
{

MpfrExponentScope::MpfrExponentScope(const NumberFormat& f)
  : SavedEMin(mpfr_get_emin())
  , SavedEMax(mpfr_get_emax())
{
  // Widen first so that setting emin never meets a smaller current emax.
  mpfr_set_emax(mpfr_get_emax_max());
  mpfr_set_emin(f.EMin);
  mpfr_set_emax(f.EMax);
}

MpfrExponentScope::~MpfrExponentScope()
{
  mpfr_set_emax(mpfr_get_emax_max());
  mpfr_set_emin(this->SavedEMin);
  mpfr_set_emax(this->SavedEMax);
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
  Rounding(f.Subnormals).SetDouble(r, x);
  return r.ToDouble();
}

} // namespace pdvr
