#include "vtkMarschnerLobbVolume.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMarschnerLobbSource.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPrecisionRenderSettings.h"
#include "vtkPrecisionVolumeMapper.h"
#include "vtkVolumeProperty.h"

vtkStandardNewMacro(vtkMarschnerLobbVolume);

vtkMarschnerLobbVolume::vtkMarschnerLobbVolume()
{
  this->Source->Update();
  double range[2];
  this->Source->GetOutput()->GetPointData()->GetScalars()->GetRange(range);
  const double lo = range[0], width = range[1] - range[0];
  // PrecisionDVR's "transparent" preset on the data range.
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(lo, 0.0);
  opacity->AddPoint(lo + 0.15 * width, 0.0);
  opacity->AddPoint(lo + 0.5 * width, 0.05);
  opacity->AddPoint(lo + 0.85 * width, 0.0);
  opacity->AddPoint(lo + width, 0.0);
  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(lo, 1.0, 1.0, 1.0);
  colour->AddRGBPoint(lo + width, 1.0, 1.0, 1.0);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(colour);
  property->SetInterpolationTypeToLinear();

  this->PrecisionMapper->SetInputConnection(this->Source->GetOutputPort());
  this->PrecisionMapper->GetRenderSettings()->SetPrecision(6);
  this->PrecisionMapper->GetRenderSettings()->SetSamplesPerVoxel(2.0);
  this->SetMapper(this->PrecisionMapper);
  this->SetProperty(property);
}

vtkMarschnerLobbVolume::~vtkMarschnerLobbVolume() = default;

void vtkMarschnerLobbVolume::SetPrecision(int p)
{
  this->PrecisionMapper->GetRenderSettings()->SetPrecision(p);
}

int vtkMarschnerLobbVolume::GetPrecision()
{
  return this->PrecisionMapper->GetRenderSettings()->GetPrecision();
}

const char* vtkMarschnerLobbVolume::GetLastError()
{
  return this->PrecisionMapper->GetLastError();
}
