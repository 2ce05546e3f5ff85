#include "ScenePreparation.h"

#include "MpfrArithmetic.h"
#include "RayIntegratorSimd.h"
#include "WorkerThreads.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cmath>
#include <cstddef>
#include <cstring>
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
// The voxels are judged as the integrator loads them: rounded into the
// interpolation format by `load` when it is given.
template <class T>
bool BlockIsTransparent(const T* voxels, const size_t dims[3], const size_t block[3], int B,
  const NumberFormat& fint, DoubleRounder* load, DoubleRounder& cls, const std::vector<ZeroRun>& runs,
  double clsLimit, double colourSampleLimit)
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
        const double stored = static_cast<double>(voxels[x + dims[0] * (y + dims[1] * z)]);
        const double v = load ? (*load)(stored) : stored;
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
// The brick storages, narrowest first: the first that holds every loaded
// value exactly is used (ties: float, which float lanes can load, before
// int32).
constexpr BrickStorage BrickTypes[] = { BrickStorage::UInt8, BrickStorage::Int8, BrickStorage::UInt16,
  BrickStorage::Int16, BrickStorage::Binary16, BrickStorage::BFloat16, BrickStorage::Float32, BrickStorage::Int32,
  BrickStorage::Float64 };
constexpr int NumberOfBrickTypes = sizeof(BrickTypes) / sizeof(BrickTypes[0]);

// Whether v is a binary16 number: +-0, +-infinity, or k 2^(e-10) with k
// below 2^11 and e in [-14, 15] (k 2^-24 below 2^-14). NaN is not, so that
// its payload is kept as float or double bricks keep it. On v's bits (a
// frexp per voxel cost more than the rest of the preparation).
bool IsBinary16(double v)
{
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  const int biased = static_cast<int>((bits >> 52) & 0x7FF);
  const std::uint64_t fraction = bits & ((std::uint64_t(1) << 52) - 1);
  if (biased == 0x7FF)
  {
    return fraction == 0; // infinity, not NaN
  }
  if (biased == 0)
  {
    return fraction == 0; // +-0 (binary64 subnormals are far below 2^-24)
  }
  const int e = biased - 1023; // |v| in [2^e, 2^(e+1))
  if (e > 15 || e < -24 || (e == 15 && fraction > (std::uint64_t(0x3FF) << 42)))
  {
    return false; // beyond 65504, or below 2^-24
  }
  // The bits below 2^(e-10) (normal), or below 2^-24 (subnormal), are zero.
  const int dropped = e >= -14 ? 42 : 42 + (-14 - e);
  return (fraction & ((std::uint64_t(1) << dropped) - 1)) == 0;
}

// The bit pattern of a binary16 number (IsBinary16).
std::uint16_t Binary16Bits(double v)
{
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  const auto sign = static_cast<std::uint16_t>((bits >> 48) & 0x8000);
  const int biased = static_cast<int>((bits >> 52) & 0x7FF);
  const std::uint64_t fraction = bits & ((std::uint64_t(1) << 52) - 1);
  if (biased == 0x7FF)
  {
    return sign | 0x7C00;
  }
  if (biased == 0)
  {
    return sign;
  }
  const int e = biased - 1023;
  if (e >= -14)
  {
    return sign | static_cast<std::uint16_t>((e + 15) << 10) | static_cast<std::uint16_t>(fraction >> 42);
  }
  // Subnormal: |v| / 2^-24, the significand with its leading bit shifted down.
  return sign | static_cast<std::uint16_t>(((std::uint64_t(1) << 52) | fraction) >> (52 - (e + 24)));
}

// The bits of v as a float (a float itself).
std::uint32_t FloatBits(double v)
{
  const float f = static_cast<float>(v);
  std::uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof bits);
  return bits;
}

// Whether v is a float whose lower 16 bits are zero (not NaN, as binary16).
bool IsBFloat16(double v)
{
  return static_cast<double>(static_cast<float>(v)) == v && (FloatBits(v) & 0xFFFF) == 0;
}

// A loaded value (held exactly by D) as D stores it.
template <class D>
D StoreAs(double v)
{
  return static_cast<D>(v);
}
template <>
Binary16 StoreAs<Binary16>(double v)
{
  return { Binary16Bits(v) };
}
template <>
BFloat16 StoreAs<BFloat16>(double v)
{
  return { static_cast<std::uint16_t>(FloatBits(v) >> 16) };
}

