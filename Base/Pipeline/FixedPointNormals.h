// The fixed-point mapper's normals (VTK 9.2): one encoded direction per
// voxel, as vtkFixedPointVolumeRayCastMapper::ComputeGradients estimates
// them and vtkSphericalDirectionEncoder encodes them (the mapper's
// DirectionEncoder), and the table that decodes them again
// (vtkSphericalDirectionEncoder::InitializeDecodedGradientTable, which the
// shading tables are built over). VTK-free; every variable keeps the type
// VTK gives it (float or double), built with -ffp-contract=off.
#pragma once

#include <cstdint>
#include <vector>

namespace pdvr
{
namespace pipeline
{

// vtkSphericalDirectionEncoder: a unit vector as two bytes, theta (the
// angle about z, 256 steps over 0..359 degrees) in the low byte and phi
// (the elevation, 255 steps over -90..90) in the high byte; 255 * 256 is
// the zero normal.
namespace sphericaldirection
{
constexpr int Count = 65536;
constexpr uint16_t ZeroNormal = 255 * 256;
// GetEncodedDirection.
uint16_t Encode(const float n[3]);
// The decoded unit vector of each code (3 floats each; the zero vector for
// the high byte 255), built once as VTK builds it: (1, 0, 0) rotated about
// y by -phi, then about z by theta, through vtkTransform's quaternion
// matrices and its float point transform.
const std::vector<float>& DecodedTable();
} // namespace sphericaldirection

// Which of ComputeGradients' two estimators the mapper runs (it chooses by
// the scalar type).
enum class FixedPointGradientEstimator : int
{
  // One-component VTK_UNSIGNED_CHAR, VTK_CHAR, VTK_UNSIGNED_SHORT or
  // VTK_SHORT (vtkFixedPointVolumeRayCastMapperComputeCS1CGradients):
  // integer central differences, one-sided (and not doubled) at the
  // volume's faces and, along z, at the last slice of each thread's slab
  // of slices (its z_limit), divided by the aspect (spacing * 2 / mean
  // spacing).
  IntegerSlabs = 0,
  // Every other type, VTK_SIGNED_CHAR included
  // (vtkFixedPointVolumeRayCastMapperComputeGradients): float central
  // differences of the values cast to float, doubled one-sided ones at
  // the faces, retried at distances 2 and 3 while the magnitude is at most
  // 0.00001 of the data range.
  Generic = 1
};

struct FixedPointGradientJob
{
  const std::vector<double>* Voxels = nullptr; // x fastest
  int Dimensions[3] = { 0, 0, 0 };
  double Spacing[3] = { 1.0, 1.0, 1.0 };
  double Range[2] = { 0.0, 0.0 }; // GetRange(0): the tolerance of the Generic estimator
  FixedPointGradientEstimator Estimator = FixedPointGradientEstimator::IntegerSlabs;
  // The mapper's thread count (vtkMultiThreader's): IntegerSlabs splits
  // the slices into this many slabs, z in [(int)(t / T * nz),
  // (int)((t + 1) / T * nz)) in float.
  int Threads = 1;
};

// Each voxel's encoded normal (the gradient estimate normalized, or the
// zero normal). (The gradient magnitudes, which only a gradient opacity
// reads, are not computed.)
void EncodeFixedPointNormals(const FixedPointGradientJob& job, std::vector<uint16_t>* normals);

namespace fixedpoint
{
// The normal the estimator gives voxel (x, y, z) before it is encoded: the
// normalized estimate, or (0, 0, 0).
void NormalAt(const FixedPointGradientJob& job, int x, int y, int z, float n[3]);
} // namespace fixedpoint

} // namespace pipeline
} // namespace pdvr
