#include "RayIntegrator.h"

#include "MpfrArithmetic.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstddef>
#include <limits>

namespace pdvr
{
namespace
{
// ---------------------------------------------------------------------------
// Back-ends. Each gives the operations the algorithm needs with MPFR's
// semantics; comparisons follow mpfr_cmp (0 for NaN operands).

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
  void Add(Value& r, const Value& a, const Value& b) { this->R.Add(r, a, b); }
  void Sub(Value& r, const Value& a, const Value& b) { this->R.Sub(r, a, b); }
  void Mul(Value& r, const Value& a, const Value& b) { this->R.Mul(r, a, b); }
  void Div(Value& r, const Value& a, const Value& b) { this->R.Div(r, a, b); }
  void Pow(Value& r, const Value& a, const Value& b) { this->R.Pow(r, a, b); }
  void OneMinus(Value& r, const Value& a) { this->R.OneMinus(r, a); }
  void SubInt(Value& r, const Value& a, long i) { this->R.SubInt(r, a, i); }
  void DivDoubles(Value& r, double n, double d) { this->R.DivDoubles(r, n, d); }
  static void SetZero(Value& r) { mpfr_set_zero(r.get(), 1); }
  static void SetOne(Value& r) { mpfr_set_ui(r.get(), 1, MPFR_RNDN); }
  static int Cmp(const Value& a, const Value& b) { return mpfr_cmp(a.get(), b.get()); }
  static int CmpOne(const Value& a) { return mpfr_cmp_ui(a.get(), 1); }
  static int Sign(const Value& a) { return mpfr_sgn(a.get()); }
  static bool IsZero(const Value& a) { return mpfr_zero_p(a.get()) != 0; }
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
  {
  }
  Value Make() const { return 0.0; }
  void Init(Value& v) const { v = 0.0; }
  void SetDouble(Value& r, double d) { r = this->K.template Set<KK>(d); }
  // Voxels were rounded into the interpolation format in PrepareScene.
  void Load(Value& r, double stored) { r = stored; }
  void Set(Value& r, const Value& a) { r = this->K.template Set<KK>(a); }
  static void Copy(Value& r, const Value& a) { r = a; }
  void Add(Value& r, const Value& a, const Value& b) { r = this->K.template Add<KK>(a, b); }
  void Sub(Value& r, const Value& a, const Value& b) { r = this->K.template Sub<KK>(a, b); }
  void Mul(Value& r, const Value& a, const Value& b) { r = this->K.template Mul<KK>(a, b); }
  void Div(Value& r, const Value& a, const Value& b) { r = this->K.template Div<KK>(a, b); }
  void Pow(Value& r, const Value& a, const Value& b) { r = this->K.template Pow<KK>(a, b); }
  void OneMinus(Value& r, const Value& a) { r = this->K.template Sub<KK>(1.0, a); }
  void SubInt(Value& r, const Value& a, long i) { r = this->K.template SubInt<KK>(a, i); }
  void DivDoubles(Value& r, double n, double d)
  {
    // Matches Rounding::DivDoubles: one correctly rounded quotient of the two
    // doubles (the fast Div needs format-number operands, so use MPFR here).
    MpfrReal rr(this->K.Format().Precision), nn(53), dd(53);
    mpfr_set_d(nn.get(), n, MPFR_RNDN);
    mpfr_set_d(dd.get(), d, MPFR_RNDN);
    Rounding(this->K.Format()).Div(rr, nn, dd);
    r = rr.ToDouble();
  }
  static void SetZero(Value& r) { r = 0.0; }
  static void SetOne(Value& r) { r = 1.0; }
  static int Cmp(Value a, Value b) { return (a > b) - (a < b); }
  static int CmpOne(Value a) { return (a > 1.0) - (a < 1.0); }
  static int Sign(Value a) { return (a > 0.0) - (a < 0.0); }
  static bool IsZero(Value a) { return a == 0.0; }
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
};

// ---------------------------------------------------------------------------
// The algorithm, once, over a back-end.

template <class Arith>
class Integrator final : public RayIntegrator
{
  using V = typename Arith::Value;

