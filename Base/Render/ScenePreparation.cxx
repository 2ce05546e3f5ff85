#include "ScenePreparation.h"

#include "MpfrArithmetic.h"
#include "RayIntegratorSimd.h"
#include "WorkerThreads.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cmath>
#include <cstddef>
#include <limits>
#include <mutex>
#include <type_traits>

namespace pdvr
{
namespace
{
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
// Whether every sample in a block (its cells read voxels [bB, bB + B] per
// axis) provably classifies to opacity exactly 0, with no overflow on the way.
template <class T>
bool BlockIsTransparent(const T* rounded, const size_t dims[3], const size_t block[3], int B,
  const NumberFormat& fint, DoubleRounder& cls, const std::vector<ZeroRun>& runs, double clsLimit,
  double colourSampleLimit)
{
  size_t lo[3], hi[3];
  for (int k = 0; k < 3; ++k)
  {
    lo[k] = block[k] * B;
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
        const double v = static_cast<double>(rounded[x + dims[0] * (y + dims[1] * z)]);
        finite = finite && std::isfinite(v);
        vmin = std::min(vmin, v);
        vmax = std::max(vmax, v);
      }
    }
  }
  if (!finite || !WidenForInterpolation(fint, vmin, vmax))
  {
    return false;
  }
  // The sample is RN_cls of a value in [vmin, vmax]; rounding is monotonic,
  // so it lies in [RN(vmin), RN(vmax)]. Inside a run, v - x_j must not
  // overflow the classification format either.
  const double rlo = cls(vmin), rhi = cls(vmax);
  const double sampleMagnitude = std::max(std::fabs(rlo), std::fabs(rhi));
  for (const ZeroRun& run : runs)
  {
    if (rlo > run.Low && rhi < run.High && sampleMagnitude + run.NodeMagnitude < clsLimit &&
      sampleMagnitude < colourSampleLimit)
    {
      return true;
    }
  }
  return false;
}

// PreparedScene's bricked copy of the voxels (see there).
template <class T>
void BuildBricks(const T* voxels, const size_t dims[3], int threads, const StageFormats& formats,
  int bricks[3], std::vector<T>& out);

// Runs f(begin, end) over [0, n) in contiguous parts on up to `threads`
// threads (the caller's included); each other thread opens its own MPFR
// exponent scope (MPFR's range is per thread).
template <class F>
void ParallelRanges(size_t n, int threads, const StageFormats& formats, F&& f)
{
  const size_t parts = std::max<size_t>(1, std::min<size_t>(n, static_cast<size_t>(std::max(threads, 1))));
  RunOnThreads(static_cast<int>(parts), [&](int index) {
    const size_t t = static_cast<size_t>(index);
    if (t == 0)
    {
      f(0, n / parts);
      return;
    }
    MpfrExponentScope scope(formats);
    f(n * t / parts, n * (t + 1) / parts);
  });
}
template <class T>
void BuildBricks(const T* voxels, const size_t dims[3], int threads, const StageFormats& formats,
  int bricks[3], std::vector<T>& out)
{
  constexpr int S = PreparedScene::BrickShift, E = PreparedScene::BrickEdge;
  for (int k = 0; k < 3; ++k)
  {
    // Cells are clamped to [0, max(d - 2, 0)].
    bricks[k] = static_cast<int>((std::max<size_t>(dims[k], 2) - 2) >> S) + 1;
  }
  const size_t perBrick = static_cast<size_t>(E) * E * E;
  out.resize(perBrick * bricks[0] * bricks[1] * bricks[2]);
  ParallelRanges(static_cast<size_t>(bricks[2]), threads, formats, [&](size_t zBegin, size_t zEnd) {
    for (size_t bz = zBegin; bz < zEnd; ++bz)
    {
      for (int by = 0; by < bricks[1]; ++by)
      {
        for (int bx = 0; bx < bricks[0]; ++bx)
        {
          T* brick = out.data() + perBrick * (bx + static_cast<size_t>(bricks[0]) * (by + static_cast<size_t>(bricks[1]) * bz));
          for (int lz = 0; lz < E; ++lz)
          {
            const size_t z = std::min((bz << S) + lz, dims[2] - 1);
            for (int ly = 0; ly < E; ++ly)
            {
              const size_t y = std::min((static_cast<size_t>(by) << S) + ly, dims[1] - 1);
              for (int lx = 0; lx < E; ++lx)
              {
                const size_t x = std::min((static_cast<size_t>(bx) << S) + lx, dims[0] - 1);
                brick[lx + E * (ly + E * lz)] = voxels[x + dims[0] * (y + dims[1] * z)];
              }
            }
          }
        }
      }
    }
  });
}

