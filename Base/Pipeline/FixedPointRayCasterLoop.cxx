// The fixed-point mapper's space leaping (vtkVolumeRayCastSpaceLeapingImageFilter)
// and its ray loops with the VTKKWRCHelper macros: the composite helper's
// (vtkFixedPointCompositeHelperGenerateImageOne[Simple]Trilin and
// ...One[Simple]NN, which also render Additive) and the MIP helper's
// (vtkFixedPointMIPHelperGenerateImageOne[Simple]Trilin and ...OneNN, for
// Maximum and Minimum Intensity), rows spread over threads as the mapper
// does (pixels are independent, so the image does not depend on it), and the
// display of the image (vtkOpenGLRayCastImageDisplayHelper on Mesa's
// llvmpipe). Built with -ffp-contract=off: nothing is fused except the
// texture unit's explicit fmaf.
#include "FixedPointRayCaster.h"
#include "FixedPointRayCasterInternals.h"
#include "TextureFilter.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace pdvr
{
namespace pipeline
{
namespace
{

std::string CheckVolume(const FixedPointJob& job)
{
  for (int a = 0; a < 3; ++a)
  {
    if (job.Dimensions[a] < 1 || job.Dimensions[a] > 1000000)
    {
      return "bad volume dimensions";
    }
    if (!std::isfinite(job.Spacing[a]) || job.Spacing[a] <= 0.0)
    {
      return "the spacing must be finite and positive";
    }
  }
  const size_t n = static_cast<size_t>(job.Dimensions[0]) * job.Dimensions[1] * job.Dimensions[2];
  const std::string blend = BlendModeRefusal(PipelineProfile::Family::VtkFixedPoint, job.Modes.Blend);
  if (!blend.empty())
  {
    return blend;
  }
  if (job.Voxels.size() != n)
  {
    return "the voxel count (" + std::to_string(job.Voxels.size()) +
      ") does not match the dimensions (" + std::to_string(n) + ")";
  }
  for (size_t i = 0; i < n; ++i)
  {
    const double v = job.Voxels[i];
    if (!std::isfinite(v))
    {
      return "voxel " + std::to_string(i) + " is not finite";
    }
    if (v < job.Range[0] || v > job.Range[1])
    {
      return "voxel " + std::to_string(i) + " lies outside the data range";
    }
  }
  return "";
}

std::string CheckView(const FixedPointJob& job)
{
  if (job.Width < 1 || job.Height < 1 || job.Width > 16384 || job.Height > 16384)
  {
    return "bad image size " + std::to_string(job.Width) + "x" + std::to_string(job.Height);
  }
  const float sd = static_cast<float>(job.SampleDistance);
  if (!std::isfinite(job.SampleDistance) || !(sd > 0.0f) || !std::isfinite(sd))
  {
    return "the sample distance must be finite and positive (as a float)";
  }
  if (!std::isfinite(job.ScalarOpacityUnitDistance) || job.ScalarOpacityUnitDistance <= 0.0)
  {
    return "the scalar opacity unit distance must be finite and positive";
  }
  for (int k = 0; k < 16; ++k)
  {
    if (!std::isfinite(job.ViewToVoxels[k]) || !std::isfinite(job.VoxelsToView[k]))
    {
      return "a view matrix entry is not finite";
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    if (!std::isfinite(job.CameraInVoxels[a]))
    {
      return "the camera position is not finite";
    }
  }
  return "";
}

std::string CheckJob(const FixedPointJob& job)
{
  std::string error = CheckVolume(job);
  return error.empty() ? CheckView(job) : error;
}

using SpaceLeap = FixedPointSpaceLeap;
using RayScene = FixedPointRayScene;

void BuildSpaceLeap(const FixedPointJob& job, const std::vector<uint32_t>& index,
  const std::vector<uint16_t>& opacity, SpaceLeap* leap)
{
  const int* dim = job.Dimensions;
  for (int a = 0; a < 3; ++a)
  {
    leap->Blocks[a] = dim[a] < 2 ? 1 : (dim[a] - 2) / 4 + 1;
  }
  const int* nb = leap->Blocks;
  std::vector<uint32_t> lo(static_cast<size_t>(nb[0]) * nb[1] * nb[2], 0xffff);
  std::vector<uint32_t> hi(lo.size(), 0);
  for (int z = 0; z < dim[2]; ++z)
  {
    for (int y = 0; y < dim[1]; ++y)
    {
      for (int x = 0; x < dim[0]; ++x)
      {
        const uint32_t v = static_cast<uint16_t>(
          index[x + static_cast<size_t>(dim[0]) * (y + static_cast<size_t>(dim[1]) * z)]);
        const int p[3] = { x, y, z };
        int b0[3], b1[3];
        for (int a = 0; a < 3; ++a)
        {
          b0[a] = p[a] < 1 ? 0 : (p[a] - 1) / 4;
          b1[a] = std::min(p[a] == dim[a] - 1 ? b0[a] : p[a] / 4, nb[a] - 1);
        }
        for (int bz = b0[2]; bz <= b1[2]; ++bz)
          for (int by = b0[1]; by <= b1[1]; ++by)
            for (int bx = b0[0]; bx <= b1[0]; ++bx)
            {
              const size_t b = bx + static_cast<size_t>(nb[0]) * (by + static_cast<size_t>(nb[1]) * bz);
              lo[b] = std::min(lo[b], v);
              hi[b] = std::max(hi[b], v);
            }
      }
    }
  }
  leap->Flag.assign(lo.size(), 0);
  leap->Min.assign(lo.begin(), lo.end());
  leap->Max.assign(hi.begin(), hi.end());
  for (size_t b = 0; b < lo.size(); ++b)
  {
    for (uint32_t i = lo[b]; i <= hi[b] && i < opacity.size(); ++i)
    {
      if (opacity[i])
      {
        leap->Flag[b] = 1;
        break;
      }
    }
  }
}

// One ray's march in the mapper's fixed point, shared by its helpers'
// loops: the position, the 4-voxel block last entered (for the space-leap
// flags and the min-max volume) and the cell whose corner indices were last
// read.
class FixedPointMarch
{
public:
  FixedPointMarch(const RayScene& s, const uint32_t pos[3], const uint32_t dir[3])
    : S(s)
  {
    std::copy(pos, pos + 3, this->Pos);
    std::copy(dir, dir + 3, this->Dir);
    const int* dim = s.Job->Dimensions;
    const size_t inc[3] = { 1, static_cast<size_t>(dim[0]),
      static_cast<size_t>(dim[0]) * static_cast<size_t>(dim[1]) };
    std::copy(inc, inc + 3, this->Inc);
    // The mapper's "no block, no cell yet": one past the first on x.
    this->OldBlock[0] = (pos[0] >> 17) + 1;
    this->OldCell[0] = (pos[0] >> 15) + 1;
  }
  // FixedPointIncrement.
  void Step()
  {
    for (int a = 0; a < 3; ++a)
    {
      this->Pos[a] = (this->Dir[a] & 0x80000000u) ? this->Pos[a] + (this->Dir[a] & 0x7fffffffu)
                                                  : this->Pos[a] - this->Dir[a];
    }
  }
  // Whether the position entered another block (then Block is the new one).
  bool EnteredBlock()
  {
    const uint32_t block[3] = { this->Pos[0] >> 17, this->Pos[1] >> 17, this->Pos[2] >> 17 };
    if (std::equal(block, block + 3, this->OldBlock))
    {
      return false;
    }
    std::copy(block, block + 3, this->OldBlock);
    const int* nb = this->S.Leap.Blocks;
    this->Block = block[0] + static_cast<size_t>(nb[0]) * (block[1] + static_cast<size_t>(nb[1]) * block[2]);
    return true;
  }
  // Reads the eight corner indices of the position's cell when it changed;
  // returns whether it did.
  bool LoadCell()
  {
    const uint32_t cell[3] = { this->Pos[0] >> 15, this->Pos[1] >> 15, this->Pos[2] >> 15 };
    if (std::equal(cell, cell + 3, this->OldCell))
    {
      return false;
    }
    std::copy(cell, cell + 3, this->OldCell);
    const size_t base = cell[0] * this->Inc[0] + cell[1] * this->Inc[1] + cell[2] * this->Inc[2];
    const size_t offset[8] = { 0, this->Inc[0], this->Inc[1], this->Inc[1] + this->Inc[0], this->Inc[2],
      this->Inc[2] + this->Inc[0], this->Inc[2] + this->Inc[1], this->Inc[2] + this->Inc[1] + this->Inc[0] };
    for (int c = 0; c < 8; ++c)
    {
      this->Corners[c] = this->S.Index[base + offset[c]];
    }
    for (int c = 0; !this->S.Normals.empty() && c < 8; ++c)
    {
      this->NormalCorners[c] = this->S.Normals[base + offset[c]];
    }
    return true;
  }
  // ShiftVectorDown: the voxel a nearest-neighbour helper reads (pos >> 15
  // on each axis, the floor of x 32767 / 32768 of the voxel coordinate).
  size_t Voxel() const
  {
    return (this->Pos[0] >> 15) * this->Inc[0] + (this->Pos[1] >> 15) * this->Inc[1] +
      (this->Pos[2] >> 15) * this->Inc[2];
  }

  uint32_t Pos[3];
  size_t Block = 0;
  uint32_t Corners[8] = { 0 };
  uint32_t NormalCorners[8] = { 0 }; // shaded scenes: the cell's encoded normals

private:
  const RayScene& S;
  uint32_t Dir[3];
  size_t Inc[3];
  uint32_t OldBlock[3] = { 0, 0, 0 };
  uint32_t OldCell[3] = { 0, 0, 0 };
};

// One sample of the composite helpers, table index val: its opacity (a
// sample of opacity 0 is not blended), premultiplied colour and blend.
// False once the ray is opaque enough to stop.
bool CompositeSample(const RayScene& s, uint32_t val, uint32_t color[3], uint16_t* remaining)
{
  const uint16_t alpha = s.Tables.Opacity[val];
  if (!alpha)
  {
    return true;
  }
  uint16_t sample[3];
  fixedpoint::Premultiply(&s.Tables.Color[3 * static_cast<size_t>(val)], alpha, sample);
  return fixedpoint::Composite(color, remaining, sample, alpha);
}

// The composite helpers' one-component trilinear ray loop (the unshaded
// ...GenerateImageOne[Simple]Trilin and the shade helper's alike): each
// sample's table index, the cell interpolated, handed to sample(val, the
// march, colour, remaining) until it says the ray is opaque enough.
template <class Sample>
void MarchTrilinear(const RayScene& s, int x, int y, uint16_t out[4], Sample sample)
{
  uint32_t pos[3], dir[3], numSteps;
  fixedpoint::ComputeRayInfo(s.Geometry, x, y, pos, dir, &numSteps);
  std::fill(out, out + 4, 0);
  if (numSteps == 0)
  {
    return;
  }
  FixedPointMarch m(s, pos, dir);
  bool blockValid = false;
  uint32_t color[3] = { 0, 0, 0 };
  uint16_t remaining = 0x7fff;
  for (uint32_t k = 0; k < numSteps; ++k)
  {
    if (k)
    {
      m.Step();
    }
    if (m.EnteredBlock())
    {
      blockValid = s.Leap.Flag[m.Block] != 0;
    }
    if (!blockValid)
    {
      continue;
    }
    m.LoadCell();
    const uint16_t val = fixedpoint::Interpolate(m.Corners, m.Pos);
    if (!sample(val, m, color, &remaining))
    {
      break;
    }
  }
  fixedpoint::PixelValue(color, remaining, out);
}

// Their nearest-neighbour loop (...OneNN, ...OneSimpleNN): the voxel at
// pos >> 15; the helper moves the position only while k < numSteps - 1,
// so its last sample repeats the one before and the last position is
// never read. sample(val, the voxel, colour, remaining) as above.
template <class Sample>
void MarchNearest(const RayScene& s, int x, int y, uint16_t out[4], Sample sample)
{
  uint32_t pos[3], dir[3], numSteps;
  fixedpoint::ComputeRayInfo(s.Geometry, x, y, pos, dir, &numSteps);
  std::fill(out, out + 4, 0);
  if (numSteps == 0)
  {
    return;
  }
  FixedPointMarch m(s, pos, dir);
  size_t voxel = m.Voxel();
  bool blockValid = false;
  uint32_t color[3] = { 0, 0, 0 };
  uint16_t remaining = 0x7fff;
  for (uint32_t k = 0; k < numSteps; ++k)
  {
    if (k && k < numSteps - 1)
    {
      m.Step();
      voxel = m.Voxel();
    }
    if (m.EnteredBlock())
    {
      blockValid = s.Leap.Flag[m.Block] != 0;
    }
    if (!blockValid)
    {
      continue;
    }
    const uint32_t val = static_cast<uint16_t>(s.Index[voxel]);
    if (!sample(val, voxel, color, &remaining))
    {
      break;
    }
  }
  fixedpoint::PixelValue(color, remaining, out);
}

// One ray of the one-component trilinear composite helper.
void CastRay(const RayScene& s, int x, int y, uint16_t out[4])
{
  MarchTrilinear(s, x, y, out, [&s](uint32_t val, const FixedPointMarch&, uint32_t color[3], uint16_t* remaining) {
    return CompositeSample(s, val, color, remaining);
  });
}

// One ray of the composite helper's one-component nearest-neighbour loop.
void CastNearestRay(const RayScene& s, int x, int y, uint16_t out[4])
{
  MarchNearest(s, x, y, out, [&s](uint32_t val, size_t, uint32_t color[3], uint16_t* remaining) {
    return CompositeSample(s, val, color, remaining);
  });
}

// One sample of the composite shade helper, table index val: as
// CompositeSample, with the sample's colour shaded before it is blended
// (nearest: the voxel's normal; trilinear: the cell's 8 normals at the
// sample's weights).
bool ShadedSample(const RayScene& s, uint32_t val, const FixedPointMarch* cell, size_t voxel, uint32_t color[3],
  uint16_t* remaining)
{
  uint16_t tmp[4];
  tmp[3] = s.Tables.Opacity[val];
  if (!tmp[3])
  {
    return true;
  }
  fixedpoint::Premultiply(&s.Tables.Color[3 * static_cast<size_t>(val)], tmp[3], tmp);
  if (cell)
  {
    fixedpoint::ShadeSample(s.Shading, cell->NormalCorners, cell->Pos, tmp);
  }
  else
  {
    fixedpoint::ShadeSampleNearest(s.Shading, s.Normals[voxel], tmp);
  }
  return fixedpoint::Composite(color, remaining, tmp, tmp[3]);
}

// One ray of the composite shade helper's one-component trilinear loops
// (vtkFixedPointCompositeShadeHelperGenerateImageOne[Simple]Trilin): the
// unshaded loop's samples, each shaded.
void CastShadedRay(const RayScene& s, int x, int y, uint16_t out[4])
{
  MarchTrilinear(s, x, y, out, [&s](uint32_t val, const FixedPointMarch& m, uint32_t color[3], uint16_t* remaining) {
    return ShadedSample(s, val, &m, 0, color, remaining);
  });
}

// One ray of the composite shade helper's nearest-neighbour loops
// (...OneSimpleNN, ...OneNN): CastNearestRay's samples (the last one
// repeating the one before), each shaded with its voxel's normal.
void CastShadedNearestRay(const RayScene& s, int x, int y, uint16_t out[4])
{
  MarchNearest(s, x, y, out, [&s](uint32_t val, size_t voxel, uint32_t color[3], uint16_t* remaining) {
    return ShadedSample(s, val, nullptr, voxel, color, remaining);
  });
}

// CheckMIPMinMaxVolumeFlag: a block is visited when its flag is set and
// its index range can beat the extreme index so far.
bool ExtremeBlockValid(const RayScene& s, size_t block, uint16_t extreme, bool minimum)
{
  if (!s.Leap.Flag[block])
  {
    return false;
  }
  return minimum ? s.Leap.Min[block] < extreme : s.Leap.Max[block] > extreme;
}

// One ray of the MIP helper's one-component trilinear loops (Maximum or,
// with FlipMIPComparison, Minimum Intensity): the extreme interpolated
// index along the ray, looked up once. With the table's scale 1 and shift 0
// (...OneSimpleTrilin) a cell is interpolated only when its extreme corner
// beats the extreme so far, which can skip a sample whose rounded
// interpolation would have won (the 15-bit weights sum to less than 1).
void CastExtremeRay(const RayScene& s, int x, int y, bool minimum, uint16_t out[4])
{
  uint32_t pos[3], dir[3], numSteps;
  fixedpoint::ComputeRayInfo(s.Geometry, x, y, pos, dir, &numSteps);
  std::fill(out, out + 4, 0);
  if (numSteps == 0)
  {
    return;
  }
  const bool simple = s.Tables.Layout.Scale == 1.0f && s.Tables.Layout.Shift == 0.0f;
  FixedPointMarch m(s, pos, dir);
  bool blockValid = false, defined = false;
  uint16_t extreme = 0;
  uint32_t cornerExtreme = 0;
  auto beats = [minimum](uint32_t v, uint32_t e) { return minimum ? v < e : v > e; };
  for (uint32_t k = 0; k < numSteps; ++k)
  {
    if (k)
    {
      m.Step();
    }
    if (m.EnteredBlock())
    {
      blockValid = !defined || ExtremeBlockValid(s, m.Block, extreme, minimum);
    }
    if (!blockValid)
    {
      continue;
    }
    if (m.LoadCell() && simple)
    {
      cornerExtreme = m.Corners[0];
      for (int c = 1; c < 8; ++c)
      {
        cornerExtreme = beats(m.Corners[c], cornerExtreme) ? m.Corners[c] : cornerExtreme;
      }
    }
    if (simple && defined && !beats(cornerExtreme, extreme))
    {
      continue;
    }
    const uint16_t val = fixedpoint::Interpolate(m.Corners, m.Pos);
    if (!defined || beats(val, extreme))
    {
      extreme = val;
      defined = true;
    }
  }
  if (defined)
  {
    fixedpoint::ExtremePixel(s.Tables, extreme, out);
  }
}

// One ray of the MIP helper's one-component nearest-neighbour loop
// (...OneNN): the extreme voxel value (compared in the data's type) from
// the voxel at the first position on, its table index looked up once.
void CastExtremeNearestRay(const RayScene& s, int x, int y, bool minimum, uint16_t out[4])
{
  uint32_t pos[3], dir[3], numSteps;
  fixedpoint::ComputeRayInfo(s.Geometry, x, y, pos, dir, &numSteps);
  std::fill(out, out + 4, 0);
  if (numSteps == 0)
  {
    return;
  }
  FixedPointMarch m(s, pos, dir);
  size_t best = m.Voxel();
  bool blockValid = false;
  for (uint32_t k = 0; k < numSteps; ++k)
  {
    if (k)
    {
      m.Step();
    }
    if (m.EnteredBlock())
    {
      blockValid = ExtremeBlockValid(s, m.Block, static_cast<uint16_t>(s.Index[best]), minimum);
    }
    if (!blockValid)
    {
      continue;
    }
    const size_t voxel = m.Voxel();
    const double v = s.Job->Voxels[voxel], e = s.Job->Voxels[best];
    if (minimum ? v < e : v > e)
    {
      best = voxel;
    }
  }
  fixedpoint::ExtremePixel(s.Tables, static_cast<uint16_t>(s.Index[best]), out);
}

// The mapper's own loop for the job's modes.
void CastModesRay(const RayScene& s, int x, int y, uint16_t out[4])
{
  const RayModes& modes = s.Job->Modes;
  const bool nearest = modes.Interpolation == SampleInterpolation::Nearest;
  if (modes.Blend == BlendMode::MaximumIntensity || modes.Blend == BlendMode::MinimumIntensity)
  {
    const bool minimum = modes.Blend == BlendMode::MinimumIntensity;
    return nearest ? CastExtremeNearestRay(s, x, y, minimum, out) : CastExtremeRay(s, x, y, minimum, out);
  }
  if (s.Job->Shaded())
  {
    return nearest ? CastShadedNearestRay(s, x, y, out) : CastShadedRay(s, x, y, out);
  }
  return nearest ? CastNearestRay(s, x, y, out) : CastRay(s, x, y, out);
}

void CastRows(const RayScene& s, int first, int stride, FixedPointImage* image)
{
  const fixedpoint::RayGeometry& g = s.Geometry;
  for (int j = first; j < g.InUseSize[1]; j += stride)
  {
    for (int i = g.RowBounds[2 * j]; i <= g.RowBounds[2 * j + 1]; ++i)
    {
      const size_t p = 4 * (i + static_cast<size_t>(g.MemorySize[0]) * j);
      if (s.Job->Stages.AnyInLoop())
      {
        double value[4];
        CastStagedRay(s, i, j, &image->Pixels[p], value);
        if (!image->Values.empty())
        {
          std::copy(value, value + 4, &image->Values[p]);
        }
      }
      else
      {
        CastModesRay(s, i, j, &image->Pixels[p]);
      }
    }
  }
}

} // namespace

std::string RenderFixedPointRayImage(const FixedPointJob& job, FixedPointImage* image)
{
  std::string error = CheckJob(job);
  RayScene s;
  s.Job = &job;
  if (error.empty())
  {
    error = CheckFixedPointStages(job);
  }
  if (error.empty())
  {
    error = BuildFixedPointTables(job, &s.Tables);
  }
  if (!error.empty())
  {
    return error;
  }
  if (job.Shaded())
  {
    error = CheckFixedPointLighting(job.Lighting);
    if (!error.empty())
    {
      return error;
    }
    FixedPointGradientJob gradients;
    gradients.Voxels = &job.Voxels;
    std::copy(job.Dimensions, job.Dimensions + 3, gradients.Dimensions);
    std::copy(job.Spacing, job.Spacing + 3, gradients.Spacing);
    std::copy(job.Range, job.Range + 2, gradients.Range);
    gradients.Estimator = job.GradientEstimator;
    gradients.Threads = job.GradientThreads;
    EncodeFixedPointNormals(gradients, &s.Normals);
    EncodedShadingTables shading;
    BuildEncodedShadingTables(job.Lighting, &shading);
    ToFixedPointShadingTables(shading, &s.Shading);
  }
  const bool doubleArithmetic = job.Kind == ScalarKind::Other && job.DoubleScalars;
  s.Index.resize(job.Voxels.size());
  for (size_t i = 0; i < job.Voxels.size(); ++i)
  {
    s.Index[i] = fixedpoint::ScalarIndex(job.Voxels[i], s.Tables.Layout, doubleArithmetic);
  }
  *image = FixedPointImage();
  image->ViewportSize[0] = job.Width;
  image->ViewportSize[1] = job.Height;
  if (!fixedpoint::SetupGeometry(job, &s.Geometry))
  {
    return ""; // outside the view: nothing drawn
  }
  s.Factor = fixedpoint::ToFloat(job.SampleDistance) / job.ScalarOpacityUnitDistance;
  if (job.Stages.AnyInLoop())
  {
    BuildStagedSpaceLeap(&s);
  }
  else
  {
    BuildSpaceLeap(job, s.Index, s.Tables.Opacity, &s.Leap);
  }
  const fixedpoint::RayGeometry& g = s.Geometry;
  std::copy(g.Origin, g.Origin + 2, image->Origin);
  std::copy(g.InUseSize, g.InUseSize + 2, image->InUseSize);
  std::copy(g.MemorySize, g.MemorySize + 2, image->MemorySize);
  image->Drawn = true;
  image->Pixels.assign(4 * static_cast<size_t>(g.MemorySize[0]) * g.MemorySize[1], 0);
  if (job.Stages.ExactArithmetic)
  {
    image->Values.assign(image->Pixels.size(), 0.0);
  }
  int threads = job.Threads > 0 ? job.Threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::max(1, std::min(threads, std::max(1, g.InUseSize[1])));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
  {
    pool.emplace_back(CastRows, std::cref(s), t, threads, image);
  }
  CastRows(s, 0, threads, image);
  for (std::thread& t : pool)
  {
    t.join();
  }
  return "";
}

std::string RenderFixedPointImage(const FixedPointJob& job, double* rgba)
{
  FixedPointImage image;
  const std::string error = RenderFixedPointRayImage(job, &image);
  if (error.empty() && job.Stages.FloatOutput)
  {
    WriteFixedPointRays(image, job.Width, job.Height, rgba);
  }
  else if (error.empty())
  {
    DisplayFixedPointImage(image, job.Width, job.Height, rgba);
  }
  return error;
}

void WriteFixedPointRays(const FixedPointImage& im, int width, int height, double* rgba)
{
  std::fill(rgba, rgba + 4 * static_cast<size_t>(width) * height, 0.0);
  if (!im.Drawn)
  {
    return;
  }
  const size_t m = static_cast<size_t>(im.MemorySize[0]);
  for (int j = 0; j < im.InUseSize[1] && im.Origin[1] + j < height; ++j)
  {
    for (int i = 0; i < im.InUseSize[0] && im.Origin[0] + i < width; ++i)
    {
      const size_t src = 4 * (i + m * j);
      double* dst = &rgba[4 * (im.Origin[0] + i + static_cast<size_t>(width) * (im.Origin[1] + j))];
      for (int c = 0; c < 4; ++c)
      {
        dst[c] = im.Values.empty() ? im.Pixels[src + c] / 32767.0 : im.Values[src + c];
      }
    }
  }
}

namespace
{

// llvmpipe's plane equation of a texture coordinate across the quad
// (lp_state_setup.c calc_coef4 for either triangle, which give the same
// plane): gradient along the axis from the vertices [x0, x1] x [y0, y1]
// carrying [t0, t1], the value at the window origin with the half-pixel
// centre folded in, then t = dtdp * p + a0 at integer pixel p. (Measured:
// the product and sum are not fused here, 2 pixels in 400000 differ from
// the real llvmpipe with this form against 12 with a fused one.)
struct QuadPlane
{
  float Gradient;
  float Origin;
};
QuadPlane QuadCoordinatePlane(float t0, float t1, float x0, float x1, float y0, float y1, bool alongX)
{
  const float ooa = 1.0f / ((x0 - x1) * (y1 - y0));
  QuadPlane q;
  q.Gradient = alongX ? (t0 - t1) * ((y1 - y0) * ooa) : (t1 - t0) * ((x0 - x1) * ooa);
  q.Origin = t0 - q.Gradient * ((alongX ? x0 : y0) - 0.5f);
  return q;
}

} // namespace

void DisplayFixedPointImage(const FixedPointImage& im, int width, int height, double* rgba)
{
  std::fill(rgba, rgba + 4 * static_cast<size_t>(width) * height, 0.0);
  if (!im.Drawn || im.InUseSize[0] <= 0 || im.InUseSize[1] <= 0)
  {
    return;
  }
  // The quad (vtkOpenGLRayCastImageDisplayHelper::RenderTextureInternal):
  // texture coordinates from the first to the last in-use texel centre,
  // vertices over the in-use pixels, NDC then the viewport transform.
  float t0[2], t1[2], x0[2], x1[2];
  for (int a = 0; a < 2; ++a)
  {
    const float offset = fixedpoint::ToFloat(.5 / static_cast<float>(im.MemorySize[a]));
    t0[a] = fixedpoint::ToFloat(0.0 + offset);
    t1[a] = static_cast<float>(im.InUseSize[a]) / static_cast<float>(im.MemorySize[a]) - offset;
    const int vp = im.ViewportSize[a];
    const float n0 = 2.0f * im.Origin[a] / vp - 1.0f;
    const float n1 = 2.0f * (im.Origin[a] + im.InUseSize[a]) / vp - 1.0f;
    const float half = 0.5f * static_cast<float>(a ? height : width);
    x0[a] = n0 * half + half;
    x1[a] = n1 * half + half;
  }
  const QuadPlane qx = QuadCoordinatePlane(t0[0], t1[0], x0[0], x1[0], x0[1], x1[1], true);
  const QuadPlane qy = QuadCoordinatePlane(t0[1], t1[1], x0[0], x1[0], x0[1], x1[1], false);
  const float texelScale = fixedpoint::ToFloat(1.0 / 65535.0);
  for (int py = 0; py < height; ++py)
  {
    if (py + 0.5f < x0[1] || py + 0.5f >= x1[1])
    {
      continue;
    }
    int j0, j1;
    float wy;
    LinearTexel(qy.Gradient * static_cast<float>(py) + qy.Origin, im.MemorySize[1], &j0, &j1, &wy);
    for (int px = 0; px < width; ++px)
    {
      if (px + 0.5f < x0[0] || px + 0.5f >= x1[0])
      {
        continue;
      }
      int i0, i1;
      float wx;
      LinearTexel(qx.Gradient * static_cast<float>(px) + qx.Origin, im.MemorySize[0], &i0, &i1, &wx);
      const size_t m = static_cast<size_t>(im.MemorySize[0]);
      const uint16_t* a = &im.Pixels[4 * (i0 + m * j0)];
      const uint16_t* b = &im.Pixels[4 * (i1 + m * j0)];
      const uint16_t* c = &im.Pixels[4 * (i0 + m * j1)];
      const uint16_t* d = &im.Pixels[4 * (i1 + m * j1)];
      for (int ch = 0; ch < 4; ++ch)
      {
        const float ta = a[ch] * texelScale, tb = b[ch] * texelScale;
        const float tc = c[ch] * texelScale, td = d[ch] * texelScale;
        const float lo = LerpTexel(wx, ta, tb);
        const float hi = LerpTexel(wx, tc, td);
        const float v = LerpTexel(wy, lo, hi) * 2.0f; // the shader's scale
        // Blend ONE, ONE_MINUS_SRC_ALPHA over 0: the source in unorm8
        // (llvmpipe: x * 255.0f, rounded to nearest even).
        const float k = std::nearbyint(std::min(std::max(v * 255.0f, 0.0f), 255.0f));
        rgba[4 * (px + static_cast<size_t>(width) * py) + ch] = k / 255.0;
      }
    }
  }
}

} // namespace pipeline
} // namespace pdvr