  // A classification function with its nodes held in the classification format.
  struct RoundedFunction
  {
    std::vector<V> X, Y;
    std::vector<V> DX, DY; // RN(x[j+1] - x[j]), RN(y[j+1] - y[j]) per segment
  };

public:
  Integrator(const PreparedScene& scene, const TransferFunctions& tf, const IntegrationSettings& s)
    : Scene(scene)
    , Settings(s)
    , APos(s.Formats[Stage::Position])
    , AInt(s.Formats[Stage::Interpolation])
    , ACls(s.Formats[Stage::Classification])
    , ACor(s.Formats[Stage::Correction])
    , ACmp(s.Formats[Stage::Compositing])
    , Sample(ACls.Make())
    , CDiff(ACls.Make())
    , CT(ACls.Make())
    , CProd(ACls.Make())
    , IDiff(AInt.Make())
    , IProd(AInt.Make())
    , Alpha(ACor.Make())
    , OneMinusAlpha(ACor.Make())
    , Powered(ACor.Make())
    , Corrected(ACor.Make())
    , Exponent(ACor.Make())
    , AlphaD(ACmp.Make())
    , Associated(ACmp.Make())
    , Transparency(ACmp.Make())
    , Product(ACmp.Make())
    , AccAlpha(ACmp.Make())
  {
    for (int k = 0; k < 3; ++k)
    {
      this->APos.Init(this->Pos[k]);
      this->APos.Init(this->Step[k]);
      this->AInt.Init(this->X[k]);
      this->AInt.Init(this->Frac[k]);
      this->ACmp.Init(this->Colour[k]);
      this->ACmp.Init(this->AccColour[k]);
      this->Dim[k] = std::max(scene.Volume.Dimensions[k], 1);
    }
    for (auto& c : this->Corner)
    {
      this->AInt.Init(c);
    }
    for (auto& c : this->Classified)
    {
      this->ACls.Init(c);
    }
    this->Functions.push_back(this->Round(tf.Opacity));
    for (const auto& c : tf.Colour)
    {
      this->Functions.push_back(this->Round(c));
    }
    this->Channels = static_cast<int>(tf.Colour.size());
    // The correction exponent d/d_r, one rounding (exactly 1 when s = 1).
    this->ACor.DivDoubles(this->Exponent, s.CorrectionNumerator, s.CorrectionDenominator);
    this->Skipping = s.EmptySpaceSkipping && !scene.Transparent.empty();
    const auto& F = s.Formats;
    this->SamePosInt = F[Stage::Position] == F[Stage::Interpolation];
    this->SameIntCls = F[Stage::Interpolation] == F[Stage::Classification];
    this->SameClsCor = F[Stage::Classification] == F[Stage::Correction];
    this->SameCorCmp = F[Stage::Correction] == F[Stage::Compositing];
    this->SameClsCmp = F[Stage::Classification] == F[Stage::Compositing];
  }

  long long Fallbacks() const override
  {
    return this->APos.Fallbacks() + this->AInt.Fallbacks() + this->ACls.Fallbacks() +
      this->ACor.Fallbacks() + this->ACmp.Fallbacks();
  }

