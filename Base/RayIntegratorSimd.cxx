#include "RayIntegratorSimd.h"

#include "MpfrArithmetic.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define PDVR_HAVE_AVX2_INTEGRATOR 1
#include <immintrin.h>
#endif

namespace pdvr
{
#if PDVR_HAVE_AVX2_INTEGRATOR
namespace
{
// Everything below runs only after the processor was found to have AVX2; the
// rest of the library is built for baseline x86-64.
#define PDVR_AVX2 __attribute__((target("avx2")))
#define PDVR_AVX2_INLINE __attribute__((target("avx2"), always_inline)) inline

constexpr int W = 4; // lanes per register

PDVR_AVX2_INLINE __m256i Broadcast(std::uint64_t v)
{
  return _mm256_set1_epi64x(static_cast<long long>(v));
}

PDVR_AVX2_INLINE __m256i AsInt(__m256d x)
{
  return _mm256_castpd_si256(x);
}

PDVR_AVX2_INLINE __m256d AsDouble(__m256i x)
{
  return _mm256_castsi256_pd(x);
}

PDVR_AVX2_INLINE __m256i Magnitude(__m256d x)
{
  return _mm256_and_si256(AsInt(x), Broadcast(0x7FFFFFFFFFFFFFFFull));
}

// Lanes whose magnitude bits lie in [lo, hi) (both below 2^63, lo >= 1).
PDVR_AVX2_INLINE __m256i InBits(__m256i magnitude, std::uint64_t lo, std::uint64_t hi)
{
  return _mm256_and_si256(_mm256_cmpgt_epi64(magnitude, Broadcast(lo - 1)),
    _mm256_cmpgt_epi64(Broadcast(hi), magnitude));
}

// fast_detail::Moderate: |x| in [2^-960, 2^961).
PDVR_AVX2_INLINE __m256i Moderate(__m256d x)
{
  return InBits(Magnitude(x), 63ull << 52, 1984ull << 52);
}

PDVR_AVX2_INLINE __m256i IsZero(__m256d x)
{
  return _mm256_cmpeq_epi64(Magnitude(x), _mm256_setzero_si256());
}

PDVR_AVX2_INLINE int LaneBits(__m256i m)
{
  return _mm256_movemask_pd(AsDouble(m));
}

PDVR_AVX2_INLINE int LaneBits(__m256d m)
{
  return _mm256_movemask_pd(m);
}

// The lanes set in bits (bit i: lane i) as a mask register.
PDVR_AVX2_INLINE __m256i LaneMask(int bits)
{
  alignas(32) static const std::int64_t masks[16][W] = { { 0, 0, 0, 0 }, { -1, 0, 0, 0 }, { 0, -1, 0, 0 },
    { -1, -1, 0, 0 }, { 0, 0, -1, 0 }, { -1, 0, -1, 0 }, { 0, -1, -1, 0 }, { -1, -1, -1, 0 }, { 0, 0, 0, -1 },
    { -1, 0, 0, -1 }, { 0, -1, 0, -1 }, { -1, -1, 0, -1 }, { 0, 0, -1, -1 }, { -1, 0, -1, -1 },
    { 0, -1, -1, -1 }, { -1, -1, -1, -1 } };
  return _mm256_load_si256(reinterpret_cast<const __m256i*>(masks[bits & 0xF]));
}

// Lane i of a register (the vector kernels' fallbacks are per lane).
struct Lanes
{
  alignas(32) double V[W];
  PDVR_AVX2_INLINE explicit Lanes(__m256d x) { _mm256_store_pd(this->V, x); }
  double operator[](int i) const { return this->V[i]; }
};

// One stage's format: the rounding of FastFormat::RoundBits with t = 0 on four
// values at once. A lane is kept only where the scalar kernel would round the
// same binary64 result with t = 0: inside the fast range and, for the
// error-free kernel (ErrorFree), not on a p-bit midpoint (there the scalar
// kernel needs the exact error's sign). Every other live lane is redone by the
// scalar kernel, which also counts its own fallbacks to MPFR. The constants
// live in the object so that the instructions read them from memory.
template <bool ErrorFree>
class SimdFormat
{
public:
  explicit SimdFormat(const NumberFormat& f)
    : Scalar(f)
  {
    const FastFormat::RoundingBits b = this->Scalar.RoundingConstants();
    const std::uint64_t sign = 1ull << 63;
    // [Lo, Hi) as one signed comparison: |x| + (2^63 - Lo) < (Hi - Lo) - 2^63.
    const std::uint64_t v[][2] = { { 0x7FFFFFFFFFFFFFFFull, 0 }, { sign - b.LoBits, 0 },
      { (b.HiBits - b.LoBits) ^ sign, 0 }, { b.Mask, 0 }, { b.Half, 0 }, { b.HalfMinusOne, 0 },
      { b.KeepMask, 0 }, { 1, 0 } };
    std::uint64_t* dest[] = { this->AbsMask, this->RangeShift, this->RangeEnd, this->Mask, this->Half,
      this->HalfMinusOne, this->Keep, this->One };
    for (int j = 0; j < 8; ++j)
    {
      for (int i = 0; i < W; ++i)
      {
        dest[j][i] = v[j][0];
      }
    }
    this->Shift[0] = static_cast<std::uint64_t>(b.Shift);
    this->Shift[1] = 0;
  }

