// The real renderers the audit measures: VTK's own volume mappers drawn by
// the OpenGL this machine has (Mesa's llvmpipe under Xvfb here), each in an
// offscreen window of its own, read back as the framebuffer holds them
// (premultiplied RGBA8 over black with alpha 0) as k / 255.
//
// Each is set up the way the audit's simulation assumes (docs/audit.md):
// automatic sample distances off, the sample distance given, one still
// render repeated until two agree (VTK's GPU mapper skips the opacity
// correction of its first table build after a transfer-function change, so
// the first frame differs from the later ones). A window lives only inside
// one call, on the calling thread (its own X connection and GL context), so
// the audit may run on a worker thread beside a GUI.
#pragma once

#include "PrecisionAuditImage.h"

#include "vtkFloatArray.h"
#include "vtkSmartPointer.h"

#include <array>
#include <string>
#include <vector>

class vtkCamera;
class vtkImageData;
class vtkVolumeProperty;

namespace pdvr
{
namespace audit
{

// How a real mapper is set up beyond the scene: the sample distance (world
// units, automatic adjustment off), VTK's ray jitter (GPU only), the
// mapper's blend mode (vtkVolumeMapper's number) and the lights: the
// renderer's own headlight, or VTK's light kit (ParaView's default lights).
struct RealSettings
{
  double SampleDistance = 1.0;
  bool Jitter = false;
  int BlendMode = 0;
  bool LightKit = false;
  // The mapper's clipping planes (origin, normal in world coordinates) and
  // cropping (region planes in data coordinates, VTK's region flags).
  std::vector<std::array<double, 6>> ClippingPlanes;
  bool Cropping = false;
  double CroppingRegionPlanes[6] = { 0, 0, 0, 0, 0, 0 };
  int CroppingRegionFlags = 0x2000;
};

struct RealRecord
{
  std::string Renderer, OpenGLRenderer, OpenGLVersion;
  int Frames = 0;
  double SampleDistance = 0.0;
  bool Jitter = false;
  int BlendMode = 0;
  int Lights = 0;
  // vtk-fixed-point: the mapper's 16-bit image before its display, each
  // in-use pixel's four values / 32767 at its window pixel (width x height
  // x 4, rows from the bottom, 0 where no ray was cast): what the
  // vtk-fixed-point profile gives with output=float.
  std::vector<double> RayImage;
};

// The real mapper's image ("vtk-gpu": vtkOpenGLGPUVolumeRayCastMapper,
// "vtk-fixed-point": vtkFixedPointVolumeRayCastMapper on one thread) of the
// volume seen by the camera at width x height, rows from the bottom. False
// with *error: no OpenGL 3.2 (VTK's message quoted), jitter asked of the
// fixed-point mapper, or frames that never agree.
bool RenderReal(const std::string& renderer, vtkImageData* image, vtkVolumeProperty* property, vtkCamera* camera,
  int width, int height, const RealSettings& settings, RgbaImage* out, RealRecord* record, std::string* error);

// VTK's 64 x 64 jitter noise as 4096 values k / 255.0f, rows from the
// bottom (jitter of window pixel (x, y) = table[(y % 64) * 64 + x % 64]),
// measured from the real GPU mapper once per process: a float volume two
// points thick with scalar = z seen along -z, one ray per pixel, opacity 1,
// colour = scalar, so red = 1 - jitter exactly. False with *error when this
// OpenGL does not render that scene as llvmpipe does.
bool JitterNoise(std::vector<float>* table, std::string* error);
// The table as vtkPipelineProfileRenderer::SetJitterTable takes it (none
// for an empty table).
vtkSmartPointer<vtkFloatArray> JitterArray(const std::vector<float>& table);

} // namespace audit
} // namespace pdvr
