// Private to PrecisionDVR::Rendering: the inputs of VTK's
// vtkFixedPointVolumeRayCastMapper, gathered with VTK's own routines, for the
// VTK-free emulation in Base/Pipeline/FixedPointRayCaster.h.
#pragma once

#include "FixedPointRayCaster.h"

#include <string>

class vtkCamera;
class vtkImageData;
class vtkVolumeProperty;

namespace pdvr
{
namespace pipeline
{
// Fills job as the mapper sees its inputs when it renders image (point
// scalars, component 0 of one) with property in a vtkVolume with an
// identity matrix, through camera, in a width x height vtkRenderer, with
// AutoAdjustSampleDistances off and SampleDistance = sampleDistance (world
// units), ImageSampleDistance 1, linear interpolation, no shading: the data
// range (GetRange), the transfer-function tables (GetTable over that range,
// as many entries as the mapper takes), and the matrices of
// ComputeMatrices (vtkCamera, vtkTransform, vtkMatrix4x4, in double).
// Returns "" or a message naming the problem.
std::string FixedPointJobFromVTK(vtkImageData* image, vtkVolumeProperty* property,
  vtkCamera* camera, int width, int height, double sampleDistance, FixedPointJob* job);
}
}
