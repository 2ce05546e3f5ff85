#include "RayIntegratorSimd.h"

#include "MpfrArithmetic.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <type_traits>
#include <vector>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define PDVR_HAVE_AVX2_INTEGRATOR 1
#include <immintrin.h>
// std::array of __m256 drops only the intrinsic types' may_alias attribute
// (alignment is kept); the arrays are never accessed through other types.
#pragma GCC diagnostic ignored "-Wignored-attributes"
#endif

namespace pdvr
{
#if PDVR_HAVE_AVX2_INTEGRATOR
namespace
{
// Everything below runs only after the processor was found to have AVX2; the
// rest of the library is built for baseline x86-64.
#define PDVR_AVX2 __attribute__((target("avx2,fma")))
#define PDVR_AVX2_INLINE __attribute__((target("avx2,fma"), always_inline)) inline

// Lane types: the registers the integrator runs on and the few instructions it
// needs, for four doubles or eight floats per AVX2 register.
struct Double4
{
  using T = double;
  using R = __m256d;            // values
  using I = __m256i;            // bit patterns and lane masks
  using Index = __m128i;        // 32-bit indices, one per lane
  using Bits = std::uint64_t;
  static constexpr int W = 4;
  static constexpr int Precision = 53;

  static PDVR_AVX2_INLINE R Splat(T x) { return _mm256_set1_pd(x); }
  static PDVR_AVX2_INLINE R Zero() { return _mm256_setzero_pd(); }
  static PDVR_AVX2_INLINE R Load(const T* p) { return _mm256_load_pd(p); }
  static PDVR_AVX2_INLINE void Store(T* p, R x) { _mm256_store_pd(p, x); }
  static PDVR_AVX2_INLINE R Add(R a, R b) { return _mm256_add_pd(a, b); }
  static PDVR_AVX2_INLINE R Sub(R a, R b) { return _mm256_sub_pd(a, b); }
  static PDVR_AVX2_INLINE R Mul(R a, R b) { return _mm256_mul_pd(a, b); }
  static PDVR_AVX2_INLINE R Div(R a, R b) { return _mm256_div_pd(a, b); }
  static PDVR_AVX2_INLINE R Sqrt(R a) { return _mm256_sqrt_pd(a); }
  static PDVR_AVX2_INLINE R Min(R a, R b) { return _mm256_min_pd(a, b); }
  static PDVR_AVX2_INLINE R Max(R a, R b) { return _mm256_max_pd(a, b); }
  static PDVR_AVX2_INLINE R Floor(R a) { return _mm256_floor_pd(a); }
  static PDVR_AVX2_INLINE R And(R a, R b) { return _mm256_and_pd(a, b); }
  static PDVR_AVX2_INLINE R AndNot(R a, R b) { return _mm256_andnot_pd(a, b); }
  static PDVR_AVX2_INLINE R Or(R a, R b) { return _mm256_or_pd(a, b); }
  static PDVR_AVX2_INLINE R Xor(R a, R b) { return _mm256_xor_pd(a, b); }
  // The exact errors the error-free kernel takes the sign of (one fma each).
  static PDVR_AVX2_INLINE R MulError(R a, R b, R m) { return _mm256_fmsub_pd(a, b, m); }
  static PDVR_AVX2_INLINE R DivError(R q, R b, R a) { return _mm256_fnmadd_pd(q, b, a); }
  static PDVR_AVX2_INLINE R SqrtError(R r, R a) { return _mm256_fnmadd_pd(r, r, a); }
  template <int Predicate>
  static PDVR_AVX2_INLINE R Cmp(R a, R b)
  {
    return _mm256_cmp_pd(a, b, Predicate);
  }
  static PDVR_AVX2_INLINE R Blend(R a, R b, R takeB) { return _mm256_blendv_pd(a, b, takeB); }
  static PDVR_AVX2_INLINE I AsI(R x) { return _mm256_castpd_si256(x); }
  static PDVR_AVX2_INLINE R AsR(I x) { return _mm256_castsi256_pd(x); }
  static PDVR_AVX2_INLINE int LaneBits(R m) { return _mm256_movemask_pd(m); }
  static PDVR_AVX2_INLINE int LaneBits(I m) { return _mm256_movemask_pd(AsR(m)); }

  static PDVR_AVX2_INLINE I ISplat(Bits v) { return _mm256_set1_epi64x(static_cast<long long>(v)); }
  static PDVR_AVX2_INLINE I ILoad(const Bits* v) { return _mm256_load_si256(reinterpret_cast<const __m256i*>(v)); }
  static PDVR_AVX2_INLINE I IAdd(I a, I b) { return _mm256_add_epi64(a, b); }
  static PDVR_AVX2_INLINE I ICmpGt(I a, I b) { return _mm256_cmpgt_epi64(a, b); }
  static PDVR_AVX2_INLINE I ICmpEq(I a, I b) { return _mm256_cmpeq_epi64(a, b); }
  static PDVR_AVX2_INLINE I ISrl(I a, I counts) { return _mm256_srlv_epi64(a, counts); }

  // The lanes set in bits (bit i: lane i) as a mask.
  static PDVR_AVX2_INLINE I LaneMask(int bits)
  {
    alignas(32) static const std::int64_t masks[16][W] = { { 0, 0, 0, 0 }, { -1, 0, 0, 0 },
      { 0, -1, 0, 0 }, { -1, -1, 0, 0 }, { 0, 0, -1, 0 }, { -1, 0, -1, 0 }, { 0, -1, -1, 0 },
      { -1, -1, -1, 0 }, { 0, 0, 0, -1 }, { -1, 0, 0, -1 }, { 0, -1, 0, -1 }, { -1, -1, 0, -1 },
      { 0, 0, -1, -1 }, { -1, 0, -1, -1 }, { 0, -1, -1, -1 }, { -1, -1, -1, -1 } };
    return _mm256_load_si256(reinterpret_cast<const __m256i*>(masks[bits & 0xF]));
  }

  // Values that are exact integers in [0, 2^31).
  static PDVR_AVX2_INLINE Index ToIndex(R x) { return _mm256_cvttpd_epi32(x); }
  static PDVR_AVX2_INLINE Index IndexSplat(int v) { return _mm_set1_epi32(v); }
  static PDVR_AVX2_INLINE Index IndexAdd(Index a, Index b) { return _mm_add_epi32(a, b); }
  static PDVR_AVX2_INLINE Index IndexSub(Index a, Index b) { return _mm_sub_epi32(a, b); }
  static PDVR_AVX2_INLINE Index IndexMul(Index a, Index b) { return _mm_mullo_epi32(a, b); }
  static PDVR_AVX2_INLINE Index IndexMin(Index a, Index b) { return _mm_min_epi32(a, b); }
  static PDVR_AVX2_INLINE void IndexStore(int* p, Index x) { _mm_storeu_si128(reinterpret_cast<__m128i*>(p), x); }
  static PDVR_AVX2_INLINE Index IndexLoad(const int* p) { return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p)); }
  static PDVR_AVX2_INLINE Index IndexShiftRight(Index x, int n) { return _mm_srai_epi32(x, n); }
  static PDVR_AVX2_INLINE Index IndexAnd(Index a, Index b) { return _mm_and_si128(a, b); }
  static PDVR_AVX2_INLINE int IndexNonzero(Index x)
  {
    return 0xF & ~_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(x, _mm_setzero_si128())));
  }
  // -1 in the lanes set in bits.
  static PDVR_AVX2_INLINE Index IndexLaneMask(int bits)
  {
    const __m128i bit = _mm_setr_epi32(1, 2, 4, 8);
    return _mm_cmpeq_epi32(_mm_and_si128(_mm_set1_epi32(bits), bit), bit);
  }
  // The low byte of the 32 bits at bytes + i, per lane.
  static PDVR_AVX2_INLINE Index GatherBytes(const std::uint8_t* bytes, Index i)
  {
    return _mm_and_si128(_mm_i32gather_epi32(reinterpret_cast<const int*>(bytes), i, 1), _mm_set1_epi32(0xFF));
  }
  static PDVR_AVX2_INLINE R Gather(const T* base, Index i) { return _mm256_i32gather_pd(base, i, 8); }
  static PDVR_AVX2_INLINE R GatherFloat(const float* base, Index i)
  {
    return _mm256_cvtps_pd(_mm_i32gather_ps(base, i, 4));
  }
};

