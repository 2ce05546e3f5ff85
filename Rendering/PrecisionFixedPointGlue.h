// Private to PrecisionDVR::Rendering: the inputs of VTK's
// vtkFixedPointVolumeRayCastMapper, gathered with VTK's own routines, for the
// VTK-free emulation in Base/Pipeline/FixedPointRayCaster.h.
#pragma once

#include "FixedPointRayCaster.h"

#include <string>

class vtkCamera;
class vtkImageData;
class vtkLightCollection;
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
// as many entries as the mapper takes), the matrices of ComputeMatrices
// (vtkCamera, vtkTransform, vtkMatrix4x4, in double), and the gradient
// estimator the scalar type selects (with one thread, as the audit's real
// renderer runs the mapper). Returns "" or a message naming the problem.
std::string FixedPointJobFromVTK(vtkImageData* image, vtkVolumeProperty* property,
  vtkCamera* camera, int width, int height, double sampleDistance, FixedPointJob* job);
// Shade and what vtkEncodedGradientShader reads for it: the property's
// material (component 0), the camera, and the renderer's switched-on lights
// as placed for this camera (vtkRenderer::UpdateLightsGeometryToFollowCamera
// done); lights null or empty: the headlight a vtkRenderer creates for
// itself. A collection whose every light is off is refused (the mapper
// would build no table). Two-sided lighting on (vtkRenderer's default).
std::string FixedPointLightingFromVTK(
  vtkVolumeProperty* property, vtkCamera* camera, vtkLightCollection* lights, FixedPointLighting* lighting);
}
}
