#include "RayIntegrator.h"

#include "IntegratorArithmetic.h"
#include "LightingTerms.h"
#include "MpfrArithmetic.h"
#include "RayIntegratorSimd.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace pdvr
{
namespace
{
using integrator::FastArith;
using integrator::MpfrArith;

// ---------------------------------------------------------------------------
// The algorithm, once, over a back-end, on L rays at a time. Each lane runs
// exactly the scalar algorithm on its own ray; the lanes only share the loop,
// so that the fast kernels' dependency chains of L rays interleave (one ray's
// chain of rounded operations is latency-bound). Lanes never exchange values.
// Work is skipped only when it provably changes no bit in any live lane; a
// lane for which skipping would be allowed but which computes anyway gets the
// same bits, by the same argument.

template <class Arith, int L>
class Integrator final : public RayIntegrator
{
  using V = typename Arith::Value;

  // A classification function with its nodes held in the classification format.
  struct RoundedFunction
  {
    std::vector<V> X, Y;
    std::vector<V> DX, DY; // RN(x[j+1] - x[j]), RN(y[j+1] - y[j]) per segment
    // Every node value is the same finite y (not -0): then every segment adds
    // RN(t * 0) = +0 to y (t >= 0 and finite when v - x_j cannot overflow).
    bool Constant = false;
  };

  // One lane's temporaries of the lighting (shading format but Neighbour,
  // which is a position in the interpolation format).
  struct LightingState
  {
    std::array<V, 3> Neighbour, Difference, Normal, Colour, Diffuse, Specular;
    V Up, Down, Length, T, U;
    lighting::LightTemporaries<V> Light; // AddLight's
  };

  // One ray's state. The first sample is at the entry point; each later one
  // adds the step (incremental positions, rounded per addition).
  struct Lane
  {
    std::array<V, 3> Pos, Step, X, Frac;
    std::array<V, 8> Corner;
    V Sample, CDiff, CT, CProd, IDiff, IProd;
    std::array<V, 4> Classified; // opacity, then 1 or 3 colour channels
    V Alpha, OneMinusAlpha, Powered, Corrected;
    V AlphaD, Associated, Transparency, Product;
    std::array<V, 3> Colour, AccColour;
    V AccAlpha;
    V Extreme;            // Maximum, Minimum: the extreme sample so far
    long long Counted = 0; // Average: the samples in its range
    int IsoInterval = 0;  // Isosurface: Iso[k] <= the last sample <= Iso[k + 1]
    bool HasExtreme = false; // Maximum, Minimum: a sample has counted
    bool Kept = true;        // the current sample lies in the region (SampleRegion)
    bool InPlanes = false;   // a sample of this ray has passed the clipping planes
    std::array<V, 3> Direction; // Shade: the ray's unit direction (shading format)
    std::array<V, 3> Lit;       // Shade: the lit colour of the sample (shading format)
    LightingState Shading;
    long Cell[3] = { 0, 0, 0 };
    bool Inside[3] = { false, false, false }; // the cell is floor(X), not clamped
    long long N = 0;     // samples taken so far
    long long Total = 0; // samples on this ray
    int Pixel = -1;      // index into the caller's rays; -1: idle
  };

public:
  Integrator(const PreparedScene& scene, const TransferFunctions& tf, const IntegrationSettings& s)
    : Scene(scene)
    , Settings(s)
    , Same(s.Formats)
    , APos(s.Formats[Stage::Position])
    , AInt(s.Formats[Stage::Interpolation])
    , ACls(s.Formats[Stage::Classification])
    , ACor(s.Formats[Stage::Correction])
    , ACmp(s.Formats[Stage::Compositing])
    , AShd(s.Formats[Stage::Shading])
    , SameIntShd(s.Formats[Stage::Interpolation] == s.Formats[Stage::Shading])
    , SameClsShd(s.Formats[Stage::Classification] == s.Formats[Stage::Shading])
    , SameShdCmp(s.Formats[Stage::Shading] == s.Formats[Stage::Compositing])
    , Exponent(ACor.Make())
  {
    // Lighting for the blend modes VTK lights (Composite and Isosurface).
    this->Shading = s.Lighting.Shade && (s.Blend == BlendMode::Composite || s.Blend == BlendMode::Isosurface);
    for (Lane& l : this->Lanes)
    {
      this->InitLane(l);
    }
    for (int k = 0; k < 3; ++k)
    {
      this->Dim[k] = std::max(scene.Volume.Dimensions[k], 1);
    }
    this->Functions.push_back(this->Round(tf.Opacity));
    for (const auto& c : tf.Colour)
    {
      this->Functions.push_back(this->Round(c));
    }
    this->Channels = static_cast<int>(tf.Colour.size());
    // The correction exponent d/d_r, one rounding (exactly 1 when s = 1).
    this->ACor.DivDoubles(this->Exponent, s.CorrectionNumerator, s.CorrectionDenominator);
    this->Nearest = s.Interpolation == SampleInterpolation::Nearest;
    this->Clipped = s.Region.Active();
    this->Blend = s.Blend;
    // Skipping rests on composite blending's arithmetic (docs/numerics.md 6).
    const bool composite = s.Blend == BlendMode::Composite;
    this->SetUpBlend(s);
    this->SetUpLighting(s.Lighting);
    this->OutChannels = this->Shading ? 3 : this->Channels;
    // Skipping a sample of opacity 0 needs its lit colour finite too.
    const bool litFinite = !this->Shading || this->LitColoursBounded(s);
    this->Skipping = composite && litFinite && s.EmptySpaceSkipping && !scene.Transparent.empty();
    this->ZeroSkipping = composite && litFinite && s.EmptySpaceSkipping && scene.ColoursBounded;
    // Half the limit: the MPFR sample converted to double may round up.
    this->ColourSampleLimit = 0.5 * scene.ColourSampleLimit;
    // For constant functions: v - x_j must not overflow (opacity included).
    this->SampleLimit = 0.5 * scene.ConstantSampleLimit;
  }

  long long Fallbacks() const override
  {
    return this->APos.Fallbacks() + this->AInt.Fallbacks() + this->ACls.Fallbacks() +
      this->ACor.Fallbacks() + this->ACmp.Fallbacks();
  }

  void IntegrateRays(const RaySetup* rays, int count, double* rgba) override
  {
    int next = 0;
    int live = 0;
    for (Lane& l : this->Lanes)
    {
      live += this->Start(l, rays, count, next, rgba);
    }
    while (live > 0)
    {
      this->SampleAll(rays, count, next, rgba, live);
    }
  }

private:
  // The blend modes' constants, rounded once into the classification format:
  // the iso-values between -inf and +inf (Isosurface), lo and w = RN(hi - lo)
  // of the normalization (w = 1 for an empty range), the average's range.
  void SetUpBlend(const IntegrationSettings& s)
  {
    std::vector<double> iso = s.IsoValues;
    std::sort(iso.begin(), iso.end());
    iso.insert(iso.begin(), -std::numeric_limits<double>::infinity());
    iso.push_back(std::numeric_limits<double>::infinity());
    for (double v : iso)
    {
      this->Iso.push_back(this->ACls.Make());
      this->ACls.SetDouble(this->Iso.back(), v);
    }
    for (V* v : { &this->NormalizationLo, &this->NormalizationWidth, &this->AverageLo, &this->AverageHi })
    {
      this->ACls.Init(*v);
    }
    this->ACls.SetDouble(this->NormalizationLo, s.NormalizationRange[0]);
    this->ACls.Init(this->NormalizationHi);
    this->ACls.SetDouble(this->NormalizationHi, s.NormalizationRange[1]);
    this->ACls.Sub(this->NormalizationWidth, this->NormalizationHi, this->NormalizationLo);
    if (!(Arith::Sign(this->NormalizationWidth) > 0))
    {
      Arith::SetOne(this->NormalizationWidth);
    }
    this->ACls.SetDouble(this->AverageLo, s.AverageRange[0]);
    this->ACls.SetDouble(this->AverageHi, s.AverageRange[1]);
  }

  // The lighting's constants, rounded once into the shading format: the
  // world-space gradient matrix, the material, each light's direction and
  // colours, the sum of the lights' ambient colours.
  void SetUpLighting(const LightingSettings& s)
  {
    this->HeadlightModel = s.Headlight;
    this->TwoSided = s.TwoSided;
    for (auto& row : this->GradientToWorld)
    {
      for (V& v : row)
      {
        this->AShd.Init(v);
      }
    }
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        this->AShd.SetDouble(this->GradientToWorld[r][c], s.GradientToWorld[r][c]);
      }
    }
    this->AShd.Init(this->One);
    Arith::SetOne(this->One);
    const double material[4] = { s.Ambient, s.Diffuse, s.Specular, s.SpecularPower };
    V* const materialValues[4] = { &this->MaterialAmbient, &this->MaterialDiffuse, &this->MaterialSpecular,
      &this->MaterialPower };
    for (int i = 0; i < 4; ++i)
    {
      this->AShd.Init(*materialValues[i]);
      this->AShd.SetDouble(*materialValues[i], material[i]);
    }
    for (size_t j = 0; j < s.LitLights(); ++j)
    {
      const SceneLight& light = s.Lights[j];
      std::array<V, 3> direction, diffuse, specular;
      for (int c = 0; c < 3; ++c)
      {
        for (V* v : { &direction[c], &diffuse[c], &specular[c] })
        {
          this->AShd.Init(*v);
        }
        this->AShd.SetDouble(direction[c], light.Direction[c]);
        this->AShd.SetDouble(diffuse[c], light.Diffuse[c]);
        this->AShd.SetDouble(specular[c], light.Specular[c]);
      }
      this->LightDirections.push_back(std::move(direction));
      this->LightDiffuse.push_back(std::move(diffuse));
      this->LightSpecular.push_back(std::move(specular));
    }
    double ambient[3];
    s.AmbientSum(ambient);
    for (int c = 0; c < 3; ++c)
    {
      this->AShd.Init(this->AmbientSum[c]);
      this->AShd.SetDouble(this->AmbientSum[c], ambient[c]);
    }
  }

  // LitColoursBounded over this integrator's rounded colour nodes.
  bool LitColoursBounded(const IntegrationSettings& s) const
  {
    double colour = 1.0;
    for (size_t f = 1; f < this->Functions.size(); ++f)
    {
      for (const V& y : this->Functions[f].Y)
      {
        colour = std::max(colour, std::fabs(Arith::ToDouble(y)));
      }
    }
    return pdvr::LitColoursBounded(s, colour);
  }

  // Per-lane loops have the constant trip count L, which the compiler
  // unrolls: one rounded operation for every lane, then the next.

  void InitLane(Lane& l)
  {
    for (int k = 0; k < 3; ++k)
    {
      this->APos.Init(l.Pos[k]);
      this->APos.Init(l.Step[k]);
      this->AInt.Init(l.X[k]);
      this->AInt.Init(l.Frac[k]);
      this->ACmp.Init(l.Colour[k]);
      this->ACmp.Init(l.AccColour[k]);
    }
    for (auto& c : l.Corner)
    {
      this->AInt.Init(c);
    }
    for (auto& c : l.Classified)
    {
      this->ACls.Init(c);
    }
    this->AInt.Init(l.IDiff);
    this->AInt.Init(l.IProd);
    for (V* v : { &l.Sample, &l.CDiff, &l.CT, &l.CProd, &l.Extreme })
    {
      this->ACls.Init(*v);
    }
    for (V* v : { &l.Alpha, &l.OneMinusAlpha, &l.Powered, &l.Corrected })
    {
      this->ACor.Init(*v);
    }
    for (V* v : { &l.AlphaD, &l.Associated, &l.Transparency, &l.Product, &l.AccAlpha })
    {
      this->ACmp.Init(*v);
    }
    LightingState& g = l.Shading;
    for (int k = 0; k < 3; ++k)
    {
      this->AInt.Init(g.Neighbour[k]);
      for (V* v : { &g.Difference[k], &g.Normal[k], &g.Colour[k], &g.Diffuse[k], &g.Specular[k],
             &g.Light.Reflected[k], &l.Direction[k], &l.Lit[k] })
      {
        this->AShd.Init(*v);
      }
    }
    for (V* v : { &g.Up, &g.Down, &g.Length, &g.T, &g.U, &g.Light.T, &g.Light.U, &g.Light.Length,
           &g.Light.NDotL, &g.Light.RDotV })
    {
      this->AShd.Init(*v);
    }
  }

  // Gives the lane the next ray that meets the volume (rays that miss are
  // left black); false when there is none. An idle lane keeps its last
  // values, so computing it along with the others stays on ordinary numbers.
  bool Start(Lane& l, const RaySetup* rays, int count, int& next, double* rgba)
  {
    const int i = NextRayToIntegrate(rays, count, next, rgba);
    if (i >= 0)
    {
      const RaySetup& ray = rays[i];
      for (int c = 0; c < 3; ++c)
      {
        Arith::SetZero(l.AccColour[c]);
      }
      Arith::SetZero(l.AccAlpha);
      l.Counted = 0;
      l.HasExtreme = false;
      l.InPlanes = !this->Clipped;
      // VTK's initial interval: it stays when the first sample is cropped.
      l.IsoInterval = 0;
      if (this->Shading)
      {
        for (int k = 0; k < 3; ++k)
        {
          this->AShd.SetDouble(l.Direction[k], ray.Direction[k]);
        }
      }
      for (int k = 0; k < 3; ++k)
      {
        this->APos.SetDouble(l.Pos[k], ray.Entry[k]);
        this->APos.SetDouble(l.Step[k], ray.Step[k]);
      }
      l.N = 0;
      l.Total = ray.Samples;
      l.Pixel = i;
      return true;
    }
    l.Pixel = -1;
    return false;
  }

  void Finish(Lane& l, double* rgba)
  {
    double* out = rgba + 4 * l.Pixel;
    if ((this->Blend == BlendMode::MaximumIntensity || this->Blend == BlendMode::MinimumIntensity) &&
      !l.HasExtreme)
    {
      if (!l.InPlanes)
      {
        // Clipped away entirely: VTK's shader discards the ray.
        std::fill(out, out + 4, 0.0);
        return;
      }
      // Every sample cropped: VTK's shader starts the extreme at 0
      // (Maximum) or 1 (Minimum) of its normalized texture and draws that,
      // the scalar range's low or high end.
      Arith::Copy(l.Extreme,
        this->Blend == BlendMode::MaximumIntensity ? this->NormalizationLo : this->NormalizationHi);
    }
    if (this->Blend == BlendMode::MaximumIntensity || this->Blend == BlendMode::MinimumIntensity)
    {
      // The extreme sample, classified and composited once over nothing.
      Arith::Copy(l.Sample, l.Extreme);
      this->ClassifyUncorrected(l);
      bool only[L];
      for (int i = 0; i < L; ++i)
      {
        only[i] = &this->Lanes[i] == &l;
      }
      this->CompositeLanes(only);
    }
    if (this->Blend == BlendMode::AverageIntensity || this->Blend == BlendMode::Additive)
    {
      // Grey, opaque: S (Additive) or RN(S / RN(count)) (Average), clamped
      // to [0, 1]; an average of no sample leaves the pixel empty.
      V& g = l.AccColour[0];
      if (this->Blend == BlendMode::AverageIntensity)
      {
        if (l.Counted == 0)
        {
          std::fill(out, out + 4, 0.0);
          return;
        }
        this->ACmp.SetDouble(l.Transparency, static_cast<double>(l.Counted));
        this->ACmp.Div(g, g, l.Transparency);
      }
      if (Arith::Sign(g) < 0)
      {
        Arith::SetZero(g);
      }
      else if (Arith::CmpOne(g) > 0)
      {
        Arith::SetOne(g);
      }
      out[0] = out[1] = out[2] = Arith::ToDouble(g);
      out[3] = 1.0;
      return;
    }
    for (int c = 0; c < 3; ++c)
    {
      out[c] = Arith::ToDouble(l.AccColour[this->OutChannels == 1 ? 0 : c]);
    }
    out[3] = Arith::ToDouble(l.AccAlpha);
  }

  // One sample on every lane; finished lanes take the next ray.
  void SampleAll(const RaySetup* rays, int count, int& next, double* rgba, int& live)
  {
    for (int i = 0; i < L; ++i)
    {
      Lane& l = this->Lanes[i];
      if (l.N > 0)
      {
        for (int k = 0; k < 3; ++k)
        {
          this->APos.Add(l.Pos[k], l.Pos[k], l.Step[k]);
        }
      }
    }
    for (int i = 0; i < L; ++i)
    {
      this->Locate(this->Lanes[i]);
    }
    if (this->Clipped)
    {
      // The region test reads the sample's position as binary64 (exact
      // for p <= 53).
      for (int i = 0; i < L; ++i)
      {
        Lane& l = this->Lanes[i];
        const double x[3] = { Arith::ToDouble(l.Pos[0]), Arith::ToDouble(l.Pos[1]), Arith::ToDouble(l.Pos[2]) };
        const SampleRegion::Place place = this->Settings.Region.Locate(x);
        l.Kept = place == SampleRegion::KEPT;
        l.InPlanes = l.InPlanes || place != SampleRegion::CLIPPED;
      }
    }
    bool skip = this->Skipping;
    for (int i = 0; i < L; ++i)
    {
      const Lane& l = this->Lanes[i];
      skip = skip && (l.Pixel < 0 || this->InTransparentBlock(l.Cell));
    }
    if (!skip)
    {
      skip = this->Shade();
    }
    for (int i = 0; i < L; ++i)
    {
      Lane& l = this->Lanes[i];
      if (l.Pixel < 0)
      {
        continue;
      }
      ++l.N;
      ++(skip ? this->Skipped : this->Samples);
      if (l.N >= l.Total ||
        (!skip && this->Settings.EarlyTermination && Arith::CmpOne(l.AccAlpha) == 0))
      {
        this->Finish(l, rgba);
        live -= !this->Start(l, rays, count, next, rgba);
      }
    }
  }

  // The current sample on every lane: interpolation, then what the blend
  // mode does with it. Returns true when the compositing was skipped (every
  // live lane's corrected opacity is exactly 0, see Composite).
  PDVR_ALWAYS_INLINE bool Shade()
  {
    this->Interpolate();
    switch (this->Blend)
    {
      case BlendMode::Composite:
        return this->Composite();
      case BlendMode::MaximumIntensity:
      case BlendMode::MinimumIntensity:
        this->TrackExtreme();
        return false;
      case BlendMode::AverageIntensity:
      case BlendMode::Additive:
        this->Accumulate();
        return false;
      case BlendMode::Isosurface:
        this->CrossIsoValues();
        return false;
    }
    return false;
  }

  // Composite blending: classification, correction and compositing of the
  // current sample on every lane.
  PDVR_ALWAYS_INLINE bool Composite()
  {
    // Classification (post-classified) of opacity; colours only when used.
    for (int i = 0; i < L; ++i)
    {
      Lane& l = this->Lanes[i];
      this->Classify(this->Functions[0], l, l.Classified[0]);
    }
    // Opacity correction a_d = 1 - (1 - a)^(d/d_r).
    for (int i = 0; i < L; ++i)
    {
      Lane& l = this->Lanes[i];
      Convert(this->ACor, this->Same.ClsCor, l.Alpha, l.Classified[0]);
    }
    for (int i = 0; i < L; ++i)
    {
      Lane& l = this->Lanes[i];
      this->ACor.OneMinus(l.OneMinusAlpha, l.Alpha);
    }
    for (int i = 0; i < L; ++i)
    {
      Lane& l = this->Lanes[i];
      this->ACor.Pow(l.Powered, l.OneMinusAlpha, this->Exponent);
    }
    for (int i = 0; i < L; ++i)
    {
      Lane& l = this->Lanes[i];
      this->ACor.OneMinus(l.Corrected, l.Powered);
    }
    for (int i = 0; i < L; ++i)
    {
      Lane& l = this->Lanes[i];
      Convert(this->ACmp, this->Same.CorCmp, l.AlphaD, l.Corrected);
    }
    // With a_d exactly 0, finite A (so finite T) and bounded colours, every
    // update below adds RN(T * (c * 0)) = +-0: skip it, bits unchanged.
    // Lanes whose update is such a no-op skip their colour classification
    // and composite c = 0 instead (also a no-op); when all live lanes do,
    // the compositing is skipped as well.
    bool noop[L];
    if (this->ZeroSkipping)
    {
      bool all = true;
      for (int i = 0; i < L; ++i)
      {
        const Lane& l = this->Lanes[i];
        noop[i] = Arith::IsZero(l.AlphaD) && Arith::IsFinite(l.AccAlpha) &&
          std::fabs(Arith::ToDouble(l.Sample)) < this->ColourSampleLimit;
        all = all && (l.Pixel < 0 || noop[i] || !l.Kept);
      }
      if (all)
      {
        return true;
      }
    }
    else
    {
      for (int i = 0; i < L; ++i)
      {
        noop[i] = false;
      }
    }
    // A sample outside the region is not blended at all (its a_d need not
    // be 0): no colour, no lighting, no compositing.
    bool marked[L];
    bool none = true;
    for (int i = 0; i < L; ++i)
    {
      const Lane& l = this->Lanes[i];
      marked[i] = l.Kept;
      noop[i] = noop[i] || !l.Kept;
      none = none && (l.Pixel < 0 || !l.Kept);
    }
    if (none)
    {
      return true;
    }
    for (size_t f = 1; f < this->Functions.size(); ++f)
    {
      for (int i = 0; i < L; ++i)
      {
        Lane& l = this->Lanes[i];
        if (noop[i])
        {
          Arith::SetZero(l.Classified[f]);
        }
        else
        {
          this->Classify(this->Functions[f], l, l.Classified[f]);
        }
      }
    }
    if (this->Shading)
    {
      for (int i = 0; i < L; ++i)
      {
        Lane& l = this->Lanes[i];
        if (noop[i] || l.Pixel < 0)
        {
          for (V& c : l.Lit)
          {
            Arith::SetZero(c);
          }
        }
        else
        {
          this->Light(l);
        }
      }
    }
    this->CompositeLanes(marked);
    return false;
  }

  // Compositing, eqs. (2)-(3), on the lanes marked (their AlphaD and colours
  // classified): T = 1 - A'; C' += T * (c * a_d); A' += T * a_d.
  PDVR_ALWAYS_INLINE void CompositeLanes(const bool* marked)
  {
    for (int i = 0; i < L; ++i)
    {
      Lane& l = this->Lanes[i];
      if (marked[i])
      {
        this->ACmp.OneMinus(l.Transparency, l.AccAlpha);
      }
    }
    for (int c = 0; c < this->OutChannels; ++c)
    {
      for (int i = 0; i < L; ++i)
      {
        Lane& l = this->Lanes[i];
        if (marked[i] && this->Shading)
        {
          Convert(this->ACmp, this->SameShdCmp, l.Colour[c], l.Lit[c]);
        }
        else if (marked[i])
        {
          Convert(this->ACmp, this->Same.ClsCmp, l.Colour[c], l.Classified[c + 1]);
        }
      }
      for (int i = 0; i < L; ++i)
      {
        Lane& l = this->Lanes[i];
        if (marked[i])
        {
          this->ACmp.Mul(l.Associated, l.Colour[c], l.AlphaD);
        }
      }
      for (int i = 0; i < L; ++i)
      {
        Lane& l = this->Lanes[i];
        if (marked[i])
        {
          this->ACmp.Mul(l.Product, l.Transparency, l.Associated);
        }
      }
      for (int i = 0; i < L; ++i)
      {
        Lane& l = this->Lanes[i];
        if (marked[i])
        {
          this->ACmp.Add(l.AccColour[c], l.AccColour[c], l.Product);
        }
      }
    }
    for (int i = 0; i < L; ++i)
    {
      Lane& l = this->Lanes[i];
      if (marked[i])
      {
        this->ACmp.Mul(l.Product, l.Transparency, l.AlphaD);
      }
    }
    for (int i = 0; i < L; ++i)
    {
      Lane& l = this->Lanes[i];
      if (marked[i])
      {
        this->ACmp.Add(l.AccAlpha, l.AccAlpha, l.Product);
      }
    }
  }

  // One lane's Sample classified (opacity, colours) and composited without
  // correction (a_d = RN_cmp(a)): a surface of the Isosurface mode, the
  // extreme sample of Maximum and Minimum.
  void ClassifyUncorrected(Lane& l)
  {
    for (size_t f = 0; f < this->Functions.size(); ++f)
    {
      this->Classify(this->Functions[f], l, l.Classified[f]);
    }
    Convert(this->ACmp, this->Same.ClsCmp, l.AlphaD, l.Classified[0]);
  }

  // Maximum and Minimum: the extreme sample so far (the first in the
  // region, then any that compares strictly larger or smaller: a NaN never
  // replaces one).
  PDVR_ALWAYS_INLINE void TrackExtreme()
  {
    const int wanted = this->Blend == BlendMode::MaximumIntensity ? 1 : -1;
    for (int i = 0; i < L; ++i)
    {
      Lane& l = this->Lanes[i];
      if (l.Pixel >= 0 && l.Kept && (!l.HasExtreme || Arith::Cmp(l.Sample, l.Extreme) == wanted))
      {
        Arith::Copy(l.Extreme, l.Sample);
        l.HasExtreme = true;
      }
    }
  }

  // Average and Additive: S += RN(a' * n), with n the normalized sample
  // RN(RN(v - lo) / w) (classification format), a' the opacity as is
  // (Average, counting the samples in its range) or RN(a * d/d_r) in the
  // correction format (Additive, VTK's scaled opacity table).
  PDVR_ALWAYS_INLINE void Accumulate()
  {
    const bool additive = this->Blend == BlendMode::Additive;
    for (int i = 0; i < L; ++i)
    {
      Lane& l = this->Lanes[i];
      if (l.Pixel < 0 || !l.Kept)
      {
        continue;
      }
      if (!additive && (Arith::Cmp(l.Sample, this->AverageLo) < 0 || Arith::Cmp(l.Sample, this->AverageHi) > 0))
      {
        continue;
      }
      ++l.Counted;
      this->Classify(this->Functions[0], l, l.Classified[0]);
      if (additive)
      {
        Convert(this->ACor, this->Same.ClsCor, l.Alpha, l.Classified[0]);
        this->ACor.Mul(l.Corrected, l.Alpha, this->Exponent);
        Convert(this->ACmp, this->Same.CorCmp, l.AlphaD, l.Corrected);
      }
      else
      {
        Convert(this->ACmp, this->Same.ClsCmp, l.AlphaD, l.Classified[0]);
      }
      this->ACls.Sub(l.CDiff, l.Sample, this->NormalizationLo);
      this->ACls.Div(l.CT, l.CDiff, this->NormalizationWidth);
      Convert(this->ACmp, this->Same.ClsCmp, l.Colour[0], l.CT);
      this->ACmp.Mul(l.Product, l.AlphaD, l.Colour[0]);
      this->ACmp.Add(l.AccColour[0], l.AccColour[0], l.Product);
    }
  }

  // Isosurface, as VTK's GPU ray caster finds its surfaces: the first sample
  // fixes the interval of iso-values it lies in; a later sample below the
  // interval's lower value or above its upper one crosses that value (one
  // per sample), which is then classified and composited.
  PDVR_ALWAYS_INLINE void CrossIsoValues()
  {
    const int last = static_cast<int>(this->Iso.size()) - 2; // the number of iso-values
    bool crossed[L];
    bool any = false;
    for (int i = 0; i < L; ++i)
    {
      Lane& l = this->Lanes[i];
      crossed[i] = false;
      if (l.Pixel < 0 || !l.Kept)
      {
        continue; // a sample outside the region leaves the interval as it is
      }
      int& k = l.IsoInterval;
      if (l.N == 0)
      {
        k = last >> 1;
        while (Arith::Cmp(l.Sample, this->Iso[k]) > 0)
        {
          ++k;
        }
        while (Arith::Cmp(l.Sample, this->Iso[k]) < 0)
        {
          --k;
        }
        continue;
      }
      k = std::min(std::max(k, 0), last);
      int surface = -1;
      if (Arith::Cmp(l.Sample, this->Iso[k]) < 0)
      {
        surface = k--;
      }
      if (Arith::Cmp(l.Sample, this->Iso[k + 1]) > 0)
      {
        surface = ++k;
      }
      if (surface >= 0)
      {
        Arith::Copy(l.Sample, this->Iso[surface]);
        this->ClassifyUncorrected(l);
        if (this->Shading)
        {
          this->Light(l); // at the sample's position, as VTK's GPU ray caster
        }
        crossed[i] = any = true;
      }
    }
    if (any)
    {
      this->CompositeLanes(crossed);
    }
  }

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
    r.Constant = n > 0 && Arith::IsFinite(r.Y[0]) && !(Arith::IsZero(r.Y[0]) && Arith::SignBit(r.Y[0]));
    for (size_t j = 1; j < n; ++j)
    {
      r.Constant = r.Constant && Arith::Cmp(r.Y[j], r.Y[0]) == 0 && !Arith::SignBit(r.Y[j]) == !Arith::SignBit(r.Y[0]);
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
  PDVR_ALWAYS_INLINE void Classify(const RoundedFunction& f, Lane& l, V& out)
  {
    const size_t n = f.X.size();
    if (f.Constant && std::fabs(Arith::ToDouble(l.Sample)) < this->SampleLimit)
    {
      Arith::Copy(out, f.Y[0]);
      return;
    }
    if (Arith::Cmp(l.Sample, f.X[0]) <= 0)
    {
      this->ACls.Set(out, f.Y[0]);
      return;
    }
    if (Arith::Cmp(l.Sample, f.X[n - 1]) >= 0)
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
        lo += static_cast<size_t>(Arith::Cmp(f.X[j], l.Sample) <= 0);
      }
      hi = lo + 1;
    }
    while (hi - lo > 1)
    {
      const size_t mid = (lo + hi) / 2;
      if (Arith::Cmp(f.X[mid], l.Sample) <= 0)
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
    this->ACls.Sub(l.CDiff, l.Sample, f.X[lo]);
    this->ACls.Div(l.CT, l.CDiff, f.DX[lo]);
    this->ACls.Mul(l.CProd, l.CT, f.DY[lo]);
    this->ACls.Add(out, f.Y[lo], l.CProd);
  }

  // RN into dest's format of a value from another stage: a plain copy when
  // the two stages share a format (the value is already a format number).
  static PDVR_ALWAYS_INLINE void Convert(Arith& dest, bool same, V& r, const V& a)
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
  PDVR_ALWAYS_INLINE void Locate(Lane& l)
  {
    for (int k = 0; k < 3; ++k)
    {
      Convert(this->AInt, this->Same.PosInt, l.X[k], l.Pos[k]);
    }
    this->FindCell(l.X.data(), l.Cell, l.Inside);
  }

  // The cell of position x (interpolation format), clamped into the volume,
  // and per axis whether it is floor(x) itself.
  PDVR_ALWAYS_INLINE void FindCell(const V* x, long cell[3], bool inside[3]) const
  {
    for (int k = 0; k < 3; ++k)
    {
      const long c = Arith::Floor(x[k]);
      cell[k] = std::min(std::max(c, 0L), std::max(this->Dim[k] - 2, 0L));
      inside[k] = c == cell[k];
    }
  }

  PDVR_ALWAYS_INLINE bool InTransparentBlock(const long cell[3]) const
  {
    const PreparedScene& s = this->Scene;
    const int sh = s.BlockShift;
    const size_t b = static_cast<size_t>(cell[0] >> sh) +
      static_cast<size_t>(s.Blocks[0]) *
        (static_cast<size_t>(cell[1] >> sh) +
          static_cast<size_t>(s.Blocks[1]) * static_cast<size_t>(cell[2] >> sh));
    return s.Transparent[b] != 0;
  }

  // a = RN(a + RN(f * RN(b - a))) on every lane, corners a and b, fraction k.
  PDVR_ALWAYS_INLINE void Lerp(int a, int b, int k)
  {
    for (int i = 0; i < L; ++i)
    {
      Lane& l = this->Lanes[i];
      this->AInt.Sub(l.IDiff, l.Corner[b], l.Corner[a]);
    }
    for (int i = 0; i < L; ++i)
    {
      Lane& l = this->Lanes[i];
      this->AInt.Mul(l.IProd, l.Frac[k], l.IDiff);
    }
    for (int i = 0; i < L; ++i)
    {
      Lane& l = this->Lanes[i];
      this->AInt.Add(l.Corner[a], l.Corner[a], l.IProd);
    }
  }

  // A voxel into the interpolation format: as it is, or rounded where the
  // format does not hold every voxel (PreparedScene::RoundOnLoad; MPFR's
  // Load always rounds).
  PDVR_ALWAYS_INLINE void LoadVoxel(V& r, double stored)
  {
    if (this->Scene.RoundOnLoad)
    {
      this->AInt.SetDouble(r, stored);
    }
    else
    {
      this->AInt.Load(r, stored);
    }
  }

  template <class T>
  PDVR_ALWAYS_INLINE void LoadCorners(Lane& l, const T* v, size_t dx, size_t dy, size_t dz)
  {
    this->LoadVoxel(l.Corner[0], static_cast<double>(v[0]));
    this->LoadVoxel(l.Corner[1], static_cast<double>(v[dx]));
    this->LoadVoxel(l.Corner[2], static_cast<double>(v[dy]));
    this->LoadVoxel(l.Corner[3], static_cast<double>(v[dx + dy]));
    this->LoadVoxel(l.Corner[4], static_cast<double>(v[dz]));
    this->LoadVoxel(l.Corner[5], static_cast<double>(v[dx + dz]));
    this->LoadVoxel(l.Corner[6], static_cast<double>(v[dy + dz]));
    this->LoadVoxel(l.Corner[7], static_cast<double>(v[dx + dy + dz]));
  }

  // The lane's fractions at position x in cell (FindCell), and its corner
  // values: the eight of the cell, or in Corner[0] the nearest voxel.
  PDVR_ALWAYS_INLINE void LoadCell(Lane& l, const V* x, const long cell[3], const bool inside[3])
  {
    long i1[3];
    for (int k = 0; k < 3; ++k)
    {
      i1[k] = std::min(cell[k] + 1, this->Dim[k] - 1);
      if (this->Same.FracExact && inside[k])
      {
        // X - floor(X) for X >= 0 keeps a subset of X's bits, all at or
        // above 2^(1-p) >= 2^(emin-1): a format number in [0, 1), so the
        // rounding (and the clamp) cannot change it.
        Arith::SubIntExact(l.Frac[k], x[k], cell[k]);
        continue;
      }
      this->AInt.SubInt(l.Frac[k], x[k], cell[k]);
      // Clamp to [0, 1]: positions outside the box (rounding at low p)
      // take the boundary value.
      if (Arith::Sign(l.Frac[k]) < 0)
      {
        Arith::SetZero(l.Frac[k]);
      }
      else if (Arith::CmpOne(l.Frac[k]) > 0)
      {
        Arith::SetOne(l.Frac[k]);
      }
    }
    const size_t nx = static_cast<size_t>(this->Dim[0]);
    const size_t nxy = nx * static_cast<size_t>(this->Dim[1]);
    if (this->Nearest)
    {
      // The corner on each axis whose side the fraction is on, the upper
      // one from exactly 1/2 (a nearest texture filter's floor(X + 1/2)),
      // loaded as the trilinear corners are.
      long v[3];
      for (int k = 0; k < 3; ++k)
      {
        v[k] = Arith::CmpHalf(l.Frac[k]) >= 0 ? i1[k] : cell[k];
      }
      const size_t o = static_cast<size_t>(v[0]) + nx * static_cast<size_t>(v[1]) + nxy * static_cast<size_t>(v[2]);
      VisitVoxels(this->Scene.Volume.Type, this->Scene.Volume.Values,
        [&](auto* voxels) { this->LoadVoxel(l.Corner[0], static_cast<double>(voxels[o])); });
      return;
    }
    // Corners in order (x, y, z) bit 0 = x, bit 1 = y, bit 2 = z.
    const size_t o = static_cast<size_t>(cell[0]) + nx * static_cast<size_t>(cell[1]) +
      nxy * static_cast<size_t>(cell[2]);
    const size_t dx = static_cast<size_t>(i1[0] - cell[0]);
    const size_t dy = nx * static_cast<size_t>(i1[1] - cell[1]);
    const size_t dz = nxy * static_cast<size_t>(i1[2] - cell[2]);
    VisitVoxels(this->Scene.Volume.Type, this->Scene.Volume.Values,
      [&](auto* voxels) { this->LoadCorners(l, voxels + o, dx, dy, dz); });
  }

  // The sample at the current positions into Sample: trilinear, or the
  // nearest voxel.
  PDVR_ALWAYS_INLINE void Interpolate()
  {
    for (int i = 0; i < L; ++i)
    {
      Lane& l = this->Lanes[i];
      this->LoadCell(l, l.X.data(), l.Cell, l.Inside);
    }
    if (!this->Nearest)
    {
      // Along x: (y0,z0) (y1,z0) (y0,z1) (y1,z1); then y; then z.
      this->Lerp(0, 1, 0);
      this->Lerp(2, 3, 0);
      this->Lerp(4, 5, 0);
      this->Lerp(6, 7, 0);
      this->Lerp(0, 2, 1);
      this->Lerp(4, 6, 1);
      this->Lerp(0, 4, 2);
    }
    for (int i = 0; i < L; ++i)
    {
      Lane& l = this->Lanes[i];
      Convert(this->ACls, this->Same.IntCls, l.Sample, l.Corner[0]);
    }
  }

  // The same interpolation at another position x of one lane (a gradient's
  // neighbour), into Corner[0]; the lane's cell and fractions are reused.
  void InterpolateAt(Lane& l, const V* x)
  {
    long cell[3];
    bool inside[3];
    this->FindCell(x, cell, inside);
    this->LoadCell(l, x, cell, inside);
    if (!this->Nearest)
    {
      static const int order[7][3] = { { 0, 1, 0 }, { 2, 3, 0 }, { 4, 5, 0 }, { 6, 7, 0 }, { 0, 2, 1 },
        { 4, 6, 1 }, { 0, 4, 2 } };
      for (const auto& o : order)
      {
        this->AInt.Sub(l.IDiff, l.Corner[o[1]], l.Corner[o[0]]);
        this->AInt.Mul(l.IProd, l.Frac[o[2]], l.IDiff);
        this->AInt.Add(l.Corner[o[0]], l.Corner[o[0]], l.IProd);
      }
    }
  }

  // d = RN(d_0 * e_0) + ... for three products, summed left to right.
  PDVR_ALWAYS_INLINE void Dot(V& d, const V* a, const V* b, V& t) { lighting::Dot(this->AShd, d, a, b, t); }

  // Lighting of one lane's sample (docs/numerics.md 3.11): the gradient by
  // central differences one voxel either side, the world-space normal, each
  // light's diffuse and specular terms, and the lit colour into Lit (shading
  // format) from the classified colours.
  void Light(Lane& l)
  {
    LightingState& g = l.Shading;
    for (int k = 0; k < 3; ++k)
    {
      for (int side = 0; side < 2; ++side)
      {
        for (int j = 0; j < 3; ++j)
        {
          Arith::Copy(g.Neighbour[j], l.X[j]);
        }
        this->AInt.SubInt(g.Neighbour[k], l.X[k], side == 0 ? -1L : 1L);
        this->InterpolateAt(l, g.Neighbour.data());
        Convert(this->AShd, this->SameIntShd, side == 0 ? g.Up : g.Down, l.Corner[0]);
      }
      this->AShd.Sub(g.Difference[k], g.Up, g.Down);
    }
    for (int r = 0; r < 3; ++r)
    {
      this->Dot(g.Normal[r], this->GradientToWorld[r].data(), g.Difference.data(), g.T);
    }
    for (int c = 0; c < 3; ++c)
    {
      Convert(this->AShd, this->SameClsShd, g.Colour[c], l.Classified[this->Channels == 1 ? 1 : c + 1]);
      Arith::SetZero(g.Diffuse[c]);
      Arith::SetZero(g.Specular[c]);
    }
    // A zero gradient has no direction: no diffuse or specular term (VTK's
    // GPU ray caster normalizes it to NaN or to 0, which lights nothing).
    if (lighting::Normalize(this->AShd, lighting::Normalization::Divide, g.Normal.data(), g.Length, g.T, this->One))
    {
      for (size_t j = 0; j < this->LightDirections.size(); ++j)
      {
        // One light's terms (LightingTerms.h); v is the ray's direction.
        const V* toward = this->HeadlightModel ? l.Direction.data() : this->LightDirections[j].data();
        lighting::AddDirectionalLight(this->AShd, lighting::Normalization::Divide, this->TwoSided, g.Normal.data(),
          toward, l.Direction.data(), this->LightDiffuse[j].data(), this->LightSpecular[j].data(),
          this->MaterialPower, this->One, g.Diffuse.data(), g.Specular.data(), g.Light);
      }
    }
    // lit = RN(RN(RN(ka * A) + RN(RN(kd * D) * c)) + RN(ks * S)).
    lighting::LitColour(this->AShd, this->MaterialAmbient, this->HeadlightModel ? g.Colour.data() : this->AmbientSum.data(),
      this->MaterialDiffuse, g.Diffuse.data(), g.Colour.data(), this->MaterialSpecular, g.Specular.data(), l.Lit.data(),
      g.T, g.U);
  }

  const PreparedScene& Scene;
  IntegrationSettings Settings;
  StageCopies Same;
  Arith APos, AInt, ACls, ACor, ACmp, AShd;
  bool SameIntShd, SameClsShd, SameShdCmp;
  // Lighting (SetUpLighting).
  bool Shading = false;
  bool HeadlightModel = false;
  bool TwoSided = true;
  std::array<std::array<V, 3>, 3> GradientToWorld;
  V MaterialAmbient, MaterialDiffuse, MaterialSpecular, MaterialPower, One;
  std::vector<std::array<V, 3>> LightDirections, LightDiffuse, LightSpecular;
  std::array<V, 3> AmbientSum;
  long Dim[3];
  int Channels = 1;    // colour functions: 1 (grey) or 3
  int OutChannels = 1; // composited colours: 3 when lit (the lights have colours)
  bool Clipped = false; // a sample region (clipping planes, cropping) is set
  bool Nearest = false;
  BlendMode Blend = BlendMode::Composite;
  std::vector<V> Iso;
  V NormalizationLo, NormalizationHi, NormalizationWidth, AverageLo, AverageHi;
  bool Skipping = false;
  bool ZeroSkipping = false;
  double ColourSampleLimit = 0.0;
  double SampleLimit = 0.0;
  std::vector<RoundedFunction> Functions;
  V Exponent;
  std::array<Lane, L> Lanes;
};
} // namespace

