#include "vtkSheppLoganSource.h"

#include "AnalyticVolumes.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkSheppLoganSource);

vtkSheppLoganSource::vtkSheppLoganSource()
  : vtkAnalyticVolumeSource(128)
{
}

double vtkSheppLoganSource::Evaluate(double x, double y, double z)
{
  return pdvr::SheppLogan(x, y, z);
}

void vtkSheppLoganSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
