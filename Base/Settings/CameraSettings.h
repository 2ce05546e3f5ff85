// CameraSettings: how the commands that make their own view of a volume
// (the command line, the landscape filter, the reference comparison) place
// the camera, declared once, and the one placement they all use. A render
// window's camera is the view's and needs none of this.
#pragma once

#include <array>
#include <string>

namespace pdvr
{

struct CameraSettings
{
  // Look at the bounding box's centre from this direction (world units,
  // not normalized, not zero), from the distance at which the bounding
  // sphere fills the view angle.
  std::array<double, 3> CameraDirection = { 1.0, 1.0, 2.0 };
  // The vertical full view angle in degrees, 0 < angle < 180.
  double ViewAngle = 30.0;
  bool ParallelProjection = false;
  // Half the view height in world units for parallel projection; 0: the
  // bounding sphere's radius.
  double ParallelScale = 0.0;
  // Take CameraPosition, CameraFocalPoint and CameraViewUp as given (a
  // view's camera, to the last bit) instead of CameraDirection.
  bool UseExplicitCamera = false;
  std::array<double, 3> CameraPosition = { 0.0, 0.0, 1.0 };
  std::array<double, 3> CameraFocalPoint = { 0.0, 0.0, 0.0 };
  std::array<double, 3> CameraViewUp = { 0.0, 1.0, 0.0 };

  bool operator==(const CameraSettings& o) const;
};

// A placed camera, before VTK orthogonalizes a direction camera's view-up
// (vtkCamera::OrthogonalizeViewUp; the VTK holder does that).
struct PlacedCamera
{
  double Position[3];
  double FocalPoint[3];
  double ViewUp[3];
  double ViewAngle;
  bool Parallel;
  double ParallelScale;
  // True for a direction camera, whose view-up is only a hint.
  bool OrthogonalizeViewUp;
};

// The one placement (docs/numerics.md, section 8), binary64 in this order:
// centre c_k = (b_lo + b_hi) / 2; radius r = 0.5 * sqrt((dx dx + dy dy) +
// dz dz), 1 when that is not > 0; n = sqrt((d0 d0 + d1 d1) + d2 d2);
// dist = r / sin((angle * (pi / 180)) / 2) with pi / 180 the binary64
// constant 0x1.1df46a2529d39p-6 (what CPython's math.radians multiplies by)
// and glibc's sin; position c_k + (dist * d_k) / n; view-up (0, 0, 1) when
// |d_1| > 0.99 n, else (0, 1, 0); parallel scale ParallelScale, or r.
// An explicit camera is taken as given (its parallel scale too, r when 0).
// Empty on success, else what is wrong (angle, direction, a position at
// the focal point, a zero or non-finite number).
std::string PlaceCamera(const CameraSettings& settings, const double bounds[6], PlacedCamera* camera);

// Every camera setting as "|Name=text" (exact reals), for cache keys.
std::string KeyText(const CameraSettings& settings);

} // namespace pdvr
