// The emulation of vtkFixedPointVolumeRayCastMapper (Base/Pipeline):
// its fixed-point operations on hand-computed cases, one ray through a
// 2x2x2 volume against a second, plain formulation of the mapper's
// arithmetic, the display of that pixel, the switches that make single
// stages exact (FixedPointStages) on the same ray, the blend modes and
// nearest interpolation on hand-computed rays (its MIP helper, its
// composite helper's nearest loop and Additive), and the messages of bad
// jobs and refused modes.
#include "FixedPointRayCaster.h"
#include "FixedPointTestViews.h"
#include "TestHarness.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

using namespace pdvr;
using namespace pdvr::pipeline;
namespace fp = pdvr::pipeline::fixedpoint;

namespace
{

void TestElementaryOperations()
{
  // Tables: x 32767, + 0.5, truncated.
  PDVR_CHECK_EQ(fp::TableEntry(1.0f), 32767);
  PDVR_CHECK_EQ(fp::TableEntry(0.0f), 0);
  PDVR_CHECK_EQ(fp::TableEntry(0.5f), 16384); // 16383.5 + 0.5
  // Opacity correction: 1 - (1 - a)^factor, left alone at or below 0.0001.
  PDVR_CHECK_EQ(fp::CorrectOpacity(0.5f, 2.0), 0.75f);
  PDVR_CHECK_EQ(fp::CorrectOpacity(0.0001f, 2.0), 0.0001f);
  // Positions x 32767 (not 32768), directions with bit 31 for >= 0.
  PDVR_CHECK_EQ(fp::Position(1.0f), 32767);
  PDVR_CHECK_EQ(fp::Direction(0.25f), 0x80000000u + 8192u);
  PDVR_CHECK_EQ(fp::Direction(-0.25f), 8192u);
  // Weights at fraction 0: 32767 * 32767 rounded twice, sum 32765, not 32768.
  const uint32_t zero[3] = { 0, 0, 0 };
  uint32_t w[8];
  fp::Weights(zero, w);
  PDVR_CHECK_EQ(w[0], 32765);
  PDVR_CHECK_EQ(w[1] + w[2] + w[3] + w[4] + w[5] + w[6] + w[7], 0);
  // A constant cell comes back as m for small m, m - 1 above ~10922.
  const uint32_t c100[8] = { 100, 100, 100, 100, 100, 100, 100, 100 };
  const uint32_t c20000[8] = { 20000, 20000, 20000, 20000, 20000, 20000, 20000, 20000 };
  PDVR_CHECK_EQ(fp::Interpolate(c100, zero), 100);
  PDVR_CHECK_EQ(fp::Interpolate(c20000, zero), 19999);
  // Premultiplication and compositing: (a * b + 32767) >> 15.
  const uint16_t white[3] = { 32767, 32767, 32767 };
  uint16_t sample[3];
  fp::Premultiply(white, 16384, sample);
  PDVR_CHECK_EQ(sample[0], 16384); // (536854528 + 32767) >> 15
  uint32_t colour[3] = { 0, 0, 0 };
  uint16_t remaining = 32767;
  PDVR_CHECK(fp::Composite(colour, &remaining, sample, 16384));
  PDVR_CHECK_EQ(colour[0], 16384);
  PDVR_CHECK_EQ(remaining, 16383); // 32767 * 16383 + 32767 = 32767 * 16384, >> 15
  // Early termination below 255, and the pixel's clamp.
  uint16_t low = 300;
  PDVR_CHECK(!fp::Composite(colour, &low, sample, 16384));
  const uint32_t big[3] = { 40000, 5, 0 };
  uint16_t px[4];
  fp::PixelValue(big, 100, px);
  PDVR_CHECK_EQ(px[0], 32767);
  PDVR_CHECK_EQ(px[1], 5);
  PDVR_CHECK_EQ(px[3], 32667);
}

void TestLayouts()
{
  FixedPointTableLayout l;
  const double bytes[2] = { 0.0, 255.0 };
  PDVR_CHECK(FixedPointTableLayoutFor(ScalarKind::UInt8, false, bytes, &l).empty());
  PDVR_CHECK_EQ(l.Size, 256);
  PDVR_CHECK_EQ(l.Scale, 1.0f);
  const double wide[2] = { -1000.0, 40000.0 };
  PDVR_CHECK(FixedPointTableLayoutFor(ScalarKind::Int16, false, wide, &l).empty());
  PDVR_CHECK_EQ(l.Size, 32768);
  PDVR_CHECK_EQ(l.Shift, 1000.0f);
  PDVR_CHECK_EQ(l.Scale, static_cast<float>(32767.0 / 41000.0));
  const double unit[2] = { 0.0, 1.0 };
  PDVR_CHECK(FixedPointTableLayoutFor(ScalarKind::Float32, false, unit, &l).empty());
  PDVR_CHECK_EQ(l.Size, 32768);
  PDVR_CHECK_EQ(l.Scale, 32767.0f);
  // The maximum of float data truncates to 32767 (or 32766 after rounding).
  PDVR_CHECK_EQ(fp::ScalarIndex(1.0, l, false), 32767);
  const double constant[2] = { 3.0, 3.0 };
  PDVR_CHECK(FixedPointTableLayoutFor(ScalarKind::Other, true, constant, &l).empty());
  PDVR_CHECK_EQ(l.Scale, 1.0f);
  const double reversed[2] = { 1.0, 0.0 };
  PDVR_CHECK(PdvrHas(FixedPointTableLayoutFor(ScalarKind::UInt8, false, reversed, &l), "range"));
}

// A 2x2x2 uint8 volume, 0 at z = 0 and 200 at z = 1, seen along +z by a
// 1x1 parallel view: voxel = ((vx + 1) / 2, (vy + 1) / 2, vz).
// (top: the value at z = 1, uint16 above 255; opacity i / top * 0.5.)
FixedPointJob TinyJob(int top = 200)
{
  FixedPointJob job;
  job.Kind = top > 255 ? ScalarKind::UInt16 : ScalarKind::UInt8;
  job.Dimensions[0] = job.Dimensions[1] = job.Dimensions[2] = 2;
  job.Voxels = { 0, 0, 0, 0, 1.0 * top, 1.0 * top, 1.0 * top, 1.0 * top };
  job.Range[0] = 0.0;
  job.Range[1] = top;
  for (int i = 0; i <= top; ++i)
  {
    job.OpacityTable.push_back(static_cast<float>(i / static_cast<double>(top) * 0.5));
    job.ColorTable.insert(job.ColorTable.end(), { 1.0f, 0.5f, 0.25f });
  }
  job.SampleDistance = 0.25;
  AlongZ(1.0, &job);
  return job;
}

// The same ray by hand: the segment is clipped to z in [0.00099, 0.98901],
// the step is 0.25 voxel (8192 in fixed point), the first sample one step
// past the near plane: z = 8192, 16384, 24576 (fractions 1/4, 1/2, 3/4), x
// and y at 16384 (fraction 1/2) in cell 0. Plain integer arithmetic below.
void ExpectedTinyPixel(uint16_t out[4])
{
  const uint32_t r = 16384;
  auto mul = [](uint32_t a, uint32_t b) { return (a * b + 16384) / 32768; };
  const uint32_t wxy = mul(32767 - r, 32767 - r); // the four x/y products are equal here
  const double factor = static_cast<float>(0.25) / 1.0;
  uint32_t colour[3] = { 0, 0, 0 };
  uint32_t remaining = 32767;
  for (uint32_t z : { 8192u, 16384u, 24576u })
  {
    const uint32_t lowZ = mul(wxy, 32767 - z), highZ = mul(wxy, z);
    // Four corners of 0 (z = 0) and four of 200 (z = 1).
    const uint32_t val = (32767 + 4 * 200 * highZ + 4 * 0 * lowZ) / 32768;
    float alpha = static_cast<float>(val / 200.0 * 0.5);
    if (alpha > 0.0001)
    {
      alpha = static_cast<float>(1.0 - std::pow(1.0 - static_cast<double>(alpha), factor));
    }
    const uint32_t a = static_cast<uint32_t>(alpha * 32767.0 + 0.5);
    const float rgb[3] = { 1.0f, 0.5f, 0.25f };
    for (int c = 0; c < 3; ++c)
    {
      const uint32_t entry = static_cast<uint32_t>(rgb[c] * 32767.0 + 0.5);
      colour[c] += ((entry * a + 32767) / 32768 * remaining + 32767) / 32768;
    }
    remaining = (remaining * (32767 - a) + 32767) / 32768;
  }
  for (int c = 0; c < 3; ++c)
  {
    out[c] = static_cast<uint16_t>(colour[c]);
  }
  out[3] = static_cast<uint16_t>(32767 - remaining);
}

void TestTinyVolume()
{
  const FixedPointJob job = TinyJob();
  FixedPointImage image;
  PDVR_CHECK(RenderFixedPointRayImage(job, &image).empty());
  PDVR_CHECK(image.Drawn);
  PDVR_CHECK_EQ(image.InUseSize[0], 1);
  PDVR_CHECK_EQ(image.MemorySize[0], 32);
  uint16_t expected[4];
  ExpectedTinyPixel(expected);
  PDVR_CHECK(expected[3] > 1000); // the ray did composite something
  for (int c = 0; c < 4; ++c)
  {
    PDVR_CHECK_EQ(image.Pixels[c], expected[c]);
  }
  // Display of a 1x1 quad: texel centre 0 exactly, x 2 / 65535, into 8 bits.
  double rgba[4];
  PDVR_CHECK(RenderFixedPointImage(job, rgba).empty());
  for (int c = 0; c < 4; ++c)
  {
    const float v = expected[c] * static_cast<float>(1.0 / 65535.0) * 2.0f;
    PDVR_CHECK_EQ(rgba[c], std::nearbyint(v * 255.0f) / 255.0);
  }
  // Fully transparent opacity: every sample is skipped (space leaping too).
  FixedPointJob clear = job;
  std::fill(clear.OpacityTable.begin(), clear.OpacityTable.end(), 0.0f);
  PDVR_CHECK(RenderFixedPointRayImage(clear, &image).empty());
  PDVR_CHECK_EQ(image.Pixels[3], 0);
  // A volume projected beside the view: the mapper's bounds start from
  // [1, -1] in x and y, so it never finds the volume outside and casts the
  // rows anyway; every ray misses and the image stays zero.
  FixedPointJob away = job;
  away.Width = away.Height = 16;
  away.VoxelsToView[3] = 10.0;
  away.ViewToVoxels[3] = -4.5; // the inverse of x -> 2x + 9
  away.VoxelsToView[10] = 0.5; // depth inside (0.001, 0.9999)
  away.VoxelsToView[11] = 0.25;
  PDVR_CHECK(RenderFixedPointRayImage(away, &image).empty());
  PDVR_CHECK(image.Drawn);
  bool zero = true;
  for (uint16_t v : image.Pixels)
  {
    zero = zero && v == 0;
  }
  PDVR_CHECK(zero);
}

void TestBadJobs()
{
  double rgba[4];
  FixedPointJob job = TinyJob();
  job.Dimensions[2] = 0;
  PDVR_CHECK(PdvrHas(RenderFixedPointImage(job, rgba), "dimensions"));
  job = TinyJob();
  job.Voxels.pop_back();
  PDVR_CHECK(PdvrHas(RenderFixedPointImage(job, rgba), "does not match the dimensions"));
  job = TinyJob();
  job.Voxels[3] = std::nan("");
  PDVR_CHECK(PdvrHas(RenderFixedPointImage(job, rgba), "voxel 3 is not finite"));
  job = TinyJob();
  job.Voxels[2] = 300.0;
  PDVR_CHECK(PdvrHas(RenderFixedPointImage(job, rgba), "outside the data range"));
  job = TinyJob();
  job.OpacityTable.clear();
  PDVR_CHECK(PdvrHas(RenderFixedPointImage(job, rgba), "tables must have"));
  job = TinyJob();
  job.ColorTable[5] = 2.0f;
  PDVR_CHECK(PdvrHas(RenderFixedPointImage(job, rgba), "colour table entry"));
  job = TinyJob();
  job.Width = 0;
  PDVR_CHECK(PdvrHas(RenderFixedPointImage(job, rgba), "bad image size"));
  job = TinyJob();
  job.SampleDistance = 1e-60; // zero as a float
  PDVR_CHECK(PdvrHas(RenderFixedPointImage(job, rgba), "sample distance"));
  job = TinyJob();
  job.ViewToVoxels[5] = INFINITY;
  PDVR_CHECK(PdvrHas(RenderFixedPointImage(job, rgba), "matrix"));
  job = TinyJob();
  job.ScalarOpacityUnitDistance = 0.0;
  PDVR_CHECK(PdvrHas(RenderFixedPointImage(job, rgba), "unit distance"));
}

// The tiny ray's three samples composited by the 15-bit loop from their
// 15-bit opacities and the colour (1, 0.5, 0.25) as table entries.
void Composite15(const uint32_t alpha[3], uint16_t out[4])
{
  const uint32_t entry[3] = { 32767, 16384, 8192 };
  uint32_t colour[3] = { 0, 0, 0 }, remaining = 32767;
  for (int k = 0; k < 3; ++k)
  {
    for (int c = 0; c < 3; ++c)
    {
      colour[c] += ((entry[c] * alpha[k] + 32767) / 32768 * remaining + 32767) / 32768;
    }
    remaining = (remaining * (32767 - alpha[k]) + 32767) / 32768;
  }
  for (int c = 0; c < 3; ++c)
  {
    out[c] = static_cast<uint16_t>(colour[c]);
  }
  out[3] = static_cast<uint16_t>(32767 - remaining);
}

// The 15-bit opacity table entry of index i for TinyJob(top).
uint32_t TableAlpha(uint32_t i, int top)
{
  float a = static_cast<float>(i / static_cast<double>(top) * 0.5);
  a = static_cast<float>(1.0 - std::pow(1.0 - static_cast<double>(a), 0.25));
  return static_cast<uint32_t>(a * 32767.0 + 0.5);
}

bool SameRayImage(const FixedPointImage& a, const FixedPointImage& b)
{
  return a.Pixels == b.Pixels && a.Origin[0] == b.Origin[0] && a.Origin[1] == b.Origin[1] &&
    a.InUseSize[0] == b.InUseSize[0] && a.InUseSize[1] == b.InUseSize[1] &&
    a.MemorySize[0] == b.MemorySize[0] && a.Drawn == b.Drawn;
}

// The transfer functions TinyJob(top)'s tables sample: opacity 0 .. 0.5
// over the range, colour (1, 0.5, 0.25).
pdvr::TransferFunctions TinyFunctions(int top)
{
  pdvr::TransferFunctions f;
  f.Opacity.X = { 0.0, 1.0 * top };
  f.Opacity.Y = { 0.0, 0.5 };
  for (double v : { 1.0, 0.5, 0.25 })
  {
    pdvr::PiecewiseLinear c;
    c.X = { 0.0, 1.0 * top };
    c.Y = { v, v };
    f.Colour.push_back(c);
  }
  return f;
}

// Each switch on its own against a plain formulation of what it changes;
// the mapper's samples of the tiny ray are at z = 8192, 16384, 24576 / 32767
// (their cell is 0; the mapper reads fraction / 32767 of the voxel).
void TestStages()
{
  const FixedPointJob real = TinyJob();
  FixedPointImage realImage, image;
  PDVR_CHECK(RenderFixedPointRayImage(real, &realImage).empty());
  PDVR_CHECK(realImage.Values.empty());
  // All off (and functions given but unused): the mapper's bits.
  pdvr::TransferFunctions functions = TinyFunctions(200);
  FixedPointJob job = real;
  job.Functions = &functions;
  PDVR_CHECK(RenderFixedPointRayImage(job, &image).empty());
  PDVR_CHECK(SameRayImage(image, realImage));
  uint16_t expected[4];
  ExpectedTinyPixel(expected);
  PDVR_CHECK_EQ(image.Pixels[3], expected[3]);
  // FloatOutput: the same rays, each pixel its ray's value / 32767.
  job = real;
  job.Stages.FloatOutput = true;
  PDVR_CHECK(RenderFixedPointRayImage(job, &image).empty());
  PDVR_CHECK(SameRayImage(image, realImage));
  double rgba[4];
  PDVR_CHECK(RenderFixedPointImage(job, rgba).empty());
  for (int c = 0; c < 4; ++c)
  {
    PDVR_CHECK_EQ(rgba[c], expected[c] / 32767.0);
  }
  // ExactTables: the tables are not read (zeroed here), the functions are,
  // at the mapper's indices 50, 100, 150 (its data values), corrected in
  // binary64; the loop stays 15-bit.
  job = real;
  std::fill(job.OpacityTable.begin(), job.OpacityTable.end(), 0.0f);
  std::fill(job.ColorTable.begin(), job.ColorTable.end(), 0.0f);
  job.Functions = &functions;
  job.Stages.ExactTables = true;
  PDVR_CHECK(RenderFixedPointRayImage(job, &image).empty());
  uint32_t alpha[3];
  const uint32_t mapperIndex[3] = { 50, 100, 150 };
  for (int k = 0; k < 3; ++k)
  {
    const double a = -std::expm1(0.25 * std::log1p(-(mapperIndex[k] / 400.0)));
    alpha[k] = static_cast<uint32_t>(a * 32767.0 + 0.5);
  }
  Composite15(alpha, expected);
  PDVR_CHECK(image.Values.empty());
  for (int c = 0; c < 4; ++c)
  {
    PDVR_CHECK_EQ(image.Pixels[c], expected[c]);
  }
  job.Functions = nullptr;
  PDVR_CHECK(PdvrHas(RenderFixedPointRayImage(job, &image), "need the transfer functions"));
  // ExactScalars on uint16 data (0 and 30000): the nearest entry of the
  // exact scalar 30000 * z; the third sample's is 22501, the mapper's 22500.
  const FixedPointJob wide = TinyJob(30000);
  const uint32_t zs[3] = { 8192, 16384, 24576 }, exactIndex[3] = { 7500, 15000, 22501 };
  for (int k = 0; k < 3; ++k)
  {
    const uint32_t corners[8] = { 0, 0, 0, 0, 30000, 30000, 30000, 30000 };
    const uint32_t pos[3] = { 16384, 16384, zs[k] };
    PDVR_CHECK_EQ(std::floor(30000.0 * zs[k] / 32767.0 + 0.5), exactIndex[k]);
    PDVR_CHECK_EQ(fp::Interpolate(corners, pos), k == 2 ? 22500 : exactIndex[k]);
    alpha[k] = TableAlpha(exactIndex[k], 30000);
  }
  job = wide;
  job.Stages.ExactScalars = true;
  PDVR_CHECK(RenderFixedPointRayImage(job, &image).empty());
  Composite15(alpha, expected);
  for (int c = 0; c < 4; ++c)
  {
    PDVR_CHECK_EQ(image.Pixels[c], expected[c]);
  }
  // ExactArithmetic: positions 0.25, 0.5, 0.75 exactly, the index of the
  // exactly weighted corners (50, 100, 150), the table's opacities, binary64
  // compositing; the 15-bit image holds the values rounded.
  job = real;
  job.Stages.ExactArithmetic = true;
  PDVR_CHECK(RenderFixedPointRayImage(job, &image).empty());
  double sum[3] = { 0, 0, 0 }, t = 1.0;
  const double rgb[3] = { 32767 / 32767.0, 16384 / 32767.0, 8192 / 32767.0 };
  for (int k = 0; k < 3; ++k)
  {
    const double a = TableAlpha(mapperIndex[k], 200) / 32767.0;
    for (int c = 0; c < 3; ++c)
    {
      sum[c] += rgb[c] * a * t;
    }
    t *= 1.0 - a;
  }
  const double values[4] = { sum[0], sum[1], sum[2], 1.0 - t };
  PDVR_CHECK(image.Values.size() == image.Pixels.size());
  for (int c = 0; c < 4; ++c)
  {
    PDVR_CHECK_EQ(image.Values[c], values[c]);
    PDVR_CHECK_EQ(image.Pixels[c], static_cast<uint16_t>(values[c] * 32767.0 + 0.5));
  }
  // All four: exact classification of the linear field 200 z at z = 0.25,
  // 0.5, 0.75, binary64 compositing, the values as the pixel.
  job = real;
  job.Functions = &functions;
  job.Stages = { true, true, true, true };
  PDVR_CHECK(RenderFixedPointImage(job, rgba).empty());
  sum[0] = sum[1] = sum[2] = 0.0;
  t = 1.0;
  for (double z : { 0.25, 0.5, 0.75 })
  {
    const double a = -std::expm1(0.25 * std::log1p(-200.0 * z / 400.0));
    for (int c = 0; c < 3; ++c)
    {
      sum[c] += (c ? 0.5 / c : 1.0) * a * t;
    }
    t *= 1.0 - a;
  }
  for (int c = 0; c < 3; ++c)
  {
    PDVR_CHECK_NEAR(rgba[c], sum[c], 1e-15);
  }
  PDVR_CHECK_NEAR(rgba[3], 1.0 - t, 1e-15);
}

// A 2 x 2 x 5 uint8 volume, planes of constant value along z, seen along +z
// by a 1 x 1 parallel view (voxel = ((vx + 1) / 2, (vy + 1) / 2, 4 vz)),
// sample distance 1, unit distance 2 (opacity correction exponent 1/2).
// The ray's segment [0.01, 3.99] trimmed by 0.1% is sampled from the first
// grid point past it, z = 1: three samples at fixed-point z = 32767, 65534,
// 98301 (cells 0, 1, 2 after >> 15, fractions 32767, 32766, 32765), x and
// y at 16384 (fraction 1/2) in cell 0. Opacity table i / 50 * 0.5 over
// [0, 50], colour (1, 0.5, 0.25).
// (PlanesAlongZ, FixedPointTestViews.h.)

FixedPointJob PlanesJob(BlendMode blend, SampleInterpolation interpolation)
{
  FixedPointJob job = PlanesAlongZ();
  job.Modes.Blend = blend;
  job.Modes.Interpolation = interpolation;
  return job;
}

// The mapper's interpolated index of a cell between planes lo and hi at
// fixed-point z fraction f, x and y at 16384, written out: the xy weights
// (0x4000 + w w') >> 15 of (16383, 16384), then z, then (0x7fff + sum) >> 15.
uint32_t PlainPlaneIndex(uint32_t lo, uint32_t hi, uint32_t f)
{
  auto mul = [](uint32_t a, uint32_t b) { return (a * b + 16384) / 32768; };
  uint32_t sum = 0;
  for (uint32_t wx : { 16383u, 16384u })
  {
    for (uint32_t wy : { 16383u, 16384u })
    {
      const uint32_t xy = mul(wx, wy);
      sum += lo * mul(xy, 32767 - f) + hi * mul(xy, f);
    }
  }
  return (32767 + sum) / 32768;
}

// The 15-bit pixel of one table index, as the MIP helper writes it.
void PlainExtremePixel(uint32_t index, uint16_t out[4])
{
  const uint32_t a = static_cast<uint32_t>(static_cast<float>(index / 50.0 * 0.5) * 32767.0 + 0.5);
  const uint32_t entry[3] = { 32767, 16384, 8192 };
  for (int c = 0; c < 3; ++c)
  {
    out[c] = static_cast<uint16_t>((entry[c] * a + 32767) / 32768);
  }
  out[3] = static_cast<uint16_t>(a);
}

void CheckPixel(const FixedPointJob& job, const uint16_t expected[4])
{
  FixedPointImage image;
  const std::string err = RenderFixedPointRayImage(job, &image);
  PDVR_CHECK(err.empty());
  PDVR_CHECK(image.Drawn && image.InUseSize[0] == 1);
  for (int c = 0; c < 4 && !image.Pixels.empty(); ++c)
  {
    PDVR_CHECK_EQ(image.Pixels[c], expected[c]);
  }
}

void TestBlendModes()
{
  // The three trilinear samples' indices: about planes 1, 2 and 3 (the
  // positions are x 32767 / 32768 of the voxel coordinates 1, 2, 3).
  const uint32_t linear[3] = { PlainPlaneIndex(50, 20, 32767), PlainPlaneIndex(20, 30, 32766),
    PlainPlaneIndex(30, 40, 32765) };
  PDVR_CHECK(linear[0] == 20 && linear[1] == 30 && linear[2] == 40);
  uint16_t expected[4];
  // Maximum Intensity, trilinear: the largest index, its uncorrected
  // opacity and premultiplied colour.
  PlainExtremePixel(std::max({ linear[0], linear[1], linear[2] }), expected);
  CheckPixel(PlanesJob(BlendMode::MaximumIntensity, SampleInterpolation::Linear), expected);
  PlainExtremePixel(std::min({ linear[0], linear[1], linear[2] }), expected);
  CheckPixel(PlanesJob(BlendMode::MinimumIntensity, SampleInterpolation::Linear), expected);
  // Nearest: the voxel at pos >> 15, planes 0, 1, 2 (50, 20, 30). The MIP
  // helper starts from plane 0's 50; Maximum then skips the block (its
  // largest index, 50, does not beat 50) and keeps 50; Minimum finds 20.
  PlainExtremePixel(50, expected);
  CheckPixel(PlanesJob(BlendMode::MaximumIntensity, SampleInterpolation::Nearest), expected);
  PlainExtremePixel(20, expected);
  CheckPixel(PlanesJob(BlendMode::MinimumIntensity, SampleInterpolation::Nearest), expected);
  // Composite, nearest: the composite helper moves only while k < numSteps
  // - 1, so it reads planes 0, 1, 1 (50, 20, 20); opacities corrected with
  // exponent 1/2.
  auto corrected = [](uint32_t index) {
    float a = static_cast<float>(index / 50.0 * 0.5);
    a = static_cast<float>(1.0 - std::pow(1.0 - static_cast<double>(a), 0.5));
    return static_cast<uint32_t>(a * 32767.0 + 0.5);
  };
  auto raw = [](uint32_t index) {
    return static_cast<uint32_t>(static_cast<float>(index / 50.0 * 0.5) * 32767.0 + 0.5);
  };
  uint32_t alpha[3] = { corrected(50), corrected(20), corrected(20) };
  Composite15(alpha, expected);
  CheckPixel(PlanesJob(BlendMode::Composite, SampleInterpolation::Nearest), expected);
  // Additive is the composite helper with the opacity table left
  // uncorrected (UpdateColorTable corrects for Composite only).
  for (uint32_t& a : alpha)
  {
    a = 0;
  }
  const uint32_t nearestIndex[3] = { 50, 20, 20 };
  for (int k = 0; k < 3; ++k)
  {
    alpha[k] = raw(nearestIndex[k]);
  }
  Composite15(alpha, expected);
  CheckPixel(PlanesJob(BlendMode::Additive, SampleInterpolation::Nearest), expected);
  for (int k = 0; k < 3; ++k)
  {
    alpha[k] = raw(linear[k]);
  }
  Composite15(alpha, expected);
  CheckPixel(PlanesJob(BlendMode::Additive, SampleInterpolation::Linear), expected);
  for (int k = 0; k < 3; ++k)
  {
    alpha[k] = corrected(linear[k]);
  }
  Composite15(alpha, expected);
  CheckPixel(PlanesJob(BlendMode::Composite, SampleInterpolation::Linear), expected);
  // The table layout with a shift (data 10 .. 60, indices v - 10) takes the
  // MIP helper's general loop, the same indices here.
  FixedPointJob shifted = PlanesJob(BlendMode::MaximumIntensity, SampleInterpolation::Linear);
  for (double& v : shifted.Voxels)
  {
    v += 10.0;
  }
  shifted.Range[0] = 10.0;
  shifted.Range[1] = 60.0;
  shifted.OpacityTable.resize(51);
  PlainExtremePixel(std::max({ linear[0], linear[1], linear[2] }), expected);
  CheckPixel(shifted, expected);
  // Modes the mapper does not render are refused by name; the exact loop
  // stages exist for Composite with trilinear interpolation only.
  double rgba[4];
  PDVR_CHECK(PdvrHas(RenderFixedPointImage(PlanesJob(BlendMode::AverageIntensity, SampleInterpolation::Linear), rgba),
    "does not render the average blend mode"));
  PDVR_CHECK(PdvrHas(RenderFixedPointImage(PlanesJob(BlendMode::Isosurface, SampleInterpolation::Linear), rgba),
    "Selected blend mode not supported"));
  FixedPointJob staged = PlanesJob(BlendMode::MaximumIntensity, SampleInterpolation::Linear);
  staged.Stages.ExactArithmetic = true;
  PDVR_CHECK(PdvrHas(RenderFixedPointImage(staged, rgba), "Composite blending with Linear interpolation only"));
  staged = PlanesJob(BlendMode::Composite, SampleInterpolation::Nearest);
  staged.Stages.ExactScalars = true;
  PDVR_CHECK(PdvrHas(RenderFixedPointImage(staged, rgba), "nearest interpolation"));
  // The float output stage applies to every mode: the ray's 15-bit value.
  FixedPointJob floatOut = PlanesJob(BlendMode::MinimumIntensity, SampleInterpolation::Nearest);
  floatOut.Stages.FloatOutput = true;
  PDVR_CHECK(RenderFixedPointImage(floatOut, rgba).empty());
  PlainExtremePixel(20, expected);
  PDVR_CHECK_EQ(rgba[3], expected[3] / 32767.0);
}

} // namespace

int main()
{
  TestElementaryOperations();
  TestLayouts();
  TestTinyVolume();
  TestStages();
  TestBlendModes();
  TestBadJobs();
  return PDVR_TEST_RESULT();
}
