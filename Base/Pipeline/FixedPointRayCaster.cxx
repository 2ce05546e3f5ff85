// The fixed-point mapper's elementary operations and tables
// (vtkFixedPointVolumeRayCastMapper::UpdateColorTable, the VTKKWRCHelper
// macros) and its geometry (ComputeRowBounds, ComputeRayInfo,
// ClipRayAgainstVolume); the space leaping, the ray loop and the display of
// the image are in FixedPointRayCasterLoop.cxx. Every variable keeps the
// mapper's type (float or double), and each mixed expression is written
// with the promotions C++ applies to the mapper's code; built with
// -ffp-contract=off, as the mapper's generic x86-64 build has no FMA.
#include "FixedPointRayCaster.h"
#include "FixedPointRayCasterInternals.h"

#include <algorithm>
#include <cmath>

namespace pdvr
{
namespace pipeline
{
namespace fixedpoint
{

// x rounded to float through a volatile store: GCC 12 at -O3 (the main
// build) lets its SLP vectorizer drop some double -> float roundings of the
// ray setup, which moved a few rays by one fixed-point unit; the store keeps
// every rounding the mapper does.
float ToFloat(double x)
{
  volatile float f = static_cast<float>(x);
  return f;
}

uint32_t Position(float v)
{
  return static_cast<uint32_t>(v * 32767.0 + 0.5);
}

uint32_t Direction(float d)
{
  return d < 0.0 ? static_cast<uint32_t>(-d * 32767.0 + 0.5)
                 : 0x80000000u + static_cast<uint32_t>(d * 32767.0 + 0.5);
}

uint16_t TableEntry(float v)
{
  return static_cast<uint16_t>(v * 32767.0 + 0.5);
}

float CorrectOpacity(float alpha, double factor)
{
  if (alpha > 0.0001)
  {
    return ToFloat(1.0 - std::pow(static_cast<double>(1.0 - alpha), factor));
  }
  return alpha;
}

namespace
{
// A cast to unsigned of a value in (-1, 0) gives 0 on x86-64 (the mapper's
// casts of such values); larger values truncate toward zero.
template <typename T>
uint32_t Truncate(T x)
{
  return x <= T(0) ? 0u : static_cast<uint32_t>(x);
}
} // namespace

uint32_t ScalarIndex(double v, const FixedPointTableLayout& layout, bool doubleArithmetic)
{
  if (doubleArithmetic)
  {
    return Truncate(layout.Scale * (v + layout.Shift));
  }
  return Truncate(layout.Scale * (ToFloat(v) + layout.Shift));
}

void Weights(const uint32_t pos[3], uint32_t w[8])
{
  const uint32_t w2x = pos[0] & Mask, w2y = pos[1] & Mask, w2z = pos[2] & Mask;
  const uint32_t w1x = ~w2x & Mask, w1y = ~w2y & Mask, w1z = ~w2z & Mask;
  const uint32_t xy[4] = { (0x4000 + w1x * w1y) >> Shift, (0x4000 + w2x * w1y) >> Shift,
    (0x4000 + w1x * w2y) >> Shift, (0x4000 + w2x * w2y) >> Shift };
  for (int k = 0; k < 4; ++k)
  {
    w[k] = (0x4000 + xy[k] * w1z) >> Shift;
    w[k + 4] = (0x4000 + xy[k] * w2z) >> Shift;
  }
}

uint16_t Interpolate(const uint32_t corners[8], const uint32_t pos[3])
{
  uint32_t w[8];
  Weights(pos, w);
  uint32_t sum = 0;
  for (int k = 0; k < 8; ++k)
  {
    sum += corners[k] * w[k];
  }
  return static_cast<uint16_t>((0x7fff + sum) >> Shift);
}

void Premultiply(const uint16_t rgb[3], uint16_t a, uint16_t out[3])
{
  for (int c = 0; c < 3; ++c)
  {
    out[c] = static_cast<uint16_t>((rgb[c] * a + 0x7fff) >> Shift);
  }
}

bool Composite(uint32_t color[3], uint16_t* remaining, const uint16_t sample[3], uint16_t alpha)
{
  for (int c = 0; c < 3; ++c)
  {
    color[c] += (sample[c] * *remaining + 0x7fff) >> Shift;
  }
  *remaining = static_cast<uint16_t>((*remaining * (~alpha & Mask) + 0x7fff) >> Shift);
  return *remaining >= 0xff;
}

void ExtremePixel(const FixedPointTables& tables, uint16_t index, uint16_t out[4])
{
  out[3] = tables.Opacity[index];
  Premultiply(&tables.Color[3 * static_cast<size_t>(index)], out[3], out);
}

void PixelValue(const uint32_t color[3], uint16_t remaining, uint16_t out[4])
{
  for (int c = 0; c < 3; ++c)
  {
    out[c] = static_cast<uint16_t>(std::min<uint32_t>(color[c], 32767));
  }
  out[3] = static_cast<uint16_t>(~static_cast<uint32_t>(remaining) & Mask);
}

namespace
{
void ApplyShading(uint32_t diffuse, uint32_t specular, int c, uint16_t tmp[4])
{
  tmp[c] = static_cast<uint16_t>((diffuse * tmp[c] + 0x7fff) >> Shift);
  tmp[c] = static_cast<uint16_t>(tmp[c] + ((specular * tmp[3] + 0x7fff) >> Shift));
}
} // namespace

void ShadeSample(const FixedPointShadingTables& tables, const uint32_t normals[8], const uint32_t pos[3],
  uint16_t tmp[4])
{
  uint32_t w[8];
  Weights(pos, w);
  for (int c = 0; c < 3; ++c)
  {
    uint32_t diffuse = 0, specular = 0;
    for (int k = 0; k < 8; ++k)
    {
      diffuse += tables.Diffuse[3 * static_cast<size_t>(normals[k]) + c] * w[k];
      specular += tables.Specular[3 * static_cast<size_t>(normals[k]) + c] * w[k];
    }
    ApplyShading((0x7fff + diffuse) >> Shift, (0x7fff + specular) >> Shift, c, tmp);
  }
}

void ShadeSampleNearest(const FixedPointShadingTables& tables, uint32_t normal, uint16_t tmp[4])
{
  for (int c = 0; c < 3; ++c)
  {
    ApplyShading(tables.Diffuse[3 * static_cast<size_t>(normal) + c],
      tables.Specular[3 * static_cast<size_t>(normal) + c], c, tmp);
  }
}

} // namespace fixedpoint

std::string FixedPointTableLayoutFor(
  ScalarKind kind, bool doubleScalars, const double range[2], FixedPointTableLayout* layout)
{
  if (!std::isfinite(range[0]) || !std::isfinite(range[1]) || range[1] < range[0])
  {
    return "the data range is not finite and increasing";
  }
  const bool floating = kind == ScalarKind::Float32 || (kind == ScalarKind::Other && doubleScalars);
  const double width = range[1] - range[0];
  layout->Shift = fixedpoint::ToFloat(-range[0]);
  if (floating || width > 32767)
  {
    layout->Size = 32768;
    layout->Scale = width != 0.0 ? fixedpoint::ToFloat(32767.0 / width) : 1.0f;
  }
  else
  {
    layout->Size = static_cast<int>(width + 1);
    layout->Scale = 1.0f;
  }
  return "";
}

std::string BuildFixedPointTables(const FixedPointJob& job, FixedPointTables* tables)
{
  std::string error = FixedPointTableLayoutFor(job.Kind, job.DoubleScalars, job.Range, &tables->Layout);
  if (!error.empty())
  {
    return error;
  }
  const size_t n = static_cast<size_t>(tables->Layout.Size);
  if (job.ColorTable.size() != 3 * n || job.OpacityTable.size() != n)
  {
    return "the colour and opacity tables must have 3*" + std::to_string(n) + " and " +
      std::to_string(n) + " entries (got " + std::to_string(job.ColorTable.size()) + " and " +
      std::to_string(job.OpacityTable.size()) + ")";
  }
  for (float v : job.ColorTable)
  {
    if (!(v >= 0.0f && v <= 1.0f))
    {
      return "a colour table entry is not in [0, 1]";
    }
  }
  for (float v : job.OpacityTable)
  {
    if (!(v >= 0.0f && v <= 1.0f))
    {
      return "an opacity table entry is not in [0, 1]";
    }
  }
  tables->Color.assign(3 * 32768, 0);
  tables->Opacity.assign(32768, 0);
  const double factor = fixedpoint::ToFloat(job.SampleDistance) / job.ScalarOpacityUnitDistance;
  const bool correct = job.Modes.Blend == BlendMode::Composite;
  for (size_t i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      tables->Color[3 * i + c] = fixedpoint::TableEntry(job.ColorTable[3 * i + c]);
    }
    const float a = job.OpacityTable[i];
    tables->Opacity[i] = fixedpoint::TableEntry(correct ? fixedpoint::CorrectOpacity(a, factor) : a);
  }
  return "";
}

namespace fixedpoint
{
namespace
{

// vtkVRCMultiplyPointMacro: float point, float matrix, float sums stored to
// double, then the double division by w.
void MultiplyPoint(const float a[3], const float m[16], double b[4])
{
  for (int r = 0; r < 4; ++r)
  {
    const float sum = a[0] * m[4 * r] + a[1] * m[4 * r + 1] + a[2] * m[4 * r + 2] + m[4 * r + 3];
    b[r] = sum;
  }
  if (b[3] != 1.0)
  {
    b[0] /= b[3];
    b[1] /= b[3];
    b[2] /= b[3];
  }
}

bool Outside(const double p[3], const double b[6])
{
  return p[0] >= b[1] || p[1] >= b[3] || p[2] >= b[5] || p[0] < b[0] || p[1] < b[2] || p[2] < b[4];
}

// Moves p onto the box shrunk by 0.01 along the direction (forward for the
// start, backward for the end), one axis after the other.
void MoveInside(double p[3], const float d[3], const double b[6], bool forward)
{
  for (int a = 0; a < 3; ++a)
  {
    float diff = 0.0f;
    if (p[a] < b[2 * a] + 0.01)
    {
      diff = ToFloat((b[2 * a] + 0.01) - p[a]);
    }
    else if (p[a] > b[2 * a + 1] - 0.01)
    {
      diff = ToFloat((b[2 * a + 1] - 0.01) - p[a]);
    }
    if (diff != 0.0f)
    {
      const float t = d[a] != 0.0f ? diff / d[a] : (forward ? -1.0f : 1.0f);
      if (forward ? t > 0.0f : t < 0.0f)
      {
        for (int k = 0; k < 3; ++k)
        {
          p[k] += d[k] * t;
        }
      }
    }
  }
}

bool ClipRayAgainstVolume(double s[3], double e[3], const float d[3], const double b[6])
{
  if (Outside(s, b))
  {
    MoveInside(s, d, b, true);
  }
  if (Outside(s, b))
  {
    return false;
  }
  if (Outside(e, b))
  {
    MoveInside(e, d, b, false);
  }
  for (int a = 0; a < 3; ++a)
  {
    const float offset = ToFloat((e[a] - s[a]) * 0.001);
    s[a] += offset;
    e[a] -= offset;
  }
  if (Outside(e, b))
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    if ((e[a] - s[a]) * d[a] < 0.0)
    {
      return false;
    }
  }
  return true;
}

// The number of samples before the clipped end on every stepping axis.
uint32_t CountSteps(const uint32_t pos[3], const uint32_t dir[3], const double end[3])
{
  uint32_t numSteps = 0;
  bool valid = false;
  for (int a = 0; a < 3; ++a)
  {
    if (!(dir[a] & 0x7fffffffu))
    {
      continue;
    }
    const uint32_t endVal = Position(ToFloat(end[a]));
    uint32_t steps = 0;
    if (dir[a] & 0x80000000u)
    {
      steps = endVal > pos[a] ? 1 + (endVal - pos[a]) / (dir[a] & 0x7fffffffu) : 0;
    }
    else
    {
      steps = pos[a] > endVal ? 1 + (pos[a] - endVal) / dir[a] : 0;
    }
    if (!valid || steps < numSteps)
    {
      numSteps = steps;
      valid = true;
    }
  }
  return numSteps;
}

// The first sample: the first grid point (from the unclipped start, in
// steps of d) past the clipped start, along the axis that moved most.
void AlignStart(double start[3], const float original[3], const float d[3])
{
  float diff[3];
  for (int a = 0; a < 3; ++a)
  {
    diff[a] = ToFloat((start[a] - original[a]) * (d[a] < 0 ? -1 : 1));
  }
  int steps = -1;
  for (int a = 0; a < 3; ++a)
  {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    if (diff[a] >= diff[b] && diff[a] >= diff[c] && d[a] != 0.0f)
    {
      steps = 1 + static_cast<int>(diff[a] / (d[a] < 0 ? -d[a] : d[a]));
    }
  }
  if (steps > 0)
  {
    for (int a = 0; a < 3; ++a)
    {
      start[a] = original[a] + static_cast<float>(steps) * d[a];
    }
  }
}

// The 12 box edges in pixel units relative to the image origin, each with
// its lower-y end first (x1, y1, x2, y2).
void EdgeLines(const double view[8][4], const RayGeometry& g, float lines[12][4])
{
  static const int edge[12][2] = { { 0, 1 }, { 2, 3 }, { 4, 5 }, { 6, 7 }, { 0, 2 }, { 1, 3 },
    { 4, 6 }, { 5, 7 }, { 0, 4 }, { 1, 5 }, { 2, 6 }, { 3, 7 } };
  for (int i = 0; i < 12; ++i)
  {
    float p[2][2];
    for (int e = 0; e < 2; ++e)
    {
      const double* v = view[edge[i][e]];
      p[e][0] = ToFloat((v[0] + 1.0) * 0.5 * g.ViewportSize[0] - g.Origin[0]);
      p[e][1] = ToFloat((v[1] + 1.0) * 0.5 * g.ViewportSize[1] - g.Origin[1]);
    }
    const int lo = p[0][1] < p[1][1] ? 0 : 1;
    lines[i][0] = p[lo][0];
    lines[i][1] = p[lo][1];
    lines[i][2] = p[1 - lo][0];
    lines[i][3] = p[1 - lo][1];
  }
}

void ComputeRows(const double view[8][4], bool inside, RayGeometry* g)
{
  const int w = g->InUseSize[0];
  g->RowBounds.assign(2 * static_cast<size_t>(g->InUseSize[1]), 0);
  float lines[12][4];
  if (!inside)
  {
    EdgeLines(view, *g, lines);
  }
  for (int j = 0; j < g->InUseSize[1]; ++j)
  {
    int first = inside ? 0 : g->MemorySize[0], last = inside ? w - 1 : -1;
    for (int i = 0; !inside && i < 12; ++i)
    {
      const float* l = lines[i];
      if (j >= l[1] && j <= l[3] && l[1] != l[3])
      {
        const float x1 = l[0] + (static_cast<float>(j) - l[1]) / (l[3] - l[1]) * (l[2] - l[0]);
        const int xlow = std::min(std::max(static_cast<int>(x1 + 1.5), 0), w - 1);
        const int xhigh = std::min(std::max(static_cast<int>(x1 - 1.0), 0), w - 1);
        first = std::min(first, xlow);
        last = std::max(last, xhigh);
      }
    }
    if (!inside && first == last)
    {
      first = g->MemorySize[0];
      last = -1;
    }
    g->RowBounds[2 * j] = first;
    g->RowBounds[2 * j + 1] = last;
  }
}

} // namespace

bool SetupGeometry(const FixedPointJob& job, RayGeometry* g)
{
  for (int k = 0; k < 16; ++k)
  {
    g->ViewToVoxels[k] = ToFloat(job.ViewToVoxels[k]);
    g->VoxelsToView[k] = ToFloat(job.VoxelsToView[k]);
  }
  float bounds[6];
  for (int a = 0; a < 3; ++a)
  {
    g->Bounds[2 * a] = 0.0;
    g->Bounds[2 * a + 1] = job.Dimensions[a] - 1;
    bounds[2 * a] = 0.0f;
    bounds[2 * a + 1] = static_cast<float>(job.Dimensions[a] - 1);
    g->Spacing[a] = job.Spacing[a];
  }
  g->SampleDistance = ToFloat(job.SampleDistance);
  g->ViewportSize[0] = job.Width;
  g->ViewportSize[1] = job.Height;
  const double* c = job.CameraInVoxels;
  bool inside = c[0] >= bounds[0] && c[0] <= bounds[1] && c[1] >= bounds[2] && c[1] <= bounds[3] &&
    c[2] >= bounds[4] && c[2] <= bounds[5];
  float minX = 1.0f, minY = 1.0f, maxX = -1.0f, maxY = -1.0f, minZ = 1.0f, maxZ = 0.0f;
  double view[8][4] = {};
  if (inside)
  {
    minX = minY = -1.0f;
    maxX = maxY = 1.0f;
    minZ = maxZ = 0.001f;
  }
  for (int idx = 0; !inside && idx < 8; ++idx)
  {
    const float p[3] = { bounds[idx & 1], bounds[2 + ((idx >> 1) & 1)], bounds[4 + (idx >> 2)] };
    MultiplyPoint(p, g->VoxelsToView, view[idx]);
    const double* v = view[idx];
    minX = v[0] < minX ? ToFloat(v[0]) : minX;
    minY = v[1] < minY ? ToFloat(v[1]) : minY;
    maxX = v[0] > maxX ? ToFloat(v[0]) : maxX;
    maxY = v[1] > maxY ? ToFloat(v[1]) : maxY;
    minZ = v[2] < minZ ? ToFloat(v[2]) : minZ;
    maxZ = v[2] > maxZ ? ToFloat(v[2]) : maxZ;
  }
  if (minZ < 0.001 || maxZ > 0.9999)
  {
    minX = minY = -1.0f;
    maxX = maxY = 1.0f;
    inside = true;
  }
  const int* vp = g->ViewportSize;
  minX = ToFloat((minX + 1.0) * 0.5 * vp[0] - 2);
  minY = ToFloat((minY + 1.0) * 0.5 * vp[1] - 2);
  maxX = ToFloat((maxX + 1.0) * 0.5 * vp[0] + 2);
  maxY = ToFloat((maxY + 1.0) * 0.5 * vp[1] + 2);
  if ((minX < 0 && maxX < 0) || (minY < 0 && maxY < 0) || (minX > vp[0] - 1 && maxX > vp[0] - 1) ||
    (minY > vp[1] - 1 && maxY > vp[1] - 1))
  {
    return false;
  }
  minX = minX < 0 ? 0.0f : minX;
  minY = minY < 0 ? 0.0f : minY;
  maxX = maxX > vp[0] - 1 ? static_cast<float>(vp[0] - 1) : maxX;
  maxY = maxY > vp[1] - 1 ? static_cast<float>(vp[1] - 1) : maxY;
  g->InUseSize[0] = static_cast<int>((maxX - minX) + 1.0);
  g->InUseSize[1] = static_cast<int>((maxY - minY) + 1.0);
  for (int a = 0; a < 2; ++a)
  {
    g->MemorySize[a] = 32;
    while (g->MemorySize[a] < g->InUseSize[a])
    {
      g->MemorySize[a] *= 2;
    }
  }
  g->Origin[0] = static_cast<int>(minX);
  g->Origin[1] = static_cast<int>(minY);
  ComputeRows(view, inside, g);
  return true;
}

void ComputeRayInfo(const RayGeometry& g, int x, int y, uint32_t pos[3], uint32_t dir[3],
  uint32_t* numSteps, ExactRay* exact)
{
  *numSteps = 0;
  const double offsetX = 1.0 / static_cast<double>(g.ViewportSize[0]);
  const double offsetY = 1.0 / static_cast<double>(g.ViewportSize[1]);
  float viewRay[3];
  const float fy = (static_cast<float>(y) + static_cast<float>(g.Origin[1])) /
    static_cast<float>(g.ViewportSize[1]);
  const float fx = (static_cast<float>(x) + static_cast<float>(g.Origin[0])) /
    static_cast<float>(g.ViewportSize[0]);
  viewRay[1] = ToFloat(fy * 2.0 - 1.0 + offsetY);
  viewRay[0] = ToFloat(fx * 2.0 - 1.0 + offsetX);
  viewRay[2] = 0.0f;
  double start[4], end[4];
  MultiplyPoint(viewRay, g.ViewToVoxels, start);
  viewRay[2] = 1.0f; // no z-buffer: the far plane
  MultiplyPoint(viewRay, g.ViewToVoxels, end);
  float d[3], original[3];
  for (int a = 0; a < 3; ++a)
  {
    d[a] = ToFloat(end[a] - start[a]);
    original[a] = ToFloat(start[a]);
  }
  if (!ClipRayAgainstVolume(start, end, d, g.Bounds))
  {
    return;
  }
  double world[3];
  for (int a = 0; a < 3; ++a)
  {
    world[a] = d[a] * g.Spacing[a];
  }
  const double norm = std::sqrt(world[0] * world[0] + world[1] * world[1] + world[2] * world[2]);
  const double worldLength = norm / g.SampleDistance;
  for (int a = 0; a < 3; ++a)
  {
    d[a] = ToFloat(d[a] / worldLength);
  }
  AlignStart(start, original, d);
  if (!(start[0] > 0.0 && start[1] > 0.0 && start[2] > 0.0))
  {
    return;
  }
  for (int a = 0; a < 3; ++a)
  {
    pos[a] = Position(ToFloat(start[a]));
    dir[a] = Direction(d[a]);
    if (exact)
    {
      exact->Valid = true;
      exact->Start[a] = start[a];
      exact->End[a] = end[a];
      exact->Step[a] = d[a];
    }
  }
  *numSteps = CountSteps(pos, dir, end);
}

} // namespace fixedpoint

} // namespace pipeline
} // namespace pdvr
