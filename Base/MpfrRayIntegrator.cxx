#include "MpfrRayIntegrator.h"

#include <algorithm>
#include <cstddef>

namespace pdvr
{
namespace
{
// A classification function with its nodes held in the classification format.
struct RoundedFunction
{
  std::vector<MpfrReal> X, Y;
  std::vector<MpfrReal> DX, DY; // RN(x[j+1] - x[j]), RN(y[j+1] - y[j]) per segment
};

std::vector<MpfrReal> MakeReals(size_t n, int precision)
{
  std::vector<MpfrReal> v;
  v.reserve(n);
  for (size_t i = 0; i < n; ++i)
  {
    v.emplace_back(precision);
  }
  return v;
}
} // namespace

struct MpfrRayIntegrator::Impl
{
  Impl(const VolumeSamples& volume, const TransferFunctions& tf, const IntegrationSettings& s)
    : Volume(volume)
    , Settings(s)
    , Rnd(s.Formats[Stage::Position].Subnormals)
    , PPos(s.Formats[Stage::Position].Precision)
    , PInt(s.Formats[Stage::Interpolation].Precision)
    , PCls(s.Formats[Stage::Classification].Precision)
    , PCor(s.Formats[Stage::Correction].Precision)
    , PCmp(s.Formats[Stage::Compositing].Precision)
    , Pos(MakeReals(3, PPos))
    , Step(MakeReals(3, PPos))
    , X(PInt)
    , Frac(MakeReals(3, PInt))
    , Corner(MakeReals(8, PInt))
    , IDiff(PInt)
    , IProd(PInt)
    , Sample(PCls)
    , CDiff(PCls)
    , CT(PCls)
    , CProd(PCls)
    , Classified(MakeReals(4, PCls))
    , Alpha(PCor)
    , OneMinusAlpha(PCor)
    , Powered(PCor)
    , Corrected(PCor)
    , Exponent(PCor)
    , AlphaD(PCmp)
    , Colour(MakeReals(3, PCmp))
    , Associated(PCmp)
    , Transparency(PCmp)
    , Product(PCmp)
    , AccColour(MakeReals(3, PCmp))
    , AccAlpha(PCmp)
  {
    this->Functions.push_back(this->Round(tf.Opacity));
    for (const auto& c : tf.Colour)
    {
      this->Functions.push_back(this->Round(c));
    }
    this->Channels = static_cast<int>(tf.Colour.size());
    // The correction exponent d/d_r, one rounding (exactly 1 when s = 1).
    this->Rnd.DivDoubles(this->Exponent, s.CorrectionNumerator, s.CorrectionDenominator);
    for (int k = 0; k < 3; ++k)
    {
      this->Dim[k] = std::max(volume.Dimensions[k], 1);
    }
  }

  RoundedFunction Round(const PiecewiseLinear& f)
  {
    RoundedFunction r;
    const size_t n = f.X.size();
    r.X = MakeReals(n, this->PCls);
    r.Y = MakeReals(n, this->PCls);
    r.DX = MakeReals(n > 0 ? n - 1 : 0, this->PCls);
    r.DY = MakeReals(n > 0 ? n - 1 : 0, this->PCls);
    for (size_t j = 0; j < n; ++j)
    {
      this->Rnd.SetDouble(r.X[j], f.X[j]);
      this->Rnd.SetDouble(r.Y[j], f.Y[j]);
    }
    for (size_t j = 0; j + 1 < n; ++j)
    {
      this->Rnd.Sub(r.DX[j], r.X[j + 1], r.X[j]);
      this->Rnd.Sub(r.DY[j], r.Y[j + 1], r.Y[j]);
    }
    return r;
  }