  void Integrate(const RaySetup& ray, double rgba[4]) override
  {
    for (int c = 0; c < 3; ++c)
    {
      Arith::SetZero(this->AccColour[c]);
    }
    Arith::SetZero(this->AccAlpha);
    for (int k = 0; k < 3; ++k)
    {
      this->APos.SetDouble(this->Pos[k], ray.Entry[k]);
      this->APos.SetDouble(this->Step[k], ray.Step[k]);
    }
    long cell[3];
    for (long long n = 0; n < ray.Samples; ++n)
    {
      if (n > 0)
      {
        for (int k = 0; k < 3; ++k)
        {
          this->APos.Add(this->Pos[k], this->Pos[k], this->Step[k]);
        }
      }
      this->Locate(cell);
      if (this->Skipping && this->InTransparentBlock(cell))
      {
        ++this->Skipped;
        continue;
      }
      this->Interpolate(cell);
      // Classification (post-classified): opacity, then colour channels.
      for (size_t f = 0; f < this->Functions.size(); ++f)
      {
        this->Classify(this->Functions[f], this->Classified[f]);
      }
      // Opacity correction a_d = 1 - (1 - a)^(d/d_r).
      Convert(this->ACor, this->SameClsCor, this->Alpha, this->Classified[0]);
      this->ACor.OneMinus(this->OneMinusAlpha, this->Alpha);
      this->ACor.Pow(this->Powered, this->OneMinusAlpha, this->Exponent);
      this->ACor.OneMinus(this->Corrected, this->Powered);
      // Compositing, eqs. (2)-(3): T = 1 - A'; C' += T * (c * a_d); A' += T * a_d.
      Convert(this->ACmp, this->SameCorCmp, this->AlphaD, this->Corrected);
      this->ACmp.OneMinus(this->Transparency, this->AccAlpha);
      for (int c = 0; c < this->Channels; ++c)
      {
        Convert(this->ACmp, this->SameClsCmp, this->Colour[c], this->Classified[c + 1]);
        this->ACmp.Mul(this->Associated, this->Colour[c], this->AlphaD);
        this->ACmp.Mul(this->Product, this->Transparency, this->Associated);
        this->ACmp.Add(this->AccColour[c], this->AccColour[c], this->Product);
      }
      this->ACmp.Mul(this->Product, this->Transparency, this->AlphaD);
      this->ACmp.Add(this->AccAlpha, this->AccAlpha, this->Product);
      ++this->Samples;
      if (this->Settings.EarlyTermination && Arith::CmpOne(this->AccAlpha) == 0)
      {
        break;
      }
    }
    for (int c = 0; c < 3; ++c)
    {
      rgba[c] = Arith::ToDouble(this->AccColour[this->Channels == 1 ? 0 : c]);
    }
    rgba[3] = Arith::ToDouble(this->AccAlpha);
  }

private:
  RoundedFunction Round(const PiecewiseLinear& f)
  {
    RoundedFunction r;
    const size_t n = f.X.size();
    for (size_t j = 0; j < n; ++j)
    {
      r.X.push_back(this->ACls.Make());
      r.Y.push_back(this->ACls.Make());
      this->ACls.SetDouble(r.X[j], f.X[j]);
      this->ACls.SetDouble(r.Y[j], f.Y[j]);
    }
    for (size_t j = 0; j + 1 < n; ++j)
    {
      r.DX.push_back(this->ACls.Make());
      r.DY.push_back(this->ACls.Make());
      this->ACls.Sub(r.DX[j], r.X[j + 1], r.X[j]);
      this->ACls.Sub(r.DY[j], r.Y[j + 1], r.Y[j]);
    }
    return r;
  }

  // out = f(Sample): clamp outside the nodes; inside, with j the last node at
  // or below the sample, y_j + RN(RN(RN(v - x_j) / dx_j) * dy_j).
  void Classify(const RoundedFunction& f, V& out)
  {
    const size_t n = f.X.size();
    if (Arith::Cmp(this->Sample, f.X[0]) <= 0)
    {
      this->ACls.Set(out, f.Y[0]);
      return;
    }
    if (Arith::Cmp(this->Sample, f.X[n - 1]) >= 0)
    {
      this->ACls.Set(out, f.Y[n - 1]);
      return;
    }
    size_t lo = 0, hi = n - 1; // invariant: x[lo] <= v < x[hi]
    if (n <= 16)
    {
      // The same segment (the last node at or below v; nodes are sorted) by
      // counting, without data-dependent branches.
      for (size_t j = 1; j + 1 < n; ++j)
      {
        lo += static_cast<size_t>(Arith::Cmp(f.X[j], this->Sample) <= 0);
      }
      hi = lo + 1;
    }
    while (hi - lo > 1)
    {
      const size_t mid = (lo + hi) / 2;
      if (Arith::Cmp(f.X[mid], this->Sample) <= 0)
      {
        lo = mid;
      }
      else
      {
        hi = mid;
      }
    }
    if (Arith::IsZero(f.DX[lo]))
    {
      // Nodes merged by underflow of their difference: take the right value.
      this->ACls.Set(out, f.Y[lo + 1]);
      return;
    }
    this->ACls.Sub(this->CDiff, this->Sample, f.X[lo]);
    this->ACls.Div(this->CT, this->CDiff, f.DX[lo]);
    this->ACls.Mul(this->CProd, this->CT, f.DY[lo]);
    this->ACls.Add(out, f.Y[lo], this->CProd);
  }

