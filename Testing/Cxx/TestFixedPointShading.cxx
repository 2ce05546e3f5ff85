// The fixed-point mapper's shading (Base/Pipeline: FixedPointNormals,
// EncodedGradientShading, the shade helper's per-sample arithmetic in
// FixedPointRayCaster): vtkSphericalDirectionEncoder's codes and decoded
// vectors, both gradient estimators (faces, the integer estimator's thread
// slabs, the generic one's doubled faces and zero normals), the shading
// tables of a headlight (ambient, diffuse, specular, two-sided lighting,
// the zero normal), the tables' 16-bit conversion with x86-64's
// wrap-around, the shading of one sample (nearest and trilinear, the
// unsigned short wrap), all against hand-computed values; then whole
// renders: a light that gives every normal the table value 1 leaves the
// image bit for bit the unlit one, a dimmer one darkens the colour and
// never the opacity, two-sided lighting changes the image, MIP never
// shades, and the exact loop stages refuse a shaded job by name.
#include "EncodedGradientShading.h"
#include "FixedPointNormals.h"
#include "FixedPointRayCaster.h"
#include "FixedPointTestViews.h"
#include "TestHarness.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

using namespace pdvr;
using namespace pdvr::pipeline;
namespace fp = pdvr::pipeline::fixedpoint;
namespace sd = pdvr::pipeline::sphericaldirection;