  FastFormat Scalar;

  PDVR_AVX2_INLINE __m256d Set(__m256d x, __m256i live)
  {
    // A conversion takes t = 0 at a midpoint too (the double is the exact value).
    const __m256i m = this->Mag(x);
    const __m256i ok = _mm256_or_si256(this->InFast(m), Zero(m));
    return this->Patch(this->Round(x), ok, live, x, x, [this](double a, double) { return this->Scalar.Set(a); });
  }

  PDVR_AVX2_INLINE __m256d Add(__m256d a, __m256d b, __m256i live)
  {
    const __m256d s = _mm256_add_pd(a, b);
    return this->Patch(this->Round(s), this->SumOk(s), live, a, b,
      [this](double x, double y) { return this->Scalar.Add(x, y); });
  }

  PDVR_AVX2_INLINE __m256d Sub(__m256d a, __m256d b, __m256i live)
  {
    const __m256d s = _mm256_sub_pd(a, b);
    return this->Patch(this->Round(s), this->SumOk(s), live, a, b,
      [this](double x, double y) { return this->Scalar.Sub(x, y); });
  }

  PDVR_AVX2_INLINE __m256d Mul(__m256d a, __m256d b, __m256i live)
  {
    const __m256d m = _mm256_mul_pd(a, b);
    const __m256i mm = this->Mag(m);
    // An exact zero (a or b zero) is the scalar kernel's result as is; a
    // zero from underflow is not.
    const __m256d zero = _mm256_setzero_pd();
    const __m256i exactZero = _mm256_and_si256(Zero(mm),
      AsInt(_mm256_or_pd(_mm256_cmp_pd(a, zero, _CMP_EQ_OQ), _mm256_cmp_pd(b, zero, _CMP_EQ_OQ))));
    return this->Patch(this->Round(m), _mm256_or_si256(this->Rounded(m, mm), exactZero), live, a, b,
      [this](double x, double y) { return this->Scalar.Mul(x, y); });
  }

  PDVR_AVX2_INLINE __m256d Div(__m256d a, __m256d b, __m256i live)
  {
    const __m256d q = _mm256_div_pd(a, b);
    __m256i ok = this->Rounded(q, this->Mag(q));
    if (ErrorFree)
    {
      ok = _mm256_and_si256(ok, _mm256_and_si256(Moderate(a), Moderate(b)));
    }
    return this->Patch(this->Round(q), ok, live, a, b,
      [this](double x, double y) { return this->Scalar.Div(x, y); });
  }

  PDVR_AVX2_INLINE __m256d Sqrt(__m256d a, __m256i live)
  {
    const __m256d r = _mm256_sqrt_pd(a);
    const __m256i positive = AsInt(_mm256_cmp_pd(a, _mm256_setzero_pd(), _CMP_GT_OQ));
    const __m256i ok = _mm256_and_si256(_mm256_and_si256(Moderate(a), positive), this->Rounded(r, this->Mag(r)));
    return this->Patch(this->Round(r), ok, live, a, a, [this](double x, double) { return this->Scalar.Sqrt(x); });
  }

  // a - c for an integer c (a cell index): the scalar kernel always takes the
  // exact error's sign there, since c need not be a p-bit number.
  PDVR_AVX2_INLINE __m256d SubInt(__m256d a, __m256d c, __m256i live)
  {
    const __m256d s = _mm256_sub_pd(a, c);
    const __m256i m = this->Mag(s);
    const __m256i ok = _mm256_or_si256(_mm256_andnot_si256(this->Midpoint(s), this->InFast(m)), Zero(m));
    return this->Patch(this->Round(s), ok, live, a, c,
      [this](double x, double y) { return this->Scalar.SubInt(x, static_cast<long>(y)); });
  }

