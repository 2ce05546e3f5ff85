// Private to Base/Render's scalar integrator (RayIntegrator.cxx): its two
// arithmetic back-ends. Each gives the operations the algorithm needs with
// MPFR's semantics; comparisons follow mpfr_cmp (0 for NaN operands).
#pragma once

#include "FastArithmetic.h"
#include "MpfrArithmetic.h"
#include "NumberFormat.h"
#include "RayIntegratorSimd.h"

#include <memory>

namespace pdvr
{
namespace integrator
{

class MpfrArith
{
public:
  using Value = MpfrReal;
  explicit MpfrArith(const NumberFormat& f)
    : P(f.Precision)
    , R(f)
  {
  }
  Value Make() const { return MpfrReal(this->P); }
  void Init(Value& v) const { v.SetPrecision(this->P); }
  void SetDouble(Value& r, double d) { this->R.SetDouble(r, d); }
  // Voxels are stored unrounded; rounding into the format happens on load.
  void Load(Value& r, double stored) { this->R.SetDouble(r, stored); }
  void Set(Value& r, const Value& a) { this->R.Set(r, a); }
  static void Copy(Value& r, const Value& a) { mpfr_set(r.get(), a.get(), MPFR_RNDN); }
  // a - i when it is known to be exact (mpfr_sub_si is then exact too).
  static void SubIntExact(Value& r, const Value& a, long i) { mpfr_sub_si(r.get(), a.get(), i, MPFR_RNDN); }
  void Add(Value& r, const Value& a, const Value& b) { this->R.Add(r, a, b); }
  void Sub(Value& r, const Value& a, const Value& b) { this->R.Sub(r, a, b); }
  void Mul(Value& r, const Value& a, const Value& b) { this->R.Mul(r, a, b); }
  void Div(Value& r, const Value& a, const Value& b) { this->R.Div(r, a, b); }
  void Pow(Value& r, const Value& a, const Value& b) { this->R.Pow(r, a, b); }
  void Sqrt(Value& r, const Value& a) { this->R.Sqrt(r, a); }
  static void Neg(Value& r, const Value& a) { mpfr_neg(r.get(), a.get(), MPFR_RNDN); }
  void OneMinus(Value& r, const Value& a) { this->R.OneMinus(r, a); }
  void SubInt(Value& r, const Value& a, long i) { this->R.SubInt(r, a, i); }
  void DivDoubles(Value& r, double n, double d) { this->R.DivDoubles(r, n, d); }
  static void SetZero(Value& r) { mpfr_set_zero(r.get(), 1); }
  static void SetOne(Value& r) { mpfr_set_ui(r.get(), 1, MPFR_RNDN); }
  static int Cmp(const Value& a, const Value& b) { return mpfr_cmp(a.get(), b.get()); }
  static int CmpOne(const Value& a) { return mpfr_cmp_ui(a.get(), 1); }
  static int CmpHalf(const Value& a) { return mpfr_cmp_d(a.get(), 0.5); }
  static int Sign(const Value& a) { return mpfr_sgn(a.get()); }
  static bool IsZero(const Value& a) { return mpfr_zero_p(a.get()) != 0; }
  static bool IsFinite(const Value& a) { return mpfr_number_p(a.get()) != 0; }
  static bool SignBit(const Value& a) { return mpfr_signbit(a.get()) != 0; }
  static long Floor(const Value& a) { return mpfr_get_si(a.get(), MPFR_RNDD); }
  static double ToDouble(const Value& a) { return a.ToDouble(); }
  long long Fallbacks() const { return 0; }

private:
  int P;
  Rounding R;
};

// KK: the kernel every stage uses, fixed at compile time, or AnyKernel.
template <Kernel KK>
class FastArith
{
public:
  using Value = double;
  explicit FastArith(const NumberFormat& f)
    : K(f)
    , WidePow(MakeOneLanePow(this->K))
  {
  }
  Value Make() const { return 0.0; }
  void Init(Value& v) const { v = 0.0; }
  PDVR_ALWAYS_INLINE void SetDouble(Value& r, double d) { r = this->K.template Set<KK>(d); }
  // A voxel the interpolation format holds exactly (else the integrator
  // rounds it with SetDouble: PreparedScene::RoundOnLoad).
  PDVR_ALWAYS_INLINE void Load(Value& r, double stored) { r = stored; }
  PDVR_ALWAYS_INLINE void Set(Value& r, const Value& a) { r = this->K.template Set<KK>(a); }
  static void Copy(Value& r, const Value& a) { r = a; }
  static void SubIntExact(Value& r, const Value& a, long i) { r = a - static_cast<double>(i); }
  PDVR_ALWAYS_INLINE void Add(Value& r, const Value& a, const Value& b) { r = this->K.template Add<KK>(a, b); }
  PDVR_ALWAYS_INLINE void Sub(Value& r, const Value& a, const Value& b) { r = this->K.template Sub<KK>(a, b); }
  PDVR_ALWAYS_INLINE void Mul(Value& r, const Value& a, const Value& b) { r = this->K.template Mul<KK>(a, b); }
  PDVR_ALWAYS_INLINE void Div(Value& r, const Value& a, const Value& b) { r = this->K.template Div<KK>(a, b); }
  // Above 40 bits the vector pow on one lane first (where it answers, its
  // value is mpfr_pow's, as the kernel's is); exponents 1 and 1/2 keep the
  // kernel's shortcuts.
  PDVR_ALWAYS_INLINE void Pow(Value& r, const Value& a, const Value& b)
  {
    if (this->WidePow && b != 1.0 && b != 0.5 && this->WidePow->Round(a, b, &r))
    {
      return;
    }
    r = this->K.template Pow<KK>(a, b);
  }
  PDVR_ALWAYS_INLINE void Sqrt(Value& r, const Value& a) { r = this->K.template Sqrt<KK>(a); }
  static void Neg(Value& r, const Value& a) { r = -a; }
  PDVR_ALWAYS_INLINE void OneMinus(Value& r, const Value& a) { r = this->K.template Sub<KK>(1.0, a); }
  PDVR_ALWAYS_INLINE void SubInt(Value& r, const Value& a, long i) { r = this->K.template SubInt<KK>(a, i); }
  void DivDoubles(Value& r, double n, double d)
  {
    // Once per integrator, and the fast Div needs format-number operands: the
    // MPFR path's own routine.
    MpfrReal rr(this->K.Format().Precision);
    Rounding(this->K.Format()).DivDoubles(rr, n, d);
    r = rr.ToDouble();
  }
  static void SetZero(Value& r) { r = 0.0; }
  static void SetOne(Value& r) { r = 1.0; }
  static int Cmp(Value a, Value b) { return (a > b) - (a < b); }
  static int CmpOne(Value a) { return (a > 1.0) - (a < 1.0); }
  static int CmpHalf(Value a) { return (a > 0.5) - (a < 0.5); }
  static int Sign(Value a) { return (a > 0.0) - (a < 0.0); }
  static bool IsZero(Value a) { return a == 0.0; }
  static bool IsFinite(Value a) { return std::isfinite(a); }
  static bool SignBit(Value a) { return std::signbit(a); }
  static long Floor(Value a)
  {
    // mpfr_get_si(RNDD): NaN gives 0, out-of-range values saturate.
    if (std::isnan(a))
    {
      return 0;
    }
    if (!(a > -0x1p62 && a < 0x1p62))
    {
      return a < 0.0 ? LONG_MIN : LONG_MAX;
    }
    // Truncate, then step down for negative non-integers (no libm call).
    const long t = static_cast<long>(a);
    return t - (static_cast<double>(t) > a);
  }
  static double ToDouble(Value a) { return a; }
  long long Fallbacks() const { return this->K.Fallbacks(); }

private:
  FastFormat K;
  std::shared_ptr<const OneLanePow> WidePow; // 41 <= p <= 53 with AVX2, else null
};

} // namespace integrator
} // namespace pdvr