  // RN into dest's format of a value from another stage: a plain copy when
  // the two stages share a format (the value is already a format number).
  static void Convert(Arith& dest, bool same, V& r, const V& a)
  {
    if (same)
    {
      Arith::Copy(r, a);
    }
    else
    {
      dest.Set(r, a);
    }
  }

  // The position in the interpolation format and the cell it falls in.
  void Locate(long cell[3])
  {
    for (int k = 0; k < 3; ++k)
    {
      Convert(this->AInt, this->SamePosInt, this->X[k], this->Pos[k]);
      long c = Arith::Floor(this->X[k]);
      cell[k] = std::min(std::max(c, 0L), std::max(this->Dim[k] - 2, 0L));
    }
  }

  bool InTransparentBlock(const long cell[3]) const
  {
    const PreparedScene& s = this->Scene;
    const int sh = s.BlockShift;
    const size_t b = static_cast<size_t>(cell[0] >> sh) +
      static_cast<size_t>(s.Blocks[0]) *
        (static_cast<size_t>(cell[1] >> sh) +
          static_cast<size_t>(s.Blocks[1]) * static_cast<size_t>(cell[2] >> sh));
    return s.Transparent[b] != 0;
  }

  double Voxel(long i, long j, long k) const
  {
    const size_t idx = static_cast<size_t>(i) +
      static_cast<size_t>(this->Dim[0]) *
        (static_cast<size_t>(j) + static_cast<size_t>(this->Dim[1]) * static_cast<size_t>(k));
    return this->Scene.Voxels[idx];
  }

  // r = RN(a + RN(f * RN(b - a))), in place into a.
  void Lerp(V& a, const V& b, const V& f)
  {
    this->AInt.Sub(this->IDiff, b, a);
    this->AInt.Mul(this->IProd, f, this->IDiff);
    this->AInt.Add(a, a, this->IProd);
  }

  // Trilinear interpolation at the current position into Sample.
  void Interpolate(const long cell[3])
  {
    long i1[3];
    for (int k = 0; k < 3; ++k)
    {
      i1[k] = std::min(cell[k] + 1, this->Dim[k] - 1);
      this->AInt.SubInt(this->Frac[k], this->X[k], cell[k]);
      // Clamp to [0, 1]: positions outside the box (rounding at low p) take
      // the boundary value.
      if (Arith::Sign(this->Frac[k]) < 0)
      {
        Arith::SetZero(this->Frac[k]);
      }
      else if (Arith::CmpOne(this->Frac[k]) > 0)
      {
        Arith::SetOne(this->Frac[k]);
      }
    }
    // Corners in order (x, y, z) bit 0 = x, bit 1 = y, bit 2 = z.
    for (int c = 0; c < 8; ++c)
    {
      const long x = (c & 1) ? i1[0] : cell[0];
      const long y = (c & 2) ? i1[1] : cell[1];
      const long z = (c & 4) ? i1[2] : cell[2];
      this->AInt.Load(this->Corner[c], this->Voxel(x, y, z));
    }
    // Along x: (y0,z0) (y1,z0) (y0,z1) (y1,z1); then y; then z.
    this->Lerp(this->Corner[0], this->Corner[1], this->Frac[0]);
    this->Lerp(this->Corner[2], this->Corner[3], this->Frac[0]);
    this->Lerp(this->Corner[4], this->Corner[5], this->Frac[0]);
    this->Lerp(this->Corner[6], this->Corner[7], this->Frac[0]);
    this->Lerp(this->Corner[0], this->Corner[2], this->Frac[1]);
    this->Lerp(this->Corner[4], this->Corner[6], this->Frac[1]);
    this->Lerp(this->Corner[0], this->Corner[4], this->Frac[2]);
    Convert(this->ACls, this->SameIntCls, this->Sample, this->Corner[0]);
  }