// The back-end and each stage's kernel: every kernel MPFR unless every stage
// has a fast one and MPFR was not demanded. An error when the fast back-end
// was demanded and a stage has none.
std::string ChooseBackend(const IntegrationSettings& settings, PreparedScene& s)
{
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
  return std::string();
}

// The voxel grid as preparation walks it (every dimension at least 1).
struct VoxelGrid
{
  explicit VoxelGrid(const VolumeSamples& volume)
  {
    for (int k = 0; k < 3; ++k)
    {
      this->Dims[k] = static_cast<size_t>(std::max(volume.Dimensions[k], 1));
    }
    this->Count = this->Dims[0] * this->Dims[1] * this->Dims[2];
  }
  size_t Dims[3];
  size_t Count;
};

// Voxels rounded into the interpolation format, once, exactly as the MPFR
// path rounds each corner it loads (s.RoundedFloat or s.RoundedStorage).
// At p <= 24 the rounded values are normally floats: rounded straight into
// a float array (half the memory and memory traffic), checked value by
// value; if one is not a float, the doubles are used instead. useFloat
// tells which; identity becomes true when the rounding changed no voxel.
void RoundVoxels(const VolumeSamples& volume, const VoxelGrid& grid, const IntegrationSettings& settings,
  int threads, PreparedScene& s, bool& useFloat, bool& identity)
{
  const NumberFormat& fint = settings.Formats[Stage::Interpolation];
  auto roundInto = [&](auto* out, bool& same, bool& exact) {
    std::atomic<bool> allSame(true), allExact(true);
    std::mutex magnitudeMutex;
    double magnitude = 0.0;
    ParallelRanges(grid.Count, threads, settings.Formats, [&](size_t begin, size_t end) {
      using T = std::remove_pointer_t<decltype(out)>;
      DoubleRounder round(fint);
      bool mySame = true, myExact = true;
      double myMagnitude = 0.0;
      for (size_t i = begin; i < end; ++i)
      {
        const double v = volume.Values[i];
        const double r = round(v);
        const T stored = static_cast<T>(r);
        mySame = mySame && (r == v || (std::isnan(r) && std::isnan(v)));
        myExact = myExact && (static_cast<double>(stored) == r || std::isnan(r));
        // NaN counts as unbounded (!(a <= b) is true for it).
        myMagnitude = !(std::fabs(r) <= myMagnitude) ? std::fabs(r) : myMagnitude;
        out[i] = stored;
      }
      allSame = allSame && mySame;
      allExact = allExact && myExact;
      std::lock_guard<std::mutex> lock(magnitudeMutex);
      magnitude = !(myMagnitude <= magnitude) ? myMagnitude : magnitude;
    });
    same = allSame;
    exact = allExact;
    s.VoxelMagnitude = std::isnan(magnitude) ? std::numeric_limits<double>::infinity() : magnitude;
  };
  useFloat = fint.Precision <= 24;
  if (useFloat)
  {
    s.RoundedFloat.resize(grid.Count);
    bool same = false, exact = false;
    roundInto(s.RoundedFloat.data(), same, exact);
    if (!exact)
    {
      std::vector<float>().swap(s.RoundedFloat);
      useFloat = false;
    }
  }
  if (!useFloat)
  {
    s.RoundedStorage.resize(grid.Count);
    bool same = false, exact = false;
    roundInto(s.RoundedStorage.data(), same, exact);
    identity = same;
  }
}

