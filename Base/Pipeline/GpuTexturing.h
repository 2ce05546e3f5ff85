// Private to GpuRayCaster.cxx: the texture unit, as llvmpipe filters VTK's
// volume texture and transfer-function tables. Every operation is IEEE
// binary32 (float) or integer arithmetic in the order written, or binary64
// for the exact variants; nothing depends on the ray loop's format.
#pragma once

#include "PipelineProfile.h"
#include "ScenePreparation.h"
#include "TransferFunction.h"

#include <cstdint>
#include <string>
#include <vector>

namespace pdvr
{
namespace pipeline
{

// The volume texture: texels as stored, and the scale and bias the shader
// applies to a filtered texel (u = texel * Scale + Bias is the
// transfer-function coordinate, 0 at the data's minimum). Nearest
// interpolation: VTK sets the texture's filter to GL_NEAREST (one texel, no
// weights); the linear filter's kind (TextureFilter) then only says how the
// texel is stored and read.
class VolumeTexture
{
public:
  std::string Build(const double* values, const int dims[3], ScalarKind kind, const double range[2],
    VolumeStorage storage, TextureFilter filter, SampleInterpolation interpolation = SampleInterpolation::Linear);
  // The filtered texel at texture coordinate p (x, y, z), as a float; for
  // the exact filter the exact coordinate u itself (binary64: the trilinear
  // interpolation of the voxels, or under Nearest the voxel at floor(p n)).
  double Fetch(const float p[3]) const;
  double FetchExact(const double p[3]) const;
  bool Exact() const { return this->Filter == TextureFilter::Exact; }
  // Whether the shader's scale and bias apply (false: the texel is u).
  bool ScaleInShader = true;
  float Scale = 1.0f;
  float Bias = 0.0f;

private:
  double FetchInteger8(const float p[3]) const;
  double FetchFloat(const float p[3]) const;
  double FetchNearest(const float p[3]) const;
  TextureFilter Filter = TextureFilter::Exact;
  SampleInterpolation Interpolation = SampleInterpolation::Linear;
  int N[3] = { 0, 0, 0 };
  std::vector<std::uint8_t> Bytes;  // unorm8 texels for the integer path
  std::vector<float> Floats;        // texel values for the float path
  std::vector<double> Doubles;      // exact: data values
  double Lo = 0.0, Hi = 1.0;        // exact: the data range
};

// The transfer-function tables: W x 1 float textures, clamped, filtered as
// the volume is (GL_LINEAR, or GL_NEAREST under Nearest interpolation), the
// opacity adjusted for the sample distance on the CPU in binary64 and stored
// as float as vtkOpenGLVolumeOpacityTable does for the blend mode
// (Composite: 1 - (1 - a)^(d / unit); Additive: a d / unit; the other modes:
// a as it is); or, exact, the binary64 functions adjusted per sample.
class FunctionTables
{
public:
  std::string Build(const std::vector<float>& opacity, const std::vector<float>& colour,
    const TransferFunctions* exact, double sampleDistance, double unitDistance, const double range[2],
    BlendMode blend = BlendMode::Composite, SampleInterpolation interpolation = SampleInterpolation::Linear);
  // Adjusted opacity and clamped colour at coordinate u.
  void Lookup(double u, double* alpha) const;
  void LookupColour(double u, double rgb[3]) const;

private:
  double Adjust(double alpha) const;
  bool ExactFunctions = false;
  BlendMode Blend = BlendMode::Composite;
  SampleInterpolation Interpolation = SampleInterpolation::Linear;
  std::vector<float> Opacity;
  std::vector<float> Colour;
  const TransferFunctions* Functions = nullptr;
  double Factor = 1.0;
  double Lo = 0.0, Hi = 1.0;
};

} // namespace pipeline
} // namespace pdvr
