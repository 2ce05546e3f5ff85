// VTK's OpenGL GPU ray caster (vtkOpenGLGPUVolumeRayCastMapper, VTK 9.2) as
// it runs on Mesa's llvmpipe, emulated on the CPU stage by stage: the volume
// texture as VTK uploads it and the texture unit filters it, the
// transfer-function tables (width, float entries, opacity correction on the
// CPU, texel-centred lookup), the GLSL ray loop (first sample one step in,
// no partial last step, early termination at alpha > 1 - 1/255) with each
// of VTK's blend modes but Slice, linear or nearest sampling, in a chosen
// format, and the RGBA8 framebuffer. docs/audit.md lists every operation
// and what still differs from the real renderer.
#pragma once

#include "PipelineProfile.h"
#include "RayGeometry.h"
#include "RayModes.h"
#include "TransferFunction.h"

#include <string>
#include <vector>

namespace pdvr
{
namespace pipeline
{

struct GpuVolume
{
  const double* Values = nullptr; // voxels, x fastest, as the data holds them
  int Dimensions[3] = { 0, 0, 0 };
  ScalarKind Kind = ScalarKind::Other;
  double Range[2] = { 0.0, 1.0 }; // the array's finite range (vtkDataArray::GetFiniteRange)
};

// The tables as VTK samples them (vtkPiecewiseFunction / vtkColorTransferFunction
// GetTable over the data range, float entries), before opacity correction.
struct GpuTables
{
  std::vector<float> Opacity;
  std::vector<float> Colour; // r, g, b per entry (its own width: Colour.size() / 3)
};

struct GpuJob
{
  // Pixel rays, with GridGeometry::StepWorld the sample distance.
  const RayGenerator* Rays = nullptr;
  GpuVolume Volume;
  GpuTables Tables;
  // The functions in binary64, for an exact table (Profile.TableWidth < 0).
  const TransferFunctions* Functions = nullptr;
  double SampleDistance = 1.0; // as the mapper holds it (a float)
  double UnitDistance = 1.0;   // the property's scalar opacity unit distance
  PipelineProfile Profile;
  // Nearest or linear sampling, the blend mode and what it reads.
  RayModes Modes;
  int Width = 0;
  int Height = 0;
  int Threads = 0;
  // Ray jitter (vtkGPUVolumeRayCastMapper::UseJittering, on in ParaView's
  // Volume representation): the first sample lies jitter(x, y) steps past
  // the entry instead of one, jitter read from a JitterSize^2 table (rows
  // from the bottom, repeated over the window) at the pixel's window
  // coordinates: image pixel (i, j) is window pixel (i, j) + WindowOffset.
  // Empty: no jitter.
  std::vector<float> Jitter;
  int JitterSize = 64;
  int WindowOffset[2] = { 0, 0 };
  // For tests: the ray loop's operations through MPFR instead of the fast
  // kernels (the same bits).
  bool UseMpfr = false;
};

struct GpuStatistics
{
  long long Samples = 0;
  long long RaysHit = 0;
  double Seconds = 0.0;
  VolumeStorage Storage = VolumeStorage::Native; // as resolved for the data
  TextureFilter Filter = TextureFilter::Native;
};

// VTK's table width for a function whose EstimateMinNumberOfSamples over
// the data range is `estimate`: max(1024, next power of two), at most
// `maxTexture` (GL_MAX_TEXTURE_SIZE).
int VtkGpuTableWidth(int estimate, int maxTexture = 16384);

// The storage and filter VTK and llvmpipe use for this kind of data.
VolumeStorage ResolveStorage(VolumeStorage s, ScalarKind kind);
TextureFilter ResolveFilter(TextureFilter f, VolumeStorage resolved);

// Fills rgba (Width * Height * 4, premultiplied, row 0 at the bottom): the
// framebuffer's values k / 255 with 8-bit output, else the ray loop's
// values. Returns "" or a message naming the problem.
std::string RenderGpuImage(const GpuJob& job, double* rgba, GpuStatistics* stats = nullptr);

} // namespace pipeline
} // namespace pdvr