// The limits of classification without overflow (see PreparedScene).
struct ClassificationLimits
{
  double Overflow = 0.0;            // the classification format's threshold, capped
  double ColourNodeMagnitude = 0.0; // the largest |x| among the colour nodes
};

// The empty-space blocks: s.Transparent marks each block whose every sample
// provably classifies to opacity exactly 0, with colours bounded so that
// c * 0 = +-0 (what skipping needs). voxels: the rounded voxels the blocks
// are judged on.
template <class T>
void MarkTransparentBlocks(const T* voxels, const VoxelGrid& grid, const TransferFunctions& tf,
  const IntegrationSettings& settings, const ClassificationLimits& limits, DoubleRounder& cls,
  int threads, PreparedScene& s)
{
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
  // A colour is then finite for any sample v with |v| + |x_j| below the
  // classification format's overflow threshold (v - x_j cannot overflow;
  // the rest of the interpolation stays within the node values).
  s.ColourSampleLimit = limits.Overflow - limits.ColourNodeMagnitude;
  s.ColoursBounded = coloursFinite && s.ColourSampleLimit > 0.0;
  if (!s.ColoursBounded || runs.empty())
  {
    return;
  }
  const int B = 1 << s.BlockShift;
  for (int k = 0; k < 3; ++k)
  {
    const size_t cells = grid.Dims[k] > 1 ? grid.Dims[k] - 1 : 1;
    s.Blocks[k] = static_cast<int>((cells + B - 1) / B);
  }
  // Three bytes of padding: the vector integrator reads 32 bits per block.
  s.Transparent.assign(static_cast<size_t>(s.Blocks[0]) * s.Blocks[1] * s.Blocks[2] + 3, 0);
  std::atomic<long long> transparent(0);
  const NumberFormat fint = settings.Formats[Stage::Interpolation];
  const NumberFormat fcls = settings.Formats[Stage::Classification];
  ParallelRanges(static_cast<size_t>(s.Blocks[2]), threads, settings.Formats, [&](size_t zBegin, size_t zEnd) {
    DoubleRounder blockCls(fcls);
    long long mine = 0;
    for (size_t bz = zBegin; bz < zEnd; ++bz)
    {
      for (int by = 0; by < s.Blocks[1]; ++by)
      {
        for (int bx = 0; bx < s.Blocks[0]; ++bx)
        {
          const size_t block[3] = { static_cast<size_t>(bx), static_cast<size_t>(by), bz };
          if (BlockIsTransparent(voxels, grid.Dims, block, B, fint, blockCls, runs, limits.Overflow,
                s.ColourSampleLimit))
          {
            s.Transparent[bx + static_cast<size_t>(s.Blocks[0]) * (by + static_cast<size_t>(s.Blocks[1]) * bz)] = 1;
            ++mine;
          }
        }
      }
    }
    transparent += mine;
  });
  s.TransparentBlocks = transparent;
  if (s.TransparentBlocks == 0)
  {
    s.Transparent.clear();
  }
}

