// Internal to the fixed-point emulation (FixedPointRayCaster*.cxx): the
// mapper's image layout, row bounds and per-ray setup, in the mapper's own
// mix of float and double arithmetic.
#pragma once

#include "FixedPointRayCaster.h"

#include <cstdint>
#include <vector>

namespace pdvr
{
namespace pipeline
{
namespace fixedpoint
{

// x rounded to float, a rounding no optimizer may drop (a volatile store).
float ToFloat(double x);

struct RayGeometry
{
  float ViewToVoxels[16];  // the mapper's ViewToVoxelsArray
  float VoxelsToView[16];  // ComputeRowBounds' voxelsToViewMatrix
  double Bounds[6];        // CroppingBounds: 0 .. dim-1
  double Spacing[3];       // SavedSpacing
  float SampleDistance;    // the mapper's float member
  int ViewportSize[2];
  int Origin[2];
  int InUseSize[2];
  int MemorySize[2];
  std::vector<int> RowBounds; // 2 per in-use row: first, last pixel (first > last: none)
};

// Fills the geometry from the job (ComputeRowBounds with a fresh image).
// Returns false when the volume projects outside the view.
bool SetupGeometry(const FixedPointJob& job, RayGeometry* g);

// A ray in binary64 (FixedPointStages::ExactArithmetic): the first
// sample's position and the clipped end (voxels, double, as the mapper has
// them before rounding to float and 15 bits), the float step vector, and
// Valid false when the mapper clears the pixel before counting samples.
struct ExactRay
{
  bool Valid = false;
  double Start[3] = { 0, 0, 0 };
  double End[3] = { 0, 0, 0 };
  float Step[3] = { 0, 0, 0 };
};

// ComputeRayInfo for in-use pixel (x, y): start position, direction and
// number of samples (0: the pixel is cleared); exact, if given, gets the
// same ray before its fixed-point rounding.
void ComputeRayInfo(const RayGeometry& g, int x, int y, uint32_t pos[3], uint32_t dir[3],
  uint32_t* numSteps, ExactRay* exact = nullptr);

} // namespace fixedpoint

// Per 4x4x4 block of cells (voxels 4b .. 4b+4 on each axis): may a sample
// in it have a non-zero opacity, and the range of its voxels' table indices
// (vtkVolumeRayCastSpaceLeapingImageFilter's min-max volume; the MIP helper
// skips blocks that cannot beat the extreme so far). Min and Max are filled
// for the mapper's own loop only.
struct FixedPointSpaceLeap
{
  int Blocks[3];
  std::vector<unsigned char> Flag;
  std::vector<uint16_t> Min, Max;
};

struct FixedPointRayScene
{
  const FixedPointJob* Job;
  FixedPointTables Tables;
  std::vector<uint32_t> Index; // each voxel's table index
  FixedPointSpaceLeap Leap;
  fixedpoint::RayGeometry Geometry;
  double Factor = 1.0; // the opacity correction's exponent, sample / unit distance
  // Shaded jobs only: each voxel's encoded normal and the shading tables.
  std::vector<uint16_t> Normals;
  FixedPointShadingTables Shading;
};

// FixedPointRayCasterStages.cxx: the ray loop with Job->Stages' exact
// stages. The checks of the stages' inputs ("" or the problem), the space
// leaping flags of a staged loop (conservative: a block is skipped only if
// no sample in it can have a non-zero opacity), and one staged ray: out
// gets the 15-bit pixel, value (ExactArithmetic only) the binary64 one.
std::string CheckFixedPointStages(const FixedPointJob& job);
void BuildStagedSpaceLeap(FixedPointRayScene* s);
void CastStagedRay(const FixedPointRayScene& s, int x, int y, uint16_t out[4], double value[4]);
} // namespace pipeline
} // namespace pdvr