struct Float8
{
  using T = float;
  using R = __m256;
  using I = __m256i;
  using Index = __m256i;
  using Bits = std::uint32_t;
  static constexpr int W = 8;
  static constexpr int Precision = 24;

  static PDVR_AVX2_INLINE R Splat(T x) { return _mm256_set1_ps(x); }
  static PDVR_AVX2_INLINE R Zero() { return _mm256_setzero_ps(); }
  static PDVR_AVX2_INLINE R Load(const T* p) { return _mm256_load_ps(p); }
  static PDVR_AVX2_INLINE void Store(T* p, R x) { _mm256_store_ps(p, x); }
  static PDVR_AVX2_INLINE R Add(R a, R b) { return _mm256_add_ps(a, b); }
  static PDVR_AVX2_INLINE R Sub(R a, R b) { return _mm256_sub_ps(a, b); }
  static PDVR_AVX2_INLINE R Mul(R a, R b) { return _mm256_mul_ps(a, b); }
  static PDVR_AVX2_INLINE R Div(R a, R b) { return _mm256_div_ps(a, b); }
  static PDVR_AVX2_INLINE R Sqrt(R a) { return _mm256_sqrt_ps(a); }
  static PDVR_AVX2_INLINE R Min(R a, R b) { return _mm256_min_ps(a, b); }
  static PDVR_AVX2_INLINE R Max(R a, R b) { return _mm256_max_ps(a, b); }
  static PDVR_AVX2_INLINE R Floor(R a) { return _mm256_floor_ps(a); }
  static PDVR_AVX2_INLINE R And(R a, R b) { return _mm256_and_ps(a, b); }
  static PDVR_AVX2_INLINE R AndNot(R a, R b) { return _mm256_andnot_ps(a, b); }
  static PDVR_AVX2_INLINE R Or(R a, R b) { return _mm256_or_ps(a, b); }
  static PDVR_AVX2_INLINE R Xor(R a, R b) { return _mm256_xor_ps(a, b); }
  static PDVR_AVX2_INLINE R MulError(R a, R b, R m) { return _mm256_fmsub_ps(a, b, m); }
  static PDVR_AVX2_INLINE R DivError(R q, R b, R a) { return _mm256_fnmadd_ps(q, b, a); }
  static PDVR_AVX2_INLINE R SqrtError(R r, R a) { return _mm256_fnmadd_ps(r, r, a); }
  template <int Predicate>
  static PDVR_AVX2_INLINE R Cmp(R a, R b)
  {
    return _mm256_cmp_ps(a, b, Predicate);
  }
  static PDVR_AVX2_INLINE R Blend(R a, R b, R takeB) { return _mm256_blendv_ps(a, b, takeB); }
  static PDVR_AVX2_INLINE I AsI(R x) { return _mm256_castps_si256(x); }
  static PDVR_AVX2_INLINE R AsR(I x) { return _mm256_castsi256_ps(x); }
  static PDVR_AVX2_INLINE int LaneBits(R m) { return _mm256_movemask_ps(m); }
  static PDVR_AVX2_INLINE int LaneBits(I m) { return _mm256_movemask_ps(AsR(m)); }

  static PDVR_AVX2_INLINE I ISplat(Bits v) { return _mm256_set1_epi32(static_cast<int>(v)); }
  static PDVR_AVX2_INLINE I ILoad(const Bits* v) { return _mm256_load_si256(reinterpret_cast<const __m256i*>(v)); }
  static PDVR_AVX2_INLINE I IAdd(I a, I b) { return _mm256_add_epi32(a, b); }
  static PDVR_AVX2_INLINE I ICmpGt(I a, I b) { return _mm256_cmpgt_epi32(a, b); }
  static PDVR_AVX2_INLINE I ICmpEq(I a, I b) { return _mm256_cmpeq_epi32(a, b); }
  static PDVR_AVX2_INLINE I ISrl(I a, I counts) { return _mm256_srlv_epi32(a, counts); }

  static PDVR_AVX2_INLINE I LaneMask(int bits)
  {
    // Lane i is all ones where bit i is set.
    const __m256i bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
    return _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(bits), bit), bit);
  }

  // Values that are exact integers in [0, 2^24).
  static PDVR_AVX2_INLINE Index ToIndex(R x) { return _mm256_cvttps_epi32(x); }
  static PDVR_AVX2_INLINE Index IndexSplat(int v) { return _mm256_set1_epi32(v); }
  static PDVR_AVX2_INLINE Index IndexAdd(Index a, Index b) { return _mm256_add_epi32(a, b); }
  static PDVR_AVX2_INLINE Index IndexSub(Index a, Index b) { return _mm256_sub_epi32(a, b); }
  static PDVR_AVX2_INLINE Index IndexMul(Index a, Index b) { return _mm256_mullo_epi32(a, b); }
  static PDVR_AVX2_INLINE Index IndexMin(Index a, Index b) { return _mm256_min_epi32(a, b); }
  static PDVR_AVX2_INLINE void IndexStore(int* p, Index x) { _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), x); }
  static PDVR_AVX2_INLINE Index IndexLoad(const int* p) { return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)); }
  static PDVR_AVX2_INLINE Index IndexShiftRight(Index x, int n) { return _mm256_srai_epi32(x, n); }
  static PDVR_AVX2_INLINE Index IndexAnd(Index a, Index b) { return _mm256_and_si256(a, b); }
  static PDVR_AVX2_INLINE int IndexNonzero(Index x)
  {
    return 0xFF & ~_mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(x, _mm256_setzero_si256())));
  }
  static PDVR_AVX2_INLINE Index IndexLaneMask(int bits) { return LaneMask(bits); }
  static PDVR_AVX2_INLINE Index GatherBytes(const std::uint8_t* bytes, Index i)
  {
    return _mm256_and_si256(_mm256_i32gather_epi32(reinterpret_cast<const int*>(bytes), i, 1), _mm256_set1_epi32(0xFF));
  }
  static PDVR_AVX2_INLINE R Gather(const T* base, Index i) { return _mm256_i32gather_ps(base, i, 4); }
  static PDVR_AVX2_INLINE R GatherFloat(const float* base, Index i) { return _mm256_i32gather_ps(base, i, 4); }
};

// NG registers processed together so that their chains of rounded operations
// interleave.
template <class V, int NG>
using Pack = std::array<typename V::R, NG>;
template <class V, int NG>
using Masks = std::array<typename V::I, NG>;
#define PDVR_EACH _Pragma("GCC unroll 4") for (int j = 0; j < NG; ++j)