namespace
{

void TestEncoder()
{
  const float zero[3] = { 0, 0, 0 };
  PDVR_CHECK_EQ(sd::Encode(zero), 65280); // 255 * 256
  // theta = 0, phi = 0: low 0, high int(90 * 254 / 180 + 0.5) = 127.
  const float x[3] = { 1, 0, 0 };
  PDVR_CHECK_EQ(sd::Encode(x), 127 * 256);
  // n0 == 0: theta 90 (n1 > 0) or 270; low int(90 * 255 / 359 + 0.5) = 64,
  // int(270 * 255 / 359 + 0.5) = 192.
  const float y[3] = { 0, 1, 0 };
  PDVR_CHECK_EQ(sd::Encode(y), 64 + 127 * 256);
  const float z[3] = { 0, 0, 1 };
  PDVR_CHECK_EQ(sd::Encode(z), 192 + 254 * 256); // phi 90: high 254
  const float minusZ[3] = { 0, 0, -1 };
  PDVR_CHECK_EQ(sd::Encode(minusZ), 192); // phi -90: high 0
  // atan2(0, -1) = 180 degrees: low int(180 * 255 / 359 + 0.5) = 128.
  const float minusX[3] = { -1, 0, 0 };
  PDVR_CHECK_EQ(sd::Encode(minusX), 128 + 127 * 256);
}

void TestDecodedTable()
{
  const std::vector<float>& t = sd::DecodedTable();
  PDVR_CHECK_EQ(t.size(), 3u * 65536u);
  // Row j = 127: phi = -89.5 + 127 * 179 / 254 = 0, column 0: theta 0, no
  // rotation at all: (1, 0, 0) exactly.
  const size_t x = 3 * (127 * 256);
  PDVR_CHECK_EQ(t[x], 1.0f);
  PDVR_CHECK_EQ(t[x + 1], 0.0f);
  PDVR_CHECK_EQ(t[x + 2], 0.0f);
  // Row 254, column 0: (1, 0, 0) turned about y by -89.5 degrees.
  const size_t top = 3 * (254 * 256);
  const double phi = 89.5 * M_PI / 180.0;
  PDVR_CHECK_NEAR(t[top], std::cos(phi), 1e-6);
  PDVR_CHECK_NEAR(t[top + 1], 0.0, 1e-6);
  PDVR_CHECK_NEAR(t[top + 2], std::sin(phi), 1e-6);
  // Row 127, column 64: theta = 64 * 359 / 255 degrees about z.
  const double theta = 64 * 359.0 / 255.0 * M_PI / 180.0;
  PDVR_CHECK_NEAR(t[3 * (127 * 256 + 64)], std::cos(theta), 1e-6);
  PDVR_CHECK_NEAR(t[3 * (127 * 256 + 64) + 1], std::sin(theta), 1e-6);
  // Row 255: the zero normal, whatever the column.
  for (int i = 0; i < 256; ++i)
  {
    const size_t k = 3 * static_cast<size_t>(255 * 256 + i);
    PDVR_CHECK(t[k] == 0.0f && t[k + 1] == 0.0f && t[k + 2] == 0.0f);
  }
  // Every other code is a unit vector.
  int notUnit = 0;
  for (int c = 0; c < 255 * 256; ++c)
  {
    const double n = std::sqrt(double(t[3 * c]) * t[3 * c] + double(t[3 * c + 1]) * t[3 * c + 1] +
      double(t[3 * c + 2]) * t[3 * c + 2]);
    notUnit += std::fabs(n - 1.0) > 1e-6 ? 1 : 0;
  }
  PDVR_CHECK_EQ(notUnit, 0);
}

// A 3 x 3 x 3 ramp, 10 x + 20 y + 30 z, unit spacing (aspect 2 per axis).
std::vector<double> Ramp()
{
  std::vector<double> v;
  for (int z = 0; z < 3; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 3; ++x)
        v.push_back(10.0 * x + 20.0 * y + 30.0 * z);
  return v;
}

void CheckNormal(const FixedPointGradientJob& job, int x, int y, int z, double ex, double ey, double ez)
{
  float n[3];
  fp::NormalAt(job, x, y, z, n);
  const double length = std::sqrt(ex * ex + ey * ey + ez * ez);
  PDVR_CHECK_NEAR(n[0], ex / length, 1e-6);
  PDVR_CHECK_NEAR(n[1], ey / length, 1e-6);
  PDVR_CHECK_NEAR(n[2], ez / length, 1e-6);
}

void TestGradients()
{
  const std::vector<double> ramp = Ramp();
  FixedPointGradientJob job;
  job.Voxels = &ramp;
  job.Dimensions[0] = job.Dimensions[1] = job.Dimensions[2] = 3;
  job.Range[0] = 0.0;
  job.Range[1] = 120.0;
  // Inside: v(x - 1) - v(x + 1) per axis over the aspect 2: (-10, -20, -30).
  CheckNormal(job, 1, 1, 1, -10, -20, -30);
  // A face of the integer estimator: one-sided and not doubled, v(0) - v(1).
  CheckNormal(job, 0, 1, 1, -5, -20, -30);
  // Two threads: slices [0, 1) and [1, 3); slice 0 is its slab's last, so
  // its z difference is v(z) - v(z) = 0.
  CheckNormal(job, 1, 1, 0, -10, -20, -15);
  job.Threads = 2;
  CheckNormal(job, 1, 1, 0, -10, -20, 0);
  CheckNormal(job, 1, 1, 1, -10, -20, -30); // slab 1 starts at 1: central
  job.Threads = 1;
  // The generic estimator doubles the one-sided difference at a face.
  job.Estimator = FixedPointGradientEstimator::Generic;
  CheckNormal(job, 0, 1, 1, -10, -20, -30);
  CheckNormal(job, 1, 1, 1, -10, -20, -30);
  // The aspect: spacing (1, 1, 4), mean 2, aspect (1, 1, 4).
  job.Spacing[2] = 4.0;
  CheckNormal(job, 1, 1, 1, -20, -40, -15);
  job.Spacing[2] = 1.0;
  // A constant volume has no normal anywhere (the generic estimator's
  // three tries find nothing above the tolerance): the zero code. (6 voxels
  // a side: its tries at distance 3 stay inside the volume.)
  const std::vector<double> flat(216, 7.0);
  job.Voxels = &flat;
  job.Dimensions[0] = job.Dimensions[1] = job.Dimensions[2] = 6;
  std::vector<uint16_t> codes;
  EncodeFixedPointNormals(job, &codes);
  PDVR_CHECK_EQ(codes.size(), 216u);
  PDVR_CHECK(std::count(codes.begin(), codes.end(), sd::ZeroNormal) == 216);
  // The ramp's codes are the encoder's codes of its normals.
  job.Voxels = &ramp;
  job.Dimensions[0] = job.Dimensions[1] = job.Dimensions[2] = 3;
  EncodeFixedPointNormals(job, &codes);
  float n[3];
  fp::NormalAt(job, 1, 1, 1, n);
  PDVR_CHECK_EQ(codes[13], sd::Encode(n));
}

void TestShadingTables()
{
  // A headlight along +z (the camera at z = -10): towards the light is
  // (0, 0, -1), the view direction (0, 0, 1), the half vector (0, 0, -1).
  FixedPointLighting lighting;
  lighting.Shade = true;
  lighting.CameraPosition[2] = -10.0;
  lighting.CameraFocalPoint[2] = 0.0;
  FixedPointLight light;
  light.Position[2] = -10.0;
  light.FocalPoint[2] = 0.0;
  light.AmbientColor[0] = light.AmbientColor[1] = light.AmbientColor[2] = 0.5;
  lighting.Lights.push_back(light);
  PDVR_CHECK(CheckFixedPointLighting(lighting).empty());
  EncodedShadingTables t;
  BuildEncodedShadingTables(lighting, &t);
  const std::vector<float>& n = sd::DecodedTable();
  // The zero normal: ambient only, 0.1 x 0.5.
  PDVR_CHECK_EQ(t.Diffuse[0][sd::ZeroNormal], static_cast<float>(0.1 * 0.5));
  PDVR_CHECK_EQ(t.Specular[0][sd::ZeroNormal], 0.0f);
  // (1, 0, 0): perpendicular to the light, ambient only.
  PDVR_CHECK_EQ(t.Diffuse[1][127 * 256], static_cast<float>(0.1 * 0.5));
  PDVR_CHECK_EQ(t.Specular[1][127 * 256], 0.0f);
  // Row 0 (phi -89.5, towards the camera): n.l = -n_z > 0, lit directly;
  // ambient, then 0.7 n.l, specular 0.2 (n.h)^10, each rounded to float.
  const int front = 0;
  const double nl = -static_cast<double>(n[3 * front + 2]);
  PDVR_CHECK_EQ(t.Diffuse[2][front], static_cast<float>(0.1 * 0.5) + static_cast<float>(0.7 * nl * 1.0));
  PDVR_CHECK_EQ(t.Specular[2][front], static_cast<float>(0.2 * std::pow(nl, 10.0) * 1.0));
  PDVR_CHECK_NEAR(t.Diffuse[2][front], 0.05 + 0.7, 1e-4);
  // Row 254 (facing away from the viewer): two-sided lighting flips it.
  const int back = 254 * 256;
  PDVR_CHECK_EQ(t.Diffuse[0][back], static_cast<float>(0.1 * 0.5) + static_cast<float>(0.7 * static_cast<double>(n[3 * back + 2]) * 1.0));
  lighting.TwoSided = false;
  BuildEncodedShadingTables(lighting, &t);
  PDVR_CHECK_EQ(t.Diffuse[0][back], static_cast<float>(0.1 * 0.5));
  PDVR_CHECK_EQ(t.Specular[0][back], 0.0f);
  // Two lights add up, ambient included.
  lighting.Lights.push_back(light);
  BuildEncodedShadingTables(lighting, &t);
  PDVR_CHECK_EQ(t.Diffuse[0][sd::ZeroNormal], static_cast<float>(0.1 * 0.5) + static_cast<float>(0.1 * 0.5));
  // No light at all: UpdateShadingTable's light of intensity 0.
  lighting.Lights.clear();
  BuildEncodedShadingTables(lighting, &t);
  PDVR_CHECK_EQ(t.Diffuse[0][front], 0.0f);
  // A light with no direction is refused.
  FixedPointLight still;
  still.Position[2] = still.FocalPoint[2] = 3.0;
  lighting.Lights.push_back(still);
  PDVR_CHECK(CheckFixedPointLighting(lighting).find("no direction") != std::string::npos);
  // The 16-bit entries: x 32767 + 0.5 truncated, through a 32-bit integer.
  PDVR_CHECK_EQ(fp::ShadingEntry(0.7f), 22937);  // 22936.90 + 0.5
  PDVR_CHECK_EQ(fp::ShadingEntry(1.0f), 32767);
  PDVR_CHECK_EQ(fp::ShadingEntry(2.5f), 16382);  // 81918 mod 65536
  PDVR_CHECK_EQ(fp::ShadingEntry(1e10f), 0);     // INT_MIN's low 16 bits
}

void TestShadeSample()
{
  FixedPointShadingTables tables;
  tables.Diffuse.assign(3 * 65536, 0);
  tables.Specular.assign(3 * 65536, 0);
  for (int c = 0; c < 3; ++c)
  {
    tables.Diffuse[3 * 5 + c] = 16384;
    tables.Specular[3 * 5 + c] = 3277;
    tables.Diffuse[3 * 6 + c] = 65535;
    tables.Specular[3 * 6 + c] = 65535;
  }
  // rgb = (d rgb + 0x7fff) >> 15 + (s a + 0x7fff) >> 15:
  // (16384 20000 + 32767) >> 15 = 10000, (3277 30000 + 32767) >> 15 = 3001.
  uint16_t tmp[4] = { 20000, 10000, 0, 30000 };
  fp::ShadeSampleNearest(tables, 5, tmp);
  PDVR_CHECK_EQ(tmp[0], 13001);
  PDVR_CHECK_EQ(tmp[1], 8001); // 5000 + 3001
  PDVR_CHECK_EQ(tmp[2], 3001);
  PDVR_CHECK_EQ(tmp[3], 30000); // the opacity is not shaded
  // The sum is an unsigned short: 65534 + 65534 wraps to 65532.
  uint16_t bright[4] = { 32767, 0, 0, 32767 };
  fp::ShadeSampleNearest(tables, 6, bright);
  PDVR_CHECK_EQ(bright[0], 65532);
  // Trilinear at the cell's corner A (weights 32765, 0, ...): the
  // interpolated diffuse is (0x7fff + 16384 x 32765) >> 15 = 16383.
  const uint32_t normals[8] = { 5, 5, 5, 5, 5, 5, 5, 5 };
  const uint32_t pos[3] = { 0, 0, 0 };
  uint16_t corner[4] = { 20000, 0, 0, 0 };
  fp::ShadeSample(tables, normals, pos, corner);
  PDVR_CHECK_EQ(corner[0], 10000); // (16383 x 20000 + 0x7fff) >> 15; no specular at opacity 0
}

// A 2 x 2 x 5 uint8 volume of planes along z (50, 20, 30, 40, 0), seen
// along +z (AlongZ, depth 4; the camera and the headlight at z = -10):
// normals along -z or +z.
FixedPointJob PlanesJob(SampleInterpolation interpolation)
{
  FixedPointJob job = PlanesAlongZ();
  job.Modes.Interpolation = interpolation;
  job.Lighting.CameraPosition[0] = job.Lighting.CameraPosition[1] = 0.5;
  job.Lighting.CameraPosition[2] = -10.0;
  job.Lighting.CameraFocalPoint[0] = job.Lighting.CameraFocalPoint[1] = 0.5;
  job.Lighting.CameraFocalPoint[2] = 2.0;
  FixedPointLight headlight;
  std::copy(job.Lighting.CameraPosition, job.Lighting.CameraPosition + 3, headlight.Position);
  std::copy(job.Lighting.CameraFocalPoint, job.Lighting.CameraFocalPoint + 3, headlight.FocalPoint);
  job.Lighting.Lights.push_back(headlight);
  return job;
}

std::vector<uint16_t> RayPixels(const FixedPointJob& job)
{
  FixedPointImage image;
  const std::string error = RenderFixedPointRayImage(job, &image);
  PDVR_CHECK_MSG(error.empty(), error.c_str());
  return image.Pixels;
}

void TestShadedRenders()
{
  for (SampleInterpolation interpolation : { SampleInterpolation::Linear, SampleInterpolation::Nearest })
  {
    FixedPointJob unlit = PlanesJob(interpolation);
    const std::vector<uint16_t> plain = RayPixels(unlit);
    PDVR_CHECK(plain[3] > 0); // the ray met the planes
    // Every table entry 1 (ambient 1 of a light whose ambient colour is 1,
    // no diffuse, no specular): (32767 c + 0x7fff) >> 15 = c, so the
    // nearest loop's image is the unlit one; the trilinear loop
    // interpolates the entries with weights summing to 32765..32768, which
    // takes up to one unit off a channel per sample.
    FixedPointJob neutral = unlit;
    neutral.Lighting.Shade = true;
    neutral.Lighting.Ambient = 1.0;
    neutral.Lighting.Diffuse = 0.0;
    neutral.Lighting.Specular = 0.0;
    for (double& c : neutral.Lighting.Lights[0].AmbientColor)
    {
      c = 1.0;
    }
    const std::vector<uint16_t> same = RayPixels(neutral);
    if (interpolation == SampleInterpolation::Nearest)
    {
      PDVR_CHECK(same == plain);
    }
    else
    {
      for (int c = 0; c < 4; ++c)
      {
        PDVR_CHECK(same[c] <= plain[c] && same[c] + 3 >= plain[c]);
      }
      PDVR_CHECK_EQ(same[3], plain[3]);
    }
    // Half of that: the colour darkens, the opacity stays.
    FixedPointJob dim = neutral;
    dim.Lighting.Ambient = 0.5;
    const std::vector<uint16_t> dark = RayPixels(dim);
    PDVR_CHECK(dark[0] < plain[0] && dark[0] > plain[0] / 3 && dark[3] == plain[3]);
    // The headlight's own colours (ambient 0): the planes' normals point
    // along -z (facing the light) and +z (away, flipped by two-sided
    // lighting); one-sided lighting leaves the latter dark.
    FixedPointJob lit = unlit;
    lit.Lighting.Shade = true;
    const std::vector<uint16_t> twoSided = RayPixels(lit);
    lit.Lighting.TwoSided = false;
    const std::vector<uint16_t> oneSided = RayPixels(lit);
    PDVR_CHECK(twoSided != oneSided && twoSided[3] == oneSided[3] && oneSided[0] < twoSided[0]);
    // The MIP helper does not shade.
    FixedPointJob mip = lit;
    mip.Modes.Blend = BlendMode::MaximumIntensity;
    FixedPointJob mipUnlit = unlit;
    mipUnlit.Modes.Blend = BlendMode::MaximumIntensity;
    PDVR_CHECK(RayPixels(mip) == RayPixels(mipUnlit));
    // Additive goes through the composite shade helper: shaded.
    FixedPointJob additive = lit;
    additive.Modes.Blend = BlendMode::Additive;
    FixedPointJob additiveUnlit = unlit;
    additiveUnlit.Modes.Blend = BlendMode::Additive;
    PDVR_CHECK(RayPixels(additive) != RayPixels(additiveUnlit));
  }
  // The exact loop stages are not computed for shaded jobs.
  FixedPointJob staged = PlanesJob(SampleInterpolation::Linear);
  staged.Lighting.Shade = true;
  staged.Stages.ExactArithmetic = true;
  FixedPointImage image;
  PDVR_CHECK(RenderFixedPointRayImage(staged, &image).find("unshaded scenes only") != std::string::npos);
  // A light without direction is refused before any ray.
  FixedPointJob bad = PlanesJob(SampleInterpolation::Linear);
  bad.Lighting.Shade = true;
  bad.Lighting.Lights[0].FocalPoint[2] = bad.Lighting.Lights[0].Position[2];
  PDVR_CHECK(RenderFixedPointRayImage(bad, &image).find("no direction") != std::string::npos);
}

} // namespace

int main()
{
  TestEncoder();
  TestDecodedTable();
  TestGradients();
  TestShadingTables();
  TestShadeSample();
  TestShadedRenders();
  return PDVR_TEST_RESULT();
}
