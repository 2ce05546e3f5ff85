// Ray setup in binary64: one ray per pixel centre, clipped to the volume's
// index-space box. The setup is the same for every precision p, so rounding
// starts at the sample positions (the first stage the paper rounds).
#pragma once

#include <string>

namespace pdvr
{

struct CameraModel
{
  double Position[3] = { 0, 0, 1 };
  double FocalPoint[3] = { 0, 0, 0 };
  double ViewUp[3] = { 0, 1, 0 };
  double ViewAngleDegrees = 30.0; // vertical full angle, as vtkCamera
  bool Parallel = false;
  double ParallelScale = 1.0; // half the view height in world units, as vtkCamera
  // vtkCamera's window centre, in normalized device units: the offset of
  // the image centre that tiled rendering (screenshots larger than the view,
  // vtkWindowToImageFilter) sets per tile. (0, 0) leaves every bit as it is.
  double WindowCenter[2] = { 0.0, 0.0 };
  // Width / height of the view the image covers; 0: the image's own
  // width / height. A coarse interactive image whose size does not divide
  // the view's keeps the view's aspect through this.
  double Aspect = 0.0;
};

struct GridGeometry
{
  int Dimensions[3] = { 0, 0, 0 };
  // Affine map world -> index relative to the extent start:
  // idx_r = sum_c M[r][c] * x_c + M[r][3].
  double WorldToIndex[3][4] = { { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 } };
  // Sample spacing along the ray in world units (voxel size / s).
  double StepWorld = 0.5;
};

struct RaySetup
{
  double Entry[3] = { 0, 0, 0 }; // index-space position of sample 0
  double Step[3] = { 0, 0, 0 };  // index-space increment between samples
  long long Samples = 0;         // 0: the ray misses the volume
  double Direction[3] = { 0, 0, -1 }; // world-space unit direction (shading's view and headlight)
};

// The largest number of samples one ray may take (guards against a camera
// placed absurdly far away or s set absurdly high).
constexpr long long MaxSamplesPerRay = 100000000LL;

class RayGenerator
{
public:
  RayGenerator(const CameraModel& camera, const GridGeometry& grid, int width, int height);

  // Empty when usable, else the reason (degenerate camera, bad step, ...).
  const std::string& Error() const { return this->ErrorMessage; }

  // Pixel (i, j): i from the left, j from the bottom (VTK image order).
  RaySetup Ray(int i, int j) const;

  // For renderers that draw the volume's box and march from the fragments
  // it covers (VTK's GPU ray caster): the pixel's ray set up the same way
  // even where Ray() finds it misses the box, from the farthest of the
  // slab entries (t >= 0) it would need, with one sample (Samples 1); 0
  // when no such entry exists (a ray parallel to a slab it lies outside of
  // is taken as inside that slab).
  RaySetup RayGrazingTheBox(int i, int j) const;

  // The index-space box the rays are clipped to.
  void IndexBox(double lo[3], double hi[3]) const;

  // The window position (x from the left, y from the bottom, in pixels:
  // pixel (i, j)'s centre is (i + 0.5, j + 0.5)) of an index-space point,
  // through which Ray() would shoot; false for a point on or behind the
  // camera's plane (perspective), or a singular volume matrix.
  bool WindowPosition(const double index[3], double window[2]) const;

private:
  RaySetup Clipped(int i, int j, bool grazing) const;

  CameraModel Camera;
  GridGeometry Grid;
  int Width, Height;
  double Forward[3], Right[3], Up[3];
  double TanHalfAngle;
  double Lo[3], Hi[3];
  double IndexToWorld[3][4];
  bool Invertible = false;
  std::string ErrorMessage;
};

} // namespace pdvr