  const PreparedScene& Scene;
  IntegrationSettings Settings;
  Arith APos, AInt, ACls, ACor, ACmp;
  long Dim[3];
  int Channels = 1;
  bool Skipping = false;
  bool SamePosInt, SameIntCls, SameClsCor, SameCorCmp, SameClsCmp;
  std::vector<RoundedFunction> Functions;
  std::array<V, 3> Pos, Step, X, Frac;
  std::array<V, 8> Corner;
  V Sample, CDiff, CT, CProd;
  V IDiff, IProd;
  std::array<V, 4> Classified; // opacity, then 1 or 3 colour channels
  V Alpha, OneMinusAlpha, Powered, Corrected, Exponent;
  V AlphaD;
  std::array<V, 3> Colour;
  V Associated, Transparency, Product;
  std::array<V, 3> AccColour;
  V AccAlpha;
};

// ---------------------------------------------------------------------------
// Scene preparation.

// RN of a double into a format, exactly, on whichever back-end can do it.
class DoubleRounder
{
public:
  explicit DoubleRounder(const NumberFormat& f)
    : F(f)
    , Fast(ChooseKernel(f) != Kernel::Mpfr)
    , K(f)
    , R(f.Precision)
    , Rnd(f)
  {
  }
  // Only valid inside an MpfrExponentScope covering f.
  double operator()(double x)
  {
    if (this->Fast)
    {
      return this->K.Set(x);
    }
    // A double has 53 significant bits: at p >= 53, well inside the normal
    // range, rounding leaves it unchanged.
    const double ax = std::fabs(x);
    if (this->F.Precision >= 53 &&
      (x == 0.0 ||
        (ax >= std::ldexp(1.0, static_cast<int>(std::max(this->F.EMin + this->F.Precision, -1000L))) &&
          ax < std::ldexp(1.0, static_cast<int>(std::min(this->F.EMax - 1, 1000L))))))
    {
      return x;
    }
    this->Rnd.SetDouble(this->R, x);
    return this->R.ToDouble();
  }

private:
  NumberFormat F;
  bool Fast;
  FastFormat K;
  MpfrReal R;
  Rounding Rnd;
};

// The open interval of sample values (in the classification format) whose
// opacity classifies to exactly 0, for each run of zero-valued nodes.
struct ZeroRun
{
  double Low, High;      // -inf / +inf when the run reaches an end node
  double NodeMagnitude;  // largest |x| among the run's nodes
};

std::vector<ZeroRun> ZeroOpacityRuns(const PiecewiseLinear& opacity, DoubleRounder& cls)
{
  std::vector<ZeroRun> runs;
  const size_t n = opacity.X.size();
  std::vector<double> x(n), y(n);
  for (size_t j = 0; j < n; ++j)
  {
    x[j] = cls(opacity.X[j]);
    y[j] = cls(opacity.Y[j]);
  }
  const double inf = std::numeric_limits<double>::infinity();
  size_t j = 0;
  while (j < n)
  {
    if (y[j] != 0.0)
    {
      ++j;
      continue;
    }
    size_t b = j;
    while (b + 1 < n && y[b + 1] == 0.0)
    {
      ++b;
    }
    // Inside (x_a, x_b) the search lands on a segment of the run, whose
    // dy is 0, so the value is y_a + RN(t * 0) = 0. At the ends the clamped
    // value is used (v <= x_0 or v >= x_{n-1}).
    double mag = 0.0;
    for (size_t k = j; k <= b; ++k)
    {
      mag = std::max(mag, std::fabs(x[k]));
    }
    runs.push_back({ j == 0 ? -inf : x[j], b == n - 1 ? inf : x[b], mag });
    j = b + 1;
  }
  return runs;
}

// Bounds on a rounded trilinear interpolation of values in [lo, hi]: each
// lerp RN(a + RN(f * RN(b - a))) with f in [0, 1] errs from the exact lerp by
// at most u (M + 3.5 D) + 4 eta (u = 2^-p, eta the largest absolute error of
// an underflow, M the largest magnitude, D = hi - lo); three levels. Doubled,
// plus a term for this double computation's own rounding. The bound assumes
// no overflow: returns false when an intermediate (at most M + 2D) could
// reach the format's overflow threshold.
bool WidenForInterpolation(const NumberFormat& f, double& lo, double& hi)
{
  const double limit = std::ldexp(1.0, static_cast<int>(std::min(f.EMax - 1, 1020L)));
  const double u = std::ldexp(1.0, -std::min(f.Precision, 1074));
  const double eta = std::ldexp(1.0, static_cast<int>(std::max(f.EMin - 1, -1074L)));
  for (int level = 0; level < 3; ++level)
  {
    const double m = std::max(std::fabs(lo), std::fabs(hi));
    const double d = hi - lo;
    const double e = 2.0 * (u * (m + 3.5 * d) + 4.0 * eta) + 0x1p-50 * m;
    lo -= e;
    hi += e;
    if (!(m + 2.0 * (hi - lo) < limit))
    {
      return false;
    }
  }
  return true;
}
} // namespace

