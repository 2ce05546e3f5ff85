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
  void SetNumberOfThreads(int n);

  /** The mapper, e.g. for its float image (GetOutputImage) in scripts. */
  vtkPrecisionVolumeMapper* GetPrecisionMapper();

protected:
  vtkPrecisionVolumeRepresentation();
  ~vtkPrecisionVolumeRepresentation() override = default;

private:
  vtkPrecisionVolumeRepresentation(const vtkPrecisionVolumeRepresentation&) = delete;
  void operator=(const vtkPrecisionVolumeRepresentation&) = delete;
};

#endif
