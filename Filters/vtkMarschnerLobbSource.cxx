#include "vtkMarschnerLobbSource.h"

#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cmath>

vtkStandardNewMacro(vtkMarschnerLobbSource);

namespace
{
constexpr double Pi = 3.14159265358979323846;
}

vtkMarschnerLobbSource::vtkMarschnerLobbSource()
{
  this->SetNumberOfInputPorts(0);
}

double vtkMarschnerLobbSource::Evaluate(double x, double y, double z, double fm, double alpha)
{
  const double r = std::sqrt(x * x + y * y);
  const double rhoR = std::cos(2.0 * Pi * fm * std::cos(Pi * r / 2.0));
  return (1.0 - std::sin(Pi * z / 2.0) + alpha * (1.0 + rhoR)) / (2.0 * (1.0 + alpha));
}

int vtkMarschnerLobbSource::RequestInformation(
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

void vtkMarschnerLobbSource::ExecuteDataWithInformation(vtkDataObject* output, vtkInformation* outInfo)
{
  vtkImageData* image = this->AllocateOutputData(output, outInfo);
  vtkDoubleArray* values = vtkDoubleArray::SafeDownCast(image->GetPointData()->GetScalars());
  values->SetName("MarschnerLobb");
  int ext[6];
  image->GetExtent(ext);
  const int n = this->Resolution;
  const double h = 2.0 / (n - 1);
  double* p = values->GetPointer(0);
  for (int k = ext[4]; k <= ext[5]; ++k)
  {
    for (int j = ext[2]; j <= ext[3]; ++j)
    {
      for (int i = ext[0]; i <= ext[1]; ++i)
      {
        *p++ = Evaluate(-1.0 + i * h, -1.0 + j * h, -1.0 + k * h, this->Frequency, this->Alpha);
      }
    }
  }
}

void vtkMarschnerLobbSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Resolution: " << this->Resolution << "\n"
     << indent << "Frequency: " << this->Frequency << "\n"
     << indent << "Alpha: " << this->Alpha << "\n";
}