// What the integrator loads: the rounded floats or doubles (fast back-end),
// else the volume's own values (MPFR rounds on load; or the rounding changed
// no voxel), freeing the rounded copies then.
void ChooseLoadedVoxels(const VolumeSamples& volume, bool useFloat, bool identity, PreparedScene& s)
{
  if (s.Chosen == Backend::Fast && useFloat)
  {
    s.VoxelsFloat = s.RoundedFloat.data();
  }
  else if (s.Chosen == Backend::Fast && !identity)
  {
    s.Voxels = s.RoundedStorage.data();
  }
  else
  {
    s.Voxels = volume.Values;
    std::vector<double>().swap(s.RoundedStorage);
    std::vector<float>().swap(s.RoundedFloat);
  }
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

const char* SampleInterpolationName(SampleInterpolation i)
{
  switch (i)
  {
    case SampleInterpolation::Linear:
      return "linear";
    case SampleInterpolation::Nearest:
      return "nearest";
  }
  return "unknown";
}

const char* BlendModeName(BlendMode b)
{
  switch (b)
  {
    case BlendMode::Composite:
      return "composite";
    case BlendMode::MaximumIntensity:
      return "maximum";
    case BlendMode::MinimumIntensity:
      return "minimum";
    case BlendMode::AverageIntensity:
      return "average";
    case BlendMode::Additive:
      return "additive";
    case BlendMode::Isosurface:
      return "isosurface";
  }
  return "unknown";
}

std::string PrepareScene(const VolumeSamples& volume, const TransferFunctions& tf,
  const IntegrationSettings& settings, PreparedScene* scene, int threads)
{
  PreparedScene& s = *scene;
  s = PreparedScene();
  s.Volume = volume;
  for (double v : settings.IsoValues)
  {
    if (!std::isfinite(v))
    {
      return "an iso-value is not finite";
    }
  }
  if (!std::isfinite(settings.NormalizationRange[0]) || !std::isfinite(settings.NormalizationRange[1]))
  {
    return "the normalization range of the blend mode is not finite";
  }
  if (!(settings.AverageRange[0] <= settings.AverageRange[1]))
  {
    return "the average-intensity range is empty or not a number";
  }
  const std::string err = ChooseBackend(settings, s);
  if (!err.empty())
  {
    return err;
  }

  MpfrExponentScope scope(settings.Formats);
  // Transfer-function nodes in the classification format, for the limits
  // below which no v - x_j overflows there (constant functions, skipping).
  DoubleRounder cls(settings.Formats[Stage::Classification]);
  ClassificationLimits limits;
  limits.Overflow = std::ldexp(
    1.0, static_cast<int>(std::min(settings.Formats[Stage::Classification].EMax - 1, 1020L)));
  double opacityNodeMagnitude = 0.0;
  for (double x : tf.Opacity.X)
  {
    opacityNodeMagnitude = std::max(opacityNodeMagnitude, std::fabs(cls(x)));
  }
  for (const auto& c : tf.Colour)
  {
    for (double x : c.X)
    {
      limits.ColourNodeMagnitude = std::max(limits.ColourNodeMagnitude, std::fabs(cls(x)));
    }
  }
  s.ConstantSampleLimit = limits.Overflow - std::max(opacityNodeMagnitude, limits.ColourNodeMagnitude);
  const VoxelGrid grid(volume);

  // The rounded voxels are kept for the fast back-end; for MPFR only while
  // the blocks are built.
  const bool needRounded =
    s.Chosen == Backend::Fast || (settings.EmptySpaceSkipping && settings.Blend == BlendMode::Composite);
  bool identity = s.Chosen == Backend::Fast && s.Kernels[1] == Kernel::NativeDouble;
  bool useFloat = false;
  if (needRounded)
  {
    RoundVoxels(volume, grid, settings, threads, s, useFloat, identity);
  }
  // The blocks serve composite blending only (RayIntegrator.cxx).
  if (settings.EmptySpaceSkipping && settings.Blend == BlendMode::Composite)
  {
    if (useFloat)
    {
      MarkTransparentBlocks(s.RoundedFloat.data(), grid, tf, settings, limits, cls, threads, s);
    }
    else
    {
      MarkTransparentBlocks(s.RoundedStorage.data(), grid, tf, settings, limits, cls, threads, s);
    }
  }
  ChooseLoadedVoxels(volume, useFloat, identity, s);

  // 9^3 / 8^3 of the voxels again; 32-bit offsets.
  const double bricked = 1.5 * static_cast<double>(grid.Count) + 4096.0;
  if (s.Chosen == Backend::Fast && settings.Vectorized && SimdIntegratorCovers(s.Kernels, settings) &&
    bricked < 0x1p31)
  {
    if (s.VoxelsFloat)
    {
      BuildBricks(s.VoxelsFloat, grid.Dims, threads, settings.Formats, s.Bricks, s.BrickedFloat);
    }
    else
    {
      BuildBricks(s.Voxels, grid.Dims, threads, settings.Formats, s.Bricks, s.BrickedDouble);
    }
  }
  return std::string();
}

} // namespace pdvr
