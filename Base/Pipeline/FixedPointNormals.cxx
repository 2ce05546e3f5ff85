// vtkSphericalDirectionEncoder and vtkFixedPointVolumeRayCastMapper's
// gradient estimators (FixedPointNormals.h), in VTK's types and order of
// operations: glibc's double atan2, asin, sin and cos as VTK calls them,
// float where VTK stores a float.
#include "FixedPointNormals.h"
#include "FixedPointRayCasterInternals.h"

#include <algorithm>
#include <cmath>

namespace pdvr
{
namespace pipeline
{
namespace
{

// Every double -> float rounding the mapper does, kept (ToFloat's volatile
// store: no optimizer may keep it wider).
using fixedpoint::ToFloat;

// vtkMath::DegreesFromRadians(double), RadiansFromDegrees(double).
double Degrees(double radians)
{
  return radians * 57.29577951308232;
}
double Radians(double degrees)
{
  return degrees * 0.017453292519943295;
}

// vtkMatrix4x4::MatrixFromRotation: the rotation by angle degrees about
// (x, y, z) through a normalized quaternion, row-major.
void MatrixFromRotation(double angle, double x, double y, double z, double m[16])
{
  for (int k = 0; k < 16; ++k)
  {
    m[k] = k % 5 == 0 ? 1.0 : 0.0;
  }
  if (angle == 0.0 || (x == 0.0 && y == 0.0 && z == 0.0))
  {
    return;
  }
  angle = Radians(angle);
  const double w = std::cos(0.5 * angle);
  const double f = std::sin(0.5 * angle) / std::sqrt(x * x + y * y + z * z);
  x *= f;
  y *= f;
  z *= f;
  const double ww = w * w, wx = w * x, wy = w * y, wz = w * z;
  const double xx = x * x, yy = y * y, zz = z * z;
  const double xy = x * y, xz = x * z, yz = y * z;
  const double s = ww - xx - yy - zz;
  m[0] = xx * 2 + s;
  m[4] = (xy + wz) * 2;
  m[8] = (xz - wy) * 2;
  m[1] = (xy - wz) * 2;
  m[5] = yy * 2 + s;
  m[9] = (yz + wx) * 2;
  m[2] = (xz + wy) * 2;
  m[6] = (yz - wx) * 2;
  m[10] = zz * 2 + s;
}

// vtkLinearTransformPoint with a float point: double sums, float result.
void TransformPoint(const double m[16], const float in[3], float out[3])
{
  float r[3];
  for (int i = 0; i < 3; ++i)
  {
    r[i] = ToFloat(m[4 * i] * in[0] + m[4 * i + 1] * in[1] + m[4 * i + 2] * in[2] + m[4 * i + 3]);
  }
  std::copy(r, r + 3, out);
}

std::vector<float> BuildDecodedTable()
{
  std::vector<float> table(3 * static_cast<size_t>(sphericaldirection::Count));
  const float v1[3] = { 1.0f, 0.0f, 0.0f };
  float* p = table.data();
  for (int j = 0; j < 256; ++j)
  {
    const float phi = ToFloat(-89.5 + j * (179.0 / 254.0));
    double rotatePhi[16];
    MatrixFromRotation(-static_cast<double>(phi), 0.0, 1.0, 0.0, rotatePhi);
    float v2[3];
    TransformPoint(rotatePhi, v1, v2);
    for (int i = 0; i < 256; ++i)
    {
      float v3[3] = { 0.0f, 0.0f, 0.0f };
      if (j < 255)
      {
        const float theta = ToFloat(i * (359.0 / 255.0));
        double rotateTheta[16];
        MatrixFromRotation(theta, 0.0, 0.0, 1.0, rotateTheta);
        TransformPoint(rotateTheta, v2, v3);
      }
      *p++ = v3[0];
      *p++ = v3[1];
      *p++ = v3[2];
    }
  }
  return table;
}

// The flat array's value at index i as the generic estimator reads it
// (through a float cast); past either end of the array VTK reads memory
// that is not the volume's, which no emulation can know: 0 here.
float GenericValue(const std::vector<double>& v, long long i)
{
  return i >= 0 && i < static_cast<long long>(v.size()) ? ToFloat(v[static_cast<size_t>(i)]) : 0.0f;
}

} // namespace

namespace sphericaldirection
{

uint16_t Encode(const float n[3])
{
  if (n[0] == 0.0 && n[1] == 0.0 && n[2] == 0.0)
  {
    return ZeroNormal;
  }
  float theta;
  if (n[0] == 0)
  {
    theta = n[1] > 0 ? 90.0f : 270.0f;
  }
  else
  {
    theta = ToFloat(Degrees(std::atan2(static_cast<double>(n[1]), static_cast<double>(n[0]))));
    theta = theta < 0.0 ? ToFloat(theta + 360.0) : theta;
    theta = theta >= 360.0 ? ToFloat(theta - 360.0) : theta;
  }
  float phi = ToFloat(Degrees(std::asin(static_cast<double>(n[2]))));
  phi = phi > 90.5 ? ToFloat(phi - 360) : phi;
  int low = static_cast<int>(theta * 255.0 / 359.0 + 0.5);
  int high = static_cast<int>((phi + 90.0) * 254.0 / 180.0 + 0.5);
  low = std::min(std::max(low, 0), 255);
  high = std::min(std::max(high, 0), 254);
  return static_cast<uint16_t>(low + high * 256);
}

const std::vector<float>& DecodedTable()
{
  static const std::vector<float> table = BuildDecodedTable();
  return table;
}

} // namespace sphericaldirection

namespace fixedpoint
{

void NormalAt(const FixedPointGradientJob& job, int x, int y, int z, float n[3])
{
  const std::vector<double>& v = *job.Voxels;
  const int* dim = job.Dimensions;
  const double* sp = job.Spacing;
  const double mean = (sp[0] + sp[1] + sp[2]) / 3.0;
  const double aspect[3] = { sp[0] * 2.0 / mean, sp[1] * 2.0 / mean, sp[2] * 2.0 / mean };
  const long long inc[3] = { 1, dim[0], static_cast<long long>(dim[0]) * dim[1] };
  const long long here = x + inc[1] * y + inc[2] * z;
  const int p[3] = { x, y, z };
  if (job.Estimator == FixedPointGradientEstimator::IntegerSlabs)
  {
    // The slab of slices the thread that computes slice z owns.
    const int threads = std::max(1, job.Threads);
    int zLimit = dim[2];
    for (int t = 0; t < threads; ++t)
    {
      const int lo = static_cast<int>((static_cast<float>(t) / static_cast<float>(threads)) * dim[2]);
      const int hi = static_cast<int>((static_cast<float>(t + 1) / static_cast<float>(threads)) * dim[2]);
      if (z >= lo && z < hi)
      {
        zLimit = hi;
        break;
      }
    }
    const int top[3] = { dim[0] - 1, dim[1] - 1, zLimit - 1 };
    for (int a = 0; a < 3; ++a)
    {
      const long long before = p[a] > 0 ? here - inc[a] : here;
      const long long after = p[a] < top[a] ? here + inc[a] : here;
      const int difference = static_cast<int>(v[static_cast<size_t>(before)]) - static_cast<int>(v[static_cast<size_t>(after)]);
      n[a] = ToFloat(static_cast<float>(difference) / aspect[a]);
    }
    const float t = ToFloat(std::sqrt(static_cast<double>(n[0] * n[0] + n[1] * n[1] + n[2] * n[2])));
    if (t > 0.0)
    {
      for (int a = 0; a < 3; ++a)
      {
        n[a] = n[a] / t;
      }
    }
    else
    {
      n[0] = n[1] = n[2] = 0.0f;
    }
    return;
  }
  const float tolerance = ToFloat(.00001 * (job.Range[1] - job.Range[0]));
  bool found = false;
  for (int d = 1; d <= 3 && !found; ++d)
  {
    for (int a = 0; a < 3; ++a)
    {
      const float c = GenericValue(v, here);
      if (p[a] < d)
      {
        n[a] = ToFloat(2.0 * (c - GenericValue(v, here + d * inc[a])));
      }
      else if (p[a] >= dim[a] - d)
      {
        n[a] = ToFloat(2.0 * (GenericValue(v, here - d * inc[a]) - c));
      }
      else
      {
        n[a] = GenericValue(v, here - d * inc[a]) - GenericValue(v, here + d * inc[a]);
      }
    }
    for (int a = 0; a < 3; ++a)
    {
      n[a] = ToFloat(n[a] / (d * aspect[a]));
    }
    const float t = ToFloat(std::sqrt(static_cast<double>(n[0] * n[0] + n[1] * n[1] + n[2] * n[2])));
    if (t > tolerance)
    {
      for (int a = 0; a < 3; ++a)
      {
        n[a] = n[a] / t;
      }
      found = true;
    }
    else
    {
      n[0] = n[1] = n[2] = 0.0f;
    }
  }
}

} // namespace fixedpoint

void EncodeFixedPointNormals(const FixedPointGradientJob& job, std::vector<uint16_t>* normals)
{
  const int* dim = job.Dimensions;
  normals->assign(static_cast<size_t>(dim[0]) * dim[1] * dim[2], sphericaldirection::ZeroNormal);
  size_t i = 0;
  for (int z = 0; z < dim[2]; ++z)
  {
    for (int y = 0; y < dim[1]; ++y)
    {
      for (int x = 0; x < dim[0]; ++x, ++i)
      {
        float n[3];
        fixedpoint::NormalAt(job, x, y, z, n);
        (*normals)[i] = sphericaldirection::Encode(n);
      }
    }
  }
}

} // namespace pipeline
} // namespace pdvr