  // FastFormat::Pow for one exponent on every lane.
  PDVR_AVX2_INLINE __m256d Pow(__m256d x, double e, __m256i live)
  {
    if (e == 1.0)
    {
      return x;
    }
    if (e == 0.5)
    {
      // sqrt for x > 0, +0 for +-0, the scalar rules for the rest.
      const __m256d zero = _mm256_setzero_pd();
      const __m256i positive = AsInt(_mm256_cmp_pd(x, zero, _CMP_GT_OQ));
      const __m256d zeros = _mm256_cmp_pd(x, zero, _CMP_EQ_OQ);
      __m256d r = _mm256_blendv_pd(this->Sqrt(x, _mm256_and_si256(live, positive)), zero, zeros);
      const int rest = LaneBits(_mm256_andnot_si256(_mm256_or_si256(positive, AsInt(zeros)), live));
      if (rest != 0)
      {
        r = this->PatchLanes(r, rest, x, x, [this, e](double a, double) { return this->Scalar.Pow(a, e); });
      }
      return r;
    }
    return this->PatchLanes(x, LaneBits(live), x, x, [this, e](double a, double) { return this->Scalar.Pow(a, e); });
  }

private:
  alignas(32) std::uint64_t AbsMask[W], RangeShift[W], RangeEnd[W], Mask[W], Half[W], HalfMinusOne[W],
    Keep[W], One[W];
  alignas(16) std::uint64_t Shift[2];

  static PDVR_AVX2_INLINE __m256i Load(const std::uint64_t* v)
  {
    return _mm256_load_si256(reinterpret_cast<const __m256i*>(v));
  }

  PDVR_AVX2_INLINE __m256i Mag(__m256d x) const
  {
    return _mm256_and_si256(AsInt(x), Load(this->AbsMask));
  }

  static PDVR_AVX2_INLINE __m256i Zero(__m256i magnitude)
  {
    return _mm256_cmpeq_epi64(magnitude, _mm256_setzero_si256());
  }

  PDVR_AVX2_INLINE __m256i InFast(__m256i magnitude) const
  {
    return _mm256_cmpgt_epi64(Load(this->RangeEnd), _mm256_add_epi64(magnitude, Load(this->RangeShift)));
  }

  PDVR_AVX2_INLINE __m256i Midpoint(__m256d x) const
  {
    return _mm256_cmpeq_epi64(_mm256_and_si256(AsInt(x), Load(this->Mask)), Load(this->Half));
  }

  // In the fast range, and where the kernel would ask for the error's sign,
  // not on a midpoint.
  PDVR_AVX2_INLINE __m256i Rounded(__m256d r, __m256i magnitude) const
  {
    const __m256i in = this->InFast(magnitude);
    return ErrorFree ? _mm256_andnot_si256(this->Midpoint(r), in) : in;
  }

  // A sum that is zero is exact (and Round keeps +-0).
  PDVR_AVX2_INLINE __m256i SumOk(__m256d s) const
  {
    const __m256i m = this->Mag(s);
    return _mm256_or_si256(this->Rounded(s, m), Zero(m));
  }

  // RoundBits(bits, 0): add half - 1 + lsb, truncate.
  PDVR_AVX2_INLINE __m256d Round(__m256d r) const
  {
    const __m256i b = AsInt(r);
    const __m256i lsb = _mm256_and_si256(
      _mm256_srl_epi64(b, _mm_load_si128(reinterpret_cast<const __m128i*>(this->Shift))), Load(this->One));
    return AsDouble(_mm256_and_si256(
      _mm256_add_epi64(_mm256_add_epi64(b, Load(this->HalfMinusOne)), lsb), Load(this->Keep)));
  }

  template <class F>
  PDVR_AVX2_INLINE __m256d Patch(__m256d r, __m256i ok, __m256i live, __m256d a, __m256d b, F&& scalar)
  {
    // testc: every live lane ok.
    if (_mm256_testc_si256(ok, live))
    {
      return r;
    }
    return this->PatchLanes(r, LaneBits(_mm256_andnot_si256(ok, live)), a, b, scalar);
  }

