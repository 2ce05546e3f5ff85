// The vtk-gpu emulation (Base/Pipeline): the texture unit's formulas on
// hand-computed cases (linear and nearest), VTK's table rules per blend
// mode, the ray loop's sample count and termination, each blend mode's
// arithmetic on one hand-computed ray, the framebuffer and IceT blend, the
// profile names and overrides, and the ray loop with MPFR against the fast
// kernels (the same bits) on random scenes in several formats, blend modes
// and both interpolations, unlit and lit (the shader's headlight and
// light-list models, and the profile's exact shading).
#include "BoxRasterizer.h"
#include "GpuRayCaster.h"
#include "GpuTexturing.h"
#include "ImageOutput.h"
#include "MpfrArithmetic.h"
#include "PipelineProfile.h"
#include "RayModes.h"
#include "TestHarness.h"
#include "TextureFilter.h"

#include <mpfr.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

using namespace pdvr;
using namespace pdvr::pipeline;

namespace
{
void TextureUnit()
{
  // llvmpipe's 8-bit path: two texels 0 and 255 along x (centres at 0.25 and 0.75).
  const int dims[3] = { 2, 1, 1 };
  const double range[2] = { 0.0, 255.0 };
  const double up[2] = { 0.0, 255.0 }, down[2] = { 255.0, 0.0 };
  VolumeTexture t8;
  PDVR_CHECK(t8.Build(up, dims, ScalarKind::UInt8, range, VolumeStorage::Unorm8, TextureFilter::Unorm8Integer).empty());
  const float third = static_cast<float>(1.0 / 255.0);
  const float mid[3] = { 0.5f, 0.5f, 0.5f }, at03[3] = { 0.3f, 0.5f, 0.5f }, centre0[3] = { 0.25f, 0.5f, 0.5f };
  PDVR_CHECK_EQ(t8.Fetch(mid), 128.0f * third);    // (128 * 255 + 128) >> 8 = 128, not 127.5
  PDVR_CHECK_EQ(t8.Fetch(at03), 26.0f * third);    // weight round(153.6) - 128 = 26
  PDVR_CHECK_EQ(t8.Fetch(centre0), 0.0f);
  VolumeTexture t8down;
  t8down.Build(down, dims, ScalarKind::UInt8, range, VolumeStorage::Unorm8, TextureFilter::Unorm8Integer);
  PDVR_CHECK_EQ(t8down.Fetch(at03), 229.0f * third); // 255 + floor((-6630 + 128) / 256) = 255 - 26
  // VTK's scale for 8-bit data divides by 256 where GL divided by 255.
  PDVR_CHECK_EQ(t8.Scale, static_cast<float>(256.0 / 255.0));
  PDVR_CHECK_EQ(t8.Bias, 0.0f);
  PDVR_CHECK(t8.ScaleInShader);

  // The float path: fused lerps, clamped to the edge texels.
  const double ramp[2] = { 0.0, 1.0 };
  const double unit[2] = { 0.0, 1.0 };
  VolumeTexture tf;
  PDVR_CHECK(tf.Build(ramp, dims, ScalarKind::Float32, unit, VolumeStorage::Fp32, TextureFilter::FloatFused).empty());
  const float at09[3] = { 0.9f, 0.5f, 0.5f }, at0[3] = { 0.0f, 0.5f, 0.5f };
  PDVR_CHECK_EQ(tf.Fetch(mid), 0.5);
  PDVR_CHECK_EQ(tf.Fetch(at09), 1.0);
  PDVR_CHECK_EQ(tf.Fetch(at0), 0.0);
  // 16-bit data: 1/65536 against GL's 1/65535.
  const double range16[2] = { 0.0, 65535.0 };
  VolumeTexture t16;
  t16.Build(up, dims, ScalarKind::UInt16, range16, VolumeStorage::Unorm16, TextureFilter::FloatFused);
  PDVR_CHECK_EQ(t16.Scale, static_cast<float>(65536.0 / 65535.0));
  // The 8-bit filter needs 8-bit texels.
  VolumeTexture wrong;
  PDVR_CHECK(PdvrHas(wrong.Build(ramp, dims, ScalarKind::Float32, unit, VolumeStorage::Fp32,
    TextureFilter::Unorm8Integer), "needs unorm8 storage"));
  // Exact storage interpolates the data in binary64 and normalizes it.
  VolumeTexture exact;
  exact.Build(up, dims, ScalarKind::UInt8, range, VolumeStorage::Exact, TextureFilter::Exact);
  const double p03[3] = { 0.3, 0.5, 0.5 };
  PDVR_CHECK_NEAR(exact.FetchExact(p03), 0.1, 1e-15);
}

void NearestTextureUnit()
{
  // The texel under u: trunc(u * size) in float, clamped to the edge.
  PDVR_CHECK_EQ(NearestTexel(0.49f, 2), 0);
  PDVR_CHECK_EQ(NearestTexel(0.5f, 2), 1); // exactly on the texel edge: the upper texel
  PDVR_CHECK_EQ(NearestTexel(-0.3f, 2), 0);
  PDVR_CHECK_EQ(NearestTexel(1.0f, 2), 1);
  PDVR_CHECK_EQ(NearestTexel(std::nanf(""), 4), 0);
  PDVR_CHECK_EQ(NearestTexel(1e30f, 4), 0); // beyond int: x86's integer indefinite, then the clamp
  const int dims[3] = { 2, 1, 1 };
  const double range[2] = { 0.0, 255.0 };
  const double up[2] = { 0.0, 255.0 };
  VolumeTexture t8;
  PDVR_CHECK(t8.Build(up, dims, ScalarKind::UInt8, range, VolumeStorage::Unorm8, TextureFilter::Unorm8Integer,
    SampleInterpolation::Nearest).empty());
  const float at03[3] = { 0.3f, 0.5f, 0.5f }, at07[3] = { 0.7f, 0.5f, 0.5f };
  PDVR_CHECK_EQ(t8.Fetch(at03), 0.0);                                     // linear: 26 / 255
  PDVR_CHECK_EQ(t8.Fetch(at07), 255.0f * static_cast<float>(1.0 / 255.0)); // the byte as the float path reads it
  const double ramp[2] = { 0.25, 0.75 }, unit[2] = { 0.0, 1.0 };
  VolumeTexture tf;
  tf.Build(ramp, dims, ScalarKind::Float32, unit, VolumeStorage::Fp32, TextureFilter::FloatFused,
    SampleInterpolation::Nearest);
  PDVR_CHECK_EQ(tf.Fetch(at03), 0.25);
  PDVR_CHECK_EQ(tf.Fetch(at07), 0.75);
  // Exact storage: the binary64 voxel at floor(p n), normalized.
  VolumeTexture exact;
  exact.Build(up, dims, ScalarKind::UInt8, range, VolumeStorage::Exact, TextureFilter::Exact,
    SampleInterpolation::Nearest);
  const double p07[3] = { 0.7, 0.5, 0.5 }, p03[3] = { 0.3, 0.5, 0.5 };
  PDVR_CHECK_EQ(exact.FetchExact(p07), 1.0);
  PDVR_CHECK_EQ(exact.FetchExact(p03), 0.0);
}

void Tables()
{
  const std::vector<float> opacity = { 0.0f, 0.5f, 1.0f }, colour = { 0, 0, 0, 0.5f, 0.5f, 0.5f, 1, 1, 1 };
  const double range[2] = { 0.0, 1.0 };
  FunctionTables t;
  PDVR_CHECK(t.Build(opacity, colour, nullptr, 1.0, 1.0, range).empty());
  double a = -1.0;
  t.Lookup(1.5 / 3.0, &a); // texel centre 1
  PDVR_CHECK_EQ(a, 0.5);
  t.Lookup(0.0, &a);
  PDVR_CHECK_EQ(a, 0.0);
  t.Lookup(1.0, &a); // clamped to the last texel
  PDVR_CHECK_EQ(a, 1.0);
  t.Lookup(-3.0, &a);
  PDVR_CHECK_EQ(a, 0.0);
  double rgb[3];
  t.LookupColour(0.5, rgb);
  PDVR_CHECK_EQ(rgb[1], 0.5);
  // Opacity corrected on the CPU in binary64, stored as float; entries at or
  // below 0.0001 kept.
  const std::vector<float> small = { 0.00005f, 0.5f };
  FunctionTables c;
  c.Build(small, { 0, 0, 0, 1, 1, 1 }, nullptr, 0.5, 1.0, range);
  c.Lookup(0.0, &a);
  PDVR_CHECK_EQ(a, 0.00005f);
  c.Lookup(1.0, &a);
  PDVR_CHECK_EQ(a, static_cast<float>(1.0 - std::pow(0.5, 0.5)));
  // Additive: scaled by d / unit (in binary64, stored as float), the same
  // threshold; the other modes: as sampled.
  FunctionTables add;
  add.Build(small, { 0, 0, 0, 1, 1, 1 }, nullptr, 0.5, 1.0, range, BlendMode::Additive);
  add.Lookup(0.0, &a);
  PDVR_CHECK_EQ(a, 0.00005f);
  add.Lookup(1.0, &a);
  PDVR_CHECK_EQ(a, 0.25);
  for (BlendMode b : { BlendMode::MaximumIntensity, BlendMode::MinimumIntensity, BlendMode::AverageIntensity,
         BlendMode::Isosurface })
  {
    FunctionTables raw;
    raw.Build(small, { 0, 0, 0, 1, 1, 1 }, nullptr, 0.5, 1.0, range, b);
    raw.Lookup(1.0, &a);
    PDVR_CHECK_EQ(a, 0.5);
  }
  // Nearest: texel trunc(u W), no lerp (linear gives 0.25 half-way between
  // the texel centres of 0 and 0.5).
  FunctionTables nearest;
  nearest.Build(opacity, colour, nullptr, 1.0, 1.0, range, BlendMode::MaximumIntensity, SampleInterpolation::Nearest);
  nearest.Lookup(0.32, &a);
  PDVR_CHECK_EQ(a, 0.0);
  nearest.Lookup(0.34, &a);
  PDVR_CHECK_EQ(a, 0.5);
  t.Lookup(1.0 / 3.0, &a);
  PDVR_CHECK_NEAR(a, 0.25, 1e-6);
  // Exact functions: Additive scales, Maximum leaves them.
  TransferFunctions f;
  f.Opacity.X = { 0.0, 1.0 };
  f.Opacity.Y = { 0.0, 0.8 };
  f.Colour.assign(3, f.Opacity);
  FunctionTables exactAdd, exactMax;
  exactAdd.Build({}, {}, &f, 0.5, 1.0, range, BlendMode::Additive);
  exactMax.Build({}, {}, &f, 0.5, 1.0, range, BlendMode::MaximumIntensity);
  exactAdd.Lookup(0.5, &a);
  PDVR_CHECK_EQ(a, 0.2);
  exactMax.Lookup(0.5, &a);
  PDVR_CHECK_EQ(a, 0.4);
  PDVR_CHECK(PdvrHas(c.Build(small, { 0, 0 }, nullptr, 0.5, 1.0, range), "not RGB"));
  PDVR_CHECK(PdvrHas(c.Build(small, colour, nullptr, 0.0, 1.0, range), "must be positive"));
  // VTK's width: at least 1024, a power of two, at most the GL maximum.
  PDVR_CHECK_EQ(VtkGpuTableWidth(1), 1024);
  PDVR_CHECK_EQ(VtkGpuTableWidth(-1), 1024);
  PDVR_CHECK_EQ(VtkGpuTableWidth(1025), 2048);
  PDVR_CHECK_EQ(VtkGpuTableWidth(5000, 4096), 4096);
}

// A unit-spaced 5^3 volume at the origin, one sample per voxel.
GridGeometry Cube5()
{
  GridGeometry g;
  g.Dimensions[0] = g.Dimensions[1] = g.Dimensions[2] = 5;
  g.StepWorld = 1.0;
  return g;
}

// A parallel view along -z centred on (x, y), half height `scale`.
CameraModel AlongMinusZ(double x, double y, double scale)
{
  CameraModel cam;
  cam.Parallel = true;
  cam.ParallelScale = scale;
  cam.Position[0] = cam.FocalPoint[0] = x;
  cam.Position[1] = cam.FocalPoint[1] = y;
  cam.Position[2] = 10.0;
  return cam;
}

// A 5^3 volume seen along -z by one parallel ray through (2, 2): entry at
// index z = 4, s = 1, first sample one step in, so samples at z = 3, 2, 1, 0.
GpuJob OneRayJob(const std::vector<double>& voxels, const std::vector<float>& opacity, RayGenerator** rays)
{
  *rays = new RayGenerator(AlongMinusZ(2.0, 2.0, 0.5), Cube5(), 1, 1);
  GpuJob job;
  job.Rays = *rays;
  job.Volume.Values = voxels.data();
  job.Volume.Dimensions[0] = job.Volume.Dimensions[1] = job.Volume.Dimensions[2] = 5;
  job.Volume.Kind = ScalarKind::Float32;
  job.Volume.Range[0] = 0.0;
  job.Volume.Range[1] = 1.0;
  job.Tables.Opacity = opacity;
  job.Tables.Colour.assign(3 * opacity.size(), 1.0f);
  std::string err;
  ProfileByName("vtk-gpu", &job.Profile, &err);
  job.Profile.OutputBits = 0;
  job.Width = job.Height = 1;
  job.Threads = 1;
  return job;
}

void RayLoop()
{
  const std::vector<double> voxels(125, 0.5);
  RayGenerator* rays = nullptr;
  GpuJob job = OneRayJob(voxels, { 0.25f, 0.25f }, &rays);
  double rgba[4];
  GpuStatistics st;
  PDVR_CHECK(RenderGpuImage(job, rgba, &st).empty());
  PDVR_CHECK_EQ(st.Samples, 4);
  PDVR_CHECK_EQ(rgba[3], 0.68359375); // 1 - 0.75^4, exact in float
  PDVR_CHECK_EQ(rgba[0], 0.68359375);
  job.Profile.OutputBits = 8;
  RenderGpuImage(job, rgba, &st);
  PDVR_CHECK_EQ(rgba[3], 174.0 / 255.0); // nearbyint(174.32)
  // Early termination once alpha exceeds 1 - 1/255: 0.9, 0.99, 0.999.
  delete rays;
  job = OneRayJob(voxels, { 0.9f, 0.9f }, &rays);
  RenderGpuImage(job, rgba, &st);
  PDVR_CHECK_EQ(st.Samples, 3);
  // Bad jobs.
  GpuJob empty;
  PDVR_CHECK(PdvrHas(RenderGpuImage(empty, rgba), "incomplete"));
  job.Profile.TableWidth = -1;
  PDVR_CHECK(PdvrHas(RenderGpuImage(job, rgba), "exact table needs"));
  delete rays;
}

// The blend modes on one hand-computed ray: OneRayJob's ray with Nearest
// interpolation (texel centres, so each sample is its voxel: 0.45, 0.75,
// 0.25, 0.15 at z = 3, 2, 1, 0, and u = texel since the float range is
// [0, 1]) and ten-entry tables read at trunc(10 u): opacity i / 20, colour
// (i / 10, 1, 0.5). Every expected value is the shader's float arithmetic
// written out.
void BlendModes()
{
  const float planes[5] = { 0.15f, 0.25f, 0.75f, 0.45f, 0.95f };
  std::vector<double> voxels(125);
  for (size_t i = 0; i < voxels.size(); ++i)
  {
    voxels[i] = planes[i / 25];
  }
  std::vector<float> opacity, colour;
  for (int i = 0; i < 10; ++i)
  {
    opacity.push_back(static_cast<float>(i / 20.0));
    colour.insert(colour.end(), { static_cast<float>(i / 10.0), 1.0f, 0.5f });
  }
  RayGenerator* rays = nullptr;
  GpuJob job = OneRayJob(voxels, opacity, &rays);
  job.Tables.Colour = colour;
  job.Modes.Interpolation = SampleInterpolation::Nearest;
  const float a[10] = { 0.0f, 0.05f, 0.1f, 0.15f, 0.2f, 0.25f, 0.3f, 0.35f, 0.4f, 0.45f };
  double rgba[4];
  GpuStatistics st;
  auto render = [&](BlendMode b) {
    job.Modes.Blend = b;
    const std::string err = RenderGpuImage(job, rgba, &st);
    PDVR_CHECK(err.empty());
    PDVR_CHECK_EQ(st.Samples, 4);
  };
  // Maximum: the largest sample, 0.75, classified once (table entry 7):
  // rgb = colour * a, alpha = a.
  render(BlendMode::MaximumIntensity);
  PDVR_CHECK_EQ(rgba[0], 0.7f * a[7]);
  PDVR_CHECK_EQ(rgba[1], a[7]);
  PDVR_CHECK_EQ(rgba[2], 0.5f * a[7]);
  PDVR_CHECK_EQ(rgba[3], a[7]);
  // Minimum: 0.15, entry 1.
  render(BlendMode::MinimumIntensity);
  PDVR_CHECK_EQ(rgba[0], 0.1f * a[1]);
  PDVR_CHECK_EQ(rgba[3], a[1]);
  // Additive: sum of a u, the table scaled by d / unit = 1 / 2, front to
  // back (0.45, 0.75, 0.25, 0.15), grey with alpha 1.
  job.UnitDistance = 2.0;
  render(BlendMode::Additive);
  float sum = 0.0f;
  const float samples[4] = { 0.45f, 0.75f, 0.25f, 0.15f };
  const int entries[4] = { 4, 7, 2, 1 };
  for (int k = 0; k < 4; ++k)
  {
    const float scaled = static_cast<float>(static_cast<double>(a[entries[k]]) * 0.5);
    const float term = scaled * samples[k];
    sum = sum + term;
  }
  PDVR_CHECK_EQ(rgba[0], sum);
  PDVR_CHECK_EQ(rgba[2], sum);
  PDVR_CHECK_EQ(rgba[3], 1.0);
  job.UnitDistance = 1.0;
  // Average over the samples whose data value lies in [0.2, 0.8] (the
  // intensity lo + (hi - lo) u is u here): 0.45, 0.75, 0.25, unscaled
  // opacity, divided by 3.
  job.Modes.AverageRange[0] = 0.8; // VTK orders the range itself
  job.Modes.AverageRange[1] = 0.2;
  render(BlendMode::AverageIntensity);
  sum = 0.0f;
  for (int k = 0; k < 3; ++k)
  {
    const float term = a[entries[k]] * samples[k];
    sum = sum + term;
  }
  PDVR_CHECK_EQ(rgba[0], sum / 3.0f);
  PDVR_CHECK_EQ(rgba[3], 1.0);
  // No sample in the range: the fragment is discarded.
  job.Modes.AverageRange[0] = 0.9;
  job.Modes.AverageRange[1] = 1.0;
  render(BlendMode::AverageIntensity);
  PDVR_CHECK(rgba[0] == 0.0 && rgba[3] == 0.0);
  // Isosurface at 0.55 and 0.35 (given unsorted): the first sample (0.45)
  // finds its interval, 0.75 crosses 0.55, 0.25 crosses 0.55 again, 0.15
  // crosses 0.35; each crossing is its iso-value classified (entries 5, 5,
  // 3, uncorrected) and blended front to back.
  job.Modes.IsoValues = { 0.55, 0.35 };
  render(BlendMode::Isosurface);
  float c[3] = { 0.0f, 0.0f, 0.0f }, alpha = 0.0f;
  const int crossed[3] = { 5, 5, 3 };
  for (int entry : crossed)
  {
    const float t = 1.0f - alpha;
    const float src[3] = { static_cast<float>(entry / 10.0) * a[entry], 1.0f * a[entry], 0.5f * a[entry] };
    for (int k = 0; k < 3; ++k)
    {
      const float term = t * src[k];
      c[k] = term + c[k];
    }
    const float term = t * a[entry];
    alpha = term + alpha;
  }
  PDVR_CHECK_EQ(rgba[0], c[0]);
  PDVR_CHECK_EQ(rgba[1], c[1]);
  PDVR_CHECK_EQ(rgba[3], alpha);
  // One iso-value above every sample: no crossing, nothing drawn; none at
  // all: VTK's mapper draws nothing and casts no ray.
  job.Modes.IsoValues = { 0.9 };
  render(BlendMode::Isosurface);
  PDVR_CHECK(rgba[0] == 0.0 && rgba[3] == 0.0);
  job.Modes.IsoValues.clear();
  PDVR_CHECK(RenderGpuImage(job, rgba, &st).empty());
  PDVR_CHECK(st.Samples == 0 && rgba[3] == 0.0);
  // Composite with Nearest: the four samples' corrected opacities (d / unit
  // = 1: as sampled) blended front to back.
  render(BlendMode::Composite);
  alpha = 0.0f;
  for (int entry : entries)
  {
    const float term = (1.0f - alpha) * a[entry];
    alpha = term + alpha;
  }
  PDVR_CHECK_EQ(rgba[3], alpha);
  // Slice and unknown modes are refused by name; the fixed-point family
  // refuses Average Intensity and Isosurface.
  job.Modes.Blend = static_cast<BlendMode>(6);
  PDVR_CHECK(PdvrHas(RenderGpuImage(job, rgba), "blend mode 6"));
  PDVR_CHECK(BlendModeRefusal(PipelineProfile::Family::VtkGpu, BlendMode::Isosurface).empty());
  PDVR_CHECK(PdvrHas(BlendModeRefusal(PipelineProfile::Family::VtkFixedPoint, BlendMode::AverageIntensity),
    "does not render the average"));
  PDVR_CHECK(PdvrHas(BlendModeRefusal(PipelineProfile::Family::VtkFixedPoint, BlendMode::Isosurface),
    "does not render the isosurface"));
  PDVR_CHECK(BlendModeRefusal(PipelineProfile::Family::VtkFixedPoint, BlendMode::Additive).empty());
  delete rays;
}

// The box's coverage: a 5^3 box seen along -z by a 10 x 10 parallel view
// of scale 5 (one pixel per voxel), the box's window outline [3, 7]^2
// (snapped: 640 .. 1664 in 1/256 pixel after the half-pixel offset): the
// pixels 3..6 on each axis. Shifted by half a pixel, [3.5, 7.5]^2, the
// outline passes through pixel centres: the left and the top edge keep
// theirs (columns 3..6, rows 4..7).
void Coverage()
{
  const GridGeometry g = Cube5();
  const RayGenerator rays(AlongMinusZ(2.0, 2.0, 5.0), g, 10, 10);
  const BoxRasterizer box(rays);
  PDVR_CHECK(box.Rasterized());
  int covered = 0;
  for (int j = 0; j < 10; ++j)
  {
    for (int i = 0; i < 10; ++i)
    {
      const bool inside = i >= 3 && i <= 6 && j >= 3 && j <= 6;
      covered += box.Covered(i, j);
      PDVR_CHECK(box.Covered(i, j) == inside);
      PDVR_CHECK((rays.Ray(i, j).Samples > 0) == inside);
    }
  }
  PDVR_CHECK_EQ(covered, 16);
  const RayGenerator shifted(AlongMinusZ(1.5, 1.5, 5.0), g, 10, 10);
  const BoxRasterizer onEdges(shifted);
  PDVR_CHECK(onEdges.Covered(3, 4) && onEdges.Covered(6, 7) && onEdges.Covered(3, 7));
  PDVR_CHECK(!onEdges.Covered(7, 4) && !onEdges.Covered(3, 3) && !onEdges.Covered(2, 5));
  // A camera inside the box: VTK clips the box by the near plane, which is
  // not emulated; the rays decide.
  CameraModel inside;
  inside.Position[0] = inside.Position[1] = inside.Position[2] = 2.0;
  inside.FocalPoint[0] = inside.FocalPoint[1] = 2.0;
  PDVR_CHECK(!BoxRasterizer(RayGenerator(inside, g, 4, 4)).Rasterized());
  // A fragment whose exact ray misses: the box's outline at x = 2.501, just
  // right of pixel 2's centre, snaps to 512 = 256 * 2, so the left edge
  // takes that centre; the ray, parallel to the face 0.001 voxel outside
  // it, never leaves the texture along x and takes its four samples from
  // the edge texels (clamped): 1 - 0.75^4.
  const RayGenerator graze(AlongMinusZ(2.499, 2.0, 5.0), g, 10, 10);
  PDVR_CHECK(graze.Ray(2, 5).Samples == 0 && BoxRasterizer(graze).Covered(2, 5));
  const std::vector<double> voxels(125, 0.5);
  RayGenerator* unused = nullptr;
  GpuJob job = OneRayJob(voxels, { 0.25f, 0.25f }, &unused);
  delete unused;
  job.Rays = &graze;
  job.Width = job.Height = 10;
  job.Volume.Kind = ScalarKind::Float32;
  std::vector<double> rgba(400);
  GpuStatistics st;
  PDVR_CHECK(RenderGpuImage(job, rgba.data(), &st).empty());
  PDVR_CHECK_EQ(rgba[4 * (5 * 10 + 2) + 3], 0.68359375);
  PDVR_CHECK_EQ(rgba[4 * (5 * 10 + 1) + 3], 0.0); // not covered
}

void Output()
{
  PDVR_CHECK_EQ(ToUnorm8(-0.5), 0);
  PDVR_CHECK_EQ(ToUnorm8(2.0), 255);
  PDVR_CHECK_EQ(ToUnorm8(0.5), 128); // 127.5 rounds to even
  PDVR_CHECK_EQ(ToUnorm8(1.5 / 255.0), 2);
  // IceT's over: back * (255 - a) / 255 truncated, plus front.
  const std::uint8_t front[4] = { 100, 50, 0, 128 };
  std::uint8_t back[4] = { 200, 200, 200, 255 };
  BlendOverUbyte(front, back);
  PDVR_CHECK_EQ(back[0], 100 + (200 * 127) / 255); // 100 + 99
  PDVR_CHECK_EQ(back[3], 255);
  const std::vector<std::vector<std::uint8_t>> images = { { 10, 10, 10, 10 }, { 0, 0, 0, 0 }, { 255, 0, 0, 255 } };
  const std::vector<std::uint8_t> c = CompositeFrontToBack(images);
  PDVR_CHECK_EQ(c[0], 10 + (255 * 245) / 255);
  PDVR_CHECK_EQ(c[1], 10);
}

void Profiles()
{
  PipelineProfile p;
  std::string err;
  PDVR_CHECK(ProfileByName("vtk-gpu", &p, &err) && p.RayLoop.Precision == 24 && p.OutputBits == 8);
  PDVR_CHECK(ProfileByName("paraview-icet-4", &p, &err) && p.Ranks == 4);
  PDVR_CHECK(ProfileByName("vtk-fixed-point", &p, &err) && p.Renderer == PipelineProfile::Family::VtkFixedPoint);
  PDVR_CHECK(!ProfileByName("paraview-icet-0", &p, &err) && PdvrHas(err, "number of ranks"));
  PDVR_CHECK(!ProfileByName("ospray", &p, &err) && PdvrHas(err, "vtk-fixed-point"));
  ProfileByName("vtk-gpu", &p, &err);
  PDVR_CHECK(ApplyOverrides("table=4096,arithmetic=fp16,output=float,storage=exact,s=4", &p, &err));
  PDVR_CHECK(p.TableWidth == 4096 && p.RayLoop.Precision == 11 && p.OutputBits == 0 &&
    p.Storage == VolumeStorage::Exact && p.SamplesPerVoxel == 4.0);
  PDVR_CHECK(PdvrHas(Describe(p), "table=4096,arithmetic=fp16,output=float"));
  const PipelineProfile kept = p;
  PDVR_CHECK(!ApplyOverrides("table=4096,table=1", &p, &err) && PdvrHas(err, "table '1'"));
  PDVR_CHECK(p.TableWidth == kept.TableWidth); // a refused list changes nothing
  PDVR_CHECK(!ApplyOverrides("bogus=1", &p, &err) && PdvrHas(err, "unknown profile stage 'bogus'"));
  PDVR_CHECK(!ApplyOverrides("storage", &p, &err) && PdvrHas(err, "key=value"));
  PDVR_CHECK(!ApplyOverrides("arithmetic=fp12", &p, &err) && PdvrHas(err, "not a format"));
  PDVR_CHECK(!ApplyOverrides("output=16", &p, &err) && PdvrHas(err, "8 or float"));
  // A custom ray-loop format, as the landscape filter sweeps p.
  PDVR_CHECK(ApplyOverrides("arithmetic=13:-20:20:sub", &p, &err));
  PDVR_CHECK(p.RayLoop.Precision == 13 && p.RayLoop.EMin == -20 && p.RayLoop.EMax == 20 && p.RayLoop.Subnormals);
  PDVR_CHECK(!ApplyOverrides("arithmetic=13:-20", &p, &err) && PdvrHas(err, "P:EMIN:EMAX"));
  PDVR_CHECK(!ApplyOverrides("arithmetic=1:-20:20", &p, &err));
}

// The texture unit's float path (LinearTexel, LerpTexel) against the same
// operations through MPFR in binary32 (p = 24, its exponent range and
// subnormals), each rounded once: the native code must give the same bits
// (no excess precision, the fused lerp really fused, nothing contracted).
void TextureUnitAgreesWithMpfr(int cases)
{
  NumberFormat f32;
  FormatByName("fp32", &f32);
  MpfrExponentScope scope(f32);
  mpfr_t c, t, w, d, r, x, y;
  for (mpfr_ptr v : { c, t, w, d, r, x, y })
  {
    mpfr_init2(v, 24);
  }
  auto round = [](mpfr_ptr v, int ternary) { mpfr_subnormalize(v, ternary, MPFR_RNDN); };
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> span(-0.1, 1.1), unit(0.0, 1.0);
  long long mismatches = 0;
  for (int n = 0; n < cases; ++n)
  {
    const float u = static_cast<float>(span(rng));
    const int size = 1 + static_cast<int>(rng() % 4096);
    const float a = static_cast<float>(unit(rng)), b = static_cast<float>(unit(rng) * (n % 7 ? 1.0 : 1e-30));
    int i0, i1;
    float wn;
    LinearTexel(u, size, &i0, &i1, &wn);
    const float native = LerpTexel(wn, a, b);
    // The same in MPFR.
    mpfr_set_flt(x, u, MPFR_RNDN);
    round(c, mpfr_mul_si(c, x, size, MPFR_RNDN));
    if (mpfr_cmp_si(c, size) > 0)
    {
      mpfr_set_si(c, size, MPFR_RNDN);
    }
    round(c, mpfr_sub_d(c, c, 0.5, MPFR_RNDN));
    if (mpfr_sgn(c) < 0)
    {
      mpfr_set_zero(c, 1);
    }
    mpfr_floor(t, c);
    round(w, mpfr_sub(w, c, t, MPFR_RNDN));
    const int j0 = static_cast<int>(mpfr_get_si(t, MPFR_RNDN));
    mpfr_set_flt(x, a, MPFR_RNDN);
    mpfr_set_flt(y, b, MPFR_RNDN);
    round(d, mpfr_sub(d, y, x, MPFR_RNDN));
    round(r, mpfr_fma(r, w, d, x, MPFR_RNDN));
    if (j0 != i0 || i1 != std::min(j0 + 1, size - 1) || mpfr_get_flt(w, MPFR_RNDN) != wn ||
      mpfr_get_flt(r, MPFR_RNDN) != native)
    {
      ++mismatches;
    }
    // The 8-bit path's coordinate in 8.8 fixed point: one float product.
    const float s8 = u * static_cast<float>(size * 256);
    mpfr_set_flt(x, u, MPFR_RNDN);
    round(c, mpfr_mul_si(c, x, size * 256, MPFR_RNDN));
    mismatches += mpfr_get_flt(c, MPFR_RNDN) != s8;
  }
  for (mpfr_ptr v : { c, t, w, d, r, x, y })
  {
    mpfr_clear(v);
  }
  std::printf("texture unit: MPFR against native float, %d cases, %lld mismatches\n", cases, mismatches);
  PDVR_CHECK_EQ(mismatches, 0);
}

// Random small scenes: the ray loop through MPFR and through the fast
// kernels gives the same bits, for every storage and format.
// A random rotation (three angles) as a 3 x 3 matrix.
void RandomRotation(std::mt19937_64& rng, double m[3][3])
{
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
  const double a = angle(rng), b = angle(rng), c = angle(rng);
  const double rz[3][3] = { { std::cos(a), -std::sin(a), 0 }, { std::sin(a), std::cos(a), 0 }, { 0, 0, 1 } };
  const double ry[3][3] = { { std::cos(b), 0, std::sin(b) }, { 0, 1, 0 }, { -std::sin(b), 0, std::cos(b) } };
  const double rx[3][3] = { { 1, 0, 0 }, { 0, std::cos(c), -std::sin(c) }, { 0, std::sin(c), std::cos(c) } };
  double t[3][3];
  for (int r = 0; r < 3; ++r)
  {
    for (int k = 0; k < 3; ++k)
    {
      t[r][k] = rz[r][0] * ry[0][k] + rz[r][1] * ry[1][k] + rz[r][2] * ry[2][k];
    }
  }
  for (int r = 0; r < 3; ++r)
  {
    for (int k = 0; k < 3; ++k)
    {
      m[r][k] = t[r][0] * rx[0][k] + t[r][1] * rx[1][k] + t[r][2] * rx[2][k];
    }
  }
}

// Shade on the job (Composite and Isosurface): the headlight model or two
// or three directional lights with random colours, a random view rotation
// and translation, VTK's texture-to-dataset and untransposed
// texture-to-eye matrices for a unit-spacing volume; every fourth scene
// with the profile's exact shading.
void RandomLighting(std::mt19937_64& rng, int n, const GridGeometry& g, GpuJob& job)
{
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  GpuLighting& l = job.Lighting;
  l.Shade = true;
  l.Ambient = static_cast<float>(0.3 * u01(rng));
  l.Diffuse = static_cast<float>(0.4 + 0.6 * u01(rng));
  l.Specular = static_cast<float>(0.5 * u01(rng));
  l.SpecularPower = static_cast<float>(1.0 + 40.0 * u01(rng));
  l.TwoSided = n % 5 != 0;
  l.Headlight = n % 3 == 0;
  double view[3][3];
  RandomRotation(rng, view);
  const int lights = l.Headlight ? 1 : 2 + n % 2;
  LightingSettings& e = l.Exact;
  e.Shade = true;
  e.Ambient = l.Ambient;
  e.Diffuse = l.Diffuse;
  e.Specular = l.Specular;
  e.SpecularPower = l.SpecularPower;
  e.TwoSided = l.TwoSided;
  e.Headlight = l.Headlight;
  for (int j = 0; j < lights; ++j)
  {
    GpuLight light;
    SceneLight world;
    double d[3], length = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      d[c] = u01(rng) - 0.5;
      length += d[c] * d[c];
    }
    for (int c = 0; c < 3; ++c)
    {
      world.Direction[c] = d[c] / std::sqrt(length);
      light.Ambient[c] = static_cast<float>(0.2 * u01(rng));
      light.Diffuse[c] = static_cast<float>(u01(rng));
      light.Specular[c] = static_cast<float>(u01(rng));
      world.Ambient[c] = light.Ambient[c];
      world.Diffuse[c] = light.Diffuse[c];
      world.Specular[c] = light.Specular[c];
    }
    for (int r = 0; r < 3; ++r)
    {
      light.Direction[r] = static_cast<float>(
        view[r][0] * world.Direction[0] + view[r][1] * world.Direction[1] + view[r][2] * world.Direction[2]);
    }
    l.Lights.push_back(light);
    e.Lights.push_back(world);
  }
  for (int r = 0; r < 3; ++r)
  {
    const double length = g.Dimensions[r] - 1.0;
    for (int c = 0; c < 3; ++c)
    {
      l.ModelView[r][c] = static_cast<float>(view[r][c]);
      l.TextureToEye[r][c] = static_cast<float>(view[r][c] * length);
      l.TextureToDataset[r][c] = r == c ? static_cast<float>(length) : 0.0f;
    }
    l.ModelView[r][3] = static_cast<float>(-30.0 * u01(rng));
    l.CellStep[r] = 1.0f / static_cast<float>(g.Dimensions[r] - 1);
    l.CameraPosition[r] = static_cast<float>(20.0 * (u01(rng) - 0.5));
  }
  job.Profile.ExactShading = n % 4 == 1;
  job.Modes.Blend = n % 2 ? BlendMode::Isosurface : BlendMode::Composite;
}