const char* BackendName(Backend b)
{
  switch (b)
  {
    case Backend::Automatic:
      return "automatic";
    case Backend::Mpfr:
      return "mpfr";
    case Backend::Fast:
      return "fast";
  }
  return "unknown";
}

std::string PrepareScene(const VolumeSamples& volume, const TransferFunctions& tf,
  const IntegrationSettings& settings, PreparedScene* scene)
{
  PreparedScene& s = *scene;
  s = PreparedScene();
  s.Volume = volume;
  bool allFast = true;
  for (int i = 0; i < NumberOfStages; ++i)
  {
    s.Kernels[i] = ChooseKernel(settings.Formats.Formats[i]);
    allFast = allFast && s.Kernels[i] != Kernel::Mpfr;
  }
  if (settings.Arithmetic == Backend::Fast && !allFast)
  {
    return "the fast back-end cannot emulate a stage with p > 53 or an exponent range beyond "
           "binary64's; use the automatic or MPFR back-end";
  }
  s.Chosen = (settings.Arithmetic == Backend::Mpfr || !allFast) ? Backend::Mpfr : Backend::Fast;
  if (s.Chosen == Backend::Mpfr)
  {
    for (auto& k : s.Kernels)
    {
      k = Kernel::Mpfr;
    }
  }

  MpfrExponentScope scope(settings.Formats);
  const NumberFormat& fint = settings.Formats[Stage::Interpolation];
  const size_t dims[3] = { static_cast<size_t>(std::max(volume.Dimensions[0], 1)),
    static_cast<size_t>(std::max(volume.Dimensions[1], 1)),
    static_cast<size_t>(std::max(volume.Dimensions[2], 1)) };
  const size_t count = dims[0] * dims[1] * dims[2];

  // Voxels rounded into the interpolation format, once, exactly as the MPFR
  // path rounds each corner it loads. Kept for the fast back-end; for MPFR
  // only while the blocks are built.
  const bool needRounded = s.Chosen == Backend::Fast || settings.EmptySpaceSkipping;
  bool identity = s.Chosen == Backend::Fast && s.Kernels[1] == Kernel::NativeDouble;
  if (needRounded)
  {
    DoubleRounder round(fint);
    s.RoundedStorage.resize(count);
    identity = true;
    for (size_t i = 0; i < count; ++i)
    {
      const double v = volume.Values[i];
      const double r = round(v);
      identity = identity && (r == v || (std::isnan(r) && std::isnan(v)));
      s.RoundedStorage[i] = r;
    }
  }
  const double* rounded = needRounded ? s.RoundedStorage.data() : volume.Values;

  if (settings.EmptySpaceSkipping)
  {
    // Skipping needs c * 0 = +-0 for every colour, so colours must stay finite.
    DoubleRounder cls(settings.Formats[Stage::Classification]);
    const long emaxColour = std::min(settings.Formats[Stage::Classification].EMax,
      settings.Formats[Stage::Compositing].EMax);
    const double colourLimit = std::ldexp(1.0, static_cast<int>(std::min(emaxColour - 2, 1000L)));
    bool coloursFinite = true;
    for (const auto& c : tf.Colour)
    {
      for (double y : c.Y)
      {
        coloursFinite = coloursFinite && std::fabs(cls(y)) <= colourLimit;
      }
    }
    const std::vector<ZeroRun> runs = ZeroOpacityRuns(tf.Opacity, cls);
    const double clsLimit = std::ldexp(
      1.0, static_cast<int>(std::min(settings.Formats[Stage::Classification].EMax - 1, 1020L)));
    if (coloursFinite && !runs.empty())
    {
      const int B = 1 << s.BlockShift;
      size_t cells[3];
      for (int k = 0; k < 3; ++k)
      {
        cells[k] = dims[k] > 1 ? dims[k] - 1 : 1;
        s.Blocks[k] = static_cast<int>((cells[k] + B - 1) / B);
      }
      s.Transparent.assign(
        static_cast<size_t>(s.Blocks[0]) * s.Blocks[1] * s.Blocks[2], 0);
      for (int bz = 0; bz < s.Blocks[2]; ++bz)
      {
        for (int by = 0; by < s.Blocks[1]; ++by)
        {
          for (int bx = 0; bx < s.Blocks[0]; ++bx)
          {
            // Voxels the block's cells can read: [bB, bB + B] per axis.
            const int b[3] = { bx, by, bz };
            size_t lo[3], hi[3];
            for (int k = 0; k < 3; ++k)
            {
              lo[k] = static_cast<size_t>(b[k]) * B;
              hi[k] = std::min(lo[k] + B, dims[k] - 1);
            }
            double vmin = std::numeric_limits<double>::infinity(), vmax = -vmin;
            bool finite = true;
            for (size_t z = lo[2]; z <= hi[2]; ++z)
            {
              for (size_t y = lo[1]; y <= hi[1]; ++y)
              {
                for (size_t x = lo[0]; x <= hi[0]; ++x)
                {
                  const double v = rounded[x + dims[0] * (y + dims[1] * z)];
                  finite = finite && std::isfinite(v);
                  vmin = std::min(vmin, v);
                  vmax = std::max(vmax, v);
                }
              }
            }
            if (!finite)
            {
              continue;
            }
            if (!WidenForInterpolation(fint, vmin, vmax))
            {
              continue;
            }
            // The sample is RN_cls of a value in [vmin, vmax]; rounding is
            // monotonic, so it lies in [RN(vmin), RN(vmax)]. Inside a run,
            // v - x_j must not overflow the classification format either.
            const double rlo = cls(vmin), rhi = cls(vmax);
            const double sampleMagnitude = std::max(std::fabs(rlo), std::fabs(rhi));
            for (const ZeroRun& run : runs)
            {
              if (rlo > run.Low && rhi < run.High &&
                sampleMagnitude + run.NodeMagnitude < clsLimit)
              {
                s.Transparent[bx + static_cast<size_t>(s.Blocks[0]) * (by + static_cast<size_t>(s.Blocks[1]) * bz)] = 1;
                ++s.TransparentBlocks;
                break;
              }
            }
          }
        }
      }
      if (s.TransparentBlocks == 0)
      {
        s.Transparent.clear();
      }
    }
  }

  if (s.Chosen == Backend::Fast && !identity)
  {
    s.Voxels = s.RoundedStorage.data();
  }
  else
  {
    // MPFR rounds on load; or the rounding changed no voxel.
    s.Voxels = volume.Values;
    std::vector<double>().swap(s.RoundedStorage);
  }
  return std::string();
}