// Whether storage t holds v exactly (-0 only in the floating-point ones;
// NaN in float and double, as NaN).
bool Holds(BrickStorage t, double v)
{
  // (In range first: the conversion to int64 is then defined.)
  auto integer = [v](double lo, double hi) {
    return v >= lo && v <= hi && static_cast<double>(static_cast<std::int64_t>(v)) == v && !(v == 0.0 && std::signbit(v));
  };
  switch (t)
  {
    case BrickStorage::UInt8:
      return integer(0.0, 255.0);
    case BrickStorage::Int8:
      return integer(-128.0, 127.0);
    case BrickStorage::UInt16:
      return integer(0.0, 65535.0);
    case BrickStorage::Int16:
      return integer(-32768.0, 32767.0);
    case BrickStorage::Binary16:
      return IsBinary16(v);
    case BrickStorage::BFloat16:
      return IsBFloat16(v);
    case BrickStorage::Float32:
      return static_cast<double>(static_cast<float>(v)) == v || std::isnan(v);
    case BrickStorage::Int32:
      return integer(-2147483648.0, 2147483647.0);
    case BrickStorage::Float64:
      break;
  }
  return true;
}

// PreparedScene's bricks (see there): the voxels as loaded (rounded by a
// DoubleRounder of fint when round is set), stored as D.
template <class D, class T>
void BuildBricks(const T* voxels, const size_t dims[3], int threads, const StageFormats& formats,
  bool round, int bricks[3], std::vector<std::uint8_t>& bytes)
{
  constexpr int S = PreparedScene::BrickShift, E = PreparedScene::BrickEdge;
  for (int k = 0; k < 3; ++k)
  {
    // Cells are clamped to [0, max(d - 2, 0)].
    bricks[k] = static_cast<int>((std::max<size_t>(dims[k], 2) - 2) >> S) + 1;
  }
  const size_t perBrick = static_cast<size_t>(E) * E * E;
  const size_t count = perBrick * static_cast<size_t>(bricks[0]) * static_cast<size_t>(bricks[1]) *
    static_cast<size_t>(bricks[2]);
  // Padding: a 32-bit gather of the last element reads up to 3 bytes past it.
  bytes.assign(count * sizeof(D) + 4, 0);
  D* out = reinterpret_cast<D*>(bytes.data());
  ParallelRanges(static_cast<size_t>(bricks[2]), threads, formats, [&](size_t zBegin, size_t zEnd) {
    DoubleRounder load(formats[Stage::Interpolation]);
    for (size_t bz = zBegin; bz < zEnd; ++bz)
    {
      for (int by = 0; by < bricks[1]; ++by)
      {
        for (int bx = 0; bx < bricks[0]; ++bx)
        {
          D* brick = out + perBrick * (bx + static_cast<size_t>(bricks[0]) * (by + static_cast<size_t>(bricks[1]) * bz));
          for (int lz = 0; lz < E; ++lz)
          {
            const size_t z = std::min((bz << S) + lz, dims[2] - 1);
            for (int ly = 0; ly < E; ++ly)
            {
              const size_t y = std::min((static_cast<size_t>(by) << S) + ly, dims[1] - 1);
              for (int lx = 0; lx < E; ++lx)
              {
                const size_t x = std::min((static_cast<size_t>(bx) << S) + lx, dims[0] - 1);
                const double v = static_cast<double>(voxels[x + dims[0] * (y + dims[1] * z)]);
                brick[lx + E * (ly + E * lz)] = StoreAs<D>(round ? load(v) : v);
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

// One pass over the voxels as the fast back-end loads them: rounded into
// the interpolation format, exactly as the MPFR path rounds each corner it
// loads (skipped when that rounding is the identity on doubles).
struct LoadedVoxels
{
  bool Same = true;      // rounding changed no voxel (NaN stays NaN)
  double Magnitude = 0.0; // the largest |value|, infinity with NaN
  BrickStorage Narrowest = BrickStorage::Float64; // the first of BrickTypes that holds them all
};

template <class T>
LoadedVoxels ScanLoadedVoxels(const T* voxels, const VoxelGrid& grid, const StageFormats& formats, bool round,
  int threads)
{
  std::atomic<bool> allSame(true);
  std::array<std::atomic<bool>, NumberOfBrickTypes> allHeld;
  for (auto& h : allHeld)
  {
    h = true;
  }
  std::mutex magnitudeMutex;
  double magnitude = 0.0;
  ParallelRanges(grid.Count, threads, formats, [&](size_t begin, size_t end) {
    DoubleRounder load(formats[Stage::Interpolation]);
    bool same = true;
    std::array<bool, NumberOfBrickTypes> held;
    held.fill(true);
    // From the narrowest type that may still hold every value on.
    int first = 0;
    double myMagnitude = 0.0;
    for (size_t i = begin; i < end; ++i)
    {
      const double v = static_cast<double>(voxels[i]);
      const double r = round ? load(v) : v;
      same = same && (r == v || (std::isnan(r) && std::isnan(v)));
      // NaN counts as unbounded (!(a <= b) is true for it).
      myMagnitude = !(std::fabs(r) <= myMagnitude) ? std::fabs(r) : myMagnitude;
      for (int t = first; t < NumberOfBrickTypes - 1; ++t)
      {
        if (held[t] && !Holds(BrickTypes[t], r))
        {
          held[t] = false;
        }
      }
      while (first < NumberOfBrickTypes - 1 && !held[first])
      {
        ++first;
      }
    }
    // Only ever cleared: a load-and-store of a && b could lose another
    // thread's false.
    if (!same)
    {
      allSame = false;
    }
    for (int t = 0; t < NumberOfBrickTypes; ++t)
    {
      if (!held[t])
      {
        allHeld[t] = false;
      }
    }
    std::lock_guard<std::mutex> lock(magnitudeMutex);
    magnitude = !(myMagnitude <= magnitude) ? myMagnitude : magnitude;
  });
  LoadedVoxels out;
  out.Same = allSame;
  out.Magnitude = std::isnan(magnitude) ? std::numeric_limits<double>::infinity() : magnitude;
  for (int t = 0; t < NumberOfBrickTypes; ++t)
  {
    if (allHeld[t])
    {
      out.Narrowest = BrickTypes[t];
      break;
    }
  }
  return out;
}

// Whether format f holds every value of an 8- or 16-bit integer type
// exactly (integers below 2^k in magnitude need p >= k and emax >= k): then
// the voxels load as they are, into bricks of their own type, and out
// gives that without a pass over them (Magnitude: the type's bound).
bool HoldsEveryValueOf(VoxelType type, const NumberFormat& f, LoadedVoxels* out)
{
  int k = 0;
  switch (type)
  {
    case VoxelType::UInt8:
      k = 8;
      out->Narrowest = BrickStorage::UInt8;
      out->Magnitude = 255.0;
      break;
    case VoxelType::Int8:
      k = 8;
      out->Narrowest = BrickStorage::Int8;
      out->Magnitude = 128.0;
      break;
    case VoxelType::UInt16:
      k = 16;
      out->Narrowest = BrickStorage::UInt16;
      out->Magnitude = 65535.0;
      break;
    case VoxelType::Int16:
      k = 16;
      out->Narrowest = BrickStorage::Int16;
      out->Magnitude = 32768.0;
      break;
    default:
      return false;
  }
  out->Same = true;
  return f.Precision >= k && f.EMax >= k;
}

// The limits of classification without overflow (see PreparedScene).
struct ClassificationLimits
{
  double Overflow = 0.0;            // the classification format's threshold, capped
  double ColourNodeMagnitude = 0.0; // the largest |x| among the colour nodes
};

// The empty-space blocks: s.Transparent marks each block whose every sample
// provably classifies to opacity exactly 0, with colours bounded so that
// c * 0 = +-0 (what skipping needs). The blocks are judged on the voxels
// as loaded: rounded into the interpolation format when round is set.
template <class T>
void MarkTransparentBlocks(const T* voxels, bool round, const VoxelGrid& grid, const TransferFunctions& tf,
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
    DoubleRounder load(fint);
    long long mine = 0;
    for (size_t bz = zBegin; bz < zEnd; ++bz)
    {
      for (int by = 0; by < s.Blocks[1]; ++by)
      {
        for (int bx = 0; bx < s.Blocks[0]; ++bx)
        {
          const size_t block[3] = { static_cast<size_t>(bx), static_cast<size_t>(by), bz };
          if (BlockIsTransparent(voxels, grid.Dims, block, B, fint, round ? &load : nullptr, blockCls, runs,
                limits.Overflow, s.ColourSampleLimit))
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

// The bricks of the narrowest storage that holds the loaded voxels.
template <class T>
void BuildBricksOf(BrickStorage type, const T* voxels, const VoxelGrid& grid, int threads, const StageFormats& formats,
  bool round, PreparedScene& s)
{
  s.BrickType = type;
  switch (type)
  {
    case BrickStorage::UInt8:
      return BuildBricks<std::uint8_t>(voxels, grid.Dims, threads, formats, round, s.Bricks, s.BrickBytes);
    case BrickStorage::Int8:
      return BuildBricks<std::int8_t>(voxels, grid.Dims, threads, formats, round, s.Bricks, s.BrickBytes);
    case BrickStorage::UInt16:
      return BuildBricks<std::uint16_t>(voxels, grid.Dims, threads, formats, round, s.Bricks, s.BrickBytes);
    case BrickStorage::Int16:
      return BuildBricks<std::int16_t>(voxels, grid.Dims, threads, formats, round, s.Bricks, s.BrickBytes);
    case BrickStorage::Binary16:
      return BuildBricks<Binary16>(voxels, grid.Dims, threads, formats, round, s.Bricks, s.BrickBytes);
    case BrickStorage::BFloat16:
      return BuildBricks<BFloat16>(voxels, grid.Dims, threads, formats, round, s.Bricks, s.BrickBytes);
    case BrickStorage::Float32:
      return BuildBricks<float>(voxels, grid.Dims, threads, formats, round, s.Bricks, s.BrickBytes);
    case BrickStorage::Int32:
      return BuildBricks<std::int32_t>(voxels, grid.Dims, threads, formats, round, s.Bricks, s.BrickBytes);
    case BrickStorage::Float64:
      break;
  }
  BuildBricks<double>(voxels, grid.Dims, threads, formats, round, s.Bricks, s.BrickBytes);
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

  // The fast back-end loads the voxels as they are, or rounds them as it
  // loads them (PreparedScene::RoundOnLoad); MPFR always rounds on load.
  const bool fast = s.Chosen == Backend::Fast;
  LoadedVoxels loaded;
  if (fast && HoldsEveryValueOf(volume.Type, settings.Formats[Stage::Interpolation], &loaded))
  {
    s.VoxelMagnitude = loaded.Magnitude; // the type's bound: no pass over the voxels
  }
  else if (fast)
  {
    const bool round = s.Kernels[static_cast<int>(Stage::Interpolation)] != Kernel::NativeDouble;
    loaded = VisitVoxels(volume.Type, volume.Values,
      [&](auto* v) { return ScanLoadedVoxels(v, grid, settings.Formats, round, threads); });
    s.RoundOnLoad = !loaded.Same;
    s.VoxelMagnitude = loaded.Magnitude;
  }
  const bool rounded = !fast || s.RoundOnLoad;
  // The blocks serve composite blending only (RayIntegrator.cxx).
  if (settings.EmptySpaceSkipping && settings.Blend == BlendMode::Composite)
  {
    VisitVoxels(volume.Type, volume.Values,
      [&](auto* v) { MarkTransparentBlocks(v, rounded, grid, tf, settings, limits, cls, threads, s); });
  }
  // 9^3 / 8^3 of the voxels; 32-bit offsets.
  const double bricked = 1.5 * static_cast<double>(grid.Count) + 4096.0;
  if (fast && settings.Vectorized && SimdIntegratorCovers(s.Kernels, settings) && bricked < 0x1p31)
  {
    VisitVoxels(volume.Type, volume.Values, [&](auto* v) {
      BuildBricksOf(loaded.Narrowest, v, grid, threads, settings.Formats, s.RoundOnLoad, s);
    });
  }
  return std::string();
}

} // namespace pdvr