  template <class F>
  PDVR_AVX2 __m256d PatchLanes(__m256d r, int lanes, __m256d a, __m256d b, F&& scalar)
  {
    Lanes out(r);
    const Lanes la(a), lb(b);
    for (int i = 0; i < W; ++i)
    {
      if (lanes & (1 << i))
      {
        out.V[i] = scalar(la[i], lb[i]);
      }
    }
    return _mm256_load_pd(out.V);
  }
};

PDVR_AVX2_INLINE __m256d Blend(__m256d a, __m256d b, __m256d takeB)
{
  return _mm256_blendv_pd(a, b, takeB);
}

PDVR_AVX2_INLINE __m256d Splat(double x)
{
  return _mm256_set1_pd(x);
}

// A classification function with its nodes in the classification format,
// as in Integrator::RoundedFunction; DX and DY carry one extra entry so that a
// gather at the last node stays inside.
struct SimdFunction
{
  std::vector<double> X, Y, DX, DY;
  bool Constant = false;
};

// EF: every stage has the error-free kernel (else every stage has the
// rounded-double kernel).
template <bool EF>
class SimdIntegrator final : public RayIntegrator
{
  static constexpr int Groups = 2; // registers of rays in flight

  // Four rays, structure of arrays. Idle lanes (Pixel -1) keep their last
  // values; their results are never used and never sent to the scalar kernel.
  struct Group
  {
    alignas(32) double Pos[3][W];
    alignas(32) double Step[3][W];
    alignas(32) double AccColour[3][W];
    alignas(32) double AccAlpha[W];
    long long N[W] = { 0, 0, 0, 0 };
    long long Total[W] = { 0, 0, 0, 0 };
    int Pixel[W] = { -1, -1, -1, -1 };
  };

public:
  SimdIntegrator(const PreparedScene& scene, const TransferFunctions& tf, const IntegrationSettings& s)
    : Scene(scene)
    , Settings(s)
    , FPos(s.Formats[Stage::Position])
    , FInt(s.Formats[Stage::Interpolation])
    , FCls(s.Formats[Stage::Classification])
    , FCor(s.Formats[Stage::Correction])
    , FCmp(s.Formats[Stage::Compositing])
  {
    for (Group& g : this->G)
    {
      for (int k = 0; k < 3; ++k)
      {
        for (int i = 0; i < W; ++i)
        {
          g.Pos[k][i] = g.Step[k][i] = g.AccColour[k][i] = 0.0;
        }
      }
      for (int i = 0; i < W; ++i)
      {
        g.AccAlpha[i] = 0.0;
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      const long d = std::max(scene.Volume.Dimensions[k], 1);
      this->DimMinus1[k] = static_cast<double>(d - 1);
      this->DimMinus2[k] = static_cast<double>(std::max(d - 2, 0L));
      this->Dim[k] = d;
    }
    this->Stride[0] = 1.0;
    this->Stride[1] = static_cast<double>(this->Dim[0]);
    this->Stride[2] = static_cast<double>(this->Dim[0] * this->Dim[1]);
    this->Functions.push_back(this->Round(tf.Opacity));
    for (const auto& c : tf.Colour)
    {
      this->Functions.push_back(this->Round(c));
    }
    this->Channels = static_cast<int>(tf.Colour.size());
    // The correction exponent d/d_r, rounded once, by the MPFR path's routine.
    MpfrReal e(s.Formats[Stage::Correction].Precision);
    Rounding(s.Formats[Stage::Correction]).DivDoubles(e, s.CorrectionNumerator, s.CorrectionDenominator);
    this->Exponent = e.ToDouble();
    this->Skipping = s.EmptySpaceSkipping && !scene.Transparent.empty();
    this->ZeroSkipping = s.EmptySpaceSkipping && scene.ColoursBounded;
    this->ColourSampleLimit = 0.5 * scene.ColourSampleLimit;
    this->SampleLimit = 0.5 * scene.ConstantSampleLimit;
    const auto& F = s.Formats;
    this->SamePosInt = F[Stage::Position] == F[Stage::Interpolation];
    this->FracExact = F[Stage::Interpolation].EMin <= 2 - F[Stage::Interpolation].Precision;
    this->SameIntCls = F[Stage::Interpolation] == F[Stage::Classification];
    this->SameClsCor = F[Stage::Classification] == F[Stage::Correction];
    this->SameCorCmp = F[Stage::Correction] == F[Stage::Compositing];
    this->SameClsCmp = F[Stage::Classification] == F[Stage::Compositing];
  }

  long long Fallbacks() const override
  {
    return this->FPos.Scalar.Fallbacks() + this->FInt.Scalar.Fallbacks() + this->FCls.Scalar.Fallbacks() +
      this->FCor.Scalar.Fallbacks() + this->FCmp.Scalar.Fallbacks();
  }

  bool Vectorized() const override { return true; }

  PDVR_AVX2 void IntegrateRays(const RaySetup* rays, int count, double* rgba) override
  {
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
      for (Group& g : this->G)
      {
        this->SampleGroup(g, rays, count, next, rgba, live);
      }
    }
  }

private:
  SimdFunction Round(const PiecewiseLinear& f)
  {
    SimdFunction r;
    const size_t n = f.X.size();
    for (size_t j = 0; j < n; ++j)
    {
      r.X.push_back(this->FCls.Scalar.Set(f.X[j]));
      r.Y.push_back(this->FCls.Scalar.Set(f.Y[j]));
    }
    // As the scalar integrator decides it, with FastArith's comparison.
    r.Constant = n > 0 && std::isfinite(r.Y[0]) && !(r.Y[0] == 0.0 && std::signbit(r.Y[0]));
    for (size_t j = 1; j < n; ++j)
    {
      r.Constant = r.Constant && !(r.Y[j] > r.Y[0]) && !(r.Y[j] < r.Y[0]) &&
        std::signbit(r.Y[j]) == std::signbit(r.Y[0]);
    }
    for (size_t j = 0; j + 1 < n; ++j)
    {
      r.DX.push_back(this->FCls.Scalar.Sub(r.X[j + 1], r.X[j]));
      r.DY.push_back(this->FCls.Scalar.Sub(r.Y[j + 1], r.Y[j]));
    }
    r.DX.push_back(0.0);
    r.DY.push_back(0.0);
    return r;
  }

