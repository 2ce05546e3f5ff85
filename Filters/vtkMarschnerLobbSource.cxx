#include "vtkMarschnerLobbSource.h"

#include "vtkObjectFactory.h"

#include <cmath>

vtkStandardNewMacro(vtkMarschnerLobbSource);

namespace
{
constexpr double Pi = 3.14159265358979323846;
}

vtkMarschnerLobbSource::vtkMarschnerLobbSource()
  : vtkAnalyticVolumeSource(40)
{
}

double vtkMarschnerLobbSource::Evaluate(double x, double y, double z, double fm, double alpha)
{
  const double r = std::sqrt(x * x + y * y);
  const double rhoR = std::cos(2.0 * Pi * fm * std::cos(Pi * r / 2.0));
  return (1.0 - std::sin(Pi * z / 2.0) + alpha * (1.0 + rhoR)) / (2.0 * (1.0 + alpha));
}

void vtkMarschnerLobbSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Frequency: " << this->Frequency << "\n"
     << indent << "Alpha: " << this->Alpha << "\n";
}