// How a stage's lanes round. With lane precision q (53 for doubles, 24 for
// floats), each operation is done in the lanes' arithmetic and its result then
// rounded to p: innocuous double rounding (RN_p(RN_q(x)) = RN_p(x) for
// operands with p bits and q >= 2p + 2, Figueroa 1995) gives the scalar
// kernel's value wherever the lane result lies in the fast range.
enum class LaneRounding
{
  Rounded,   // RN_p of the lane result (doubles: p <= 25; floats: p <= 11)
  ErrorFree, // doubles, 26 <= p <= 52: the same except at p-bit midpoints
  Identity,  // floats, p = 24 over a wider exponent range: the float result itself
  Native,    // floats, exactly binary32: every float result, unchecked
  Double     // doubles, p = 53 (the native-double kernel): results in its guard range
};

// The smallest T at or above x: for a T value v, v < x exactly when v < it.
template <class T>
T LimitIn(double x)
{
  if constexpr (std::is_same<T, float>::value)
  {
    float f = static_cast<float>(x);
    if (static_cast<double>(f) < x)
    {
      f = std::nextafter(f, std::numeric_limits<float>::infinity());
    }
    return f;
  }
  return x;
}

// Whether a T holds x exactly (NaN: no).
template <class T>
bool Holds(double x)
{
  return static_cast<double>(static_cast<T>(x)) == x;
}

// Vector lanes to doubles for the scalar kernel, and back.
template <class V>
struct LaneValues
{
  alignas(32) typename V::T X[V::W];
  PDVR_AVX2_INLINE explicit LaneValues(typename V::R x) { V::Store(this->X, x); }
};

// One stage's format on V's lanes: the rounding of FastFormat::RoundBits with
// t = 0, on every lane at once. A lane is kept only where the scalar kernel
// would give the same value: its result inside the fast range (for floats also
// inside [2^-100, 2^100], so that the float operation neither underflowed nor
// overflowed) and, for the error-free kernel, not on a p-bit midpoint (there
// the scalar kernel needs the exact error's sign). Every other live lane is
// redone by the scalar kernel, which also counts its own fallbacks to MPFR. A
// result the lanes cannot hold (float lanes: not a float, or NaN) sets
// Escaped; the caller then redoes the rays another way. The constants live in
// the object so that the instructions read them from memory.
template <class V, LaneRounding Mode>
class SimdFormat
{
  using R = typename V::R;
  using I = typename V::I;
  using T = typename V::T;
  using Bits = typename V::Bits;
  static constexpr int W = V::W;
  static constexpr bool Checked = Mode != LaneRounding::Native;
  static constexpr bool Rounds = Mode == LaneRounding::Rounded || Mode == LaneRounding::ErrorFree;
  static_assert(Mode != LaneRounding::Double || V::Precision == 53, "native-double lanes are doubles");

public:
  explicit SimdFormat(const NumberFormat& f)
    : Scalar(f)
  {
    const FastFormat::RoundingBits b = this->Scalar.RoundingConstants();
    const int bits = 8 * static_cast<int>(sizeof(Bits));
    const Bits sign = static_cast<Bits>(Bits(1) << (bits - 1));
    Bits lo = static_cast<Bits>(b.LoBits), hi = static_cast<Bits>(b.HiBits);
    int shift = b.Shift;
    if constexpr (Mode == LaneRounding::Double)
    {
      // The native-double kernel's range: fast_detail::Moderate.
      lo = 63ull << 52;
      hi = 1984ull << 52;
    }
    if constexpr (V::Precision == 24)
    {
      // The fast range in floats: [max(lo, 2^-100), min(hi, 2^100)), each
      // end the smallest float at or above it.
      const double dlo = std::max(fast_detail::FromBits(b.LoBits), 0x1p-100);
      const double dhi = std::min(fast_detail::FromBits(b.HiBits), 0x1p100);
      lo = FloatBits(LimitIn<float>(dlo));
      hi = std::max(lo, FloatBits(LimitIn<float>(dhi)));
      shift = 24 - f.Precision;
    }
    const Bits one = static_cast<Bits>(Bits(1) << shift);
    const Bits mask = one - 1, half = one >> 1;
    const Bits v[] = { static_cast<Bits>(sign - 1), static_cast<Bits>(sign - lo),
      static_cast<Bits>((hi - lo) ^ sign), mask, half, static_cast<Bits>(half - (half != 0)),
      static_cast<Bits>(~mask), 1 };
    Bits* dest[] = { this->AbsMask, this->RangeShift, this->RangeEnd, this->Mask, this->Half,
      this->HalfMinusOne, this->Keep, this->One };
    for (int j = 0; j < 8; ++j)
    {
      for (int i = 0; i < W; ++i)
      {
        dest[j][i] = v[j];
      }
    }
    for (int i = 0; i < W; ++i)
    {
      this->Shift[i] = static_cast<Bits>(shift); // per lane: one operand from memory
    }
  }

  FastFormat Scalar;
  bool Escaped = false;

  PDVR_AVX2_INLINE R Set(R x, I live)
  {
    if constexpr (!Checked)
    {
      return x; // a float is a binary32 number
    }
    // A conversion takes t = 0 at a midpoint too (the value is exact).
    const I m = this->Mag(x);
    const I ok = _mm256_or_si256(this->InFast(m), Zero(m));
    return this->Patch(this->Round(x), ok, live, x, x, [this](double a, double) { return this->Scalar.Set(a); });
  }

  PDVR_AVX2_INLINE R Add(R a, R b, I live)
  {
    const R s = V::Add(a, b);
    const I m = this->Mag(s);
    const I in = this->InFast(m);
    return this->template Result<ErrorOf::Sum>(s, in, _mm256_or_si256(in, Zero(m)), live, a, b, a, b,
      [this](double x, double y) { return this->Scalar.Add(x, y); });
  }

  PDVR_AVX2_INLINE R Sub(R a, R b, I live)
  {
    const R s = V::Sub(a, b);
    const I m = this->Mag(s);
    const I in = this->InFast(m);
    return this->template Result<ErrorOf::Sum>(s, in, _mm256_or_si256(in, Zero(m)), live, a,
      V::Xor(b, V::Splat(-0.0f)), a, b, [this](double x, double y) { return this->Scalar.Sub(x, y); });
  }

  PDVR_AVX2_INLINE R Mul(R a, R b, I live)
  {
    const R m = V::Mul(a, b);
    if constexpr (!Checked)
    {
      return m;
    }
    const I mm = this->Mag(m);
    const I in = this->InFast(mm);
    // An exact zero (a or b zero) is the scalar kernel's result as is; a
    // zero from underflow is not.
    const R zero = V::Zero();
    const I exactZero =
      _mm256_and_si256(Zero(mm), V::AsI(V::Or(V::template Cmp<_CMP_EQ_OQ>(a, zero), V::template Cmp<_CMP_EQ_OQ>(b, zero))));
    return this->template Result<ErrorOf::Product>(m, in, _mm256_or_si256(in, exactZero), live, a, b, a, b,
      [this](double x, double y) { return this->Scalar.Mul(x, y); });
  }

  PDVR_AVX2_INLINE R Div(R a, R b, I live)
  {
    const R q = V::Div(a, b);
    if constexpr (!Checked)
    {
      return q;
    }
    I ok = this->InFast(this->Mag(q));
    if constexpr (Mode == LaneRounding::ErrorFree || Mode == LaneRounding::Double)
    {
      ok = _mm256_and_si256(ok, _mm256_and_si256(Moderate(a), Moderate(b)));
    }
    return this->template Result<ErrorOf::Quotient>(q, ok, ok, live, a, b, a, b,
      [this](double x, double y) { return this->Scalar.Div(x, y); });
  }

