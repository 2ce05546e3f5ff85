/**
 * @class vtkPrecisionVolumeRepresentation
 * @brief ParaView's image volume representation with the volume mapper
 * replaced by vtkPrecisionVolumeMapper; p, q, s and the exponent range are
 * forwarded so they can be set as representation properties.
 */
#ifndef vtkPrecisionVolumeRepresentation_h
#define vtkPrecisionVolumeRepresentation_h

#include "vtkImageVolumeRepresentation.h"
#include "PrecisionDVRRepresentationsModule.h"

#include <string>

class vtkPrecisionVolumeMapper;

class PRECISIONDVRREPRESENTATIONS_EXPORT vtkPrecisionVolumeRepresentation
  : public vtkImageVolumeRepresentation
{
public:
  static vtkPrecisionVolumeRepresentation* New();
  vtkTypeMacro(vtkPrecisionVolumeRepresentation, vtkImageVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetPrecision(int p);
  void SetPositionPrecision(int p);
  void SetInterpolationPrecision(int p);
  void SetClassificationPrecision(int p);
  void SetCorrectionPrecision(int p);
  void SetCompositingPrecision(int p);
  void SetExponentMin(int e);
  void SetExponentMax(int e);
  void SetSubnormals(bool on);
  void SetQuantization(int q);
  void SetSamplesPerVoxel(double s);
  void SetVoxelOpacityUnitDistance(bool on);
  void SetImageSampleDistance(int d);
  void SetAutoAdjustSampleDistances(bool on);
  void SetMaximumImageSampleDistance(int d);
  void SetInteractiveFrameRate(double rate);
  void SetNumberOfThreads(int n);
  void SetBackend(int b);
  void SetEmptySpaceSkipping(bool on);

  ///@{
  /**
   * Named formats by index, as the XML's enumerations list them:
   * 0 none/custom, 1 fp64, 2 fp32, 3 tf32, 4 fp16, 5 bf16, 6 fp8-e4m3,
   * 7 fp8-e5m2.
   */
  void SetFormat(int index);
  void SetPositionFormat(int index);
  void SetInterpolationFormat(int index);
  void SetClassificationFormat(int index);
  void SetCorrectionFormat(int index);
  void SetCompositingFormat(int index);
  ///@}

  ///@{
  /**
   * A real renderer's pipeline instead of the idealized one
   * (vtkPrecisionVolumeMapper::SetProfile): 0 none, 1 vtk-gpu,
   * 2 vtk-fixed-point, as the XML lists them; and its per-stage overrides.
   */
  void SetProfile(int index);
  void SetProfileSettings(const char* settings);
  ///@}

  /**
   * The precision p each stage computes in for the current settings, by the
   * mapper's rules (a named Format replaces Precision; a per-stage precision
   * override replaces p; a per-stage named format replaces both), e.g.
   * "position 11, interpolation 11, classification 11, correction 11,
   * compositing 11 (fp16)". A named format is given in parentheses: once when
   * every stage has the same, else after each stage that has one. Settings
   * the mapper would reject give "not valid: " and the reason. For the
   * properties panel (an information-only property).
   */
  const char* GetEffectivePrecisions();

  /**
   * The stock Volume's settings this representation holds that the
   * Precision Volume does not compute, one per line with its reason
   * ("Shade: lighting ... is not computed yet"); empty when every
   * one is honoured. While any is set nothing is drawn and the render
   * reports them (Output Messages): an image without them would be another
   * scene's. For the properties panel (an information-only property).
   */
  const char* GetRefusedSettings();

  /** The lowest stage precision (what error models predict with); 0 when not valid. */
  int GetLowestPrecision();

  /** Seconds of the mapper's last exact still frame (0 before one). */
  double GetLastStillFrameSeconds();

  ///@{
  /**
   * Still frames in the background (the mapper's BackgroundStillFrames):
   * the GUI turns it on for the representations it shows, so that a slow
   * still frame (MPFR, a large view) leaves the GUI responsive and shows a
   * preview first. While a screenshot is taken (vtkPVView's
   * InCaptureScreenshot) every render waits for the exact image. Under
   * MPI with several ranks it stays off (the ranks composite one image
   * per render).
   */
  void SetBackgroundStillFrames(bool on);
  /** 0 nothing pending, 1 being cast, 2 a finished level waits to be drawn. */
  int GetStillFrameState();
  /** The exact level's progress, 0..1 (1 when none pending). */
  double GetStillFrameProgress();
  /** Stops the background still frame; the image on screen stays. */
  void CancelStillFrame();
  ///@}

  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
    vtkInformation* outInfo) override;

  /** The mapper, e.g. for its float image (GetOutputImage) in scripts. */
  vtkPrecisionVolumeMapper* GetPrecisionMapper();

protected:
  vtkPrecisionVolumeRepresentation();
  ~vtkPrecisionVolumeRepresentation() override = default;

  void UpdateMapperParameters() override;

private:
  void UpdateHostRefusals();

  vtkPrecisionVolumeRepresentation(const vtkPrecisionVolumeRepresentation&) = delete;
  void operator=(const vtkPrecisionVolumeRepresentation&) = delete;
};

#endif
