/**
 * @class vtkPipelineProfileRenderer
 * @brief Renders a vtkImageData as a real renderer's pipeline does, stage by
 * stage, on the CPU: VTK's GPU ray caster on Mesa's llvmpipe ("vtk-gpu"), VTK's
 * fixed-point ray caster ("vtk-fixed-point"), or N ranks of the GPU ray
 * caster composited by IceT ("paraview-icet-N").
 *
 * A profile (Base/Pipeline/PipelineProfile.h) names the renderer; settings
 * override single stages ("table=4096,output=float", "arithmetic=fp16",
 * "storage=exact") or make them exact, which is how `precision-dvr audit`
 * attributes a renderer's error to its stages (docs/audit.md). The image is
 * premultiplied RGBA as the renderer's framebuffer holds it (k / 255 with
 * 8-bit output), row 0 at the bottom, laid out like
 * vtkPrecisionVolumeMapper::GetOutputImage.
 */
#ifndef vtkPipelineProfileRenderer_h
#define vtkPipelineProfileRenderer_h

#include "PrecisionDVRRenderingModule.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkCamera;
class vtkDataArray;
class vtkLightCollection;
class vtkImageData;
class vtkLightCollection;
class vtkVolumeProperty;

class PRECISIONDVRRENDERING_EXPORT vtkPipelineProfileRenderer : public vtkObject
{
public:
  static vtkPipelineProfileRenderer* New();
  vtkTypeMacro(vtkPipelineProfileRenderer, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The renderer profile (default "vtk-gpu") and per-stage overrides,
   * "key=value,..." (storage, filter, table, arithmetic, output,
   * compositing, ranks, s; docs/audit.md). Checked at render time.
   */
  vtkSetStdStringFromCharMacro(Profile);
  vtkGetCharFromStdStringMacro(Profile);
  vtkSetStdStringFromCharMacro(ProfileSettings);
  vtkGetCharFromStdStringMacro(ProfileSettings);
  ///@}

  ///@{
  /**
   * The sample distance in world units; 0 (default): the smallest spacing
   * divided by the profile's s.
   */
  vtkSetMacro(SampleDistance, double);
  vtkGetMacro(SampleDistance, double);
  ///@}

  ///@{
  /**
   * The blend mode, numbered as vtkVolumeMapper's (default Composite), and
   * the range of data values Average Intensity counts
   * (vtkVolumeMapper::AverageIPScalarRange; default every value). The
   * iso-values of Isosurface and the interpolation type come from the
   * volume property. A mode the profile's mapper does not render (the
   * fixed-point mapper's Average Intensity and Isosurface) or Slice fails
   * the render with the reason.
   */
  vtkSetMacro(BlendMode, int);
  vtkGetMacro(BlendMode, int);
  vtkSetVector2Macro(AverageIPScalarRange, double);
  vtkGetVector2Macro(AverageIPScalarRange, double);
  ///@}

  ///@{
  /**
   * Ray jitter as VTK's GPU mapper does it with UseJittering on (ParaView's
   * Volume representation): a square table of values in [0, 1], rows from
   * the bottom, repeated over the window (VTK's 64 x 64 blue noise; see
   * precisiondvr.icet for how it is measured from the real renderer), and
   * the window position of the image's pixel (0, 0). nullptr: no jitter.
   */
  void SetJitterTable(vtkDataArray* values);
  ///@}

  ///@{
  /**
   * The lights a shaded volume (the property's Shade) is lit by, as the
   * renderer holds them (placed for its camera: camera lights after
   * vtkRenderer::UpdateLightsGeometryToFollowCamera, as
   * precisiondvr.render.scene_lights gives them). nullptr (default): the
   * headlight a vtkRenderer makes when it has no light. Two-sided lighting
   * is vtkRenderer's default, on. Both profiles light as their mappers do
   * (docs/audit.md); the fixed-point profile refuses Shade when every light
   * is off (its mapper would build no shading table).
   */
  void SetLights(vtkLightCollection* lights);
  vtkLightCollection* GetLights();
  /** "" when the profile computes Shade, else why not (checked before any render). */
  static std::string ShadeRefusal(const char* profile);
  /** "" when the profile computes the blend mode (vtkVolumeMapper's number), else why not. */
  static std::string BlendModeRefusal(const char* profile, int blendMode);
  ///@}

  ///@{
  /**
   * Cropping as vtkVolumeMapper holds it (off by default; the region planes
   * in data coordinates, VTK's region flags): the vtk-gpu profile crops as
   * VTK's GPU mapper does (a test per sample in texture space,
   * docs/audit.md); the fixed-point profile refuses it.
   */
  vtkSetMacro(Cropping, bool);
  vtkGetMacro(Cropping, bool);
  vtkSetVector6Macro(CroppingRegionPlanes, double);
  vtkGetVector6Macro(CroppingRegionPlanes, double);
  vtkSetMacro(CroppingRegionFlags, int);
  vtkGetMacro(CroppingRegionFlags, int);
  vtkSetVector2Macro(WindowOffset, int);
  vtkGetVector2Macro(WindowOffset, int);
  ///@}

  /**
   * The volume (point scalars, one component) and its property (opacity and
   * RGB colour of component 0, the scalar opacity unit distance, the
   * interpolation type, the iso-values) seen by the camera, width x height
   * pixels. Returns false on error (GetLastError);
   * the output image is then zero.
   */
  bool ComputeImage(vtkImageData* image, vtkVolumeProperty* property, vtkCamera* camera, int width, int height);

  vtkImageData* GetOutputImage();
  const char* GetLastError() const { return this->LastError.c_str(); }
  /** The resolved profile of the last render, every stage ("storage=unorm8,..."). */
  const char* GetLastDescription() const { return this->LastDescription.c_str(); }
  double GetLastSampleDistance() const { return this->LastSampleDistance; }
  double GetLastSeconds() const { return this->LastSeconds; }
  long long GetLastSamples() const { return this->LastSamples; }
  /** The transfer-function table widths used (opacity, colour). */
  int GetLastOpacityTableWidth() const { return this->LastTableWidths[0]; }
  int GetLastColourTableWidth() const { return this->LastTableWidths[1]; }

protected:
  vtkPipelineProfileRenderer();
  ~vtkPipelineProfileRenderer() override;

private:
  vtkPipelineProfileRenderer(const vtkPipelineProfileRenderer&) = delete;
  void operator=(const vtkPipelineProfileRenderer&) = delete;
  struct Inputs;
  bool Fail(const std::string& message);
  bool GatherInputs(vtkImageData* image, vtkVolumeProperty* property, vtkCamera* camera, Inputs& in);
  bool RenderGpu(vtkImageData* image, vtkVolumeProperty* property, vtkCamera* camera, Inputs& in, int width,
    int height, double* rgba);
  bool RenderFixedPoint(vtkImageData* image, vtkVolumeProperty* property, vtkCamera* camera, Inputs& in,
    int width, int height, double* rgba);

  std::string Profile = "vtk-gpu";
  std::string ProfileSettings;
  double SampleDistance = 0.0;
  int BlendMode = 0;
  double AverageIPScalarRange[2] = { VTK_DOUBLE_MIN, VTK_DOUBLE_MAX };
  std::vector<float> Jitter;
  vtkSmartPointer<vtkLightCollection> Lights;
  bool Cropping = false;
  double CroppingRegionPlanes[6] = { 0, 1, 0, 1, 0, 1 };
  int CroppingRegionFlags = 0x2000;
  int WindowOffset[2] = { 0, 0 };
  vtkNew<vtkImageData> Output;
  std::string LastError;
  std::string LastDescription;
  double LastSampleDistance = 0.0;
  double LastSeconds = 0.0;
  long long LastSamples = 0;
  int LastTableWidths[2] = { 0, 0 };
};

#endif