  PDVR_AVX2_INLINE R Sqrt(R a, I live)
  {
    const R r = V::Sqrt(a);
    if constexpr (!Checked)
    {
      return r;
    }
    // Float lanes hold only moderate numbers (every float is one).
    I ok = _mm256_and_si256(V::AsI(V::template Cmp<_CMP_GT_OQ>(a, V::Zero())), this->InFast(this->Mag(r)));
    if constexpr (V::Precision == 53)
    {
      ok = _mm256_and_si256(ok, Moderate(a));
    }
    return this->template Result<ErrorOf::Root>(r, ok, ok, live, a, a, a, a,
      [this](double x, double) { return this->Scalar.Sqrt(x); });
  }

  // a - c for an integer c (a cell index): the scalar kernel always takes the
  // exact error's sign there, since c need not be a p-bit number; lanes that
  // do not round (p equal to the lane precision) have no midpoints.
  PDVR_AVX2_INLINE R SubInt(R a, R c, I live)
  {
    const R s = V::Sub(a, c);
    const I m = this->Mag(s);
    I in = this->InFast(m);
    if constexpr (Rounds)
    {
      in = _mm256_andnot_si256(this->Midpoint(s), in);
    }
    return this->Patch(this->Round(s), _mm256_or_si256(in, Zero(m)), live, a, c,
      [this](double x, double y) { return this->Scalar.SubInt(x, static_cast<long>(y)); });
  }

  // FastFormat::Pow for one exponent on every lane.
  PDVR_AVX2_INLINE R Pow(R x, double e, I live)
  {
    if (e == 1.0)
    {
      return x;
    }
    if (e == 0.5)
    {
      // sqrt for x > 0, +0 for +-0, the scalar rules for the rest.
      const R zero = V::Zero();
      const I positive = V::AsI(V::template Cmp<_CMP_GT_OQ>(x, zero));
      const R zeros = V::template Cmp<_CMP_EQ_OQ>(x, zero);
      R r = V::Blend(this->Sqrt(x, _mm256_and_si256(live, positive)), zero, zeros);
      const int rest = V::LaneBits(_mm256_andnot_si256(_mm256_or_si256(positive, V::AsI(zeros)), live));
      if (rest != 0)
      {
        r = this->PatchLanes(r, rest, x, x, [this, e](double a, double) { return this->Scalar.Pow(a, e); });
      }
      return r;
    }
    return this->PatchLanes(x, V::LaneBits(live), x, x, [this, e](double a, double) { return this->Scalar.Pow(a, e); });
  }

  // The same on NG registers.
  template <int NG>
  PDVR_AVX2_INLINE Pack<V, NG> Set(const Pack<V, NG>& x, const Masks<V, NG>& live)
  {
    Pack<V, NG> r;
    PDVR_EACH r[j] = this->Set(x[j], live[j]);
    return r;
  }
#define PDVR_BINARY_PACK(Op)                                                                        \
  template <int NG>                                                                                 \
  PDVR_AVX2_INLINE Pack<V, NG> Op(const Pack<V, NG>& a, const Pack<V, NG>& b, const Masks<V, NG>& live) \
  {                                                                                                 \
    Pack<V, NG> r;                                                                                  \
    PDVR_EACH r[j] = this->Op(a[j], b[j], live[j]);                                                 \
    return r;                                                                                       \
  }
  PDVR_BINARY_PACK(Add)
  PDVR_BINARY_PACK(Sub)
  PDVR_BINARY_PACK(Mul)
  PDVR_BINARY_PACK(Div)
#undef PDVR_BINARY_PACK
  template <int NG>
  PDVR_AVX2_INLINE Pack<V, NG> Pow(const Pack<V, NG>& x, double e, const Masks<V, NG>& live)
  {
    Pack<V, NG> r;
    PDVR_EACH r[j] = this->Pow(x[j], e, live[j]);
    return r;
  }

private:
  alignas(32) Bits AbsMask[W], RangeShift[W], RangeEnd[W], Mask[W], Half[W], HalfMinusOne[W], Keep[W], One[W];
  alignas(32) Bits Shift[W];

  static Bits FloatBits(float f)
  {
    std::uint32_t b;
    std::memcpy(&b, &f, sizeof b);
    return static_cast<Bits>(b);
  }

  PDVR_AVX2_INLINE I Mag(R x) const { return _mm256_and_si256(V::AsI(x), V::ILoad(this->AbsMask)); }

  static PDVR_AVX2_INLINE I Zero(I magnitude) { return V::ICmpEq(magnitude, _mm256_setzero_si256()); }

  // fast_detail::Moderate, for double lanes: |x| in [2^-960, 2^961).
  static PDVR_AVX2_INLINE I Moderate(R x)
  {
    const I m = _mm256_and_si256(V::AsI(x), V::ISplat(static_cast<Bits>(~(Bits(1) << (8 * sizeof(Bits) - 1)))));
    return _mm256_and_si256(V::ICmpGt(m, V::ISplat(static_cast<Bits>((63ull << 52) - 1))),
      V::ICmpGt(V::ISplat(static_cast<Bits>(1984ull << 52)), m));
  }

  // [Lo, Hi) as one signed comparison: |x| + (2^(n-1) - Lo) < (Hi - Lo) - 2^(n-1).
  PDVR_AVX2_INLINE I InFast(I magnitude) const
  {
    return V::ICmpGt(V::ILoad(this->RangeEnd), V::IAdd(magnitude, V::ILoad(this->RangeShift)));
  }

  PDVR_AVX2_INLINE I Midpoint(R x) const
  {
    return V::ICmpEq(_mm256_and_si256(V::AsI(x), V::ILoad(this->Mask)), V::ILoad(this->Half));
  }

  enum class ErrorOf
  {
    Sum,      // a + b (Sub passes -b)
    Product,  // a * b
    Quotient, // a / b
    Root      // sqrt(a)
  };

  // The operation's result r (binary64 or float), rounded: the live lanes
  // outside ok are redone by the scalar kernel. For the error-free kernel a
  // lane on a p-bit midpoint whose exact value is not r (x = ea op eb) takes
  // the exact error's sign as the sticky bit, computed as the scalar kernel
  // computes it (TwoSum, or one fma). At a midpoint that is exact (a true
  // tie, frequent for sums of nearby numbers) t = 0 and Round is already
  // right; the rest are rare, and share one branch with the range test.
  template <ErrorOf E, class F>
  PDVR_AVX2_INLINE R Result(R r, I in, I ok, I live, R ea, R eb, R a, R b, F&& scalar)
  {
    if constexpr (Mode != LaneRounding::ErrorFree)
    {
      return this->Patch(this->Round(r), ok, live, a, b, scalar);
    }
    else
    {
      R err;
      I inexact;
      if constexpr (E == ErrorOf::Sum)
      {
        // Exact iff r - a == b and r - b == a: the subtraction from the
        // larger operand is exact (Sterbenz) and shows any error.
        inexact = V::AsI(V::Or(V::template Cmp<_CMP_NEQ_UQ>(V::Sub(r, ea), eb), V::template Cmp<_CMP_NEQ_UQ>(V::Sub(r, eb), ea)));
      }
      else
      {
        if constexpr (E == ErrorOf::Product)
        {
          err = V::MulError(ea, eb, r);
        }
        else if constexpr (E == ErrorOf::Quotient)
        {
          err = V::Xor(V::DivError(r, eb, ea), V::And(eb, V::Splat(-0.0f)));
        }
        else
        {
          err = V::SqrtError(r, ea);
        }
        inexact = V::AsI(V::template Cmp<_CMP_NEQ_UQ>(err, V::Zero()));
      }
      const I mid = _mm256_and_si256(_mm256_and_si256(this->Midpoint(r), inexact), _mm256_and_si256(in, live));
      const I special = _mm256_or_si256(mid, _mm256_andnot_si256(ok, live));
      if (_mm256_testz_si256(special, special))
      {
        return this->Round(r);
      }
      R rounded;
      if (_mm256_testz_si256(mid, mid))
      {
        rounded = this->Round(r);
      }
      else
      {
        if constexpr (E == ErrorOf::Sum)
        {
          const R bb = V::Sub(r, ea);
          err = V::Add(V::Sub(ea, V::Sub(r, bb)), V::Sub(eb, bb));
        }
        rounded = this->RoundSigned(r, err, mid);
      }
      return this->Patch(rounded, ok, live, a, b, scalar);
    }
  }

