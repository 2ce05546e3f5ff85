// A CPU emulation of VTK 9.2's vtkFixedPointVolumeRayCastMapper (the one in
// ParaView 5.11), VTK-free and bit-faithful: one-component point scalars,
// the blend modes the mapper renders (Composite and Additive through its
// composite helper, or with Shade its composite shade helper; Maximum and
// Minimum Intensity through its MIP helper, which never shades),
// trilinear or nearest interpolation, no gradient opacity, no cropping or
// clipping planes, ImageSampleDistance 1, one volume with an identity matrix. It
// reproduces the mapper's float ray setup, its 15-bit fixed-point
// positions, weights, tables and compositing, its space leaping over 4-voxel
// blocks, its row bounds, and the display of its 16-bit image (a GL_RGBA16
// texture scaled by 2, linearly filtered across a quad, blended into an RGBA8
// framebuffer as Mesa's llvmpipe does it).
//
// The transfer-function tables come in as VTK's GetTable calls produce them
// (floats, so midpoint, sharpness and colour spaces are VTK's own); the
// fixed-point conversion and the opacity correction are done here. The
// matrices come in as the mapper computes them (doubles); they are rounded
// to float where the mapper rounds them.
#pragma once

#include "EncodedGradientShading.h"
#include "FixedPointNormals.h"
#include "PipelineProfile.h"
#include "RayModes.h"
#include "TransferFunction.h"

#include <cstdint>
#include <string>
#include <vector>

