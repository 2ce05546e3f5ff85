// Pipeline profiles: how a real renderer rounds at each stage (volume
// storage, texture filtering, transfer-function tables, the ray loop's
// arithmetic, the pixel format it writes, compositing across ranks), as
// opposed to the idealized pipeline of Base/Render where every operation is
// rounded to one format. A named profile describes one renderer as VTK 9.2 /
// ParaView 5.11 run it (docs/audit.md); any stage can be overridden, and any
// stage can be made exact, which is how the audit attributes a renderer's
// error to its stages.
#pragma once

#include "NumberFormat.h"

#include <string>

namespace pdvr
{
namespace pipeline
{

// The scalar type of the data as the renderer receives it (it decides how
// VTK stores the volume).
enum class ScalarKind : int
{
  UInt8 = 0,
  Int8 = 1,
  UInt16 = 2,
  Int16 = 3,
  Float32 = 4,
  Other = 5 // int, double, 64-bit integers: converted on the CPU
};

// Where the sample values come from.
enum class VolumeStorage : int
{
  Exact = 0,   // the binary64 voxels, trilinear interpolation in binary64
  Native = 1,  // what VTK's mapper does with this scalar type (resolved per data set)
  Unorm8 = 2,  // GL_R8: k / 255
  Snorm8 = 3,  // GL_R8_SNORM: max(k / 127, -1)
  Unorm16 = 4, // GL_R16: k / 65535
  Snorm16 = 5, // GL_R16_SNORM: max(k / 32767, -1)
  Fp32 = 6,    // GL_R32F: the float value (VTK normalizes large types on the CPU first)
  Fp16 = 7     // GL_R16F: the value rounded to binary16 (a what-if: VTK never does this)
};
const char* VolumeStorageName(VolumeStorage s);
bool VolumeStorageByName(const std::string& name, VolumeStorage* s);

// How the texture unit filters a volume texel neighbourhood.
enum class TextureFilter : int
{
  Exact = 0,         // binary64 (only with Exact storage)
  FloatFused = 1,    // Mesa llvmpipe's float path: float weights, fmaf lerps, x then y then z
  Unorm8Integer = 2, // llvmpipe's 8-bit path: 8-bit weights, every lerp rounded to 8 bits
  Native = 3         // what the driver does for the storage: Unorm8Integer for Unorm8, else FloatFused
};
const char* TextureFilterName(TextureFilter f);
bool TextureFilterByName(const std::string& name, TextureFilter* f);

struct PipelineProfile
{
  std::string Name = "vtk-gpu";
  // Renderer family: the ray geometry and the loop follow this mapper.
  enum class Family : int
  {
    VtkGpu = 0,       // vtkOpenGLGPUVolumeRayCastMapper
    VtkFixedPoint = 1 // vtkFixedPointVolumeRayCastMapper
  } Renderer = Family::VtkGpu;

  VolumeStorage Storage = VolumeStorage::Native;
  TextureFilter Filter = TextureFilter::Native;
  // Transfer-function tables: 0 entries means VTK's own choice (GPU:
  // max(1024, next power of two of range / smallest node spacing); fixed
  // point: one entry per integer value or 32768); -1 means no table (the
  // functions evaluated exactly in binary64 for every sample).
  int TableWidth = 0;
  // The ray loop's arithmetic (GLSL float on the GPU); ignored by the
  // fixed-point family, whose loop is integer.
  NumberFormat RayLoop;
  // Lighting (Shade on): false, the shader's own (vtk-gpu: its gradient of
  // texture fetches, its frames and order of operations, in the ray loop's
  // format); true, the lit colour as the exact renderer computes it
  // (docs/numerics.md 3.11 in binary64: the gradient of the exact
  // interpolation one voxel either side, world-space normals).
  bool ExactShading = false;
  // The pixel format written: 8 (RGBA8 framebuffer) or 0 (float: exact output).
  int OutputBits = 8;
  // Ranks whose images are composited (IceT), and the bits of that
  // compositing: 8 (RGBA_UBYTE) or 0 (float).
  int Ranks = 1;
  int CompositingBits = 8;
  // Samples per voxel: the step is the smallest spacing / s.
  double SamplesPerVoxel = 1.0;
};

// "vtk-gpu", "vtk-fixed-point", "paraview-icet-N" (N >= 1 ranks of vtk-gpu).
// Returns false with a message naming the known profiles.
bool ProfileByName(const std::string& name, PipelineProfile* profile, std::string* error);
// Applies "key=value[,key=value...]" overrides: storage, filter, table,
// arithmetic (a format name), output (8 or float), ranks, compositing (8 or
// float), s. An empty string changes nothing.
bool ApplyOverrides(const std::string& overrides, PipelineProfile* profile, std::string* error);
// The profile as "key=value,..." (every stage), for records and messages.
std::string Describe(const PipelineProfile& profile);
// The names ProfileByName knows, for messages and --help.
std::string ProfileNames();
// The profiles of one renderer (no compositing of ranks), in the order the
// server-manager XML lists them: 0 vtk-gpu, 1 vtk-fixed-point; nullptr past
// the end.
const char* SingleRendererProfileAt(int i);

} // namespace pipeline
} // namespace pdvr
