// The ray integrator: emission-absorption, post-classified, trilinear,
// front-to-back, with opacity correction (Kronander et al. 2010, eqs. 2-3).
// One algorithm, written once over an arithmetic back-end: MPFR (the ground
// truth) or the exact fast kernels of FastArithmetic.h, which give the same
// bits. docs/numerics.md lists every operation in order.
#pragma once

#include "FastArithmetic.h"
#include "NumberFormat.h"
#include "RayGeometry.h"
#include "TransferFunction.h"

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace pdvr
{

// Voxel values in data units (already quantized), x fastest.
struct VolumeSamples
{
  const double* Values = nullptr;
  int Dimensions[3] = { 0, 0, 0 };
};

enum class Backend : int
{
  Automatic = 0, // fast kernels where every stage has one, else MPFR
  Mpfr = 1,      // MPFR for every operation (the reference)
  Fast = 2       // fast kernels; an error if a stage has none
};
const char* BackendName(Backend b);

struct IntegrationSettings
{
  StageFormats Formats = StageFormats::Uniform(NumberFormat());
  // Opacity-correction exponent d / d_r, given as a quotient of two doubles and
  // rounded once to the correction format: (1, s) when d_r is one voxel.
  double CorrectionNumerator = 1.0;
  double CorrectionDenominator = 1.0;
  // Stop a ray once accumulated opacity is exactly 1: every later update adds
  // RN(0 * x) = +0, so the bits cannot change.
  bool EarlyTermination = true;
  // Skip work that provably changes no bit: samples in blocks whose values
  // classify to opacity exactly 0, and the colour classification and
  // compositing of any sample whose corrected opacity is exactly 0 (each
  // would add RN(T * (c * 0)) = +-0).
  bool EmptySpaceSkipping = true;
  Backend Arithmetic = Backend::Automatic;
  // On processors with AVX2, integrate four rays per register where every
  // stage has the rounded-double or error-free-double kernel (the same bits;
  // off only to compare the two integrators).
  bool Vectorized = true;
};

// For the integrators: which conversions between stages are plain copies
// (the two stages' formats are equal), and whether x - floor(x) of a
// position inside the volume is exact in the interpolation format.
struct StageCopies
{
  explicit StageCopies(const StageFormats& f)
    : PosInt(f[Stage::Position] == f[Stage::Interpolation])
    , IntCls(f[Stage::Interpolation] == f[Stage::Classification])
    , ClsCor(f[Stage::Classification] == f[Stage::Correction])
    , CorCmp(f[Stage::Correction] == f[Stage::Compositing])
    , ClsCmp(f[Stage::Classification] == f[Stage::Compositing])
    , FracExact(f[Stage::Interpolation].EMin <= 2 - f[Stage::Interpolation].Precision)
  {
  }
  bool PosInt, IntCls, ClsCor, CorCmp, ClsCmp, FracExact;
};

// Everything shared read-only by the threads of one render: the back-end
// chosen, the voxels rounded into the interpolation format (fast back-end),
// and the empty-space blocks.
struct PreparedScene
{
  VolumeSamples Volume;
  Backend Chosen = Backend::Mpfr;
  std::array<Kernel, NumberOfStages> Kernels{};
  std::vector<double> RoundedStorage;  // empty when Volume.Values serve as is
  std::vector<float> RoundedFloat;     // the same when every value is a float
  const double* Voxels = nullptr;      // what the integrator loads...
  const float* VoxelsFloat = nullptr;  // ... unless this is set
  // The largest |value| among the voxels the fast back-end loads (infinity
  // if unknown or NaN).
  double VoxelMagnitude = std::numeric_limits<double>::infinity();
  int BlockShift = 2;                  // 2^BlockShift cells per block edge
  int Blocks[3] = { 0, 0, 0 };
  std::vector<std::uint8_t> Transparent; // per block: opacity provably 0 (and 3 bytes of padding)
  long long TransparentBlocks = 0;
  // For the vector integrator (RayIntegratorSimd.h): the voxels the fast
  // back-end loads, again in bricks of 9^3 (8^3 cells plus the layer shared
  // with the next brick, filled as the clamped lookup would), so that a cell's
  // eight corners lie in one brick at fixed offsets and nearby samples read
  // nearby memory. Empty when that integrator will not run.
  static constexpr int BrickShift = 3;
  static constexpr int BrickEdge = (1 << BrickShift) + 1;
  std::vector<float> BrickedFloat;
  std::vector<double> BrickedDouble;
  int Bricks[3] = { 0, 0, 0 };
  // Every classified colour is finite, so c * 0 = +-0 (what both skips need).
  bool ColoursBounded = false;
  double ColourSampleLimit = 0.0; // ... for samples below this magnitude
  // Below this sample magnitude no v - x_j overflows in classification.
  double ConstantSampleLimit = 0.0;
};

// Returns an empty string on success, else a message naming the problem.
// Opens its own MPFR exponent scope; uses up to `threads` threads.
std::string PrepareScene(const VolumeSamples& volume, const TransferFunctions& tf,
  const IntegrationSettings& settings, PreparedScene* scene, int threads = 1);

// One per thread: owns its temporaries. Construct it inside that thread's
// MpfrExponentScope(settings.Formats).
class RayIntegrator
{
public:
  virtual ~RayIntegrator() = default;
  // Integrates one ray; rgba receives premultiplied colour and opacity (the
  // compositing-format values converted to double, round to nearest).
  void Integrate(const RaySetup& ray, double rgba[4]) { this->IntegrateRays(&ray, 1, rgba); }
  // The same for count rays (rgba: 4 values per ray; rays that miss get 0).
  // The fast back-end advances several rays at once; each gets the bits it
  // would get alone.
  virtual void IntegrateRays(const RaySetup* rays, int count, double* rgba) = 0;

  long long SamplesTaken() const { return this->Samples; }   // composited
  long long SamplesSkipped() const { return this->Skipped; } // provably without effect
  virtual long long Fallbacks() const { return 0; }           // fast ops redone in MPFR
  // The vector integrator's lanes (RayIntegratorSimd.h), nullptr for the
  // scalar one; batches of rays (IntegrateRays calls) it handed back to the
  // scalar integrator.
  virtual const char* Lanes() const { return nullptr; }
  virtual long long BatchesRedone() const { return 0; }

protected:
  long long Samples = 0;
  long long Skipped = 0;
};

std::unique_ptr<RayIntegrator> MakeRayIntegrator(
  const PreparedScene& scene, const TransferFunctions& tf, const IntegrationSettings& settings);

// For the integrators: the index of the next of count rays from next on that
// meets the volume, or -1; rays that miss on the way are left black in rgba.
inline int NextRayToIntegrate(const RaySetup* rays, int count, int& next, double* rgba)
{
  while (next < count)
  {
    const int i = next++;
    if (rays[i].Samples > 0)
    {
      return i;
    }
    for (int c = 0; c < 4; ++c)
    {
      rgba[4 * i + c] = 0.0;
    }
  }
  return -1;
}

} // namespace pdvr
