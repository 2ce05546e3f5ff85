// Scene preparation: what the threads of one render share read-only, built
// once before any ray: the back-end chosen, the voxels rounded into the
// interpolation format, the empty-space blocks (blocks whose every sample
// provably classifies to opacity 0) and the vector integrator's bricks.
// Everything here changes work, never bits (docs/numerics.md).
#pragma once

#include <algorithm>

#include "FastArithmetic.h"
#include "NumberFormat.h"
#include "SampleRegion.h"
#include "TransferFunction.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace pdvr
{

// The types voxels are read in, as a VTK array holds them (a caller
// converts any other type, e.g. 64-bit integers, to binary64 first:
// docs/numerics.md section 1).
enum class VoxelType : int
{
  UInt8,
  Int8,
  UInt16,
  Int16,
  UInt32,
  Int32,
  Float32,
  Float64
};

// Voxel values in data units (already quantized), x fastest: a view of the
// caller's array in its own type, never a copy (a render holds the volume
// once: issue 29). The caller keeps the array alive and unchanged while
// renders read it.
struct VolumeSamples
{
  const void* Values = nullptr;
  VoxelType Type = VoxelType::Float64;
  int Dimensions[3] = { 0, 0, 0 };

  void View(const std::uint8_t* v) { this->Set(v, VoxelType::UInt8); }
  void View(const std::int8_t* v) { this->Set(v, VoxelType::Int8); }
  void View(const std::uint16_t* v) { this->Set(v, VoxelType::UInt16); }
  void View(const std::int16_t* v) { this->Set(v, VoxelType::Int16); }
  void View(const std::uint32_t* v) { this->Set(v, VoxelType::UInt32); }
  void View(const std::int32_t* v) { this->Set(v, VoxelType::Int32); }
  void View(const float* v) { this->Set(v, VoxelType::Float32); }
  void View(const double* v) { this->Set(v, VoxelType::Float64); }

private:
  void Set(const void* v, VoxelType t)
  {
    this->Values = v;
    this->Type = t;
  }
};

// f(p) with p the voxels as a pointer to their own type.
template <class F>
decltype(auto) VisitVoxels(VoxelType type, const void* values, F&& f)
{
  switch (type)
  {
    case VoxelType::UInt8:
      return f(static_cast<const std::uint8_t*>(values));
    case VoxelType::Int8:
      return f(static_cast<const std::int8_t*>(values));
    case VoxelType::UInt16:
      return f(static_cast<const std::uint16_t*>(values));
    case VoxelType::Int16:
      return f(static_cast<const std::int16_t*>(values));
    case VoxelType::UInt32:
      return f(static_cast<const std::uint32_t*>(values));
    case VoxelType::Int32:
      return f(static_cast<const std::int32_t*>(values));
    case VoxelType::Float32:
      return f(static_cast<const float*>(values));
    case VoxelType::Float64:
      break;
  }
  return f(static_cast<const double*>(values));
}

enum class Backend : int
{
  Automatic = 0, // fast kernels where every stage has one, else MPFR
  Mpfr = 1,      // MPFR for every operation (the reference)
  Fast = 2       // fast kernels; an error if a stage has none
};
const char* BackendName(Backend b);

// How a sample takes its value from the voxels (vtkVolumeProperty's
// InterpolationType).
enum class SampleInterpolation : int
{
  Linear = 0, // trilinear, in the interpolation format
  Nearest = 1 // the voxel a GPU's nearest texture filter picks (docs/numerics.md 2)
};
const char* SampleInterpolationName(SampleInterpolation i);

// How the samples of a ray make its pixel (vtkVolumeMapper's blend modes,
// with VTK's numbering; docs/numerics.md section 3a).
enum class BlendMode : int
{
  Composite = 0,        // emission-absorption, front to back
  MaximumIntensity = 1, // the classified largest sample
  MinimumIntensity = 2, // the classified smallest sample
  AverageIntensity = 3, // grey: the mean of opacity x normalized value
  Additive = 4,         // grey: the sum of corrected opacity x normalized value
  Isosurface = 5        // composited surfaces where the samples cross iso-values
};
const char* BlendModeName(BlendMode b);

// A directional light of the scene in world coordinates: the unit
// direction the light travels (from its position to its focal point) and
// its colours, each times the light's intensity.
struct SceneLight
{
  double Direction[3] = { 0.0, 0.0, -1.0 };
  double Ambient[3] = { 0.0, 0.0, 0.0 };
  double Diffuse[3] = { 1.0, 1.0, 1.0 };
  double Specular[3] = { 1.0, 1.0, 1.0 };
};

// Lighting with gradients: vtkVolumeProperty's Shade with its material and
// the scene's lights, as VTK's GPU ray caster lights a volume
// (docs/numerics.md 3.11). Composite and Isosurface blending only, as there.
struct LightingSettings
{
  bool Shade = false;
  // The material (vtkVolumeProperty's defaults).
  double Ambient = 0.1;
  double Diffuse = 0.7;
  double Specular = 0.2;
  double SpecularPower = 10.0;
  bool TwoSided = true; // vtkRenderer's TwoSidedLighting: |n.l| for back faces
  // VTK's model for a lone headlight of intensity 1 (its "default
  // lighting"): the light travels along each ray, and the ambient term is
  // Ambient x the sample's colour; Lights[0] gives the light's colours.
  // Otherwise every light of Lights, and the ambient term is Ambient x the
  // sum of the lights' ambient colours.
  bool Headlight = false;
  std::vector<SceneLight> Lights;
  // From the differences of the samples one voxel either side along each
  // index axis to the world-space gradient: the transpose of the 3x3 part
  // of GridGeometry::WorldToIndex (the chain rule).
  double GradientToWorld[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };

  // The lights that light: all of Lights, or the headlight model's one.
  size_t LitLights() const { return this->Headlight ? std::min<size_t>(this->Lights.size(), 1) : this->Lights.size(); }
  // The ambient sum A of those lights' ambient colours, in binary64 in
  // their order (the integrators round it once to the shading format).
  void AmbientSum(double sum[3]) const
  {
    sum[0] = sum[1] = sum[2] = 0.0;
    for (size_t j = 0; j < this->LitLights(); ++j)
    {
      for (int c = 0; c < 3; ++c)
      {
        sum[c] += this->Lights[j].Ambient[c];
      }
    }
  }
};

struct IntegrationSettings
{
  StageFormats Formats = StageFormats::Uniform(NumberFormat());
  SampleInterpolation Interpolation = SampleInterpolation::Linear;
  BlendMode Blend = BlendMode::Composite;
  // Isosurface: the iso-values (binary64), ascending, at least one.
  std::vector<double> IsoValues;
  // Average and Additive: the range over which a sample value v is
  // normalized, (v - lo) / (hi - lo), as VTK's GPU mapper normalizes its
  // texture (the scalars' finite range).
  double NormalizationRange[2] = { 0.0, 1.0 };
  // Average: only samples whose value lies in [lo, hi] count
  // (vtkVolumeMapper::AverageIPScalarRange).
  double AverageRange[2] = { -std::numeric_limits<double>::max(), std::numeric_limits<double>::max() };
  LightingSettings Lighting;
  // Clipping planes and cropping: the samples that count (SampleRegion.h).
  SampleRegion Region;
  // Opacity-correction exponent d / d_r, given as a quotient of two doubles and
  // rounded once to the correction format: (1, s) when d_r is one voxel.
  double CorrectionNumerator = 1.0;
  double CorrectionDenominator = 1.0;
  // Stop a ray once accumulated opacity is exactly 1: every later update adds
  // RN(0 * x) = +0, so the bits cannot change (Composite and Isosurface).
  bool EarlyTermination = true;
  // Skip work that provably changes no bit: samples in blocks whose values
  // classify to opacity exactly 0, and the colour classification and
  // compositing of any sample whose corrected opacity is exactly 0 (each
  // would add RN(T * (c * 0)) = +-0). Composite blending only.
  bool EmptySpaceSkipping = true;
  Backend Arithmetic = Backend::Automatic;
  // On processors with AVX2, integrate four rays per register where every
  // stage has the rounded-double or error-free-double kernel (the same bits;
  // off only to compare the two integrators).
  bool Vectorized = true;
};

// What the vector integrator's bricks store (PreparedScene::BrickType):
// voxel types, IEEE binary16 bit patterns (Binary16), which hold every
// number of the fp16 format (so that fp16's rounded 16-bit data, whose
// largest values round to 65504 or infinity, stays 2 bytes a voxel), and
// the upper halves of binary32 (BFloat16), which hold every float of at
// most 8 significant bits (16-bit data rounded at p <= 8, where 65535
// rounds to 65536).
enum class BrickStorage : int
{
  UInt8,
  Int8,
  UInt16,
  Int16,
  Binary16,
  BFloat16,
  Float32,
  Int32,
  Float64
};
struct Binary16
{
  std::uint16_t Bits;
};
struct BFloat16
{
  std::uint16_t Bits;
};

// Everything shared read-only by the threads of one render: the back-end
// chosen, the empty-space blocks and the vector integrator's bricks.
struct PreparedScene
{
  VolumeSamples Volume;
  Backend Chosen = Backend::Mpfr;
  std::array<Kernel, NumberOfStages> Kernels{};
  // The fast back-end's integrators load Volume's values as they are when
  // the interpolation format holds every voxel exactly (8- and 16-bit
  // integers at p >= 16, floats at p >= 24, ...), else they round each
  // value into that format as they load it (the same RN the MPFR back-end
  // applies on load): no rounded copy of the volume is kept.
  bool RoundOnLoad = false;
  // The largest |value| among the voxels as the fast back-end loads them
  // (infinity if unknown or NaN).
  double VoxelMagnitude = std::numeric_limits<double>::infinity();
  int BlockShift = 2;                  // 2^BlockShift cells per block edge
  int Blocks[3] = { 0, 0, 0 };
  std::vector<std::uint8_t> Transparent; // per block: opacity provably 0 (and 3 bytes of padding)
  long long TransparentBlocks = 0;
  // For the vector integrator (RayIntegratorSimd.h): the voxels as the fast
  // back-end loads them (rounded into the interpolation format), in bricks
  // of 9^3 (8^3 cells plus the layer shared with the next brick, filled as
  // the clamped lookup would), so that a cell's eight corners lie in one
  // brick at fixed offsets and nearby samples read nearby memory. Held in
  // the narrowest storage that holds every such value exactly
  // (BrickType), plus padding so that a 32-bit gather at the last element
  // stays inside. Empty when that integrator will not run.
  static constexpr int BrickShift = 3;
  static constexpr int BrickEdge = (1 << BrickShift) + 1;
  std::vector<std::uint8_t> BrickBytes;
  BrickStorage BrickType = BrickStorage::Float64;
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

} // namespace pdvr
