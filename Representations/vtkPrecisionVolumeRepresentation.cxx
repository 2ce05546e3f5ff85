#include "vtkPrecisionVolumeRepresentation.h"

#include "vtkObjectFactory.h"
#include "vtkPrecisionVolumeMapper.h"

vtkStandardNewMacro(vtkPrecisionVolumeRepresentation);

vtkPrecisionVolumeRepresentation::vtkPrecisionVolumeRepresentation()
{
  // The superclass owns the mapper through a smart pointer and drives it
  // (input, scalar array, property); only the mapper differs.
  this->VolumeMapper = vtkSmartPointer<vtkPrecisionVolumeMapper>::New();
}

vtkPrecisionVolumeMapper* vtkPrecisionVolumeRepresentation::GetPrecisionMapper()
{
  return vtkPrecisionVolumeMapper::SafeDownCast(this->VolumeMapper);
}

#define PDVR_FORWARD(name, type)                                                                   \
  void vtkPrecisionVolumeRepresentation::Set##name(type v)                                         \
  {                                                                                                \
    this->GetPrecisionMapper()->Set##name(v);                                                      \
    this->Modified();                                                                              \
  }

PDVR_FORWARD(Precision, int)
PDVR_FORWARD(PositionPrecision, int)
PDVR_FORWARD(InterpolationPrecision, int)
PDVR_FORWARD(ClassificationPrecision, int)
PDVR_FORWARD(CorrectionPrecision, int)
PDVR_FORWARD(CompositingPrecision, int)
PDVR_FORWARD(Subnormals, bool)
PDVR_FORWARD(Quantization, int)
PDVR_FORWARD(SamplesPerVoxel, double)
PDVR_FORWARD(VoxelOpacityUnitDistance, bool)
PDVR_FORWARD(ImageSampleDistance, int)
PDVR_FORWARD(NumberOfThreads, int)
PDVR_FORWARD(ExponentMin, int)
PDVR_FORWARD(ExponentMax, int)
#undef PDVR_FORWARD

void vtkPrecisionVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  this->GetPrecisionMapper()->PrintSelf(os, indent.GetNextIndent());
}
