#include "RayGeometry.h"
#include "NumberText.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace pdvr
{
namespace
{
void Cross(const double a[3], const double b[3], double r[3])
{
  r[0] = a[1] * b[2] - a[2] * b[1];
  r[1] = a[2] * b[0] - a[0] * b[2];
  r[2] = a[0] * b[1] - a[1] * b[0];
}

double Normalize(double v[3])
{
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (n > 0.0)
  {
    v[0] = v[0] / n;
    v[1] = v[1] / n;
    v[2] = v[2] / n;
  }
  return n;
}

bool AllFinite(const double* v, int n)
{
  for (int i = 0; i < n; ++i)
  {
    if (!std::isfinite(v[i]))
    {
      return false;
    }
  }
  return true;
}
} // namespace

RayGenerator::RayGenerator(
  const CameraModel& camera, const GridGeometry& grid, int width, int height)
  : Camera(camera)
  , Grid(grid)
  , Width(width)
  , Height(height)
{
  TextStream msg;
  if (width < 1 || height < 1)
  {
    msg << "image size " << width << "x" << height << " must be at least 1x1";
  }
  else if (!(grid.StepWorld > 0.0) || !std::isfinite(grid.StepWorld))
  {
    msg << "sample step " << grid.StepWorld << " must be a positive finite distance";
  }
  else if (!AllFinite(camera.Position, 3) || !AllFinite(camera.FocalPoint, 3) ||
    !AllFinite(camera.ViewUp, 3) || !AllFinite(&grid.WorldToIndex[0][0], 12) ||
    !AllFinite(camera.WindowCenter, 2) || !std::isfinite(camera.Aspect) || camera.Aspect < 0.0)
  {
    msg << "camera or volume geometry is not finite";
  }
  for (int k = 0; k < 3 && msg.str().empty(); ++k)
  {
    if (grid.Dimensions[k] < 1)
    {
      msg << "volume dimensions " << grid.Dimensions[0] << "x" << grid.Dimensions[1] << "x"
          << grid.Dimensions[2] << " must be at least 1 along every axis";
    }
  }
  if (msg.str().empty())
  {
    for (int k = 0; k < 3; ++k)
    {
      this->Forward[k] = camera.FocalPoint[k] - camera.Position[k];
      this->Up[k] = camera.ViewUp[k];
    }
    if (Normalize(this->Forward) == 0.0)
    {
      msg << "camera position equals its focal point";
    }
    else
    {
      Cross(this->Forward, this->Up, this->Right);
      if (Normalize(this->Right) == 0.0)
      {
        msg << "camera view-up is parallel to the view direction";
      }
      else
      {
        Cross(this->Right, this->Forward, this->Up);
      }
    }
  }
  if (msg.str().empty())
  {
    if (camera.Parallel)
    {
      if (!(camera.ParallelScale > 0.0))
      {
        msg << "parallel scale " << camera.ParallelScale << " must be positive";
      }
      this->TanHalfAngle = 0.0;
    }
    else
    {
      if (!(camera.ViewAngleDegrees > 0.0 && camera.ViewAngleDegrees < 180.0))
      {
        msg << "view angle " << camera.ViewAngleDegrees << " must be in (0, 180) degrees";
      }
      this->TanHalfAngle = std::tan(camera.ViewAngleDegrees * (3.14159265358979323846 / 360.0));
    }
  }
  // Index-space box: the points [0, n-1]; an axis with one point gets a slab of
  // one voxel, [-0.5, 0.5], so that flat volumes are visible from the side.
  for (int k = 0; k < 3; ++k)
  {
    const int n = std::max(grid.Dimensions[k], 1);
    this->Lo[k] = n == 1 ? -0.5 : 0.0;
    this->Hi[k] = n == 1 ? 0.5 : static_cast<double>(n - 1);
  }
  // Index -> world, the inverse of the affine WorldToIndex (for
  // WindowPosition only; rays never use it).
  const auto& m = grid.WorldToIndex;
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
    m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  this->Invertible = det != 0.0 && std::isfinite(det);
  for (int r = 0; r < 3 && this->Invertible; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      // The cofactor of (c, r) over the determinant.
      const int r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
      this->IndexToWorld[r][c] = (m[r1][c1] * m[r2][c2] - m[r1][c2] * m[r2][c1]) / det;
    }
  }
  for (int r = 0; r < 3 && this->Invertible; ++r)
  {
    this->IndexToWorld[r][3] =
      -(this->IndexToWorld[r][0] * m[0][3] + this->IndexToWorld[r][1] * m[1][3] + this->IndexToWorld[r][2] * m[2][3]);
  }
  this->ErrorMessage = msg.str();
}

void RayGenerator::IndexBox(double lo[3], double hi[3]) const
{
  std::copy(this->Lo, this->Lo + 3, lo);
  std::copy(this->Hi, this->Hi + 3, hi);
}