std::unique_ptr<RayIntegrator> MakeRayIntegrator(
  const PreparedScene& scene, const TransferFunctions& tf, const IntegrationSettings& settings)
{
  if (scene.Chosen == Backend::Fast)
  {
    // One compiled kernel when all stages share it (the common case), else
    // a per-operation switch.
    const Kernel k = scene.Kernels[0];
    const bool uniform = std::all_of(
      scene.Kernels.begin(), scene.Kernels.end(), [k](Kernel x) { return x == k; });
    if (uniform && k == Kernel::NativeDouble)
    {
      return std::unique_ptr<RayIntegrator>(
        new Integrator<FastArith<Kernel::NativeDouble>>(scene, tf, settings));
    }
    if (uniform && k == Kernel::NativeFloat)
    {
      return std::unique_ptr<RayIntegrator>(
        new Integrator<FastArith<Kernel::NativeFloat>>(scene, tf, settings));
    }
    if (uniform && k == Kernel::RoundedDouble)
    {
      return std::unique_ptr<RayIntegrator>(
        new Integrator<FastArith<Kernel::RoundedDouble>>(scene, tf, settings));
    }
    if (uniform && k == Kernel::ErrorFreeDouble)
    {
      return std::unique_ptr<RayIntegrator>(
        new Integrator<FastArith<Kernel::ErrorFreeDouble>>(scene, tf, settings));
    }
    return std::unique_ptr<RayIntegrator>(new Integrator<FastArith<AnyKernel>>(scene, tf, settings));
  }
  return std::unique_ptr<RayIntegrator>(new Integrator<MpfrArith>(scene, tf, settings));
}

} // namespace pdvr