  // out = f(Sample): clamp outside the nodes; inside, with j the last node at
  // or below the sample, y_j + RN(RN(RN(v - x_j) / dx_j) * dy_j).
  void Classify(const RoundedFunction& f, MpfrReal& out)
  {
    const size_t n = f.X.size();
    if (mpfr_cmp(this->Sample.get(), f.X[0].get()) <= 0)
    {
      this->Rnd.Set(out, f.Y[0]);
      return;
    }
    if (mpfr_cmp(this->Sample.get(), f.X[n - 1].get()) >= 0)
    {
      this->Rnd.Set(out, f.Y[n - 1]);
      return;
    }
    size_t lo = 0, hi = n - 1; // invariant: x[lo] <= v < x[hi]
    while (hi - lo > 1)
    {
      const size_t mid = (lo + hi) / 2;
      if (mpfr_cmp(f.X[mid].get(), this->Sample.get()) <= 0)
      {
        lo = mid;
      }
      else
      {
        hi = mid;
      }
    }
    if (mpfr_zero_p(f.DX[lo].get()))
    {
      // Nodes merged by underflow of their difference: take the right value.
      this->Rnd.Set(out, f.Y[lo + 1]);
      return;
    }
    this->Rnd.Sub(this->CDiff, this->Sample, f.X[lo]);
    this->Rnd.Div(this->CT, this->CDiff, f.DX[lo]);
    this->Rnd.Mul(this->CProd, this->CT, f.DY[lo]);
    this->Rnd.Add(out, f.Y[lo], this->CProd);
  }

  double Voxel(long i, long j, long k) const
  {
    const size_t idx = static_cast<size_t>(i) +
      static_cast<size_t>(this->Dim[0]) * (static_cast<size_t>(j) + static_cast<size_t>(this->Dim[1]) * static_cast<size_t>(k));
    return this->Volume.Values[idx];
  }

  // r = RN(a + RN(f * RN(b - a))), in place into a.
  void Lerp(MpfrReal& a, const MpfrReal& b, const MpfrReal& f)
  {
    this->Rnd.Sub(this->IDiff, b, a);
    this->Rnd.Mul(this->IProd, f, this->IDiff);
    this->Rnd.Add(a, a, this->IProd);
  }

  // Trilinear interpolation at the current position into Sample.
  void Interpolate()
  {
    long i0[3], i1[3];
    for (int k = 0; k < 3; ++k)
    {
      this->Rnd.Set(this->X, this->Pos[k]);
      const long n = this->Dim[k];
      long c = mpfr_get_si(this->X.get(), MPFR_RNDD);
      c = std::min(std::max(c, 0L), std::max(n - 2, 0L));
      i0[k] = c;
      i1[k] = std::min(c + 1, n - 1);
      this->Rnd.SubInt(this->Frac[k], this->X, c);
      // Clamp to [0, 1]: positions outside the box (rounding at low p) take
      // the boundary value.
      if (mpfr_sgn(this->Frac[k].get()) < 0)
      {
        mpfr_set_zero(this->Frac[k].get(), 1);
      }
      else if (mpfr_cmp_ui(this->Frac[k].get(), 1) > 0)
      {
        mpfr_set_ui(this->Frac[k].get(), 1, MPFR_RNDN);
      }
    }
    // Corners in order (x, y, z) bit 0 = x, bit 1 = y, bit 2 = z.
    for (int c = 0; c < 8; ++c)
    {
      const long x = (c & 1) ? i1[0] : i0[0];
      const long y = (c & 2) ? i1[1] : i0[1];
      const long z = (c & 4) ? i1[2] : i0[2];
      this->Rnd.SetDouble(this->Corner[c], this->Voxel(x, y, z));
    }
    // Along x: (y0,z0) (y1,z0) (y0,z1) (y1,z1); then y; then z.
    this->Lerp(this->Corner[0], this->Corner[1], this->Frac[0]);
    this->Lerp(this->Corner[2], this->Corner[3], this->Frac[0]);
    this->Lerp(this->Corner[4], this->Corner[5], this->Frac[0]);
    this->Lerp(this->Corner[6], this->Corner[7], this->Frac[0]);
    this->Lerp(this->Corner[0], this->Corner[2], this->Frac[1]);
    this->Lerp(this->Corner[4], this->Corner[6], this->Frac[1]);
    this->Lerp(this->Corner[0], this->Corner[4], this->Frac[2]);
    this->Rnd.Set(this->Sample, this->Corner[0]);
  }

