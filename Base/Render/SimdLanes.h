// Private to the vector integrator: only RayIntegratorSimd*.cxx include this
// (through SimdFormat.h and SimdIntegrator.h). The lane types: the AVX2
// registers the integrator runs on and the few instructions it needs, for
// four doubles or eight floats per register. Everything here is compiled
// for AVX2 and FMA by per-function target attributes and runs only after
// SimdIntegratorAvailable() found them (__builtin_cpu_supports); the rest of
// the library is built for baseline x86-64. Internal linkage (an anonymous
// namespace), as when this lived in RayIntegratorSimd.cxx.
#pragma once

#include "ScenePreparation.h"

#include <array>
#include <cstdint>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define PDVR_HAVE_AVX2_INTEGRATOR 1
#include <immintrin.h>
// std::array of __m256 drops only the intrinsic types' may_alias attribute
// (alignment is kept); the arrays are never accessed through other types.
#pragma GCC diagnostic ignored "-Wignored-attributes"
#endif

#if PDVR_HAVE_AVX2_INTEGRATOR
namespace pdvr
{
namespace
{
// (F16C for the bricks' binary16 voxels: every AVX2 processor has it.)
#define PDVR_AVX2 __attribute__((target("avx2,fma,f16c")))
#define PDVR_AVX2_INLINE __attribute__((target("avx2,fma,f16c"), always_inline)) inline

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
  // Voxels of the bricks' types (PreparedScene::BrickType), each exactly:
  // the integers through 32-bit gathers (the bricks are padded for the
  // bytes read past the last one), masked or sign-extended.
  static PDVR_AVX2_INLINE R GatherVoxels(const double* base, Index i) { return Gather(base, i); }
  static PDVR_AVX2_INLINE R GatherVoxels(const float* base, Index i) { return GatherFloat(base, i); }
  static PDVR_AVX2_INLINE R GatherVoxels(const std::int32_t* base, Index i)
  {
    return _mm256_cvtepi32_pd(_mm_i32gather_epi32(reinterpret_cast<const int*>(base), i, 4));
  }
  static PDVR_AVX2_INLINE R GatherVoxels(const std::uint16_t* base, Index i)
  {
    const Index x = _mm_i32gather_epi32(reinterpret_cast<const int*>(base), i, 2);
    return _mm256_cvtepi32_pd(_mm_and_si128(x, _mm_set1_epi32(0xFFFF)));
  }
  static PDVR_AVX2_INLINE R GatherVoxels(const std::int16_t* base, Index i)
  {
    const Index x = _mm_i32gather_epi32(reinterpret_cast<const int*>(base), i, 2);
    return _mm256_cvtepi32_pd(_mm_srai_epi32(_mm_slli_epi32(x, 16), 16));
  }
  static PDVR_AVX2_INLINE R GatherVoxels(const std::uint8_t* base, Index i)
  {
    const Index x = _mm_i32gather_epi32(reinterpret_cast<const int*>(base), i, 1);
    return _mm256_cvtepi32_pd(_mm_and_si128(x, _mm_set1_epi32(0xFF)));
  }
  static PDVR_AVX2_INLINE R GatherVoxels(const std::int8_t* base, Index i)
  {
    const Index x = _mm_i32gather_epi32(reinterpret_cast<const int*>(base), i, 1);
    return _mm256_cvtepi32_pd(_mm_srai_epi32(_mm_slli_epi32(x, 24), 24));
  }
  static PDVR_AVX2_INLINE R GatherVoxels(const Binary16* base, Index i)
  {
    const Index x = _mm_and_si128(_mm_i32gather_epi32(reinterpret_cast<const int*>(base), i, 2), _mm_set1_epi32(0xFFFF));
    return _mm256_cvtps_pd(_mm_cvtph_ps(_mm_packus_epi32(x, x)));
  }
  static PDVR_AVX2_INLINE R GatherVoxels(const BFloat16* base, Index i)
  {
    const Index x = _mm_i32gather_epi32(reinterpret_cast<const int*>(base), i, 2);
    return _mm256_cvtps_pd(_mm_castsi128_ps(_mm_slli_epi32(x, 16))); // the upper half of a float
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
  // Voxels of the bricks' types that are all floats (as Double4's; the
  // integers are below 2^24, so converting them is exact).
  static PDVR_AVX2_INLINE R GatherVoxels(const float* base, Index i) { return Gather(base, i); }
  static PDVR_AVX2_INLINE R GatherVoxels(const std::uint16_t* base, Index i)
  {
    const Index x = _mm256_i32gather_epi32(reinterpret_cast<const int*>(base), i, 2);
    return _mm256_cvtepi32_ps(_mm256_and_si256(x, _mm256_set1_epi32(0xFFFF)));
  }
  static PDVR_AVX2_INLINE R GatherVoxels(const std::int16_t* base, Index i)
  {
    const Index x = _mm256_i32gather_epi32(reinterpret_cast<const int*>(base), i, 2);
    return _mm256_cvtepi32_ps(_mm256_srai_epi32(_mm256_slli_epi32(x, 16), 16));
  }
  static PDVR_AVX2_INLINE R GatherVoxels(const std::uint8_t* base, Index i)
  {
    const Index x = _mm256_i32gather_epi32(reinterpret_cast<const int*>(base), i, 1);
    return _mm256_cvtepi32_ps(_mm256_and_si256(x, _mm256_set1_epi32(0xFF)));
  }
  static PDVR_AVX2_INLINE R GatherVoxels(const std::int8_t* base, Index i)
  {
    const Index x = _mm256_i32gather_epi32(reinterpret_cast<const int*>(base), i, 1);
    return _mm256_cvtepi32_ps(_mm256_srai_epi32(_mm256_slli_epi32(x, 24), 24));
  }
  static PDVR_AVX2_INLINE R GatherVoxels(const Binary16* base, Index i)
  {
    const Index x = _mm256_and_si256(_mm256_i32gather_epi32(reinterpret_cast<const int*>(base), i, 2),
      _mm256_set1_epi32(0xFFFF));
    // Packing works within 128-bit halves: halves 0-3 land in quadword 0,
    // 4-7 in quadword 2.
    const Index packed = _mm256_permute4x64_epi64(_mm256_packus_epi32(x, x), 0x08);
    return _mm256_cvtph_ps(_mm256_castsi256_si128(packed));
  }
  static PDVR_AVX2_INLINE R GatherVoxels(const BFloat16* base, Index i)
  {
    const Index x = _mm256_i32gather_epi32(reinterpret_cast<const int*>(base), i, 2);
    return _mm256_castsi256_ps(_mm256_slli_epi32(x, 16)); // the upper half of a float
  }
};

// NG registers processed together so that their chains of rounded operations
// interleave.
template <class V, int NG>
using Pack = std::array<typename V::R, NG>;
template <class V, int NG>
using Masks = std::array<typename V::I, NG>;
#define PDVR_EACH _Pragma("GCC unroll 4") for (int j = 0; j < NG; ++j)

// Vector lanes as an array (for the scalar kernel, and back).
template <class V>
struct LaneValues
{
  alignas(32) typename V::T X[V::W];
  PDVR_AVX2_INLINE explicit LaneValues(typename V::R x) { V::Store(this->X, x); }
};
} // namespace
} // namespace pdvr
#endif