  bool Start(Group& g, int i, const RaySetup* rays, int count, int& next, double* rgba)
  {
    while (next < count)
    {
      const int p = next++;
      const RaySetup& ray = rays[p];
      if (ray.Samples <= 0)
      {
        for (int c = 0; c < 4; ++c)
        {
          rgba[4 * p + c] = 0.0;
        }
        continue;
      }
      for (int c = 0; c < 3; ++c)
      {
        g.AccColour[c][i] = 0.0;
      }
      g.AccAlpha[i] = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        g.Pos[k][i] = this->FPos.Scalar.Set(ray.Entry[k]);
        g.Step[k][i] = this->FPos.Scalar.Set(ray.Step[k]);
      }
      g.N[i] = 0;
      g.Total[i] = ray.Samples;
      g.Pixel[i] = p;
      return true;
    }
    g.Pixel[i] = -1;
    return false;
  }

  void Finish(const Group& g, int i, double* rgba) const
  {
    double* out = rgba + 4 * g.Pixel[i];
    for (int c = 0; c < 3; ++c)
    {
      out[c] = g.AccColour[this->Channels == 1 ? 0 : c][i];
    }
    out[3] = g.AccAlpha[i];
  }

  // Where the current samples of a group lie (Integrator::Locate).
  struct Location
  {
    __m256d X[3], Cell[3], Inside[3];
    alignas(16) int CellIndex[3][W];
  };

  PDVR_AVX2_INLINE void Locate(const Group& g, __m256i live, Location& at)
  {
    for (int k = 0; k < 3; ++k)
    {
      const __m256d pos = _mm256_load_pd(g.Pos[k]);
      at.X[k] = this->SamePosInt ? pos : this->FInt.Set(pos, live);
      // floor, with NaN as 0 (mpfr_get_si); beyond the cells the clamp below
      // gives what saturating the integer would.
      const __m256d x = at.X[k];
      const __m256d fl = _mm256_blendv_pd(_mm256_floor_pd(x), _mm256_setzero_pd(), _mm256_cmp_pd(x, x, _CMP_UNORD_Q));
      const __m256d cell = _mm256_min_pd(_mm256_max_pd(fl, _mm256_setzero_pd()), Splat(this->DimMinus2[k]));
      at.Cell[k] = cell;
      at.Inside[k] = _mm256_cmp_pd(fl, cell, _CMP_EQ_OQ);
      _mm_store_si128(reinterpret_cast<__m128i*>(at.CellIndex[k]), _mm256_cvttpd_epi32(cell));
    }
  }

  bool InTransparentBlock(const Location& at, int i) const
  {
    const PreparedScene& s = this->Scene;
    const int sh = s.BlockShift;
    const size_t b = static_cast<size_t>(at.CellIndex[0][i] >> sh) +
      static_cast<size_t>(s.Blocks[0]) *
        (static_cast<size_t>(at.CellIndex[1][i] >> sh) +
          static_cast<size_t>(s.Blocks[1]) * static_cast<size_t>(at.CellIndex[2][i] >> sh));
    return s.Transparent[b] != 0;
  }