bool RayGenerator::WindowPosition(const double index[3], double window[2]) const
{
  if (!this->ErrorMessage.empty() || !this->Invertible)
  {
    return false;
  }
  double v[3];
  for (int r = 0; r < 3; ++r)
  {
    const double* a = this->IndexToWorld[r];
    v[r] = a[0] * index[0] + a[1] * index[1] + a[2] * index[2] + a[3] - this->Camera.Position[r];
  }
  const double x = v[0] * this->Right[0] + v[1] * this->Right[1] + v[2] * this->Right[2];
  const double y = v[0] * this->Up[0] + v[1] * this->Up[1] + v[2] * this->Up[2];
  const double z = v[0] * this->Forward[0] + v[1] * this->Forward[1] + v[2] * this->Forward[2];
  const double aspect =
    this->Camera.Aspect > 0.0 ? this->Camera.Aspect : static_cast<double>(this->Width) / this->Height;
  // Ray(): ndc = (2 i + 1) / W - 1 + WindowCenter, direction Forward + ndc
  // (aspect) tan Right + ..., or (parallel) an origin shifted by ndc
  // (aspect) scale; solved for the pixel coordinate i + 0.5.
  double ndc[2];
  if (this->Camera.Parallel)
  {
    ndc[0] = x / (aspect * this->Camera.ParallelScale);
    ndc[1] = y / this->Camera.ParallelScale;
  }
  else
  {
    if (!(z > 0.0))
    {
      return false;
    }
    ndc[0] = x / (z * aspect * this->TanHalfAngle);
    ndc[1] = y / (z * this->TanHalfAngle);
  }
  window[0] = (ndc[0] - this->Camera.WindowCenter[0] + 1.0) * 0.5 * this->Width;
  window[1] = (ndc[1] - this->Camera.WindowCenter[1] + 1.0) * 0.5 * this->Height;
  return std::isfinite(window[0]) && std::isfinite(window[1]);
}

RaySetup RayGenerator::Ray(int i, int j) const
{
  return this->Clipped(i, j, false);
}

RaySetup RayGenerator::RayGrazingTheBox(int i, int j) const
{
  return this->Clipped(i, j, true);
}

RaySetup RayGenerator::Clipped(int i, int j, bool grazing) const
{
  RaySetup ray;
  if (!this->ErrorMessage.empty())
  {
    return ray;
  }
  // Pixel centre in normalized device coordinates, [-1, 1], shifted by the
  // window centre as vtkCamera's frustum is (adding +0 changes no bit).
  const double ndcX = ((2.0 * i + 1.0) / this->Width - 1.0) + this->Camera.WindowCenter[0];
  const double ndcY = ((2.0 * j + 1.0) / this->Height - 1.0) + this->Camera.WindowCenter[1];
  const double aspect =
    this->Camera.Aspect > 0.0 ? this->Camera.Aspect : static_cast<double>(this->Width) / this->Height;

  double origin[3], dir[3];
  if (this->Camera.Parallel)
  {
    const double sx = ndcX * aspect * this->Camera.ParallelScale;
    const double sy = ndcY * this->Camera.ParallelScale;
    for (int k = 0; k < 3; ++k)
    {
      origin[k] = this->Camera.Position[k] + sx * this->Right[k] + sy * this->Up[k];
      dir[k] = this->Forward[k];
    }
  }
  else
  {
    const double sx = ndcX * aspect * this->TanHalfAngle;
    const double sy = ndcY * this->TanHalfAngle;
    for (int k = 0; k < 3; ++k)
    {
      origin[k] = this->Camera.Position[k];
      dir[k] = this->Forward[k] + sx * this->Right[k] + sy * this->Up[k];
    }
    Normalize(dir);
  }

  // World -> index space; t stays in world units along the unit direction.
  double o[3], d[3];
  const auto& m = this->Grid.WorldToIndex;
  for (int r = 0; r < 3; ++r)
  {
    o[r] = m[r][0] * origin[0] + m[r][1] * origin[1] + m[r][2] * origin[2] + m[r][3];
    d[r] = m[r][0] * dir[0] + m[r][1] * dir[1] + m[r][2] * dir[2];
  }

  // Slab clipping; samples start at or in front of the camera (t >= 0).
  double tNear = 0.0;
  double tFar = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
  {
    if (d[k] == 0.0)
    {
      if ((o[k] < this->Lo[k] || o[k] > this->Hi[k]) && !grazing)
      {
        return ray;
      }
      continue;
    }
    const double t1 = (this->Lo[k] - o[k]) / d[k];
    const double t2 = (this->Hi[k] - o[k]) / d[k];
    tNear = std::max(tNear, std::min(t1, t2));
    tFar = std::min(tFar, std::max(t1, t2));
  }
  const double h = this->Grid.StepWorld;
  if (grazing)
  {
    ray.Samples = std::isfinite(tNear) ? 1 : 0;
  }
  else if (!(tFar >= tNear))
  {
    return ray;
  }
  else
  {
    const double count = std::floor((tFar - tNear) / h) + 1.0;
    ray.Samples = count > static_cast<double>(MaxSamplesPerRay) ? -1 : static_cast<long long>(count);
  }
  for (int k = 0; k < 3; ++k)
  {
    ray.Entry[k] = o[k] + tNear * d[k];
    ray.Step[k] = h * d[k];
    ray.Direction[k] = dir[k];
  }
  return ray;
}

} // namespace pdvr