  void Integrate(const RaySetup& ray, double rgba[4], long long& samples)
  {
    for (int c = 0; c < 3; ++c)
    {
      mpfr_set_zero(this->AccColour[c].get(), 1);
    }
    mpfr_set_zero(this->AccAlpha.get(), 1);
    for (int k = 0; k < 3; ++k)
    {
      this->Rnd.SetDouble(this->Pos[k], ray.Entry[k]);
      this->Rnd.SetDouble(this->Step[k], ray.Step[k]);
    }
    for (long long n = 0; n < ray.Samples; ++n)
    {
      if (n > 0)
      {
        for (int k = 0; k < 3; ++k)
        {
          this->Rnd.Add(this->Pos[k], this->Pos[k], this->Step[k]);
        }
      }
      this->Interpolate();
      // Classification (post-classified): opacity, then colour channels.
      for (size_t f = 0; f < this->Functions.size(); ++f)
      {
        this->Classify(this->Functions[f], this->Classified[f]);
      }
      // Opacity correction a_d = 1 - (1 - a)^(d/d_r).
      this->Rnd.Set(this->Alpha, this->Classified[0]);
      this->Rnd.OneMinus(this->OneMinusAlpha, this->Alpha);
      this->Rnd.Pow(this->Powered, this->OneMinusAlpha, this->Exponent);
      this->Rnd.OneMinus(this->Corrected, this->Powered);
      // Compositing, eqs. (2)-(3): T = 1 - A'; C' += T * (c * a_d); A' += T * a_d.
      this->Rnd.Set(this->AlphaD, this->Corrected);
      this->Rnd.OneMinus(this->Transparency, this->AccAlpha);
      for (int c = 0; c < this->Channels; ++c)
      {
        this->Rnd.Set(this->Colour[c], this->Classified[c + 1]);
        this->Rnd.Mul(this->Associated, this->Colour[c], this->AlphaD);
        this->Rnd.Mul(this->Product, this->Transparency, this->Associated);
        this->Rnd.Add(this->AccColour[c], this->AccColour[c], this->Product);
      }
      this->Rnd.Mul(this->Product, this->Transparency, this->AlphaD);
      this->Rnd.Add(this->AccAlpha, this->AccAlpha, this->Product);
      ++samples;
      if (this->Settings.EarlyTermination && mpfr_cmp_ui(this->AccAlpha.get(), 1) == 0)
      {
        break;
      }
    }
    for (int c = 0; c < 3; ++c)
    {
      rgba[c] = this->AccColour[this->Channels == 1 ? 0 : c].ToDouble();
    }
    rgba[3] = this->AccAlpha.ToDouble();
  }

  VolumeSamples Volume;
  IntegrationSettings Settings;
  Rounding Rnd;
  int PPos, PInt, PCls, PCor, PCmp;
  long Dim[3];
  int Channels = 1;
  std::vector<RoundedFunction> Functions;
  std::vector<MpfrReal> Pos, Step;
  MpfrReal X;
  std::vector<MpfrReal> Frac, Corner;
  MpfrReal IDiff, IProd;
  MpfrReal Sample, CDiff, CT, CProd;
  std::vector<MpfrReal> Classified;
  MpfrReal Alpha, OneMinusAlpha, Powered, Corrected, Exponent;
  MpfrReal AlphaD;
  std::vector<MpfrReal> Colour;
  MpfrReal Associated, Transparency, Product;
  std::vector<MpfrReal> AccColour;
  MpfrReal AccAlpha;
};

MpfrRayIntegrator::MpfrRayIntegrator(
  const VolumeSamples& volume, const TransferFunctions& tf, const IntegrationSettings& settings)
  : P(new Impl(volume, tf, settings))
{
}

MpfrRayIntegrator::~MpfrRayIntegrator() = default;

void MpfrRayIntegrator::Integrate(const RaySetup& ray, double rgba[4])
{
  this->P->Integrate(ray, rgba, this->Samples);
}

} // namespace pdvr