// Rays per fast integrator: enough independent chains to hide the rounding
// kernels' latency.
constexpr int FastLanes = 4;

bool LitColoursBounded(const IntegrationSettings& s, double largestColour)
{
  const LightingSettings& l = s.Lighting;
  double diffuse = 0.0, specular = 0.0, ambient = 0.0;
  for (const SceneLight& light : l.Lights)
  {
    for (int c = 0; c < 3; ++c)
    {
      diffuse += std::fabs(light.Diffuse[c]);
      specular += std::fabs(light.Specular[c]);
      ambient += std::fabs(light.Ambient[c]);
    }
  }
  const double colour = std::max(largestColour, 1.0);
  const double f = 1.0 + std::ldexp(1.0, 4 - s.Formats[Stage::Shading].Precision);
  const double power = std::pow(f, std::max(l.SpecularPower, 1.0));
  const double bound = std::fabs(l.Ambient) * std::max(ambient, colour) +
    std::fabs(l.Diffuse) * f * diffuse * colour + std::fabs(l.Specular) * power * specular;
  const long emax = std::min(s.Formats[Stage::Shading].EMax, s.Formats[Stage::Compositing].EMax);
  return std::isfinite(bound) && bound < std::ldexp(1.0, static_cast<int>(std::min(emax - 3, 1000L)));
}