void MpfrAgrees(int scenes, bool lit)
{
  std::mt19937_64 rng(lit ? 20261222 : 20261218);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const char* formats[] = { "fp32", "bf16", "fp16", "fp64" };
  long long compared = 0, mismatches = 0;
  int changed = 0;
  for (int n = 0; n < scenes; ++n)
  {
    GridGeometry g;
    for (int k = 0; k < 3; ++k)
    {
      g.Dimensions[k] = 2 + static_cast<int>(rng() % 5);
    }
    const size_t count = static_cast<size_t>(g.Dimensions[0]) * g.Dimensions[1] * g.Dimensions[2];
    const ScalarKind kind = n % 3 == 0 ? ScalarKind::UInt8 : n % 3 == 1 ? ScalarKind::Float32 : ScalarKind::Other;
    std::vector<double> voxels(count);
    for (double& v : voxels)
    {
      v = kind == ScalarKind::UInt8 ? static_cast<double>(rng() % 256) : 100.0 * u01(rng) - 20.0;
    }
    g.StepWorld = 0.2 + u01(rng);
    CameraModel cam;
    for (int k = 0; k < 3; ++k)
    {
      cam.FocalPoint[k] = 0.5 * (g.Dimensions[k] - 1);
      cam.Position[k] = cam.FocalPoint[k] + 20.0 * (u01(rng) - 0.5);
    }
    cam.Position[2] += 15.0;
    RayGenerator rays(cam, g, 6, 5);
    GpuJob job;
    job.Rays = &rays;
    job.Volume.Values = voxels.data();
    for (int k = 0; k < 3; ++k)
    {
      job.Volume.Dimensions[k] = g.Dimensions[k];
    }
    job.Volume.Kind = kind;
    job.Volume.Range[0] = kind == ScalarKind::UInt8 ? 0.0 : -20.0;
    job.Volume.Range[1] = kind == ScalarKind::UInt8 ? 255.0 : 80.0;
    for (int i = 0; i < 16; ++i)
    {
      job.Tables.Opacity.push_back(static_cast<float>(0.6 * u01(rng)));
      for (int c = 0; c < 3; ++c)
      {
        job.Tables.Colour.push_back(static_cast<float>(u01(rng)));
      }
    }
    job.SampleDistance = g.StepWorld;
    job.UnitDistance = 1.0;
    std::string err;
    ProfileByName("vtk-gpu", &job.Profile, &err);
    FormatByName(formats[n % 4], &job.Profile.RayLoop);
    job.Profile.OutputBits = n % 2 ? 8 : 0;
    // Every blend mode (n % 6) with both interpolations ((n / 6) % 2), two
    // iso-values and an average range inside the data range.
    job.Modes.Blend = static_cast<BlendMode>(n % 6);
    job.Modes.Interpolation = (n / 6) % 2 ? SampleInterpolation::Nearest : SampleInterpolation::Linear;
    const double lo = job.Volume.Range[0], width = job.Volume.Range[1] - lo;
    job.Modes.IsoValues = { lo + width * u01(rng), lo + width * u01(rng) };
    job.Modes.AverageRange[0] = lo + 0.5 * width * u01(rng);
    job.Modes.AverageRange[1] = lo + width * (0.5 + 0.5 * u01(rng));
    if (lit)
    {
      RandomLighting(rng, n, g, job);
    }
    job.Width = 6;
    job.Height = 5;
    std::vector<double> fast(4 * 30), slow(4 * 30);
    const std::string e1 = RenderGpuImage(job, fast.data());
    job.UseMpfr = true;
    const std::string e2 = RenderGpuImage(job, slow.data());
    PDVR_CHECK(e1.empty() && e2.empty());
    if (lit)
    {
      // Lighting must change the scene's image (so that an ignored Shade fails).
      std::vector<double> unlit(fast.size());
      job.UseMpfr = false;
      job.Lighting.Shade = false;
      PDVR_CHECK(RenderGpuImage(job, unlit.data()).empty());
      changed += unlit != fast;
    }
    for (size_t i = 0; i < fast.size(); ++i)
    {
      ++compared;
      if (!(fast[i] == slow[i]) && !(std::isnan(fast[i]) && std::isnan(slow[i])))
      {
        ++mismatches;
      }
    }
  }
  std::printf("ray loop%s: MPFR against the fast kernels, %d scenes (%s, linear and nearest), %lld "
              "values, %lld mismatches\n",
    lit ? " with Shade" : "", scenes,
    lit ? "Composite and Isosurface lit by the headlight or a light list, shader and exact shading"
        : "all blend modes",
    compared, mismatches);
  PDVR_CHECK_EQ(mismatches, 0);
  if (lit)
  {
    std::printf("ray loop with Shade: %d of %d scenes lit differ from the unlit scene\n", changed, scenes);
    PDVR_CHECK(changed > scenes / 2);
  }
}
} // namespace

int main(int argc, char** argv)
{
  TextureUnit();
  NearestTextureUnit();
  Tables();
  RayLoop();
  BlendModes();
  Coverage();
  Output();
  Profiles();
  MpfrAgrees(argc > 1 ? std::atoi(argv[1]) : 400, false);
  MpfrAgrees(argc > 1 ? std::atoi(argv[1]) : 400, true);
  TextureUnitAgreesWithMpfr(argc > 1 ? 500 * std::atoi(argv[1]) : 200000);
  return PDVR_TEST_RESULT();
}
