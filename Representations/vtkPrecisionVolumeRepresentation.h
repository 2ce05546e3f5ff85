/**
 * @class vtkPrecisionVolumeRepresentation
 * @brief ParaView's image volume representation with the volume mapper
 * replaced by vtkPrecisionVolumeMapper. Its render settings are a
 * vtkPrecisionRenderSettings subproxy (Plugin/PrecisionDVRSettings.xml)
 * shared with the mapper; the mapper's execution choices are forwarded.
 */
#ifndef vtkPrecisionVolumeRepresentation_h
#define vtkPrecisionVolumeRepresentation_h

#include "vtkImageVolumeRepresentation.h"
#include "PrecisionDVRRepresentationsModule.h"

#include <string>

class vtkPrecisionRenderSettings;
class vtkPrecisionVolumeMapper;

class PRECISIONDVRREPRESENTATIONS_EXPORT vtkPrecisionVolumeRepresentation
  : public vtkImageVolumeRepresentation
{
public:
  static vtkPrecisionVolumeRepresentation* New();
  vtkTypeMacro(vtkPrecisionVolumeRepresentation, vtkImageVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The render settings (stage formats, q, s, unit-distance convention,
   * renderer profile), shared with the mapper; the server-manager XML
   * gives the representation its settings proxy through this.
   */
  void SetRenderSettings(vtkPrecisionRenderSettings* settings);

  // The mapper's execution choices (frames, threads, back-end, skipping):
  // they change no pixel of the exact image.
  void SetImageSampleDistance(int d);
  void SetAutoAdjustSampleDistances(bool on);
  void SetMaximumImageSampleDistance(int d);
  void SetInteractiveFrameRate(double rate);
  void SetNumberOfThreads(int n);
  void SetBackend(int b);
  void SetEmptySpaceSkipping(bool on);

  /**
   * The stock Volume's settings this representation holds that the
   * Precision Volume does not compute, one per line with its reason
   * ("Blend Mode Slice: slicing ... is not computed yet"); empty when every
   * one is honoured. While any is set nothing is drawn and the render
   * reports them (Output Messages): an image without them would be another
   * scene's. For the properties panel (an information-only property).
   */
  const char* GetRefusedSettings();

  /**
   * The settings the precision study (the advisor's fit and Compare, the
   * landscapes) refuses for this scene, one per line: the refused ones and
   * those drawn here but not rendered by the study
   * (vtkPrecisionVolumeMapper::DescribeStudyRefusals; the study renders
   * Shade, the blend modes, Nearest and the region as this mapper does).
   */
  const char* GetStudyRefusedSettings();
  /**
   * The settings the audit refuses for this scene, one per line: the
   * refused ones and those its exact reference and renderer profiles do
   * not render yet (vtkPrecisionVolumeMapper::DescribeAuditRefusals: Shade,
   * every blend mode but Composite, Nearest, cropping, clipping).
   */
  const char* GetAuditRefusedSettings();

  /**
   * ParaView's Volumetric Scattering Blending, kept here (the base class
   * hands it to the stock mappers, which this representation replaces): a
   * lit volume with scattering above 0 is refused (not computed yet).
   */
  void SetVolumetricScatteringBlending(float blending);

  /** Seconds of the mapper's last exact still frame (0 before one). */
  double GetLastStillFrameSeconds();

  /**
   * Samples per voxel of a still frame of this input (the mapper's
   * GetStillSamplesPerVoxel: Samples Per Voxel, or the stock Volume's
   * distance for Samples Per Voxel 0); 0 without an input.
   */
  double GetStillSamplesPerVoxel();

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

  float VolumetricScatteringBlending = 0.0f;

  vtkPrecisionVolumeRepresentation(const vtkPrecisionVolumeRepresentation&) = delete;
  void operator=(const vtkPrecisionVolumeRepresentation&) = delete;
};

#endif
