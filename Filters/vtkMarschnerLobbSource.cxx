#include "vtkMarschnerLobbSource.h"

#include "AnalyticVolumes.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkMarschnerLobbSource);

vtkMarschnerLobbSource::vtkMarschnerLobbSource()
  : vtkAnalyticVolumeSource(40)
{
}

double vtkMarschnerLobbSource::Evaluate(double x, double y, double z, double fm, double alpha)
{
  return pdvr::MarschnerLobb(x, y, z, fm, alpha);
}

void vtkMarschnerLobbSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Frequency: " << this->Frequency << "\n"
     << indent << "Alpha: " << this->Alpha << "\n";
}
