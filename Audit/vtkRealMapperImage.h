/**
 * @class vtkRealMapperImage
 * @brief The image one of VTK's own volume mappers draws of a scene: the
 * "real" renderer of the audit (docs/audit.md), for pvpython and the tests
 * that compare the precision ray caster with VTK's mappers.
 *
 * Render() draws the volume with the property and camera given, in an
 * offscreen window of its own, the way the audit measures a real renderer
 * (PrecisionRealRenderers.h: automatic sample distances off, one still
 * render repeated until two frames agree, read back as premultiplied RGBA8
 * over black with alpha 0, as k / 255). The blend mode and the lights (the
 * renderer's headlight, or VTK's light kit: ParaView's default lights) are
 * the scene's; the audit itself renders Composite under the headlight.
 */
#pragma once

#include "PrecisionDVRAuditModule.h"

#include "vtkObject.h"
#include "vtkSmartPointer.h"

#include <array>
#include <string>
#include <vector>

class vtkCamera;
class vtkImageData;
class vtkVolumeProperty;

class PRECISIONDVRAUDIT_EXPORT vtkRealMapperImage : public vtkObject
{
public:
  static vtkRealMapperImage* New();
  vtkTypeMacro(vtkRealMapperImage, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The mapper ("vtk-gpu": vtkOpenGLGPUVolumeRayCastMapper, the default;
   * "vtk-fixed-point": vtkFixedPointVolumeRayCastMapper on one thread), its
   * sample distance in world units (default 1), VTK's ray jitter (GPU only),
   * its blend mode (vtkVolumeMapper's number, default Composite) and the
   * light kit instead of the headlight (default off).
   */
  vtkSetStdStringFromCharMacro(Renderer);
  vtkGetCharFromStdStringMacro(Renderer);
  vtkSetMacro(SampleDistance, double);
  vtkGetMacro(SampleDistance, double);
  vtkSetMacro(Jitter, bool);
  vtkGetMacro(Jitter, bool);
  vtkSetMacro(BlendMode, int);
  vtkGetMacro(BlendMode, int);
  vtkSetMacro(LightKit, bool);
  vtkGetMacro(LightKit, bool);
  ///@}

  ///@{
  /**
   * The mapper's clipping planes (world coordinates; a point is kept where
   * normal . (x - origin) >= 0) and cropping (vtkVolumeMapper's region
   * planes in data coordinates and region flags; default off).
   */
  void AddClippingPlane(double ox, double oy, double oz, double nx, double ny, double nz);
  void RemoveAllClippingPlanes();
  vtkSetMacro(Cropping, bool);
  vtkGetMacro(Cropping, bool);
  vtkSetVector6Macro(CroppingRegionPlanes, double);
  vtkGetVector6Macro(CroppingRegionPlanes, double);
  vtkSetMacro(CroppingRegionFlags, int);
  vtkGetMacro(CroppingRegionFlags, int);
  ///@}

  /**
   * Draws the volume (its active point scalars) with the property and the
   * camera (copied; the clipping range is reset to the volume) at width x
   * height. False with GetLastError() naming the problem: no OpenGL 3.2,
   * jitter asked of the fixed-point mapper, an unknown renderer, frames
   * that never agree, or a missing input.
   */
  bool Render(vtkImageData* volume, vtkVolumeProperty* property, vtkCamera* camera, int width, int height);

  /**
   * The last image drawn: width x height points, point array "RGBA" (4
   * doubles, premultiplied, rows from the bottom); empty before a render
   * and after a failed one.
   */
  vtkImageData* GetOutputImage();

  /**
   * vtk-fixed-point: the mapper's 16-bit image of the last render before
   * its display (point array "RGBA", the four values / 32767 of each ray at
   * its window pixel, 0 where none was cast): what the vtk-fixed-point
   * profile gives with output=float. Empty for vtk-gpu.
   */
  vtkImageData* GetRayImage();

  /**
   * The sample distance VTK's GPU mapper uses in a ParaView still render of
   * the stock Volume over this extent (vtkSmartVolumeMapper, its sample
   * distance locked to the input spacing, automatic adjustment off;
   * PrecisionIceT.h): what a Precision Volume sets as its s to sample as
   * the stock Volume does.
   */
  static double ParaViewStillSampleDistance(const double spacing[3], const int extent[6]);

  ///@{
  /** What the last render says of itself. */
  vtkGetCharFromStdStringMacro(LastError);
  vtkGetCharFromStdStringMacro(OpenGLRenderer);
  vtkGetCharFromStdStringMacro(OpenGLVersion);
  vtkGetMacro(Frames, int);
  vtkGetMacro(NumberOfLights, int);
  ///@}

protected:
  vtkRealMapperImage();
  ~vtkRealMapperImage() override;

private:
  vtkRealMapperImage(const vtkRealMapperImage&) = delete;
  void operator=(const vtkRealMapperImage&) = delete;

  std::string Renderer = "vtk-gpu";
  double SampleDistance = 1.0;
  bool Jitter = false;
  int BlendMode = 0;
  bool LightKit = false;
  std::vector<std::array<double, 6>> ClippingPlanes;
  bool Cropping = false;
  double CroppingRegionPlanes[6] = { 0, 0, 0, 0, 0, 0 };
  int CroppingRegionFlags = 0x2000; // VTK's default: the sub-volume
  vtkSmartPointer<vtkImageData> Output;
  vtkSmartPointer<vtkImageData> RayImage;
  std::string LastError, OpenGLRenderer, OpenGLVersion;
  int Frames = 0;
  int NumberOfLights = 0;
};
