// Private to the vector integrator: only RayIntegratorSimd*.cxx include this,
// through SimdIntegrator.h, whose second half it is: the shading phase of
// SimdIntegrator (Integrator::Shade, Classify and Interpolate of
// RayIntegrator.cxx on the lanes).
#pragma once

#include "SimdIntegrator.h"

#if PDVR_HAVE_AVX2_INTEGRATOR
namespace pdvr
{
namespace
{
// Integrator::Shade on NG groups at once (the groups listed in which):
// interpolation, classification, correction and compositing. skip[group]
// becomes true where every live lane's compositing was a no-op.
template <class V, LaneRounding Mode>
template <int NG>
PDVR_AVX2_INLINE void SimdIntegrator<V, Mode>::Shade(const int* which, const Location* at, bool* skip)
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
    Segments<NG> opacitySegments;
    const P opacity = this->template Classify<NG>(this->Nodes[0], sample, live, opacitySegments, false);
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
  Segments<NG> segments;
  int searched = -1; // the channel whose search filled segments
  // Lit: the classified colours (cls), lit once all are known.
  std::array<P, 3> classifiedColours;
  for (int c = 0; c < this->Channels; ++c)
  {
    const int source = this->ColourSource[c];
    if (source != c && this->Shading)
    {
      classifiedColours[c] = classifiedColours[source];
      continue;
    }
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
      const bool known = searched >= 0 && searched == c - 1 && this->SameNodesAsPrevious[c];
      classified = this->template Classify<NG>(this->Nodes[c + 1], sample, classify, segments, known);
      searched = c;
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
    if (this->Shading)
    {
      classifiedColours[c] = classified;
      continue;
    }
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
  if (this->Shading)
  {
    // Integrator::Composite with Shade: the lanes that are not no-ops are
    // lit (a grey map's one channel lights three), the no-ops composite
    // +0, and every live lane composites three channels.
    std::array<P, 3> lit;
    bool anyLit = false;
    PDVR_EACH anyLit = anyLit || !_mm256_testz_si256(colourLive[j], colourLive[j]);
    if (anyLit)
    {
      lit = this->template Light<NG>(which, at, classifiedColours, colourLive);
    }
    for (int c = 0; c < 3; ++c)
    {
      P shaded;
      PDVR_EACH shaded[j] = anyLit ? V::Blend(lit[c][j], V::Zero(), V::AsR(_mm256_andnot_si256(colourLive[j], live[j])))
                                   : V::Zero();
      const P colour = this->SameShdCmp ? shaded : this->FCmp.template Set<NG>(shaded, live);
      const P associated = this->FCmp.template Mul<NG>(colour, alphaD, live);
      const P productC = this->FCmp.template Mul<NG>(transparency, associated, live);
      P acc;
      PDVR_EACH acc[j] = V::Load(this->G[which[j]].AccColour[c]);
      acc = this->FCmp.template Add<NG>(acc, productC, live);
      PDVR_EACH
      {
        if (!skip[which[j]])
        {
          V::Store(this->G[which[j]].AccColour[c], acc[j]);
        }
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
template <class V, LaneRounding Mode>
PDVR_AVX2_INLINE typename V::Index SimdIntegrator<V, Mode>::MemoKey(R sample) const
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
template <class V, LaneRounding Mode>
PDVR_AVX2_INLINE void SimdIntegrator<V, Mode>::Remember(R value, Index key, int k, int lanes)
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
template <class V, LaneRounding Mode>
template <int NG>
PDVR_AVX2_INLINE Pack<V, NG> SimdIntegrator<V, Mode>::Classify(const SimdFunction<T>& f, const Pack<V, NG>& v, const Masks<V, NG>& live,
  Segments<NG>& seg, bool known)
{
  using P = Pack<V, NG>;
  const size_t n = f.X.size();
  P ylo, constant;
  if (known && seg.HasT && !f.Constant)
  {
    // The same nodes' x as the last call, neither function constant: its
    // segments and t, this function's y.
    P out;
    PDVR_EACH
    {
      ylo[j] = V::Gather(f.Y.data(), seg.Lo[j]);
      out[j] = ylo[j];
    }
    if (seg.AnyInterior)
    {
      P dy;
      PDVR_EACH dy[j] = V::Gather(f.DY.data(), seg.Lo[j]);
      out = this->FCls.template Add<NG>(ylo, this->FCls.template Mul<NG>(seg.T, dy, seg.Interior), seg.Interior);
    }
    PDVR_EACH constant[j] = V::Zero();
    return this->ClassifyEnds<NG>(f, seg, out, constant);
  }
  const R one = V::Splat(1);
  P xlo, dx, dy;
  PDVR_EACH
  {
    // The last node at or below v among 0 .. n-2 (FastArith's
    // Cmp(x_j, v) <= 0 is "not greater", NaN included, so a NaN sample
    // lands on n - 2, as in Integrator::Classify).
    R count = V::Zero();
    if (known)
    {
      // lo comes from seg
    }
    else if (n <= 17)
    {
      // Few nodes: count those at or below v, without gathers.
      for (size_t k = 1; k + 1 < n; ++k)
      {
        count = V::Add(count, V::And(V::template Cmp<_CMP_NGT_UQ>(V::Splat(f.X[k]), v[j]), one));
      }
    }
    else if (f.Even && this->GuessSegment(f, v[j], live[j], count))
    {
      // Evenly spaced (a tabulated colour map): the guess, corrected.
    }
    else
    {
      // Many (a tabulated colour map has 1025): a branch-free binary search.
      // The rounded nodes are non-decreasing, so "x_k not greater than v"
      // holds for a prefix of 1 .. n-2 and the search lands where the count
      // would (O(log n) gathers instead of n compares).
      const int last = static_cast<int>(n - 2);
      const R lastR = V::Splat(static_cast<T>(last));
      int step = 1;
      while (step * 2 <= last)
      {
        step *= 2;
      }
      for (; step > 0; step /= 2)
      {
        const R candidate = V::Add(count, V::Splat(static_cast<T>(step)));
        const R x = V::Gather(f.X.data(), V::IndexMin(V::ToIndex(candidate), V::IndexSplat(last)));
        const R take =
          V::And(V::template Cmp<_CMP_LE_OQ>(candidate, lastR), V::template Cmp<_CMP_NGT_UQ>(x, v[j]));
        count = V::Blend(count, candidate, take);
      }
    }
    if (!known)
    {
      seg.Lo[j] = V::ToIndex(count);
    }
    const Index lo = seg.Lo[j];
    xlo[j] = V::Gather(f.X.data(), lo);
    dx[j] = V::Gather(f.DX.data(), lo);
    dy[j] = V::Gather(f.DY.data(), lo);
    ylo[j] = V::Gather(f.Y.data(), lo);
    seg.Below[j] = V::template Cmp<_CMP_NGT_UQ>(v[j], V::Splat(f.X[0]));
    seg.Above[j] = V::template Cmp<_CMP_NLT_UQ>(v[j], V::Splat(f.X[n - 1]));
    seg.Merged[j] = V::template Cmp<_CMP_EQ_OQ>(dx[j], V::Zero());
    constant[j] = f.Constant
      ? V::template Cmp<_CMP_LT_OQ>(V::AndNot(V::Splat(-0.0f), v[j]), V::Splat(this->SampleLimit))
      : V::Zero();
    seg.Interior[j] = _mm256_andnot_si256(
      V::AsI(V::Or(V::Or(seg.Below[j], seg.Above[j]), V::Or(seg.Merged[j], constant[j]))), live[j]);
  }
  seg.AnyInterior = false;
  seg.AnyMerged = false;
  PDVR_EACH
  {
    seg.AnyInterior = seg.AnyInterior || !_mm256_testz_si256(seg.Interior[j], seg.Interior[j]);
    seg.AnyMerged = seg.AnyMerged || V::LaneBits(seg.Merged[j]) != 0;
  }
  P out = ylo;
  if (seg.AnyInterior)
  {
    const P diff = this->FCls.template Sub<NG>(v, xlo, seg.Interior);
    seg.T = this->FCls.template Div<NG>(diff, dx, seg.Interior);
    const P prod = this->FCls.template Mul<NG>(seg.T, dy, seg.Interior);
    out = this->FCls.template Add<NG>(ylo, prod, seg.Interior);
  }
  // t holds for the next call only where no lane was left out as constant.
  seg.HasT = !f.Constant;
  return this->ClassifyEnds<NG>(f, seg, out, constant);
}

// Classify's lanes outside the segments' interiors: merged nodes take the
// upper node's y, the clamped ends the end nodes' y, a constant function
// its y.
template <class V, LaneRounding Mode>
template <int NG>
PDVR_AVX2_INLINE Pack<V, NG> SimdIntegrator<V, Mode>::ClassifyEnds(
  const SimdFunction<T>& f, const Segments<NG>& seg, Pack<V, NG> out, const Pack<V, NG>& constant) const
{
  const size_t n = f.X.size();
  PDVR_EACH
  {
    if (seg.AnyMerged)
    {
      out[j] = V::Blend(out[j], V::Gather(f.Y.data() + 1, seg.Lo[j]), seg.Merged[j]);
    }
    out[j] = V::Blend(out[j], V::Splat(f.Y[n - 1]), seg.Above[j]);
    out[j] = V::Blend(out[j], V::Splat(f.Y[0]), seg.Below[j]);
    out[j] = V::Blend(out[j], V::Splat(f.Y[0]), constant[j]);
  }
  return out;
}

// The segment of v among evenly spaced nodes (f.Even): the guess
// floor((v - X0) * InvStep), clamped to 0 .. n-2 (a NaN sample to n - 2, as
// the count gives), then moved by one segment at a time until x_lo <= v <
// x_(lo+1) holds on every live lane (with the count's comparisons: "not
// greater" up, "greater" down). The guess's own rounding only costs steps;
// the answer is the count's, since the nodes are non-decreasing. False
// when GuessSlack + 2 steps did not settle it (the caller then searches).
template <class V, LaneRounding Mode>
PDVR_AVX2_INLINE bool SimdIntegrator<V, Mode>::GuessSegment(const SimdFunction<T>& f, R v, I live, R& count) const
{
  const R one = V::Splat(1);
  const R lastR = V::Splat(static_cast<T>(f.X.size() - 2));
  const R guess = V::Floor(V::Mul(V::Sub(v, V::Splat(f.X0)), V::Splat(f.InvStep)));
  // min_ps / min_pd return the second operand when the first is NaN.
  count = V::Max(V::Zero(), V::Min(guess, lastR));
  const int lanes = V::LaneBits(V::AsR(live));
  for (int step = 0; step < static_cast<int>(GuessSlack) + 2; ++step)
  {
    const Index at = V::ToIndex(count);
    const R xAt = V::Gather(f.X.data(), at);
    const R xNext = V::Gather(f.X.data() + 1, at);
    const R up = V::And(V::template Cmp<_CMP_LT_OQ>(count, lastR), V::template Cmp<_CMP_NGT_UQ>(xNext, v));
    const R down = V::And(V::template Cmp<_CMP_GT_OQ>(count, V::Zero()), V::template Cmp<_CMP_GT_OQ>(xAt, v));
    if ((V::LaneBits(V::Or(up, down)) & lanes) == 0)
    {
      return true;
    }
    count = V::Sub(V::Add(count, V::And(up, one)), V::And(down, one));
  }
  return false;
}

// Whether the lerps of one level leave their a corners (listed) unchanged:
// f is +0 on every live lane and every such a is nonzero.
template <class V, LaneRounding Mode>
template <size_t NG>
PDVR_AVX2_INLINE bool SimdIntegrator<V, Mode>::LeavesCorners(const Pack<V, NG>& f, const Masks<V, NG>& live,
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
template <class V, LaneRounding Mode>
template <int NG>
PDVR_AVX2_INLINE Pack<V, NG> SimdIntegrator<V, Mode>::Lerp(const Pack<V, NG>& a, const Pack<V, NG>& b, const Pack<V, NG>& f, const Masks<V, NG>& live)
{
  return this->FInt.template Add<NG>(a, this->FInt.template Mul<NG>(f, this->FInt.template Sub<NG>(b, a, live), live), live);
}

// The eight corners at brick offset o, from bricks of Stored values.
template <class V, class Stored, size_t NG>
PDVR_AVX2_INLINE void GatherBrickCorners(
  const std::uint8_t* bytes, typename V::Index o, std::array<Pack<V, NG>, 8>& c, int j)
{
  constexpr int E = PreparedScene::BrickEdge;
  const int offsets[8] = { 0, 1, E, E + 1, E * E, E * E + 1, E * E + E, E * E + E + 1 };
  const Stored* voxels = reinterpret_cast<const Stored*>(bytes);
  for (int corner = 0; corner < 8; ++corner)
  {
    c[corner][j] = V::GatherVoxels(voxels, V::IndexAdd(o, V::IndexSplat(offsets[corner])));
  }
}

// The eight corners of every lane's cell, into c[corner][j], from the
// bricks at fixed offsets (in their type: float lanes run only on bricks
// whose values are all floats, MakeSimdRayIntegrator).
template <class V, LaneRounding Mode>
template <size_t NG>
PDVR_AVX2_INLINE void SimdIntegrator<V, Mode>::LoadCorners(const Location& at, std::array<Pack<V, NG>, 8>& c, int j) const
{
  const PreparedScene& s = this->Scene;
  constexpr int S = PreparedScene::BrickShift, E = PreparedScene::BrickEdge;
  const Index low = V::IndexSplat((1 << S) - 1);
  Index brick = V::IndexShiftRight(at.CellIndex[2], S);
  brick = V::IndexAdd(V::IndexMul(brick, V::IndexSplat(s.Bricks[1])), V::IndexShiftRight(at.CellIndex[1], S));
  brick = V::IndexAdd(V::IndexMul(brick, V::IndexSplat(s.Bricks[0])), V::IndexShiftRight(at.CellIndex[0], S));
  Index local = V::IndexAnd(at.CellIndex[2], low);
  local = V::IndexAdd(V::IndexMul(local, V::IndexSplat(E)), V::IndexAnd(at.CellIndex[1], low));
  local = V::IndexAdd(V::IndexMul(local, V::IndexSplat(E)), V::IndexAnd(at.CellIndex[0], low));
  const Index o = V::IndexAdd(V::IndexMul(brick, V::IndexSplat(E * E * E)), local);
  const std::uint8_t* bytes = s.BrickBytes.data();
  switch (s.BrickType)
  {
    case BrickStorage::UInt8:
      return GatherBrickCorners<V, std::uint8_t>(bytes, o, c, j);
    case BrickStorage::Int8:
      return GatherBrickCorners<V, std::int8_t>(bytes, o, c, j);
    case BrickStorage::UInt16:
      return GatherBrickCorners<V, std::uint16_t>(bytes, o, c, j);
    case BrickStorage::Int16:
      return GatherBrickCorners<V, std::int16_t>(bytes, o, c, j);
    case BrickStorage::Binary16:
      return GatherBrickCorners<V, Binary16>(bytes, o, c, j);
    case BrickStorage::BFloat16:
      return GatherBrickCorners<V, BFloat16>(bytes, o, c, j);
    case BrickStorage::Float32:
      return GatherBrickCorners<V, float>(bytes, o, c, j);
    default:
      break;
  }
  if constexpr (!std::is_same<T, float>::value)
  {
    if (s.BrickType == BrickStorage::Int32)
    {
      return GatherBrickCorners<V, std::int32_t>(bytes, o, c, j);
    }
    GatherBrickCorners<V, double>(bytes, o, c, j);
  }
}

// Integrator::Interpolate: fractions, the eight corners, seven lerps.
template <class V, LaneRounding Mode>
template <int NG>
PDVR_AVX2_INLINE Pack<V, NG> SimdIntegrator<V, Mode>::Interpolate(const int* which, const Location* locations, const Masks<V, NG>& live)
{
  const Pack<V, NG> v = this->template InterpolateInt<NG>(which, locations, live);
  return this->Same.IntCls ? v : this->FCls.template Set<NG>(v, live);
}

template <class V, LaneRounding Mode>
template <int NG>
PDVR_AVX2_INLINE Pack<V, NG> SimdIntegrator<V, Mode>::InterpolateInt(
  const int* which, const Location* locations, const Masks<V, NG>& live)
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
  return c[0];
}

// The lighting's lane masks: m where a compares with +0 by Predicate.
template <int Predicate, class V, int NG>
PDVR_AVX2_INLINE Masks<V, NG> WhereZeroIs(const Pack<V, NG>& a, const Masks<V, NG>& m)
{
  Masks<V, NG> r;
  PDVR_EACH r[j] = _mm256_and_si256(m[j], V::AsI(V::template Cmp<Predicate>(a[j], V::Zero())));
  return r;
}

template <class V, int NG>
PDVR_AVX2_INLINE bool AnyLane(const Masks<V, NG>& m)
{
  bool a = false;
  PDVR_EACH a = a || !_mm256_testz_si256(m[j], m[j]);
  return a;
}

// updated where m, old elsewhere.
template <class V, int NG>
PDVR_AVX2_INLINE Pack<V, NG> KeepWhere(const Pack<V, NG>& old, const Pack<V, NG>& updated, const Masks<V, NG>& m)
{
  Pack<V, NG> r;
  PDVR_EACH r[j] = V::Blend(old[j], updated[j], V::AsR(m[j]));
  return r;
}

template <class V, int NG>
PDVR_AVX2_INLINE Pack<V, NG> LaneSplat(typename V::T x)
{
  Pack<V, NG> r;
  PDVR_EACH r[j] = V::Splat(x);
  return r;
}

// d = RN(RN(RN(a_0 b_0) + RN(a_1 b_1)) + RN(a_2 b_2)) in the shading format.
template <class V, LaneRounding Mode>
template <int NG>
PDVR_AVX2_INLINE Pack<V, NG> SimdIntegrator<V, Mode>::Dot(
  const std::array<Pack<V, NG>, 3>& a, const std::array<Pack<V, NG>, 3>& b, const Masks<V, NG>& live)
{
  Pack<V, NG> d = this->FShd.template Mul<NG>(a[0], b[0], live);
  d = this->FShd.template Add<NG>(d, this->FShd.template Mul<NG>(a[1], b[1], live), live);
  return this->FShd.template Add<NG>(d, this->FShd.template Mul<NG>(a[2], b[2], live), live);
}

// Integrator::Light (docs/numerics.md 3.11), operation for operation: the
// gradient by central differences one voxel either side (x+1 before x-1,
// axes in order, each interpolated as the sample is), the world-space
// normal, each light's diffuse and specular terms where its conditions
// hold (masked lanes keep their sums), and the lit colour.
template <class V, LaneRounding Mode>
template <int NG>
PDVR_AVX2_INLINE std::array<Pack<V, NG>, 3> SimdIntegrator<V, Mode>::Light(
  const int* which, const Location* at, const std::array<Pack<V, NG>, 3>& colour, const Masks<V, NG>& live)
{
  using P = Pack<V, NG>;
  using Vec3 = std::array<P, 3>;
  Vec3 difference;
  for (int k = 0; k < 3; ++k)
  {
    P side[2];
    for (int s = 0; s < 2; ++s)
    {
      Location neighbour[Groups];
      PDVR_EACH
      {
        const Location& here = at[which[j]];
        Location& n = neighbour[which[j]];
        for (int a = 0; a < 3; ++a)
        {
          n.X[a] = here.X[a];
        }
        // x - (-1), then x - 1: RN_int(x + 1) and RN_int(x - 1).
        n.X[k] = this->FInt.SubInt(here.X[k], V::Splat(s == 0 ? -1 : 1), live[j]);
        this->LocateX(n);
      }
      const P value = this->template InterpolateInt<NG>(which, neighbour, live);
      side[s] = this->SameIntShd ? value : this->FShd.template Set<NG>(value, live);
    }
    difference[k] = this->FShd.template Sub<NG>(side[0], side[1], live);
  }
  Vec3 normal;
  for (int r = 0; r < 3; ++r)
  {
    normal[r] = this->template Dot<NG>(
      { LaneSplat<V, NG>(this->GradientToWorld[r][0]), LaneSplat<V, NG>(this->GradientToWorld[r][1]), LaneSplat<V, NG>(this->GradientToWorld[r][2]) },
      difference, live);
  }
  const P zero = LaneSplat<V, NG>(0);
  Vec3 col, diffuse{ zero, zero, zero }, specular{ zero, zero, zero };
  for (int c = 0; c < 3; ++c)
  {
    const P& classified = colour[this->Channels == 1 ? 0 : c];
    col[c] = this->SameClsShd ? classified : this->FShd.template Set<NG>(classified, live);
  }
  const P length2 = this->template Dot<NG>(normal, normal, live);
  // A zero gradient has no direction: no diffuse or specular term (a NaN
  // length goes on, as the scalar IsZero test lets it).
  const Masks<V, NG> directed = WhereZeroIs<_CMP_NEQ_UQ, V, NG>(length2, live);
  if (AnyLane<V, NG>(directed))
  {
    P length;
    PDVR_EACH length[j] = this->FShd.Sqrt(length2[j], directed[j]);
    for (int r = 0; r < 3; ++r)
    {
      normal[r] = this->FShd.template Div<NG>(normal[r], length, directed);
    }
    Vec3 view;
    for (int r = 0; r < 3; ++r)
    {
      PDVR_EACH view[r][j] = V::Load(this->G[which[j]].Direction[r]);
    }
    for (size_t light = 0; light < this->LightDirections.size(); ++light)
    {
      const Vec3 toward = this->HeadlightModel ? view
                                               : Vec3{ LaneSplat<V, NG>(this->LightDirections[light][0]),
                                                   LaneSplat<V, NG>(this->LightDirections[light][1]),
                                                   LaneSplat<V, NG>(this->LightDirections[light][2]) };
      P nl = this->template Dot<NG>(normal, toward, directed);
      if (this->TwoSided)
      {
        // nl < 0: -nl, exactly (-0 stays, and lights nothing either way).
        PDVR_EACH nl[j] = V::Blend(nl[j], V::Xor(nl[j], V::Splat(-0.0f)), V::template Cmp<_CMP_LT_OQ>(nl[j], V::Zero()));
      }
      const Masks<V, NG> facing = WhereZeroIs<_CMP_GT_OQ, V, NG>(nl, directed);
      if (!AnyLane<V, NG>(facing))
      {
        continue;
      }
      for (int c = 0; c < 3; ++c)
      {
        const P term = this->FShd.template Mul<NG>(nl, LaneSplat<V, NG>(this->LightDiffuse[light][c]), facing);
        diffuse[c] = KeepWhere<V, NG>(diffuse[c], this->FShd.template Add<NG>(diffuse[c], term, facing), facing);
      }
      const P twice = this->FShd.template Add<NG>(nl, nl, facing);
      Vec3 reflected;
      for (int r = 0; r < 3; ++r)
      {
        reflected[r] =
          this->FShd.template Sub<NG>(this->FShd.template Mul<NG>(twice, normal[r], facing), toward[r], facing);
      }
      const P w = this->template Dot<NG>(reflected, reflected, facing);
      const Masks<V, NG> reflects = WhereZeroIs<_CMP_NEQ_UQ, V, NG>(w, facing);
      if (!AnyLane<V, NG>(reflects))
      {
        continue;
      }
      P rl;
      PDVR_EACH rl[j] = this->FShd.Sqrt(w[j], reflects[j]);
      for (int r = 0; r < 3; ++r)
      {
        reflected[r] = this->FShd.template Div<NG>(reflected[r], rl, reflects);
      }
      const P rv = this->template Dot<NG>(reflected, view, reflects);
      const Masks<V, NG> towardViewer = WhereZeroIs<_CMP_GT_OQ, V, NG>(rv, reflects);
      if (!AnyLane<V, NG>(towardViewer))
      {
        continue;
      }
      const P powered = this->FShd.template Pow<NG>(rv, this->MaterialPower, towardViewer);
      for (int c = 0; c < 3; ++c)
      {
        const P term = this->FShd.template Mul<NG>(powered, LaneSplat<V, NG>(this->LightSpecular[light][c]), towardViewer);
        specular[c] =
          KeepWhere<V, NG>(specular[c], this->FShd.template Add<NG>(specular[c], term, towardViewer), towardViewer);
      }
    }
  }
  // lit = RN(RN(RN(ka * a) + RN(RN(kd * D) * c)) + RN(ks * S)).
  std::array<P, 3> lit;
  for (int c = 0; c < 3; ++c)
  {
    const P ambient = this->FShd.template Mul<NG>(
      LaneSplat<V, NG>(this->MaterialAmbient), this->HeadlightModel ? col[c] : LaneSplat<V, NG>(this->AmbientSum[c]), live);
    const P diffused = this->FShd.template Mul<NG>(
      this->FShd.template Mul<NG>(LaneSplat<V, NG>(this->MaterialDiffuse), diffuse[c], live), col[c], live);
    const P specularTerm = this->FShd.template Mul<NG>(LaneSplat<V, NG>(this->MaterialSpecular), specular[c], live);
    lit[c] = this->FShd.template Add<NG>(this->FShd.template Add<NG>(ambient, diffused, live), specularTerm, live);
  }
  return lit;
}
} // namespace
} // namespace pdvr
#endif