  // RoundBits(bits, t) with t the sign of err on the lanes in mid, else 0.
  PDVR_AVX2_INLINE R RoundSigned(R r, R err, I mid) const
  {
    const I b = V::AsI(r);
    const I one = V::ILoad(this->One);
    const I lsb = this->KeptLsb(b);
    const R tpos = V::template Cmp<_CMP_GT_OQ>(err, V::Zero());
    const R tneg = V::template Cmp<_CMP_LT_OQ>(err, V::Zero());
    // Up in magnitude: t > 0 for a positive r, t < 0 for a negative one.
    const R up = V::Blend(tpos, tneg, V::AsR(V::ICmpGt(_mm256_setzero_si256(), b)));
    const I decided = _mm256_and_si256(mid, V::AsI(V::Or(tpos, tneg)));
    return this->Truncate(b, _mm256_blendv_epi8(lsb, _mm256_and_si256(V::AsI(up), one), decided));
  }

  // The kept lsb (0 or 1) of each lane's bits.
  PDVR_AVX2_INLINE I KeptLsb(I b) const
  {
    return _mm256_and_si256(V::ISrl(b, V::ILoad(this->Shift)), V::ILoad(this->One));
  }

  // RoundBits' last step: add half - 1 + d (d 0 or 1), clear the dropped bits.
  PDVR_AVX2_INLINE R Truncate(I b, I d) const
  {
    return V::AsR(_mm256_and_si256(V::IAdd(V::IAdd(b, V::ILoad(this->HalfMinusOne)), d), V::ILoad(this->Keep)));
  }

  // RoundBits(bits, 0): add half - 1 + lsb, truncate.
  PDVR_AVX2_INLINE R Round(R r) const
  {
    if constexpr (!Rounds)
    {
      return r;
    }
    const I b = V::AsI(r);
    return this->Truncate(b, this->KeptLsb(b));
  }

  template <class F>
  PDVR_AVX2_INLINE R Patch(R r, I ok, I live, R a, R b, F&& scalar)
  {
    // testc: every live lane ok.
    if constexpr (!Checked)
    {
      return r;
    }
    if (_mm256_testc_si256(ok, live))
    {
      return r;
    }
    return this->PatchLanes(r, V::LaneBits(_mm256_andnot_si256(ok, live)), a, b, scalar);
  }

  template <class F>
  PDVR_AVX2 R PatchLanes(R r, int lanes, R a, R b, F&& scalar)
  {
    LaneValues<V> out(r);
    const LaneValues<V> la(a), lb(b);
    for (int i = 0; i < W; ++i)
    {
      if (lanes & (1 << i))
      {
        const double x = scalar(static_cast<double>(la.X[i]), static_cast<double>(lb.X[i]));
        if constexpr (V::Precision == 24)
        {
          this->Escaped = this->Escaped || !Holds<T>(x);
        }
        out.X[i] = static_cast<T>(x);
      }
    }
    return V::Load(out.X);
  }
};

