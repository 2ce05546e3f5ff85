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

// NG registers of four rays each, processed together so that their chains of
// rounded operations interleave.
template <int NG>
using VD = std::array<__m256d, NG>;
template <int NG>
using VI = std::array<__m256i, NG>;
#define PDVR_EACH _Pragma("GCC unroll 4") for (int j = 0; j < NG; ++j)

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

  // The same on NG registers.
  template <int NG>
  PDVR_AVX2_INLINE VD<NG> Set(const VD<NG>& x, const VI<NG>& live)
  {
    VD<NG> r;
    PDVR_EACH r[j] = this->Set(x[j], live[j]);
    return r;
  }
#define PDVR_BINARY_PACK(Op)                                                                        \
  template <int NG>                                                                                 \
  PDVR_AVX2_INLINE VD<NG> Op(const VD<NG>& a, const VD<NG>& b, const VI<NG>& live)                  \
  {                                                                                                 \
    VD<NG> r;                                                                                       \
    PDVR_EACH r[j] = this->Op(a[j], b[j], live[j]);                                                 \
    return r;                                                                                       \
  }
  PDVR_BINARY_PACK(Add)
  PDVR_BINARY_PACK(Sub)
  PDVR_BINARY_PACK(Mul)
  PDVR_BINARY_PACK(Div)