  PDVR_AVX2 void SampleGroup(Group& g, const RaySetup* rays, int count, int& next, double* rgba, int& live)
  {
    int liveLanes = 0, moving = 0;
    for (int i = 0; i < W; ++i)
    {
      liveLanes |= (g.Pixel[i] >= 0) << i;
      moving |= (g.N[i] > 0) << i;
    }
    if (liveLanes == 0)
    {
      return;
    }
    if (moving != 0)
    {
      const __m256d move = AsDouble(_mm256_cmpgt_epi64(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(g.N)), _mm256_setzero_si256()));
      for (int k = 0; k < 3; ++k)
      {
        const __m256d pos = _mm256_load_pd(g.Pos[k]);
        const __m256d next = this->FPos.Add(pos, _mm256_load_pd(g.Step[k]), LaneMask(liveLanes & moving));
        _mm256_store_pd(g.Pos[k], Blend(pos, next, move));
      }
    }
    Location at;
    this->Locate(g, LaneMask(liveLanes), at);
    bool skip = this->Skipping;
    for (int i = 0; i < W && skip; ++i)
    {
      skip = g.Pixel[i] < 0 || this->InTransparentBlock(at, i);
    }
    if (!skip)
    {
      skip = this->Shade(g, liveLanes, at);
    }
    const __m256d alpha = _mm256_load_pd(g.AccAlpha);
    const int opaque = this->Settings.EarlyTermination && !skip
      ? LaneBits(_mm256_cmp_pd(alpha, Splat(1.0), _CMP_EQ_OQ))
      : 0;
    for (int i = 0; i < W; ++i)
    {
      if (g.Pixel[i] < 0)
      {
        continue;
      }
      ++g.N[i];
      ++(skip ? this->Skipped : this->Samples);
      if (g.N[i] >= g.Total[i] || (opaque & (1 << i)))
      {
        this->Finish(g, i, rgba);
        live -= !this->Start(g, i, rays, count, next, rgba);
      }
    }
  }

  // Integrator::Shade on a group: interpolation, classification, correction
  // and compositing; true when every live lane's compositing was a no-op.
  PDVR_AVX2_INLINE bool Shade(Group& g, int liveLanes, const Location& at)
  {
    const __m256i live = LaneMask(liveLanes);
    const __m256d sample = this->Interpolate(live, at);
    const __m256d opacity = this->Classify(this->Functions[0], sample, live);
    // a_d = 1 - (1 - a)^(d/d_r)
    const __m256d one = Splat(1.0);
    const __m256d alpha = this->SameClsCor ? opacity : this->FCor.Set(opacity, live);
    const __m256d oneMinus = this->FCor.Sub(one, alpha, live);
    const __m256d powered = this->FCor.Pow(oneMinus, this->Exponent, live);
    const __m256d corrected = this->FCor.Sub(one, powered, live);
    const __m256d alphaD = this->SameCorCmp ? corrected : this->FCmp.Set(corrected, live);
    __m256d accAlpha = _mm256_load_pd(g.AccAlpha);
    int noop = 0;
    if (this->ZeroSkipping)
    {
      const __m256d sign = Splat(-0.0);
      const __m256d finite = _mm256_cmp_pd(_mm256_andnot_pd(sign, accAlpha), Splat(std::numeric_limits<double>::infinity()), _CMP_LT_OQ);
      const __m256d small = _mm256_cmp_pd(_mm256_andnot_pd(sign, sample), Splat(this->ColourSampleLimit), _CMP_LT_OQ);
      noop = LaneBits(_mm256_and_pd(_mm256_and_pd(AsDouble(IsZero(alphaD)), finite), small));
      if ((liveLanes & ~noop) == 0)
      {
        return true;
      }
    }
    const __m256d noopMask = AsDouble(LaneMask(noop));
    const __m256i colourLive = LaneMask(liveLanes & ~noop);
    const __m256d transparency = this->FCmp.Sub(one, accAlpha, live);
    for (int c = 0; c < this->Channels; ++c)
    {
      // Lanes whose update is a no-op composite c = 0, as the scalar path does.
      const __m256d classified = Blend(this->Classify(this->Functions[c + 1], sample, colourLive), _mm256_setzero_pd(), noopMask);
      const __m256d colour = this->SameClsCmp ? classified : this->FCmp.Set(classified, live);
      const __m256d associated = this->FCmp.Mul(colour, alphaD, live);
      const __m256d product = this->FCmp.Mul(transparency, associated, live);
      _mm256_store_pd(g.AccColour[c], this->FCmp.Add(_mm256_load_pd(g.AccColour[c]), product, live));
    }
    const __m256d product = this->FCmp.Mul(transparency, alphaD, live);
    accAlpha = this->FCmp.Add(accAlpha, product, live);
    _mm256_store_pd(g.AccAlpha, accAlpha);
    return false;
  }