namespace pdvr
{
namespace pipeline
{

// Table size, shift and scale of the scalar -> table index conversion
// (UpdateColorTable): one entry per integer value when the range fits in
// 32767 and the type is not float/double, else 32768 entries and a scale.
struct FixedPointTableLayout
{
  int Size = 0;
  float Shift = 0.0f; // -(float)min
  float Scale = 1.0f; // (float)(32767 / (max - min)), or 1
};
// The layout the mapper chooses for data of this kind (doubleScalars: a
// VTK_DOUBLE array, which ScalarKind::Other does not tell apart from
// integers) and range (GetRange). Returns "" or the problem.
std::string FixedPointTableLayoutFor(
  ScalarKind kind, bool doubleScalars, const double range[2], FixedPointTableLayout* layout);

// Stages of the mapper made exact, one switch each, so that an audit can
// attribute the mapper's error to them (docs/audit.md). All false: the
// mapper itself, bit for bit. Any combination is allowed.
struct FixedPointStages
{
  // table=exact: no tables. Opacity and colour are the piecewise-linear
  // Functions evaluated in binary64 at the sample's scalar, the opacity
  // corrected per sample, 1 - (1 - a)^(d / unit) (no 0.0001 threshold).
  // Without ExactScalars the scalar is still the mapper's truncated table
  // index, as the data value that table entry was sampled at
  // (min + index * (max - min) / (size - 1)).
  bool ExactTables = false;
  // storage=exact: the sample's scalar is the binary64 trilinear
  // interpolation of the binary64 voxels at the sample's position (the
  // mapper's cell and 15-bit fraction / 32767 unless ExactArithmetic).
  // Without ExactTables the table entry nearest to that scalar is used.
  bool ExactScalars = false;
  // arithmetic=fp64: the ray positions (the clipped, aligned start plus k
  // times the float direction, in voxels, no 15-bit positions and no
  // cell = pos >> 15 quirk), the weights, premultiplication, accumulation
  // and remaining opacity in binary64; the ray stops only when the
  // remaining transmittance is exactly 0 (the mapper: below 255/32767).
  // Without ExactScalars the index is the interpolated corner indices with
  // exact weights, rounded up as the mapper's (0x7fff + sum) >> 15 does.
  // Without FloatOutput the results are rounded to the 15-bit image.
  bool ExactArithmetic = false;
  // output=float: each ray's result (premultiplied RGBA in [0, 1]: the
  // binary64 value, or the 15-bit value / 32767) is the pixel it was cast
  // through; no unsigned-short image, texture, display filtering or RGBA8.
  // The pixels the row bounds never cast stay 0 (ray geometry).
  bool FloatOutput = false;
  // Any stage of the ray loop (not only the output) is exact. (The exact
  // loop stages exist for unshaded Composite blending with trilinear
  // interpolation only; other modes and Shade refuse them.)
  bool AnyInLoop() const { return ExactTables || ExactScalars || ExactArithmetic; }
};

struct FixedPointJob
{
  // Voxels as doubles, x fastest, Dimensions[0]*Dimensions[1]*Dimensions[2].
  std::vector<double> Voxels;
  ScalarKind Kind = ScalarKind::Float32;
  // The array is VTK_DOUBLE (then the index arithmetic is in double, else
  // in float); only meaningful with ScalarKind::Other.
  bool DoubleScalars = false;
  int Dimensions[3] = { 0, 0, 0 };
  double Spacing[3] = { 1.0, 1.0, 1.0 };
  double Range[2] = { 0.0, 0.0 }; // as vtkDataArray::GetRange(0) gives it
  // vtkColorTransferFunction::GetTable(Range[0], Range[1], size, table) and
  // vtkPiecewiseFunction::GetTable(Range[0], Range[1], size, table), size
  // FixedPointTableLayoutFor(...).Size: 3*size and size floats. (A grey
  // function: its table copied to R, G and B.)
  std::vector<float> ColorTable;
  std::vector<float> OpacityTable;
  // Nearest or trilinear sampling and the blend mode (the mapper refuses
  // Average Intensity and Isosurface; iso-values and the average range are
  // not read). The opacity table is corrected for the sample distance under
  // Composite only, as UpdateColorTable does.
  RayModes Modes;
  double SampleDistance = 1.0;            // world units; the mapper keeps it as a float
  double ScalarOpacityUnitDistance = 1.0; // vtkVolumeProperty's
  // Row-major 4x4 matrices as the mapper computes them in double
  // (ComputeMatrices): view (x, y in [-1, 1], z in [0, 1]) -> voxel index
  // coordinates, and voxel -> view.
  double ViewToVoxels[16] = { 0 };
  double VoxelsToView[16] = { 0 };
  // The camera position in voxel coordinates (WorldToVoxels times the
  // position, divided by w, in double): decides whether the camera is inside.
  double CameraInVoxels[3] = { 0, 0, 0 };
  int Width = 0; // the renderer's size in pixels
  int Height = 0;
  int Threads = 0; // 0: hardware concurrency (results do not depend on it)
  FixedPointStages Stages;
  // The transfer functions (data units), needed by Stages.ExactTables only.
  const TransferFunctions* Functions = nullptr;
  // Shade: the lights and material of the shading tables, and how the
  // mapper estimates the normals (its estimator by scalar type, and its
  // thread count, which splits the integer estimator's slices into slabs).
  // Read under Composite and Additive blending only: the MIP helper does
  // not shade.
  FixedPointLighting Lighting;
  FixedPointGradientEstimator GradientEstimator = FixedPointGradientEstimator::IntegerSlabs;
  int GradientThreads = 1;
  // Whether this job's loop shades (Shade, and a blend mode of the
  // composite helpers).
  bool Shaded() const
  {
    return this->Lighting.Shade && (this->Modes.Blend == BlendMode::Composite || this->Modes.Blend == BlendMode::Additive);
  }
};

// The fixed-point tables (ColorTable 3*32768 entries of 0..32767, not
// premultiplied; OpacityTable 32768, opacity-corrected for the sample
// distance under Composite blending), with the entries past Layout.Size
// zero.
struct FixedPointTables
{
  FixedPointTableLayout Layout;
  std::vector<uint16_t> Color;
  std::vector<uint16_t> Opacity;
};
std::string BuildFixedPointTables(const FixedPointJob& job, FixedPointTables* tables);

// The mapper's unsigned-short image before display: premultiplied RGBA,
// 0..32767, 4*MemorySize[0]*MemorySize[1] values, pixel (i, j) of the in-use
// image at 4*(i + MemorySize[0]*j), row 0 at the bottom; window pixel
// (Origin[0] + i, Origin[1] + j). Drawn is false when the volume lies
// outside the view (the mapper then draws nothing).
struct FixedPointImage
{
  int ViewportSize[2] = { 0, 0 };
  int Origin[2] = { 0, 0 };
  int InUseSize[2] = { 0, 0 };
  int MemorySize[2] = { 0, 0 };
  bool Drawn = false;
  std::vector<uint16_t> Pixels;
  // With Stages.ExactArithmetic: the binary64 ray results in [0, 1], laid
  // out as Pixels (which then hold them rounded to 0..32767); else empty.
  std::vector<double> Values;
};
std::string RenderFixedPointRayImage(const FixedPointJob& job, FixedPointImage* image);

// The display stage on its own: the image's quad over a (0,0,0,0) RGBA8
// framebuffer of width x height; rgba gets width*height*4 values k/255,
// pixel index i + width*j, row 0 at the bottom.
void DisplayFixedPointImage(const FixedPointImage& image, int width, int height, double* rgba);

// Stages.FloatOutput's output: each in-use pixel's ray result (Values, or
// Pixels / 32767) written at window pixel Origin + (i, j), the rest 0.
void WriteFixedPointRays(const FixedPointImage& image, int width, int height, double* rgba);

// Both: the frame as it lands in the framebuffer (or, with
// Stages.FloatOutput, WriteFixedPointRays). Returns "" or the problem
// (then rgba is untouched).
std::string RenderFixedPointImage(const FixedPointJob& job, double* rgba);

// The mapper's elementary operations, exposed for tests.
namespace fixedpoint
{
constexpr unsigned Shift = 15;
constexpr unsigned Mask = 0x7fff;
// (unsigned)(v * 32767 + 0.5) of a float, as ToFixedPointPosition.
uint32_t Position(float v);
// Magnitude with bit 31 set for a direction >= 0, as ToFixedPointDirection.
uint32_t Direction(float d);
// A float table value in [0, 1] -> 0..32767 (round half up).
uint16_t TableEntry(float v);
// The opacity correction of one table entry for factor = sample distance /
// unit distance (entries <= 0.0001 are left as they are).
float CorrectOpacity(float alpha, double factor);
// The table index of a voxel value (truncation of scale * (v + shift), in
// float, or in double for double scalars).
uint32_t ScalarIndex(double v, const FixedPointTableLayout& layout, bool doubleArithmetic);
// The 8 trilinear weights of a position (its low 15 bits per axis), in the
// corner order A (0,0,0), B (+x), C (+y), D (+x+y), E (+z), F, G, H.
void Weights(const uint32_t pos[3], uint32_t w[8]);
// The interpolated index of the 8 corner indices at pos.
uint16_t Interpolate(const uint32_t corners[8], const uint32_t pos[3]);
// One sample's premultiplied colour (LookupColorUS): rgb from the table
// entry and opacity a (a != 0).
void Premultiply(const uint16_t rgb[3], uint16_t a, uint16_t out[3]);
// Front-to-back compositing of a premultiplied sample; returns false when
// the ray terminates (remaining transmittance below 255).
bool Composite(uint32_t color[3], uint16_t* remaining, const uint16_t sample[3], uint16_t alpha);
// The MIP helper's pixel of the extreme index (VTKKWRCHelper_LookupColorMax):
// the table's opacity and the colour premultiplied by it, even for opacity 0.
void ExtremePixel(const FixedPointTables& tables, uint16_t index, uint16_t out[4]);
// The pixel written from the accumulated colour and remaining opacity.
void PixelValue(const uint32_t color[3], uint16_t remaining, uint16_t out[4]);
// The composite shade helper's shading of a premultiplied sample tmp (rgb,
// opacity tmp[3]): VTKKWRCHelper_InterpolateShading, the 8 corners'
// diffuse and specular entries (normals[k]: corner k's encoded normal, the
// corner order of Weights) interpolated with the sample's weights, then
// rgb = diffuse x rgb + specular x opacity, each rounded as (a b + 0x7fff)
// >> 15, the sum kept in 16 bits (as the helper's unsigned short).
void ShadeSample(const FixedPointShadingTables& tables, const uint32_t normals[8], const uint32_t pos[3],
  uint16_t tmp[4]);
// The nearest-neighbour helpers' VTKKWRCHelper_LookupShading: the same with
// the voxel's one normal.
void ShadeSampleNearest(const FixedPointShadingTables& tables, uint32_t normal, uint16_t tmp[4]);
} // namespace fixedpoint

} // namespace pipeline
} // namespace pdvr
