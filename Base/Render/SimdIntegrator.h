// Private to the vector integrator: only RayIntegratorSimd*.cxx include this.
// SimdIntegrator: the scalar Integrator of RayIntegrator.cxx on the lanes of
// SimdLanes.h, every stage rounding through a SimdFormat (SimdFormat.h). This
// file holds its set-up and the stepping of rays from sample to sample; the
// shading of the samples (interpolation, classification, correction,
// compositing) is in SimdShading.h, included at the end: it is inlined into
// the sampling loop, so the two halves are one translation unit.
#pragma once

#include "MpfrArithmetic.h"
#include "RayIntegrator.h"
#include "SimdFormat.h"
#include "SimdLanes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <memory>
#include <type_traits>
#include <vector>

#if PDVR_HAVE_AVX2_INTEGRATOR
namespace pdvr
{
namespace
{
// A classification function with its nodes in the classification format,
// as in Integrator::RoundedFunction; DX and DY carry one extra entry so that a
// gather at the last node stays inside.
template <class T>
struct SimdFunction
{
  std::vector<T> X, Y, DX, DY;
  bool Constant = false;
  // Nodes close to evenly spaced (a tabulated colour map): the segment of v
  // is guessed as (v - X0) * InvStep and corrected against its two nodes
  // (Classify), instead of a binary search. Only where every rounded node
  // lies within GuessSlack segments of its even place.
  bool Even = false;
  T X0 = 0, InvStep = 0;
};

// How far (in segments) a rounded node may lie from its even place for the
// guessed segment search; its correction takes up to GuessSlack + 1 steps.
constexpr double GuessSlack = 2.0;

template <class T>
bool SameBits(const std::vector<T>& a, const std::vector<T>& b)
{
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// Integrator (RayIntegrator.cxx) on V's lanes, every stage rounding in Mode.
template <class V, LaneRounding Mode>
class SimdIntegrator final : public RayIntegrator
{
  using T = typename V::T;
  using R = typename V::R;
  using I = typename V::I;
  using Index = typename V::Index;
  static constexpr int W = V::W;
  static constexpr int Groups = 2; // registers of rays in flight

  // W rays, structure of arrays. Idle lanes (Pixel -1) keep their last
  // values; their results are never used and never sent to the scalar kernel.
  struct Group
  {
    alignas(32) T Pos[3][W];
    alignas(32) T Step[3][W];
    alignas(32) T AccColour[3][W];
    alignas(32) T AccAlpha[W];
    alignas(32) T Direction[3][W]; // Shade: the ray's unit direction (shading format)
    int Left[W];     // samples still to take on the lane's ray
    int Pixel[W];    // index into the caller's rays; -1: idle
    int Live = 0;    // lanes with a ray (bit i: lane i)
    int Moving = 0;  // lanes past their ray's first sample
  };

  // Where the current samples of a group lie (Integrator::Locate).
  struct Location
  {
    R X[3], Cell[3], Inside[3];
    Index CellIndex[3];
  };

public:
  SimdIntegrator(const PreparedScene& scene, const TransferFunctions& tf, const IntegrationSettings& s)
    : Scene(scene)
    , Functions(tf)
    , Settings(s)
    , Same(s.Formats)
    , FPos(s.Formats[Stage::Position])
    , FInt(s.Formats[Stage::Interpolation])
    , FCls(s.Formats[Stage::Classification])
    , FCor(s.Formats[Stage::Correction])
    , FCmp(s.Formats[Stage::Compositing])
    , FShd(s.Formats[Stage::Shading])
  {
    for (Group& g : this->G)
    {
      for (int i = 0; i < W; ++i)
      {
        for (int k = 0; k < 3; ++k)
        {
          g.Pos[k][i] = g.Step[k][i] = g.AccColour[k][i] = g.Direction[k][i] = 0;
        }
        g.AccAlpha[i] = 0;
        g.Left[i] = 0;
        g.Pixel[i] = -1;
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      const int d = std::max(scene.Volume.Dimensions[k], 1);
      this->DimMinus1[k] = d - 1;
      this->DimMinus2[k] = std::max(d - 2, 0);
    }
    this->Nodes.push_back(this->Round(tf.Opacity));
    for (const auto& c : tf.Colour)
    {
      this->Nodes.push_back(this->Round(c));
    }
    this->Channels = static_cast<int>(tf.Colour.size());
    for (int c = 0; c < this->Channels; ++c)
    {
      // A grey map's channels are one function three times.
      this->ColourSource[c] = c;
      for (int d = 0; d < c; ++d)
      {
        const SimdFunction<T>& a = this->Nodes[c + 1];
        const SimdFunction<T>& b = this->Nodes[d + 1];
        if (this->ColourSource[c] == c && a.Constant == b.Constant && SameBits(a.X, b.X) && SameBits(a.Y, b.Y))
        {
          this->ColourSource[c] = d;
        }
      }
      // A tabulated map's channels share their node positions: a sample's
      // segment is then searched once for all of them.
      this->SameNodesAsPrevious[c] = c > 0 && SameBits(this->Nodes[c + 1].X, this->Nodes[c].X);
    }
    // The correction exponent d/d_r, rounded once, by the MPFR path's routine.
    MpfrReal e(s.Formats[Stage::Correction].Precision);
    Rounding(s.Formats[Stage::Correction]).DivDoubles(e, s.CorrectionNumerator, s.CorrectionDenominator);
    this->Exponent = e.ToDouble();
    // Lighting (Composite only: the lanes take no other blend mode).
    this->Shading = s.Lighting.Shade && s.Blend == BlendMode::Composite;
    this->OutChannels = this->Shading ? 3 : this->Channels;
    bool litFinite = true;
    if (this->Shading)
    {
      this->SetUpLighting(s);
      double colour = 1.0;
      for (size_t f = 1; f < this->Nodes.size(); ++f)
      {
        for (const T y : this->Nodes[f].Y)
        {
          colour = std::max(colour, std::fabs(static_cast<double>(y)));
        }
      }
      litFinite = LitColoursBounded(s, colour);
    }
    // Skipping a sample of opacity 0 needs its lit colour finite too.
    this->Skipping = litFinite && s.EmptySpaceSkipping && !scene.Transparent.empty();
    this->ZeroSkipping = litFinite && s.EmptySpaceSkipping && scene.ColoursBounded;
    this->LerpShortcut = 4.0 * scene.VoxelMagnitude <
      std::ldexp(1.0, static_cast<int>(std::min(s.Formats[Stage::Interpolation].EMax - 1, 1000L)));
    this->ColourSampleLimit = LimitIn<T>(0.5 * scene.ColourSampleLimit);
    this->SampleLimit = LimitIn<T>(0.5 * scene.ConstantSampleLimit);
    const int pc = s.Formats[Stage::Classification].Precision;
    this->MemoStride = 1 + this->Channels;
    const size_t entries = (size_t(1) << (8 + pc)) * this->MemoStride;
    // Up to 8 MiB per thread: an RGB map at p = 11 (fp16) needs exactly that
    // (2^19 keys x 4 floats); at 4 MiB it went without the memo and fp16
    // cost more than p = 24.
    if (W == 8 && Mode == LaneRounding::Rounded && entries * sizeof(T) <= (size_t(8) << 20))
    {
      this->MemoShift = 24 - pc;
      this->Memo.assign(entries, std::numeric_limits<T>::quiet_NaN());
    }
  }

  // Float lanes need every node value to be a float.
  bool NodesFit() const { return this->NodesHeld; }

  long long Fallbacks() const override
  {
    return this->FPos.Scalar.Fallbacks() + this->FInt.Scalar.Fallbacks() + this->FCls.Scalar.Fallbacks() +
      this->FCor.Scalar.Fallbacks() + this->FCmp.Scalar.Fallbacks() + this->FShd.Scalar.Fallbacks() +
      (this->Redo ? this->Redo->Fallbacks() : 0);
  }

  long long PowLanes() const override { return this->FCor.PowAsked + this->FShd.PowAsked; }
  long long PowLanesDeclined() const override { return this->FCor.PowDeclined + this->FShd.PowDeclined; }

  const char* Lanes() const override
  {
    switch (Mode)
    {
      case LaneRounding::Rounded:
        return W == 8 ? "8 x float, rounded to p" : "4 x double, rounded to p";
      case LaneRounding::ErrorFree:
        return "4 x double, error-free";
      case LaneRounding::Identity:
        return "8 x float, p = 24";
      case LaneRounding::Native:
        return "8 x binary32";
      case LaneRounding::Double:
        return "4 x double, native";
    }
    return "";
  }

  long long BatchesRedone() const override { return this->Redone; }

  PDVR_AVX2 void IntegrateRays(const RaySetup* rays, int count, double* rgba) override
  {
    const long long samples = this->Samples, skipped = this->Skipped;
    int next = 0;
    int live = 0;
    for (Group& g : this->G)
    {
      for (int i = 0; i < W; ++i)
      {
        live += this->Start(g, i, rays, count, next, rgba);
      }
    }
    while (live > 0)
    {
      this->SampleAll(rays, count, next, rgba, live);
    }
    if (this->Escaped())
    {
      // A value the lanes cannot hold: the whole batch again on the scalar
      // integrator (the same bits by construction), counted once.
      this->Samples = samples;
      this->Skipped = skipped;
      for (auto* f : { &this->FPos, &this->FInt, &this->FCls, &this->FCor, &this->FCmp, &this->FShd })
      {
        f->Escaped = false;
      }
      this->StartEscaped = false;
      std::fill(this->Memo.begin(), this->Memo.end(), std::numeric_limits<T>::quiet_NaN());
      if (!this->Redo)
      {
        IntegrationSettings scalar = this->Settings;
        scalar.Vectorized = false;
        this->Redo = MakeRayIntegrator(this->Scene, this->Functions, scalar);
      }
      ++this->Redone;
      const long long s0 = this->Redo->SamplesTaken(), k0 = this->Redo->SamplesSkipped();
      this->Redo->IntegrateRays(rays, count, rgba);
      this->Samples += this->Redo->SamplesTaken() - s0;
      this->Skipped += this->Redo->SamplesSkipped() - k0;
    }
  }

private:
  bool Escaped() const
  {
    return this->StartEscaped || this->FPos.Escaped || this->FInt.Escaped || this->FCls.Escaped ||
      this->FCor.Escaped || this->FCmp.Escaped || this->FShd.Escaped;
  }

  // A constant of the render in a lane: float lanes hold only floats (else
  // the integrator declines, as for transfer-function nodes).
  T HoldConstant(double x)
  {
    this->NodesHeld = this->NodesHeld && Holds<T>(x);
    return static_cast<T>(x);
  }

  // Integrator::SetUpLighting: the lighting's constants rounded once into
  // the shading format.
  void SetUpLighting(const IntegrationSettings& s)
  {
    const LightingSettings& l = s.Lighting;
    this->HeadlightModel = l.Headlight;
    this->TwoSided = l.TwoSided;
    this->SameIntShd = s.Formats[Stage::Interpolation] == s.Formats[Stage::Shading];
    this->SameClsShd = s.Formats[Stage::Classification] == s.Formats[Stage::Shading];
    this->SameShdCmp = s.Formats[Stage::Shading] == s.Formats[Stage::Compositing];
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        this->GradientToWorld[r][c] = this->HoldConstant(this->FShd.Scalar.Set(l.GradientToWorld[r][c]));
      }
    }
    this->MaterialAmbient = this->HoldConstant(this->FShd.Scalar.Set(l.Ambient));
    this->MaterialDiffuse = this->HoldConstant(this->FShd.Scalar.Set(l.Diffuse));
    this->MaterialSpecular = this->HoldConstant(this->FShd.Scalar.Set(l.Specular));
    this->MaterialPower = this->FShd.Scalar.Set(l.SpecularPower);
    for (size_t j = 0; j < l.LitLights(); ++j)
    {
      const SceneLight& light = l.Lights[j];
      std::array<T, 3> direction, diffuse, specular;
      for (int c = 0; c < 3; ++c)
      {
        direction[c] = this->HoldConstant(this->FShd.Scalar.Set(light.Direction[c]));
        diffuse[c] = this->HoldConstant(this->FShd.Scalar.Set(light.Diffuse[c]));
        specular[c] = this->HoldConstant(this->FShd.Scalar.Set(light.Specular[c]));
      }
      this->LightDirections.push_back(direction);
      this->LightDiffuse.push_back(diffuse);
      this->LightSpecular.push_back(specular);
    }
    double ambient[3];
    l.AmbientSum(ambient);
    for (int c = 0; c < 3; ++c)
    {
      this->AmbientSum[c] = this->HoldConstant(this->FShd.Scalar.Set(ambient[c]));
    }
  }

  // Stores a scalar kernel's result in a lane.
  T Hold(double x)
  {
    if constexpr (std::is_same<T, float>::value)
    {
      this->StartEscaped = this->StartEscaped || !Holds<T>(x);
    }
    return static_cast<T>(x);
  }

  SimdFunction<T> Round(const PiecewiseLinear& f)
  {
    SimdFunction<T> r;
    std::vector<double> x, y;
    for (size_t j = 0; j < f.X.size(); ++j)
    {
      x.push_back(this->FCls.Scalar.Set(f.X[j]));
      y.push_back(this->FCls.Scalar.Set(f.Y[j]));
    }
    const size_t n = x.size();
    // As the scalar integrator decides it, with FastArith's comparison.
    r.Constant = n > 0 && std::isfinite(y[0]) && !(y[0] == 0.0 && std::signbit(y[0]));
    for (size_t j = 1; j < n; ++j)
    {
      r.Constant = r.Constant && !(y[j] > y[0]) && !(y[j] < y[0]) && std::signbit(y[j]) == std::signbit(y[0]);
    }
    std::vector<double> dx, dy;
    for (size_t j = 0; j + 1 < n; ++j)
    {
      dx.push_back(this->FCls.Scalar.Sub(x[j + 1], x[j]));
      dy.push_back(this->FCls.Scalar.Sub(y[j + 1], y[j]));
    }
    dx.push_back(0.0);
    dy.push_back(0.0);
    for (const auto* v : { &x, &y, &dx, &dy })
    {
      for (double d : *v)
      {
        this->NodesHeld = this->NodesHeld && Holds<T>(d);
      }
    }
    if (n > 17 && x[n - 1] > x[0] && GuessedSegmentsEnabled())
    {
      const double inv = static_cast<double>(n - 1) / (x[n - 1] - x[0]);
      r.Even = std::isfinite(inv);
      for (size_t k = 0; k < n && r.Even; ++k)
      {
        r.Even = std::fabs((x[k] - x[0]) * inv - static_cast<double>(k)) <= GuessSlack;
      }
      r.X0 = static_cast<T>(x[0]);
      r.InvStep = static_cast<T>(inv);
    }
    r.X.assign(x.begin(), x.end());
    r.Y.assign(y.begin(), y.end());
    r.DX.assign(dx.begin(), dx.end());
    r.DY.assign(dy.begin(), dy.end());
    return r;
  }

  bool Start(Group& g, int i, const RaySetup* rays, int count, int& next, double* rgba)
  {
    const int p = NextRayToIntegrate(rays, count, next, rgba);
    if (p >= 0)
    {
      const RaySetup& ray = rays[p];
      for (int c = 0; c < 3; ++c)
      {
        g.AccColour[c][i] = 0;
      }
      g.AccAlpha[i] = 0;
      for (int k = 0; k < 3; ++k)
      {
        g.Pos[k][i] = this->Hold(this->FPos.Scalar.Set(ray.Entry[k]));
        g.Step[k][i] = this->Hold(this->FPos.Scalar.Set(ray.Step[k]));
        if (this->Shading)
        {
          g.Direction[k][i] = this->Hold(this->FShd.Scalar.Set(ray.Direction[k]));
        }
      }
      g.Left[i] = static_cast<int>(ray.Samples); // at most MaxSamplesPerRay
      g.Pixel[i] = p;
      g.Live |= 1 << i;
      g.Moving &= ~(1 << i);
      return true;
    }
    g.Pixel[i] = -1;
    g.Live &= ~(1 << i);
    return false;
  }

  void Finish(const Group& g, int i, double* rgba) const
  {
    double* out = rgba + 4 * g.Pixel[i];
    for (int c = 0; c < 3; ++c)
    {
      out[c] = static_cast<double>(g.AccColour[this->OutChannels == 1 ? 0 : c][i]);
    }
    out[3] = static_cast<double>(g.AccAlpha[i]);
  }

  PDVR_AVX2_INLINE void Locate(const Group& g, I live, Location& at)
  {
    for (int k = 0; k < 3; ++k)
    {
      const R pos = V::Load(g.Pos[k]);
      at.X[k] = this->Same.PosInt ? pos : this->FInt.Set(pos, live);
    }
    this->LocateX(at);
  }

  // The cells of the positions at.X (interpolation format).
  PDVR_AVX2_INLINE void LocateX(Location& at) const
  {
    for (int k = 0; k < 3; ++k)
    {
      // floor, with NaN as 0 (mpfr_get_si); beyond the cells the clamp below
      // gives what saturating the integer would.
      const R x = at.X[k];
      const R fl = V::Blend(V::Floor(x), V::Zero(), V::template Cmp<_CMP_UNORD_Q>(x, x));
      const R cell = V::Min(V::Max(fl, V::Zero()), V::Splat(static_cast<T>(this->DimMinus2[k])));
      at.Cell[k] = cell;
      at.Inside[k] = V::template Cmp<_CMP_EQ_OQ>(fl, cell);
      at.CellIndex[k] = V::ToIndex(cell);
    }
  }

  bool InTransparentBlock(const int cell[3]) const
  {
    const PreparedScene& s = this->Scene;
    const int sh = s.BlockShift;
    const size_t b = static_cast<size_t>(cell[0] >> sh) +
      static_cast<size_t>(s.Blocks[0]) *
        (static_cast<size_t>(cell[1] >> sh) + static_cast<size_t>(s.Blocks[1]) * static_cast<size_t>(cell[2] >> sh));
    return s.Transparent[b] != 0;
  }

  // Lane i is at a sample in a transparent block: counts it as skipped and
  // steps on (taking the next ray when this one ends) to the first sample
  // outside such blocks, or idles when no ray is left. Positions and cells as
  // the vector code computes them (the same scalar kernels).
  PDVR_AVX2 void SkipLane(Group& g, int i, const RaySetup* rays, int count, int& next, double* rgba, int& live)
  {
    for (;;)
    {
      ++this->Skipped;
      bool ended = --g.Left[i] == 0;
      if (!ended)
      {
        bool moved = false;
        for (int k = 0; k < 3; ++k)
        {
          const T p = this->Hold(this->FPos.Scalar.Add(g.Pos[k][i], g.Step[k][i]));
          moved = moved || std::memcmp(&p, &g.Pos[k][i], sizeof p) != 0;
          g.Pos[k][i] = p;
        }
        if (!moved)
        {
          // RN(x + step) = x on every axis: the ray stays at this sample, in
          // this transparent block, to its end.
          this->Skipped += g.Left[i];
          g.Left[i] = 0;
          ended = true;
        }
      }
      if (ended)
      {
        this->Finish(g, i, rgba);
        if (!this->Start(g, i, rays, count, next, rgba))
        {
          --live;
          return;
        }
      }
      int cell[3];
      for (int k = 0; k < 3; ++k)
      {
        const double p = g.Pos[k][i];
        const double x = this->Same.PosInt ? p : this->FInt.Scalar.Set(p);
        const double fl = std::isnan(x) ? 0.0 : std::floor(x);
        cell[k] = static_cast<int>(std::min(std::max(fl, 0.0), static_cast<double>(this->DimMinus2[k])));
      }
      if (!this->InTransparentBlock(cell))
      {
        return;
      }
    }
  }

  // The lanes of a group whose samples lie in transparent blocks.
  PDVR_AVX2_INLINE int TransparentLanes(const Location& at) const
  {
    const PreparedScene& s = this->Scene;
    const int sh = s.BlockShift;
    const Index block = V::IndexAdd(V::IndexShiftRight(at.CellIndex[0], sh),
      V::IndexMul(V::IndexSplat(s.Blocks[0]),
        V::IndexAdd(V::IndexShiftRight(at.CellIndex[1], sh),
          V::IndexMul(V::IndexSplat(s.Blocks[1]), V::IndexShiftRight(at.CellIndex[2], sh)))));
    return V::IndexNonzero(V::GatherBytes(s.Transparent.data(), block));
  }

  // Integrator::SampleAll on every group: one sample per live lane; the groups
  // with a lane to shade are shaded together.
  PDVR_AVX2 void SampleAll(const RaySetup* rays, int count, int& next, double* rgba, int& live)
  {
    Location at[Groups];
    bool skip[Groups];
    int shaded[Groups];
    int nShaded = 0;
    // Lanes whose position did not move this step, and their accumulators
    // before it: if those do not change either, every later sample of the
    // ray repeats this one with the same result (the state it starts from is
    // the same), so the ray ends here, bits unchanged.
    int stalled[Groups];
    alignas(32) T before[Groups][4][W];
    for (int j = 0; j < Groups; ++j)
    {
      Group& g = this->G[j];
      skip[j] = true;
      stalled[j] = 0;
      if (g.Live == 0)
      {
        continue;
      }
      if (g.Moving != 0)
      {
        const R move = V::AsR(V::LaneMask(g.Moving));
        const I movingLive = V::LaneMask(g.Live & g.Moving);
        I same = V::ICmpEq(_mm256_setzero_si256(), _mm256_setzero_si256());
        for (int k = 0; k < 3; ++k)
        {
          const R pos = V::Load(g.Pos[k]);
          const R stepped = this->FPos.Add(pos, V::Load(g.Step[k]), movingLive);
          same = _mm256_and_si256(same, V::ICmpEq(V::AsI(stepped), V::AsI(pos)));
          V::Store(g.Pos[k], V::Blend(pos, stepped, move));
        }
        stalled[j] = V::LaneBits(same) & g.Live & g.Moving;
      }
      this->Locate(g, V::LaneMask(g.Live), at[j]);
      if (this->Skipping)
      {
        // A lane in a transparent block runs on alone through the skipped
        // samples (positions only) to its next sample that needs shading;
        // the register then shades only such samples.
        int moved = this->TransparentLanes(at[j]) & g.Live;
        if (moved != 0)
        {
          for (int i = 0; i < W; ++i)
          {
            if (moved & (1 << i))
            {
              this->SkipLane(g, i, rays, count, next, rgba, live);
            }
          }
          stalled[j] &= ~moved;
          if (g.Live == 0)
          {
            continue;
          }
          this->Locate(g, V::LaneMask(g.Live), at[j]);
        }
      }
      skip[j] = false;
      shaded[nShaded++] = j;
      if (stalled[j] != 0)
      {
        for (int c = 0; c < this->OutChannels; ++c)
        {
          V::Store(before[j][c], V::Load(g.AccColour[c]));
        }
        V::Store(before[j][3], V::Load(g.AccAlpha));
      }
    }
    static_assert(Groups == 2, "the dispatch below pairs two groups");
    if (nShaded == 2)
    {
      this->template Shade<2>(shaded, at, skip);
    }
    else if (nShaded == 1)
    {
      this->template Shade<1>(shaded, at, skip);
    }
    for (int j = 0; j < Groups; ++j)
    {
      Group& g = this->G[j];
      const int lanes = g.Live;
      if (lanes == 0)
      {
        continue;
      }
      (skip[j] ? this->Skipped : this->Samples) += __builtin_popcount(static_cast<unsigned>(lanes));
      const Index left = V::IndexAdd(V::IndexLoad(g.Left), V::IndexLaneMask(lanes));
      V::IndexStore(g.Left, left);
      g.Moving |= lanes;
      const int opaque = this->Settings.EarlyTermination && !skip[j]
        ? V::LaneBits(V::template Cmp<_CMP_EQ_OQ>(V::Load(g.AccAlpha), V::Splat(1)))
        : 0;
      int done = (~V::IndexNonzero(left) | opaque) & lanes;
      if (stalled[j] != 0)
      {
        I same = V::ICmpEq(V::AsI(V::Load(g.AccAlpha)), V::AsI(V::Load(before[j][3])));
        for (int c = 0; c < this->OutChannels; ++c)
        {
          same = _mm256_and_si256(same, V::ICmpEq(V::AsI(V::Load(g.AccColour[c])), V::AsI(V::Load(before[j][c]))));
        }
        int fixed = V::LaneBits(same) & stalled[j] & ~done;
        done |= fixed;
        while (fixed != 0)
        {
          const int i = __builtin_ctz(static_cast<unsigned>(fixed));
          fixed &= fixed - 1;
          this->Skipped += g.Left[i];
          g.Left[i] = 0;
        }
      }
      while (done != 0)
      {
        const int i = __builtin_ctz(static_cast<unsigned>(done));
        done &= done - 1;
        this->Finish(g, i, rgba);
        live -= !this->Start(g, i, rays, count, next, rgba);
      }
    }
  }
  // The segment of v among evenly spaced nodes, or false (SimdShading.h).
  PDVR_AVX2_INLINE bool GuessSegment(const SimdFunction<T>& f, R v, I live, R& count) const;

  // The shading phase (SimdShading.h).
  template <int NG>
  PDVR_AVX2_INLINE void Shade(const int* which, const Location* at, bool* skip);
  PDVR_AVX2_INLINE Index MemoKey(R sample) const;
  PDVR_AVX2_INLINE void Remember(R value, Index key, int k, int lanes);
  // What one Classify of some samples leaves for the next over the same
  // node positions (the colour channels of a map): the segment of each lane
  // and, unless either function is constant, the rounded position t =
  // RN(RN(v - x_j) / dx_j) in it with the lanes it holds for, since t
  // depends on the nodes' x alone.
  template <int NG>
  struct Segments
  {
    std::array<Index, NG> Lo;
    Pack<V, NG> T, Below, Above, Merged;
    Masks<V, NG> Interior;
    bool AnyInterior = false, AnyMerged = false;
    bool HasT = false;
  };
  // known: seg holds an earlier call's answers for the same samples over
  // the same node positions (and live lanes); no search is done, nor t
  // computed again where seg has it.
  template <int NG>
  PDVR_AVX2_INLINE Pack<V, NG> Classify(const SimdFunction<T>& f, const Pack<V, NG>& v, const Masks<V, NG>& live,
    Segments<NG>& seg, bool known);
  template <int NG>
  PDVR_AVX2_INLINE Pack<V, NG> ClassifyEnds(
    const SimdFunction<T>& f, const Segments<NG>& seg, Pack<V, NG> out, const Pack<V, NG>& constant) const;
  template <size_t NG>
  PDVR_AVX2_INLINE bool LeavesCorners(const Pack<V, NG>& f, const Masks<V, NG>& live,
    const std::array<Pack<V, NG>, 8>& c, std::initializer_list<int> corners) const;
  template <int NG>
  PDVR_AVX2_INLINE Pack<V, NG> Lerp(const Pack<V, NG>& a, const Pack<V, NG>& b, const Pack<V, NG>& f, const Masks<V, NG>& live);
  template <size_t NG>
  PDVR_AVX2_INLINE void LoadCorners(const Location& at, std::array<Pack<V, NG>, 8>& c, int j) const;
  template <int NG>
  PDVR_AVX2_INLINE Pack<V, NG> Interpolate(const int* which, const Location* locations, const Masks<V, NG>& live);
  // The same in the interpolation format (Interpolate converts it to cls).
  template <int NG>
  PDVR_AVX2_INLINE Pack<V, NG> InterpolateInt(const int* which, const Location* locations, const Masks<V, NG>& live);
  // Integrator::Light on the lanes (SimdShading.h): the lit colours (shading
  // format) of the samples at `at`, from their classified colours (cls; one
  // channel for a grey map), on the lanes in live.
  template <int NG>
  PDVR_AVX2_INLINE std::array<Pack<V, NG>, 3> Light(
    const int* which, const Location* at, const std::array<Pack<V, NG>, 3>& colour, const Masks<V, NG>& live);
  template <int NG>
  PDVR_AVX2_INLINE Pack<V, NG> Dot(const std::array<Pack<V, NG>, 3>& a, const std::array<Pack<V, NG>, 3>& b,
    const Masks<V, NG>& live);

  const PreparedScene& Scene;
  TransferFunctions Functions;
  IntegrationSettings Settings;
  StageCopies Same;
  SimdFormat<V, Mode> FPos, FInt, FCls, FCor, FCmp, FShd;
  // Lighting (SetUpLighting), in the shading format.
  bool Shading = false, HeadlightModel = false, TwoSided = true;
  bool SameIntShd = false, SameClsShd = false, SameShdCmp = false;
  int OutChannels = 1; // 3 when lit (a grey map gives three lit channels)
  T GradientToWorld[3][3] = {};
  T MaterialAmbient = 0, MaterialDiffuse = 0, MaterialSpecular = 0, AmbientSum[3] = {};
  double MaterialPower = 0.0;
  std::vector<std::array<T, 3>> LightDirections, LightDiffuse, LightSpecular;
  int DimMinus1[3], DimMinus2[3];
  int Channels = 1;
  int ColourSource[3] = { 0, 1, 2 }; // the first channel with the same function
  bool SameNodesAsPrevious[3] = { false, false, false }; // channel c's x equal channel c-1's
  bool Skipping = false, ZeroSkipping = false;
  T ColourSampleLimit = 0, SampleLimit = 0;
  double Exponent = 1.0;
  bool NodesHeld = true, StartEscaped = false;
  // Every b - a of the interpolation is finite: interpolated values stay
  // within the voxels' magnitude M (plus rounding), and 4M is below the
  // interpolation format's overflow threshold.
  bool LerpShortcut = false;
  std::vector<SimdFunction<T>> Nodes;
  std::array<Group, Groups> G;
  std::unique_ptr<RayIntegrator> Redo; // batches the lanes could not hold
  long long Redone = 0;
  // Float lanes at p <= 11 in classification: a_d and the classified colours
  // of each sample value seen, NaN until computed (a NaN result is never
  // kept, so it is computed each time). Entry i holds 1 + Channels values.
  std::vector<T> Memo;
  int MemoShift = 0, MemoStride = 1;
};
} // namespace
} // namespace pdvr
#endif

#include "SimdShading.h"