  // Integrator::Classify: the clamped ends, constant functions, merged nodes,
  // else y_j + RN(RN(RN(v - x_j) / dx_j) * dy_j) with j the last node <= v.
  PDVR_AVX2_INLINE __m256d Classify(const SimdFunction& f, __m256d v, __m256i live)
  {
    const size_t n = f.X.size();
    // Counting the nodes at or below v (FastArith's Cmp(x_j, v) <= 0 is
    // "not greater", NaN included).
    __m256d count = _mm256_setzero_pd();
    const __m256d one = Splat(1.0);
    for (size_t j = 1; j + 1 < n; ++j)
    {
      count = _mm256_add_pd(count, _mm256_and_pd(_mm256_cmp_pd(Splat(f.X[j]), v, _CMP_NGT_UQ), one));
    }
    const __m128i lo = _mm256_cvttpd_epi32(count);
    const __m256d xlo = _mm256_i32gather_pd(f.X.data(), lo, 8);
    const __m256d dx = _mm256_i32gather_pd(f.DX.data(), lo, 8);
    const __m256d dy = _mm256_i32gather_pd(f.DY.data(), lo, 8);
    const __m256d ylo = _mm256_i32gather_pd(f.Y.data(), lo, 8);
    const __m256d below = _mm256_cmp_pd(v, Splat(f.X[0]), _CMP_NGT_UQ);
    const __m256d above = _mm256_cmp_pd(v, Splat(f.X[n - 1]), _CMP_NLT_UQ);
    const __m256d merged = _mm256_cmp_pd(dx, _mm256_setzero_pd(), _CMP_EQ_OQ);
    __m256d constant = _mm256_setzero_pd();
    if (f.Constant)
    {
      constant = _mm256_cmp_pd(_mm256_andnot_pd(Splat(-0.0), v), Splat(this->SampleLimit), _CMP_LT_OQ);
    }
    const __m256i interior =
      _mm256_andnot_si256(AsInt(_mm256_or_pd(_mm256_or_pd(below, above), _mm256_or_pd(merged, constant))), live);
    __m256d out = ylo;
    if (!_mm256_testz_si256(interior, interior))
    {
      const __m256d diff = this->FCls.Sub(v, xlo, interior);
      const __m256d t = this->FCls.Div(diff, dx, interior);
      const __m256d prod = this->FCls.Mul(t, dy, interior);
      out = this->FCls.Add(ylo, prod, interior);
    }
    if (LaneBits(merged) != 0)
    {
      const __m256d yhi = _mm256_i32gather_pd(f.Y.data() + 1, lo, 8);
      out = Blend(out, yhi, merged);
    }
    out = Blend(out, Splat(f.Y[n - 1]), above);
    out = Blend(out, Splat(f.Y[0]), below);
    return Blend(out, Splat(f.Y[0]), constant);
  }

  // RN(a + RN(f * RN(b - a)))
  PDVR_AVX2_INLINE __m256d Lerp(__m256d a, __m256d b, __m256d f, __m256i live)
  {
    return this->FInt.Add(a, this->FInt.Mul(f, this->FInt.Sub(b, a, live), live), live);
  }