// A classification function with its nodes in the classification format,
// as in Integrator::RoundedFunction; DX and DY carry one extra entry so that a
// gather at the last node stays inside.
template <class T>
struct SimdFunction
{
  std::vector<T> X, Y, DX, DY;
  bool Constant = false;
};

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
  {
    for (Group& g : this->G)
    {
      for (int i = 0; i < W; ++i)
      {
        for (int k = 0; k < 3; ++k)
        {
          g.Pos[k][i] = g.Step[k][i] = g.AccColour[k][i] = 0;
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
    this->Stride[0] = 1;
    this->Stride[1] = std::max(scene.Volume.Dimensions[0], 1);
    this->Stride[2] = this->Stride[1] * std::max(scene.Volume.Dimensions[1], 1);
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
    }
    // The correction exponent d/d_r, rounded once, by the MPFR path's routine.
    MpfrReal e(s.Formats[Stage::Correction].Precision);
    Rounding(s.Formats[Stage::Correction]).DivDoubles(e, s.CorrectionNumerator, s.CorrectionDenominator);
    this->Exponent = e.ToDouble();
    this->Skipping = s.EmptySpaceSkipping && !scene.Transparent.empty();
    this->ZeroSkipping = s.EmptySpaceSkipping && scene.ColoursBounded;
    this->LerpShortcut = 4.0 * scene.VoxelMagnitude <
      std::ldexp(1.0, static_cast<int>(std::min(s.Formats[Stage::Interpolation].EMax - 1, 1000L)));
    this->Bricked = !scene.BrickedFloat.empty() || (!std::is_same<T, float>::value && !scene.BrickedDouble.empty());
    this->ColourSampleLimit = LimitIn<T>(0.5 * scene.ColourSampleLimit);
    this->SampleLimit = LimitIn<T>(0.5 * scene.ConstantSampleLimit);
    const int pc = s.Formats[Stage::Classification].Precision;
    this->MemoStride = 1 + this->Channels;
    const size_t entries = (size_t(1) << (8 + pc)) * this->MemoStride;
    if (W == 8 && Mode == LaneRounding::Rounded && entries * sizeof(T) <= (size_t(4) << 20))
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
      this->FCor.Scalar.Fallbacks() + this->FCmp.Scalar.Fallbacks() +
      (this->Redo ? this->Redo->Fallbacks() : 0);
  }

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
      for (auto* f : { &this->FPos, &this->FInt, &this->FCls, &this->FCor, &this->FCmp })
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
      this->FCor.Escaped || this->FCmp.Escaped;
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
      out[c] = static_cast<double>(g.AccColour[this->Channels == 1 ? 0 : c][i]);
    }
    out[3] = static_cast<double>(g.AccAlpha[i]);
  }

  PDVR_AVX2_INLINE void Locate(const Group& g, I live, Location& at)
  {
    for (int k = 0; k < 3; ++k)
    {
      const R pos = V::Load(g.Pos[k]);
      at.X[k] = this->Same.PosInt ? pos : this->FInt.Set(pos, live);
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
        for (int c = 0; c < this->Channels; ++c)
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
        for (int c = 0; c < this->Channels; ++c)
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

  // Integrator::Shade on NG groups at once (the groups listed in which):
  // interpolation, classification, correction and compositing. skip[group]
  // becomes true where every live lane's compositing was a no-op.
  template <int NG>
  PDVR_AVX2_INLINE void Shade(const int* which, const Location* at, bool* skip)
  {
    using P = Pack<V, NG>;
    Masks<V, NG> live;
    PDVR_EACH live[j] = V::LaneMask(this->G[which[j]].Live);
    const P sample = this->template Interpolate<NG>(which, at, live);
    P one;
    PDVR_EACH one[j] = V::Splat(1);
    // Classification and correction depend on the sample alone: looked up
    // where the memo has the sample's entry (see Memo).
    std::array<Index, NG> key;
    int missing[NG];
    const bool memo = this->Memo.data() != nullptr;
    bool computed = !memo;
    P alphaD;
    if (memo)
    {
      PDVR_EACH
      {
        key[j] = this->MemoKey(sample[j]);
        alphaD[j] = V::Gather(this->Memo.data(), key[j]);
        missing[j] = V::LaneBits(V::template Cmp<_CMP_UNORD_Q>(alphaD[j], alphaD[j])) & this->G[which[j]].Live;
        computed = computed || missing[j] != 0;
      }
    }
    if (computed)
    {
      const P opacity = this->template Classify<NG>(this->Nodes[0], sample, live);
      // a_d = 1 - (1 - a)^(d/d_r)
      const P alpha = this->Same.ClsCor ? opacity : this->FCor.template Set<NG>(opacity, live);
      const P oneMinus = this->FCor.template Sub<NG>(one, alpha, live);
      const P powered = this->FCor.template Pow<NG>(oneMinus, this->Exponent, live);
      const P corrected = this->FCor.template Sub<NG>(one, powered, live);
      alphaD = this->Same.CorCmp ? corrected : this->FCmp.template Set<NG>(corrected, live);
      if (memo)
      {
        PDVR_EACH this->Remember(alphaD[j], key[j], 0, missing[j]);
      }
    }
    P accAlpha, noopMask;
    Masks<V, NG> colourLive;
    PDVR_EACH
    {
      accAlpha[j] = V::Load(this->G[which[j]].AccAlpha);
      int noop = 0;
      if (this->ZeroSkipping)
      {
        const R sign = V::Splat(-0.0f);
        const R finite = V::template Cmp<_CMP_LT_OQ>(
          V::AndNot(sign, accAlpha[j]), V::Splat(std::numeric_limits<T>::infinity()));
        const R small = V::template Cmp<_CMP_LT_OQ>(V::AndNot(sign, sample[j]), V::Splat(this->ColourSampleLimit));
        const R zeroAlpha = V::template Cmp<_CMP_EQ_OQ>(alphaD[j], V::Zero());
        noop = V::LaneBits(V::And(V::And(zeroAlpha, finite), small));
      }
      const int lanes = this->G[which[j]].Live;
      // Every live lane a no-op: the scalar integrator skips the compositing
      // (this group computes along with the others, with no lane live, and
      // keeps nothing).
      skip[which[j]] = (lanes & ~noop) == 0;
      if (skip[which[j]])
      {
        live[j] = _mm256_setzero_si256();
      }
      noopMask[j] = V::AsR(V::LaneMask(noop));
      colourLive[j] = _mm256_andnot_si256(V::AsI(noopMask[j]), live[j]);
    }
    const P transparency = this->FCmp.template Sub<NG>(one, accAlpha, live);
    for (int c = 0; c < this->Channels; ++c)
    {
      const int source = this->ColourSource[c];
      if (source != c)
      {
        // The same function as an earlier channel: the same updates of an
        // accumulator that started equal, so the same value.
        PDVR_EACH
        {
          if (!skip[which[j]])
          {
            V::Store(this->G[which[j]].AccColour[c], V::Load(this->G[which[j]].AccColour[source]));
          }
        }
        continue;
      }
      // Lanes whose update is a no-op composite c = 0, as the scalar path does.
      P classified;
      if (computed)
      {
        // Entries still missing take the colour too (no-op lanes included).
        Masks<V, NG> classify = colourLive;
        if (memo)
        {
          PDVR_EACH classify[j] = _mm256_or_si256(classify[j], V::LaneMask(missing[j]));
        }
        classified = this->template Classify<NG>(this->Nodes[c + 1], sample, classify);
        if (memo)
        {
          PDVR_EACH this->Remember(classified[j], key[j], c + 1, missing[j]);
        }
      }
      else
      {
        PDVR_EACH classified[j] = V::Gather(this->Memo.data() + c + 1, key[j]);
      }
      PDVR_EACH classified[j] = V::Blend(classified[j], V::Zero(), noopMask[j]);
      const P colour = this->Same.ClsCmp ? classified : this->FCmp.template Set<NG>(classified, live);
      const P associated = this->FCmp.template Mul<NG>(colour, alphaD, live);
      const P product = this->FCmp.template Mul<NG>(transparency, associated, live);
      P acc;
      PDVR_EACH acc[j] = V::Load(this->G[which[j]].AccColour[c]);
      acc = this->FCmp.template Add<NG>(acc, product, live);
      PDVR_EACH
      {
        if (!skip[which[j]])
        {
          V::Store(this->G[which[j]].AccColour[c], acc[j]);
        }
      }
    }
    const P product = this->FCmp.template Mul<NG>(transparency, alphaD, live);
    accAlpha = this->FCmp.template Add<NG>(accAlpha, product, live);
    PDVR_EACH
    {
      if (!skip[which[j]])
      {
        V::Store(this->G[which[j]].AccAlpha, accAlpha[j]);
      }
    }
  }

  // The memo entry of a sample: its float bits without the bits a p-bit
  // number leaves zero, times the entry size.
  PDVR_AVX2_INLINE Index MemoKey(R sample) const
  {
    if constexpr (W == 8)
    {
      return V::IndexMul(_mm256_srl_epi32(V::AsI(sample), _mm_cvtsi32_si128(this->MemoShift)),
        V::IndexSplat(this->MemoStride));
    }
    else
    {
      return V::IndexSplat(0); // float lanes only (Memo is empty otherwise)
    }
  }

  // Stores value's lanes in `lanes` as part k of their memo entries (not
  // once a lane's value could not be held: the batch is redone and the memo
  // cleared).
  PDVR_AVX2_INLINE void Remember(R value, Index key, int k, int lanes)
  {
    if (lanes == 0 || this->Escaped())
    {
      return;
    }
    const LaneValues<V> v(value);
    alignas(32) int keys[W];
    V::IndexStore(keys, key);
    for (int i = 0; i < W; ++i)
    {
      if (lanes & (1 << i))
      {
        this->Memo[static_cast<size_t>(keys[i]) + k] = v.X[i];
      }
    }
  }

  // Integrator::Classify: the clamped ends, constant functions, merged nodes,
  // else y_j + RN(RN(RN(v - x_j) / dx_j) * dy_j) with j the last node <= v.
  template <int NG>
  PDVR_AVX2_INLINE Pack<V, NG> Classify(const SimdFunction<T>& f, const Pack<V, NG>& v, const Masks<V, NG>& live)
  {
    using P = Pack<V, NG>;
    const size_t n = f.X.size();
    const R one = V::Splat(1);
    P xlo, dx, dy, ylo, below, above, merged, constant;
    std::array<Index, NG> lo;
    Masks<V, NG> interior;
    bool anyInterior = false, anyMerged = false;
    PDVR_EACH
    {
      // Counting the nodes at or below v (FastArith's Cmp(x_j, v) <= 0 is
      // "not greater", NaN included).
      R count = V::Zero();
      for (size_t k = 1; k + 1 < n; ++k)
      {
        count = V::Add(count, V::And(V::template Cmp<_CMP_NGT_UQ>(V::Splat(f.X[k]), v[j]), one));
      }
      lo[j] = V::ToIndex(count);
      xlo[j] = V::Gather(f.X.data(), lo[j]);
      dx[j] = V::Gather(f.DX.data(), lo[j]);
      dy[j] = V::Gather(f.DY.data(), lo[j]);
      ylo[j] = V::Gather(f.Y.data(), lo[j]);
      below[j] = V::template Cmp<_CMP_NGT_UQ>(v[j], V::Splat(f.X[0]));
      above[j] = V::template Cmp<_CMP_NLT_UQ>(v[j], V::Splat(f.X[n - 1]));
      merged[j] = V::template Cmp<_CMP_EQ_OQ>(dx[j], V::Zero());
      constant[j] = f.Constant
        ? V::template Cmp<_CMP_LT_OQ>(V::AndNot(V::Splat(-0.0f), v[j]), V::Splat(this->SampleLimit))
        : V::Zero();
      interior[j] = _mm256_andnot_si256(V::AsI(V::Or(V::Or(below[j], above[j]), V::Or(merged[j], constant[j]))), live[j]);
      anyInterior = anyInterior || !_mm256_testz_si256(interior[j], interior[j]);
      anyMerged = anyMerged || V::LaneBits(merged[j]) != 0;
    }
    P out = ylo;
    if (anyInterior)
    {
      const P diff = this->FCls.template Sub<NG>(v, xlo, interior);
      const P t = this->FCls.template Div<NG>(diff, dx, interior);
      const P prod = this->FCls.template Mul<NG>(t, dy, interior);
      out = this->FCls.template Add<NG>(ylo, prod, interior);
    }
    PDVR_EACH
    {
      if (anyMerged)
      {
        out[j] = V::Blend(out[j], V::Gather(f.Y.data() + 1, lo[j]), merged[j]);
      }
      out[j] = V::Blend(out[j], V::Splat(f.Y[n - 1]), above[j]);
      out[j] = V::Blend(out[j], V::Splat(f.Y[0]), below[j]);
      out[j] = V::Blend(out[j], V::Splat(f.Y[0]), constant[j]);
    }
    return out;
  }

  // Whether the lerps of one level leave their a corners (listed) unchanged:
  // f is +0 on every live lane and every such a is nonzero.
  template <size_t NG>
  PDVR_AVX2_INLINE bool LeavesCorners(const Pack<V, NG>& f, const Masks<V, NG>& live,
    const std::array<Pack<V, NG>, 8>& c, std::initializer_list<int> corners) const
  {
    if (!this->LerpShortcut)
    {
      return false;
    }
    for (size_t j = 0; j < NG; ++j)
    {
      I ok = V::ICmpEq(V::AsI(f[j]), _mm256_setzero_si256());
      for (int a : corners)
      {
        ok = _mm256_andnot_si256(V::AsI(V::template Cmp<_CMP_EQ_OQ>(c[a][j], V::Zero())), ok);
      }
      if (!_mm256_testc_si256(ok, live[j]))
      {
        return false;
      }
    }
    return true;
  }

  // RN(a + RN(f * RN(b - a)))
  template <int NG>
  PDVR_AVX2_INLINE Pack<V, NG> Lerp(const Pack<V, NG>& a, const Pack<V, NG>& b, const Pack<V, NG>& f, const Masks<V, NG>& live)
  {
    return this->FInt.template Add<NG>(a, this->FInt.template Mul<NG>(f, this->FInt.template Sub<NG>(b, a, live), live), live);
  }

  // The eight corners of every lane's cell, into c[corner][j]: from the
  // bricks at fixed offsets, else from the voxel array (corners i and i + 1
  // per axis, i + 1 clamped).
  template <size_t NG>
  PDVR_AVX2_INLINE void LoadCorners(const Location& at, std::array<Pack<V, NG>, 8>& c, int j) const
  {
    const PreparedScene& s = this->Scene;
    if (this->Bricked)
    {
      constexpr int S = PreparedScene::BrickShift, E = PreparedScene::BrickEdge;
      const Index low = V::IndexSplat((1 << S) - 1);
      Index brick = V::IndexShiftRight(at.CellIndex[2], S);
      brick = V::IndexAdd(V::IndexMul(brick, V::IndexSplat(s.Bricks[1])), V::IndexShiftRight(at.CellIndex[1], S));
      brick = V::IndexAdd(V::IndexMul(brick, V::IndexSplat(s.Bricks[0])), V::IndexShiftRight(at.CellIndex[0], S));
      Index local = V::IndexAnd(at.CellIndex[2], low);
      local = V::IndexAdd(V::IndexMul(local, V::IndexSplat(E)), V::IndexAnd(at.CellIndex[1], low));
      local = V::IndexAdd(V::IndexMul(local, V::IndexSplat(E)), V::IndexAnd(at.CellIndex[0], low));
      const Index o = V::IndexAdd(V::IndexMul(brick, V::IndexSplat(E * E * E)), local);
      const int offsets[8] = { 0, 1, E, E + 1, E * E, E * E + 1, E * E + E, E * E + E + 1 };
      for (int corner = 0; corner < 8; ++corner)
      {
        const Index idx = V::IndexAdd(o, V::IndexSplat(offsets[corner]));
        if constexpr (std::is_same<T, float>::value)
        {
          c[corner][j] = V::GatherFloat(s.BrickedFloat.data(), idx);
        }
        else
        {
          c[corner][j] = s.BrickedFloat.empty() ? V::Gather(s.BrickedDouble.data(), idx)
                                                : V::GatherFloat(s.BrickedFloat.data(), idx);
        }
      }
      return;
    }
    Index offset = V::IndexSplat(0);
    Index delta[3];
    for (int k = 0; k < 3; ++k)
    {
      const Index stride = V::IndexSplat(this->Stride[k]);
      const Index ci = at.CellIndex[k];
      offset = V::IndexAdd(offset, V::IndexMul(ci, stride));
      const Index i1 = V::IndexMin(V::IndexAdd(ci, V::IndexSplat(1)), V::IndexSplat(this->DimMinus1[k]));
      delta[k] = V::IndexMul(V::IndexSub(i1, ci), stride);
    }
    // Offsets are below 2^31 (checked when the integrator is chosen).
    const Index o = offset, dx = delta[0], dy = delta[1], dz = delta[2];
    const Index idx[8] = { o, V::IndexAdd(o, dx), V::IndexAdd(o, dy), V::IndexAdd(o, V::IndexAdd(dx, dy)),
      V::IndexAdd(o, dz), V::IndexAdd(o, V::IndexAdd(dx, dz)), V::IndexAdd(o, V::IndexAdd(dy, dz)),
      V::IndexAdd(V::IndexAdd(o, dx), V::IndexAdd(dy, dz)) };
    for (int corner = 0; corner < 8; ++corner)
    {
      if constexpr (std::is_same<T, float>::value)
      {
        c[corner][j] = V::GatherFloat(s.VoxelsFloat, idx[corner]);
      }
      else
      {
        c[corner][j] = s.VoxelsFloat ? V::GatherFloat(s.VoxelsFloat, idx[corner]) : V::Gather(s.Voxels, idx[corner]);
      }
    }
  }

  // Integrator::Interpolate: fractions, the eight corners, seven lerps.
  template <int NG>
  PDVR_AVX2_INLINE Pack<V, NG> Interpolate(const int* which, const Location* locations, const Masks<V, NG>& live)
  {
    std::array<Pack<V, NG>, 3> frac;
    std::array<Pack<V, NG>, 8> c;
    PDVR_EACH
    {
      const Location& at = locations[which[j]];
      for (int k = 0; k < 3; ++k)
      {
        const R cell = at.Cell[k];
        const R exactLanes = this->Same.FracExact ? at.Inside[k] : V::Zero();
        // X - floor(X) is a format number in [0, 1) there (exact, no clamp).
        const R exact = V::Sub(at.X[k], cell);
        R f = exact;
        const I rounded = _mm256_andnot_si256(V::AsI(exactLanes), live[j]);
        if (!_mm256_testz_si256(rounded, rounded))
        {
          R r = this->FInt.SubInt(at.X[k], cell, rounded);
          r = V::Blend(r, V::Zero(), V::template Cmp<_CMP_LT_OQ>(r, V::Zero()));
          r = V::Blend(r, V::Splat(1), V::template Cmp<_CMP_GT_OQ>(r, V::Splat(1)));
          f = V::Blend(r, exact, exactLanes);
        }
        frac[k][j] = f;
      }
      this->LoadCorners(at, c, j);
    }
    // Along x: (y0,z0) (y1,z0) (y0,z1) (y1,z1); then y; then z. A level
    // whose fraction is +0 on every live lane leaves each nonzero a as it is:
    // RN(a + RN(+0 * RN(b - a))) = a + (+-0) = a, with b - a finite (see
    // LerpShortcut). At low p in a large volume positions are often
    // integers (p = 8: every coordinate from 128 up).
    if (!this->template LeavesCorners<NG>(frac[0], live, c, { 0, 2, 4, 6 }))
    {
      c[0] = this->template Lerp<NG>(c[0], c[1], frac[0], live);
      c[2] = this->template Lerp<NG>(c[2], c[3], frac[0], live);
      c[4] = this->template Lerp<NG>(c[4], c[5], frac[0], live);
      c[6] = this->template Lerp<NG>(c[6], c[7], frac[0], live);
    }
    if (!this->template LeavesCorners<NG>(frac[1], live, c, { 0, 4 }))
    {
      c[0] = this->template Lerp<NG>(c[0], c[2], frac[1], live);
      c[4] = this->template Lerp<NG>(c[4], c[6], frac[1], live);
    }
    if (!this->template LeavesCorners<NG>(frac[2], live, c, { 0 }))
    {
      c[0] = this->template Lerp<NG>(c[0], c[4], frac[2], live);
    }
    return this->Same.IntCls ? c[0] : this->FCls.template Set<NG>(c[0], live);
  }

  const PreparedScene& Scene;
  TransferFunctions Functions;
  IntegrationSettings Settings;
  StageCopies Same;
  SimdFormat<V, Mode> FPos, FInt, FCls, FCor, FCmp;
  int DimMinus1[3], DimMinus2[3], Stride[3];
  int Channels = 1;
  int ColourSource[3] = { 0, 1, 2 }; // the first channel with the same function
  bool Skipping = false, ZeroSkipping = false;
  T ColourSampleLimit = 0, SampleLimit = 0;
  double Exponent = 1.0;
  bool NodesHeld = true, StartEscaped = false;
  bool Bricked = false; // the scene's bricks hold the voxels this integrator loads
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

bool SimdIntegratorAvailable()
{
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
}

namespace
{
// One lane kind for all stages (mixes take the scalar integrator). Floats
// where rounding through binary32 is innocuous (p <= 11), where p = 24, and
// for binary32 itself.
struct StageLanes
{
  StageLanes(const std::array<Kernel, NumberOfStages>& kernels, const StageFormats& formats)
  {
    for (int s = 0; s < NumberOfStages; ++s)
    {
      const Kernel k = kernels[s];
      const int p = formats.Formats[s].Precision;
      this->Native = this->Native && k == Kernel::NativeFloat;
      this->Rounded = this->Rounded && k == Kernel::RoundedDouble;
      this->ErrorFree = this->ErrorFree && k == Kernel::ErrorFreeDouble;
      this->Double = this->Double && k == Kernel::NativeDouble;
      this->Small = this->Small && p <= 11;
      this->All24 = this->All24 && p == 24;
    }
  }
  bool Native = true, Rounded = true, ErrorFree = true, Double = true, Small = true, All24 = true;
};

// Float lanes need every transfer-function node value to be a float.
template <class Integrator>
std::unique_ptr<RayIntegrator> MakeIfNodesFit(
  const PreparedScene& scene, const TransferFunctions& tf, const IntegrationSettings& settings)
{
  std::unique_ptr<Integrator> p(new Integrator(scene, tf, settings));
  if (!p->NodesFit())
  {
    return nullptr;
  }
  return p;
}
} // namespace

std::unique_ptr<RayIntegrator> MakeSimdRayIntegrator(
  const PreparedScene& scene, const TransferFunctions& tf, const IntegrationSettings& settings)
{
  if (scene.Chosen != Backend::Fast || !SimdIntegratorAvailable())
  {
    return nullptr;
  }
  // Voxel offsets in 32-bit gathers (and cells exact in floats); functions
  // with nodes to clamp to.
  double voxels = 1.0;
  int largest = 1;
  for (int k = 0; k < 3; ++k)
  {
    voxels *= std::max(scene.Volume.Dimensions[k], 1);
    largest = std::max(largest, scene.Volume.Dimensions[k]);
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
  const StageLanes lanes(scene.Kernels, settings.Formats);
  if (scene.VoxelsFloat && largest < (1 << 24))
  {
    std::unique_ptr<RayIntegrator> r;
    if (lanes.Native)
    {
      r = MakeIfNodesFit<SimdIntegrator<Float8, LaneRounding::Native>>(scene, tf, settings);
    }
    else if (lanes.Rounded && lanes.Small)
    {
      r = MakeIfNodesFit<SimdIntegrator<Float8, LaneRounding::Rounded>>(scene, tf, settings);
    }
    else if (lanes.Rounded && lanes.All24)
    {
      r = MakeIfNodesFit<SimdIntegrator<Float8, LaneRounding::Identity>>(scene, tf, settings);
    }
    if (r)
    {
      return r;
    }
  }
  if (lanes.Rounded)
  {
    return std::unique_ptr<RayIntegrator>(new SimdIntegrator<Double4, LaneRounding::Rounded>(scene, tf, settings));
  }
  if (lanes.ErrorFree)
  {
    return std::unique_ptr<RayIntegrator>(new SimdIntegrator<Double4, LaneRounding::ErrorFree>(scene, tf, settings));
  }
  if (lanes.Double)
  {
    return std::unique_ptr<RayIntegrator>(new SimdIntegrator<Double4, LaneRounding::Double>(scene, tf, settings));
  }
  return nullptr;
}

bool SimdIntegratorCovers(const std::array<Kernel, NumberOfStages>& kernels, const StageFormats& formats)
{
  const StageLanes lanes(kernels, formats);
  return SimdIntegratorAvailable() && (lanes.Native || lanes.Rounded || lanes.ErrorFree || lanes.Double);
}
#else
bool SimdIntegratorAvailable()
{
  return false;
}

bool SimdIntegratorCovers(const std::array<Kernel, NumberOfStages>&, const StageFormats&)
{
  return false;
}

std::unique_ptr<RayIntegrator> MakeSimdRayIntegrator(
  const PreparedScene&, const TransferFunctions&, const IntegrationSettings&)
{
  return nullptr;
}
#endif
} // namespace pdvr
