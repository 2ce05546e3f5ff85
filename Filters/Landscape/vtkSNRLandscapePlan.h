// Private to vtkSNRLandscape: the landscape's plan from the filter's
// properties, and the geometry of its output image (p along x, then q or s).
#pragma once

#include "Landscape.h"

#include <string>

class vtkInformation;
class vtkSNRLandscape;

namespace vtkSNRLandscapePlan
{

// The swept axes and the plan of renders; q capped at the data's own
// resolution (dataBits; 0 when unknown). Empty string or the problem.
std::string BuildSpec(
  const vtkSNRLandscape* self, int kind, int dataBits, pdvr::LandscapeSpec& spec, pdvr::LandscapePlan& plan);

// The resolution in bits of the input's point scalars, from the pipeline
// information (0 when unknown).
int DataBitsOf(vtkInformation* inInfo);

// Extent, origin and spacing of the landscape image.
void Geometry(const pdvr::LandscapeSpec& spec, const pdvr::LandscapePlan& plan, int extent[6], double origin[3],
  double spacing[3]);

} // namespace vtkSNRLandscapePlan