  // Integrator::Interpolate: fractions, the eight corners, seven lerps.
  PDVR_AVX2_INLINE __m256d Interpolate(__m256i live, const Location& at)
  {
    __m256d frac[3];
    __m256d offset = _mm256_setzero_pd();
    __m256d delta[3];
    for (int k = 0; k < 3; ++k)
    {
      const __m256d cell = at.Cell[k];
      const __m256d exactLanes = this->FracExact ? at.Inside[k] : _mm256_setzero_pd();
      // X - floor(X) is a format number in [0, 1) there (exact, no clamp).
      const __m256d exact = _mm256_sub_pd(at.X[k], cell);
      __m256d f = exact;
      const __m256i rounded = _mm256_andnot_si256(AsInt(exactLanes), live);
      if (!_mm256_testz_si256(rounded, rounded))
      {
        __m256d r = this->FInt.SubInt(at.X[k], cell, rounded);
        r = Blend(r, _mm256_setzero_pd(), _mm256_cmp_pd(r, _mm256_setzero_pd(), _CMP_LT_OQ));
        r = Blend(r, Splat(1.0), _mm256_cmp_pd(r, Splat(1.0), _CMP_GT_OQ));
        f = Blend(r, exact, exactLanes);
      }
      frac[k] = f;
      const __m256d stride = Splat(this->Stride[k]);
      offset = _mm256_add_pd(offset, _mm256_mul_pd(cell, stride));
      delta[k] = _mm256_mul_pd(_mm256_sub_pd(_mm256_min_pd(_mm256_add_pd(cell, Splat(1.0)), Splat(this->DimMinus1[k])), cell), stride);
    }
    // Offsets are below 2^31 (checked when the integrator is chosen).
    const __m128i o = _mm256_cvttpd_epi32(offset);
    const __m128i dx = _mm256_cvttpd_epi32(delta[0]);
    const __m128i dy = _mm256_cvttpd_epi32(delta[1]);
    const __m128i dz = _mm256_cvttpd_epi32(delta[2]);
    const __m128i idx[8] = { o, _mm_add_epi32(o, dx), _mm_add_epi32(o, dy),
      _mm_add_epi32(o, _mm_add_epi32(dx, dy)), _mm_add_epi32(o, dz), _mm_add_epi32(o, _mm_add_epi32(dx, dz)),
      _mm_add_epi32(o, _mm_add_epi32(dy, dz)), _mm_add_epi32(_mm_add_epi32(o, dx), _mm_add_epi32(dy, dz)) };
    __m256d c[8];
    if (this->Scene.VoxelsFloat)
    {
      for (int j = 0; j < 8; ++j)
      {
        c[j] = _mm256_cvtps_pd(_mm_i32gather_ps(this->Scene.VoxelsFloat, idx[j], 4));
      }
    }
    else
    {
      for (int j = 0; j < 8; ++j)
      {
        c[j] = _mm256_i32gather_pd(this->Scene.Voxels, idx[j], 8);
      }
    }
    // Along x: (y0,z0) (y1,z0) (y0,z1) (y1,z1); then y; then z.
    c[0] = this->Lerp(c[0], c[1], frac[0], live);
    c[2] = this->Lerp(c[2], c[3], frac[0], live);
    c[4] = this->Lerp(c[4], c[5], frac[0], live);
    c[6] = this->Lerp(c[6], c[7], frac[0], live);
    c[0] = this->Lerp(c[0], c[2], frac[1], live);
    c[4] = this->Lerp(c[4], c[6], frac[1], live);
    c[0] = this->Lerp(c[0], c[4], frac[2], live);
    return this->SameIntCls ? c[0] : this->FCls.Set(c[0], live);
  }

  const PreparedScene& Scene;
  IntegrationSettings Settings;
  SimdFormat<EF> FPos, FInt, FCls, FCor, FCmp;
  long Dim[3];
  double DimMinus1[3], DimMinus2[3], Stride[3];
  int Channels = 1;
  bool Skipping = false, ZeroSkipping = false, FracExact = false;
  double ColourSampleLimit = 0.0, SampleLimit = 0.0, Exponent = 1.0;
  bool SamePosInt, SameIntCls, SameClsCor, SameCorCmp, SameClsCmp;
  std::vector<SimdFunction> Functions;
  std::array<Group, Groups> G;
};
} // namespace

std::unique_ptr<RayIntegrator> MakeSimdRayIntegrator(
  const PreparedScene& scene, const TransferFunctions& tf, const IntegrationSettings& settings)
{
  if (scene.Chosen != Backend::Fast || !__builtin_cpu_supports("avx2"))
  {
    return nullptr;
  }
  // One kernel for all stages (mixes take the scalar integrator).
  const Kernel k = scene.Kernels[0];
  for (Kernel other : scene.Kernels)
  {
    if (other != k || (k != Kernel::RoundedDouble && k != Kernel::ErrorFreeDouble))
    {
      return nullptr;
    }
  }
  // Voxel offsets in 32-bit gathers; functions with nodes to clamp to.
  double voxels = 1.0;
  for (int k = 0; k < 3; ++k)
  {
    voxels *= std::max(scene.Volume.Dimensions[k], 1);
  }
  if (voxels >= 0x1p31 || tf.Opacity.X.empty() || (!scene.Voxels && !scene.VoxelsFloat))
  {
    return nullptr;
  }
  for (const auto& c : tf.Colour)
  {
    if (c.X.empty())
    {
      return nullptr;
    }
  }
  if (k == Kernel::ErrorFreeDouble)
  {
    return std::unique_ptr<RayIntegrator>(new SimdIntegrator<true>(scene, tf, settings));
  }
  return std::unique_ptr<RayIntegrator>(new SimdIntegrator<false>(scene, tf, settings));
}
#else
std::unique_ptr<RayIntegrator> MakeSimdRayIntegrator(
  const PreparedScene&, const TransferFunctions&, const IntegrationSettings&)
{
  return nullptr;
}
#endif
} // namespace pdvr