std::unique_ptr<RayIntegrator> MakeRayIntegrator(
  const PreparedScene& scene, const TransferFunctions& tf, const IntegrationSettings& settings)
{
  if (scene.Chosen == Backend::Fast)
  {
    if (settings.Vectorized)
    {
      if (auto simd = MakeSimdRayIntegrator(scene, tf, settings))
      {
        return simd;
      }
    }
    // One compiled kernel when all stages share it (the common case), else
    // a per-operation switch.
    const Kernel k = scene.Kernels[0];
    const bool uniform = std::all_of(
      scene.Kernels.begin(), scene.Kernels.end(), [k](Kernel x) { return x == k; });
    if (uniform && k == Kernel::NativeDouble)
    {
      return std::unique_ptr<RayIntegrator>(
        new Integrator<FastArith<Kernel::NativeDouble>, FastLanes>(scene, tf, settings));
    }
    if (uniform && k == Kernel::NativeFloat)
    {
      return std::unique_ptr<RayIntegrator>(
        new Integrator<FastArith<Kernel::NativeFloat>, FastLanes>(scene, tf, settings));
    }
    if (uniform && k == Kernel::RoundedDouble)
    {
      return std::unique_ptr<RayIntegrator>(
        new Integrator<FastArith<Kernel::RoundedDouble>, FastLanes>(scene, tf, settings));
    }
    if (uniform && k == Kernel::ErrorFreeDouble)
    {
      return std::unique_ptr<RayIntegrator>(
        new Integrator<FastArith<Kernel::ErrorFreeDouble>, FastLanes>(scene, tf, settings));
    }
    return std::unique_ptr<RayIntegrator>(new Integrator<FastArith<AnyKernel>, FastLanes>(scene, tf, settings));
  }
  return std::unique_ptr<RayIntegrator>(new Integrator<MpfrArith, 1>(scene, tf, settings));
}

} // namespace pdvr