#undef PDVR_BINARY_PACK
  template <int NG>
  PDVR_AVX2_INLINE VD<NG> Pow(const VD<NG>& x, double e, const VI<NG>& live)
  {
    VD<NG> r;
    PDVR_EACH r[j] = this->Pow(x[j], e, live[j]);
    return r;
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
      this->SampleAll(rays, count, next, rgba, live);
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

  // Integrator::SampleAll on every group: one sample per live lane; the groups
  // that are not skipped are shaded together.
  PDVR_AVX2 void SampleAll(const RaySetup* rays, int count, int& next, double* rgba, int& live)
  {
    int liveLanes[Groups];
    Location at[Groups];
    bool skip[Groups];
    int shaded[Groups];
    int nShaded = 0;
    for (int j = 0; j < Groups; ++j)
    {
      Group& g = this->G[j];
      int moving = 0;
      liveLanes[j] = 0;
      for (int i = 0; i < W; ++i)
      {
        liveLanes[j] |= (g.Pixel[i] >= 0) << i;
        moving |= (g.N[i] > 0) << i;
      }
      skip[j] = true;
      if (liveLanes[j] == 0)
      {
        continue;
      }
      if (moving != 0)
      {
        const __m256d move = AsDouble(LaneMask(moving));
        for (int k = 0; k < 3; ++k)
        {
          const __m256d pos = _mm256_load_pd(g.Pos[k]);
          const __m256d stepped = this->FPos.Add(pos, _mm256_load_pd(g.Step[k]), LaneMask(liveLanes[j] & moving));
          _mm256_store_pd(g.Pos[k], Blend(pos, stepped, move));
        }
      }
      this->Locate(g, LaneMask(liveLanes[j]), at[j]);
      bool transparent = this->Skipping;
      for (int i = 0; i < W && transparent; ++i)
      {
        transparent = g.Pixel[i] < 0 || this->InTransparentBlock(at[j], i);
      }
      skip[j] = transparent;
      if (!transparent)
      {
        shaded[nShaded++] = j;
      }
    }
    static_assert(Groups == 2, "the dispatch below pairs two groups");
    if (nShaded == 2)
    {
      this->Shade<2>(shaded, liveLanes, at, skip);
    }
    else if (nShaded == 1)
    {
      this->Shade<1>(shaded, liveLanes, at, skip);
    }
    for (int j = 0; j < Groups; ++j)
    {
      Group& g = this->G[j];
      const int opaque = this->Settings.EarlyTermination && !skip[j]
        ? LaneBits(_mm256_cmp_pd(_mm256_load_pd(g.AccAlpha), Splat(1.0), _CMP_EQ_OQ))
        : 0;
      for (int i = 0; i < W; ++i)
      {
        if (g.Pixel[i] < 0)
        {
          continue;
        }
        ++g.N[i];
        ++(skip[j] ? this->Skipped : this->Samples);
        if (g.N[i] >= g.Total[i] || (opaque & (1 << i)))
        {
          this->Finish(g, i, rgba);
          live -= !this->Start(g, i, rays, count, next, rgba);
        }
      }
    }
  }

  // Integrator::Shade on NG groups at once (the groups listed in which):
  // interpolation, classification, correction and compositing. skip[group]
  // becomes true where every live lane's compositing was a no-op.
  template <int NG>
  PDVR_AVX2_INLINE void Shade(const int* which, const int* liveLanes, const Location* at, bool* skip)
  {
    VI<NG> live;
    PDVR_EACH live[j] = LaneMask(liveLanes[which[j]]);
    const VD<NG> sample = this->Interpolate<NG>(which, at, live);
    const VD<NG> opacity = this->Classify<NG>(this->Functions[0], sample, live);
    // a_d = 1 - (1 - a)^(d/d_r)
    VD<NG> one;
    PDVR_EACH one[j] = Splat(1.0);
    const VD<NG> alpha = this->SameClsCor ? opacity : this->FCor.template Set<NG>(opacity, live);
    const VD<NG> oneMinus = this->FCor.template Sub<NG>(one, alpha, live);
    const VD<NG> powered = this->FCor.template Pow<NG>(oneMinus, this->Exponent, live);
    const VD<NG> corrected = this->FCor.template Sub<NG>(one, powered, live);
    const VD<NG> alphaD = this->SameCorCmp ? corrected : this->FCmp.template Set<NG>(corrected, live);
    VD<NG> accAlpha, noopMask;
    VI<NG> colourLive;
    PDVR_EACH
    {
      accAlpha[j] = _mm256_load_pd(this->G[which[j]].AccAlpha);
      int noop = 0;
      if (this->ZeroSkipping)
      {
        const __m256d sign = Splat(-0.0);
        const __m256d finite = _mm256_cmp_pd(
          _mm256_andnot_pd(sign, accAlpha[j]), Splat(std::numeric_limits<double>::infinity()), _CMP_LT_OQ);
        const __m256d small =
          _mm256_cmp_pd(_mm256_andnot_pd(sign, sample[j]), Splat(this->ColourSampleLimit), _CMP_LT_OQ);
        noop = LaneBits(_mm256_and_pd(_mm256_and_pd(AsDouble(IsZero(alphaD[j])), finite), small));
      }
      const int lanes = liveLanes[which[j]];
      // Every live lane a no-op: the scalar integrator skips the compositing
      // (this group computes along with the others, with no lane live, and
      // keeps nothing).
      skip[which[j]] = (lanes & ~noop) == 0;
      if (skip[which[j]])
      {
        live[j] = _mm256_setzero_si256();
      }
      noopMask[j] = AsDouble(LaneMask(noop));
      colourLive[j] = _mm256_andnot_si256(AsInt(noopMask[j]), live[j]);
    }
    const VD<NG> transparency = this->FCmp.template Sub<NG>(one, accAlpha, live);
    for (int c = 0; c < this->Channels; ++c)
    {
      // Lanes whose update is a no-op composite c = 0, as the scalar path does.
      VD<NG> classified = this->Classify<NG>(this->Functions[c + 1], sample, colourLive);
      PDVR_EACH classified[j] = Blend(classified[j], _mm256_setzero_pd(), noopMask[j]);
      const VD<NG> colour = this->SameClsCmp ? classified : this->FCmp.template Set<NG>(classified, live);
      const VD<NG> associated = this->FCmp.template Mul<NG>(colour, alphaD, live);
      const VD<NG> product = this->FCmp.template Mul<NG>(transparency, associated, live);
      VD<NG> acc;
      PDVR_EACH acc[j] = _mm256_load_pd(this->G[which[j]].AccColour[c]);
      acc = this->FCmp.template Add<NG>(acc, product, live);
      PDVR_EACH
      {
        if (!skip[which[j]])
        {
          _mm256_store_pd(this->G[which[j]].AccColour[c], acc[j]);
        }
      }
    }
    const VD<NG> product = this->FCmp.template Mul<NG>(transparency, alphaD, live);
    accAlpha = this->FCmp.template Add<NG>(accAlpha, product, live);
    PDVR_EACH
    {
      if (!skip[which[j]])
      {
        _mm256_store_pd(this->G[which[j]].AccAlpha, accAlpha[j]);
      }
    }
  }

  // Integrator::Classify: the clamped ends, constant functions, merged nodes,
  // else y_j + RN(RN(RN(v - x_j) / dx_j) * dy_j) with j the last node <= v.
  template <int NG>
  PDVR_AVX2_INLINE VD<NG> Classify(const SimdFunction& f, const VD<NG>& v, const VI<NG>& live)
  {
    const size_t n = f.X.size();
    const __m256d one = Splat(1.0);
    VD<NG> xlo, dx, dy, ylo, below, above, merged, constant;
    std::array<__m128i, NG> lo;
    VI<NG> interior;
    bool anyInterior = false, anyMerged = false;
    PDVR_EACH
    {
      // Counting the nodes at or below v (FastArith's Cmp(x_j, v) <= 0 is
      // "not greater", NaN included).
      __m256d count = _mm256_setzero_pd();
      for (size_t k = 1; k + 1 < n; ++k)
      {
        count = _mm256_add_pd(count, _mm256_and_pd(_mm256_cmp_pd(Splat(f.X[k]), v[j], _CMP_NGT_UQ), one));
      }
      lo[j] = _mm256_cvttpd_epi32(count);
      xlo[j] = _mm256_i32gather_pd(f.X.data(), lo[j], 8);
      dx[j] = _mm256_i32gather_pd(f.DX.data(), lo[j], 8);
      dy[j] = _mm256_i32gather_pd(f.DY.data(), lo[j], 8);
      ylo[j] = _mm256_i32gather_pd(f.Y.data(), lo[j], 8);
      below[j] = _mm256_cmp_pd(v[j], Splat(f.X[0]), _CMP_NGT_UQ);
      above[j] = _mm256_cmp_pd(v[j], Splat(f.X[n - 1]), _CMP_NLT_UQ);
      merged[j] = _mm256_cmp_pd(dx[j], _mm256_setzero_pd(), _CMP_EQ_OQ);
      constant[j] = f.Constant
        ? _mm256_cmp_pd(_mm256_andnot_pd(Splat(-0.0), v[j]), Splat(this->SampleLimit), _CMP_LT_OQ)
        : _mm256_setzero_pd();
      interior[j] = _mm256_andnot_si256(
        AsInt(_mm256_or_pd(_mm256_or_pd(below[j], above[j]), _mm256_or_pd(merged[j], constant[j]))), live[j]);
      anyInterior = anyInterior || !_mm256_testz_si256(interior[j], interior[j]);
      anyMerged = anyMerged || LaneBits(merged[j]) != 0;
    }
    VD<NG> out = ylo;
    if (anyInterior)
    {
      const VD<NG> diff = this->FCls.template Sub<NG>(v, xlo, interior);
      const VD<NG> t = this->FCls.template Div<NG>(diff, dx, interior);
      const VD<NG> prod = this->FCls.template Mul<NG>(t, dy, interior);
      out = this->FCls.template Add<NG>(ylo, prod, interior);
    }
    PDVR_EACH
    {
      if (anyMerged)
      {
        out[j] = Blend(out[j], _mm256_i32gather_pd(f.Y.data() + 1, lo[j], 8), merged[j]);
      }
      out[j] = Blend(out[j], Splat(f.Y[n - 1]), above[j]);
      out[j] = Blend(out[j], Splat(f.Y[0]), below[j]);
      out[j] = Blend(out[j], Splat(f.Y[0]), constant[j]);
    }
    return out;
  }

  // RN(a + RN(f * RN(b - a)))
  template <int NG>
  PDVR_AVX2_INLINE VD<NG> Lerp(const VD<NG>& a, const VD<NG>& b, const VD<NG>& f, const VI<NG>& live)
  {
    return this->FInt.template Add<NG>(
      a, this->FInt.template Mul<NG>(f, this->FInt.template Sub<NG>(b, a, live), live), live);
  }

  // Integrator::Interpolate: fractions, the eight corners, seven lerps.
  template <int NG>
  PDVR_AVX2_INLINE VD<NG> Interpolate(const int* which, const Location* locations, const VI<NG>& live)
  {
    std::array<VD<NG>, 3> frac;
    std::array<VD<NG>, 8> c;
    PDVR_EACH
    {
      const Location& at = locations[which[j]];
      __m256d offset = _mm256_setzero_pd();
      __m256d delta[3];
      for (int k = 0; k < 3; ++k)
      {
        const __m256d cell = at.Cell[k];
        const __m256d exactLanes = this->FracExact ? at.Inside[k] : _mm256_setzero_pd();
        // X - floor(X) is a format number in [0, 1) there (exact, no clamp).
        const __m256d exact = _mm256_sub_pd(at.X[k], cell);
        __m256d f = exact;
        const __m256i rounded = _mm256_andnot_si256(AsInt(exactLanes), live[j]);
        if (!_mm256_testz_si256(rounded, rounded))
        {
          __m256d r = this->FInt.SubInt(at.X[k], cell, rounded);
          r = Blend(r, _mm256_setzero_pd(), _mm256_cmp_pd(r, _mm256_setzero_pd(), _CMP_LT_OQ));
          r = Blend(r, Splat(1.0), _mm256_cmp_pd(r, Splat(1.0), _CMP_GT_OQ));
          f = Blend(r, exact, exactLanes);
        }
        frac[k][j] = f;
        const __m256d stride = Splat(this->Stride[k]);
        offset = _mm256_add_pd(offset, _mm256_mul_pd(cell, stride));
        delta[k] = _mm256_mul_pd(
          _mm256_sub_pd(_mm256_min_pd(_mm256_add_pd(cell, Splat(1.0)), Splat(this->DimMinus1[k])), cell), stride);
      }
      // Offsets are below 2^31 (checked when the integrator is chosen).
      const __m128i o = _mm256_cvttpd_epi32(offset);
      const __m128i dx = _mm256_cvttpd_epi32(delta[0]);
      const __m128i dy = _mm256_cvttpd_epi32(delta[1]);
      const __m128i dz = _mm256_cvttpd_epi32(delta[2]);
      const __m128i idx[8] = { o, _mm_add_epi32(o, dx), _mm_add_epi32(o, dy),
        _mm_add_epi32(o, _mm_add_epi32(dx, dy)), _mm_add_epi32(o, dz), _mm_add_epi32(o, _mm_add_epi32(dx, dz)),
        _mm_add_epi32(o, _mm_add_epi32(dy, dz)), _mm_add_epi32(_mm_add_epi32(o, dx), _mm_add_epi32(dy, dz)) };
      for (int corner = 0; corner < 8; ++corner)
      {
        c[corner][j] = this->Scene.VoxelsFloat
          ? _mm256_cvtps_pd(_mm_i32gather_ps(this->Scene.VoxelsFloat, idx[corner], 4))
          : _mm256_i32gather_pd(this->Scene.Voxels, idx[corner], 8);
      }
    }
    // Along x: (y0,z0) (y1,z0) (y0,z1) (y1,z1); then y; then z.
    c[0] = this->Lerp<NG>(c[0], c[1], frac[0], live);
    c[2] = this->Lerp<NG>(c[2], c[3], frac[0], live);
    c[4] = this->Lerp<NG>(c[4], c[5], frac[0], live);
    c[6] = this->Lerp<NG>(c[6], c[7], frac[0], live);
    c[0] = this->Lerp<NG>(c[0], c[2], frac[1], live);
    c[4] = this->Lerp<NG>(c[4], c[6], frac[1], live);
    c[0] = this->Lerp<NG>(c[0], c[4], frac[2], live);
    return this->SameIntCls ? c[0] : this->FCls.template Set<NG>(c[0], live);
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
