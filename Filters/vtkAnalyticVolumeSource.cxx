#include "vtkAnalyticVolumeSource.h"

#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

vtkAnalyticVolumeSource::vtkAnalyticVolumeSource(int resolution)
  : Resolution(resolution)
{
  this->SetNumberOfInputPorts(0);
}

int vtkAnalyticVolumeSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int n = this->Resolution;
  int extent[6] = { 0, n - 1, 0, n - 1, 0, n - 1 };
  const double h = 2.0 / (n - 1);
  double spacing[3] = { h, h, h };
  double origin[3] = { -1.0, -1.0, -1.0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_DOUBLE, 1);
  return 1;
}

void vtkAnalyticVolumeSource::ExecuteDataWithInformation(
  vtkDataObject* output, vtkInformation* outInfo)
{
  vtkImageData* image = this->AllocateOutputData(output, outInfo);
  vtkDoubleArray* values = vtkDoubleArray::SafeDownCast(image->GetPointData()->GetScalars());
  values->SetName(this->ArrayName());
  int ext[6];
  image->GetExtent(ext);
  const double h = 2.0 / (this->Resolution - 1);
  double* p = values->GetPointer(0);
  for (int k = ext[4]; k <= ext[5]; ++k)
  {
    for (int j = ext[2]; j <= ext[3]; ++j)
    {
      for (int i = ext[0]; i <= ext[1]; ++i)
      {
        *p++ = this->Value(-1.0 + i * h, -1.0 + j * h, -1.0 + k * h);
      }
    }
  }
}

void vtkAnalyticVolumeSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Resolution: " << this->Resolution << "\n";
}
