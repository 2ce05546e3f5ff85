#include "CameraSettings.h"

#include "NumberText.h"

#include <cmath>

namespace pdvr
{

bool CameraSettings::operator==(const CameraSettings& o) const
{
  return CameraDirection == o.CameraDirection && ViewAngle == o.ViewAngle &&
    ParallelProjection == o.ParallelProjection && ParallelScale == o.ParallelScale &&
    UseExplicitCamera == o.UseExplicitCamera && CameraPosition == o.CameraPosition &&
    CameraFocalPoint == o.CameraFocalPoint && CameraViewUp == o.CameraViewUp;
}

namespace
{
bool Finite3(const std::array<double, 3>& v)
{
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}
} // namespace

std::string PlaceCamera(const CameraSettings& s, const double b[6], PlacedCamera* out)
{
  if (!(s.ViewAngle > 0.0 && s.ViewAngle < 180.0))
  {
    return "view angle " + FormatDouble(s.ViewAngle) + " must be between 0 and 180 degrees";
  }
  if (!(s.ParallelScale >= 0.0) || !std::isfinite(s.ParallelScale))
  {
    return "parallel scale " + FormatDouble(s.ParallelScale) + " must be 0 (the bounding radius) or positive";
  }
  const double dx = b[1] - b[0], dy = b[3] - b[2], dz = b[5] - b[4];
  double radius = 0.5 * std::sqrt((dx * dx + dy * dy) + dz * dz);
  if (!(radius > 0.0) || !std::isfinite(radius))
  {
    radius = 1.0;
  }
  PlacedCamera& c = *out;
  c.ViewAngle = s.ViewAngle;
  c.Parallel = s.ParallelProjection;
  c.ParallelScale = s.ParallelScale > 0.0 ? s.ParallelScale : radius;
  if (s.UseExplicitCamera)
  {
    if (!Finite3(s.CameraPosition) || !Finite3(s.CameraFocalPoint) || !Finite3(s.CameraViewUp))
    {
      return "the camera's position, focal point and view-up must be finite";
    }
    if (s.CameraPosition == s.CameraFocalPoint)
    {
      return "the camera's position is its focal point: no view direction";
    }
    for (int k = 0; k < 3; ++k)
    {
      c.Position[k] = s.CameraPosition[k];
      c.FocalPoint[k] = s.CameraFocalPoint[k];
      c.ViewUp[k] = s.CameraViewUp[k];
    }
    c.OrthogonalizeViewUp = false; // a view's camera, to the last bit
    return std::string();
  }
  const std::array<double, 3>& d = s.CameraDirection;
  const double n = std::sqrt((d[0] * d[0] + d[1] * d[1]) + d[2] * d[2]);
  if (!(n > 0.0) || !std::isfinite(n))
  {
    return "camera direction must be finite and not zero";
  }
  // pi / 180 as one binary64 constant (CPython's math.radians), then the
  // half angle.
  constexpr double DegreesToRadians = 3.14159265358979323846 / 180.0;
  const double dist = radius / std::sin((s.ViewAngle * DegreesToRadians) / 2.0);
  const double centre[3] = { (b[0] + b[1]) / 2.0, (b[2] + b[3]) / 2.0, (b[4] + b[5]) / 2.0 };
  for (int k = 0; k < 3; ++k)
  {
    c.FocalPoint[k] = centre[k];
    c.Position[k] = centre[k] + (dist * d[k]) / n;
  }
  const bool alongY = std::fabs(d[1]) > 0.99 * n;
  c.ViewUp[0] = 0.0;
  c.ViewUp[1] = alongY ? 0.0 : 1.0;
  c.ViewUp[2] = alongY ? 1.0 : 0.0;
  c.OrthogonalizeViewUp = true;
  return std::string();
}

std::string KeyText(const CameraSettings& s)
{
  auto three = [](const std::array<double, 3>& v) {
    return FormatDouble(v[0]) + "," + FormatDouble(v[1]) + "," + FormatDouble(v[2]);
  };
  return "|CameraDirection=" + three(s.CameraDirection) + "|ViewAngle=" + FormatDouble(s.ViewAngle) +
    "|ParallelProjection=" + (s.ParallelProjection ? "1" : "0") + "|ParallelScale=" +
    FormatDouble(s.ParallelScale) + "|UseExplicitCamera=" + (s.UseExplicitCamera ? "1" : "0") +
    "|CameraPosition=" + three(s.CameraPosition) + "|CameraFocalPoint=" + three(s.CameraFocalPoint) +
    "|CameraViewUp=" + three(s.CameraViewUp);
}

} // namespace pdvr
