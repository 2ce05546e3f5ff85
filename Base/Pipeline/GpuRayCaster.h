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
#include "ScenePreparation.h"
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

// One switched-on light as VTK's GPU mapper uploads it (floats): its
// colours times its intensity and, for the light-list model, its direction
// in eye coordinates (in_lightDirection: the view transform's
// TransformNormal of normalize(focal point - position)).
struct GpuLight
{
  float Direction[3] = { 0.0f, 0.0f, -1.0f };
  float Ambient[3] = { 0.0f, 0.0f, 0.0f };
  float Diffuse[3] = { 1.0f, 1.0f, 1.0f };
  float Specular[3] = { 1.0f, 1.0f, 1.0f };
};

// Lighting (the property's Shade, Composite and Isosurface only) as VTK's
// shader computes it: the uniforms it reads, as the floats VTK sets
// (vtkOpenGLGPUVolumeRayCastMapper.cxx), gathered by
// vtkPipelineProfileRenderer; docs/audit.md lists the shader's operations.
struct GpuLighting
{
  bool Shade = false;
  // in_ambient, in_diffuse, in_specular, in_shininess (component 0).
  float Ambient = 0.1f, Diffuse = 0.7f, Specular = 0.2f, SpecularPower = 10.0f;
  bool TwoSided = true; // in_twoSidedLighting
  // VTK's DefaultLighting: one switched-on light, a headlight of intensity
  // 1; its direction is from the box's entry point toward in_cameraPos.
  // Otherwise every light of Lights (directional; positional ones refused).
  bool Headlight = false;
  std::vector<GpuLight> Lights;
  float CameraPosition[3] = { 0.0f, 0.0f, 0.0f }; // in_cameraPos (world = dataset coordinates)
  // in_textureToEye as the shader multiplies the gradient by it:
  // normal_r = ((E[r][0] g_0 + E[r][1] g_1) + E[r][2] g_2) (VTK uploads
  // it without the transpose its other matrices get).
  float TextureToEye[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  // in_modelViewMatrix and in_textureDatasetMatrix as GLSL matrices
  // (M[row][column]): the shader forms g_texToView = MV * TD (the volume
  // matrix is the identity) for the sample's eye position.
  float ModelView[4][4] = { { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 }, { 0, 0, 0, 1 } };
  float TextureToDataset[4][4] = { { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 }, { 0, 0, 0, 1 } };
  // in_cellStep (1.f / (n - 1) per axis, texture units) and in_cellSpacing.
  float CellStep[3] = { 1.0f, 1.0f, 1.0f };
  float CellSpacing[3] = { 1.0f, 1.0f, 1.0f };
  // The box's entry points in world coordinates from index space (binary64;
  // the headlight's ip_vertexPos).
  double IndexToWorld[3][4] = { { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 } };
  // For the profile's exact shading (PipelineProfile::ExactShading): the
  // idealized pipeline's lighting of the same scene (world-space lights,
  // the gradient matrix; docs/numerics.md 3.11).
  LightingSettings Exact;
};

// Cropping (vtkVolumeMapper's Cropping) as VTK's shader tests it: each
// sample's texture position g_dataPos against the planes carried into
// texture coordinates, a sample in a region whose flag is off skipped
// (g_skip: not fetched, not blended, not counted).
struct GpuCropping
{
  bool On = false;
  // in_croppingPlanes: the region planes (x0, x1, y0, y1, z0, z1, data
  // coordinates) clamped to the point bounds, as floats.
  float Planes[6] = { 0, 1, 0, 1, 0, 1 };
  // in_inverseTextureDatasetMatrix's diagonal and translation per axis (the
  // shader's datasetToTextureMat * vec4(plane, 0, 0, 1) reads only these).
  float DatasetToTexture[3][2] = { { 1, 0 }, { 1, 0 }, { 1, 0 } };
  int Flags = 0x2000; // VTK's region flags: bit r - 1 keeps region r (1..27)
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
  GpuLighting Lighting;
  GpuCropping Cropping;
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
