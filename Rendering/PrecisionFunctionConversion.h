// Private to PrecisionDVR::Rendering: a vtkVolumeProperty's transfer
// functions, interpolation type and iso-values, and a camera, as the
// VTK-free renderers take them (docs/numerics.md 2.5), one path for the
// precision mapper and the renderer-profile emulation.
#pragma once

#include "RayGeometry.h"
#include "ScenePreparation.h"
#include "TransferFunction.h"

#include <string>
#include <vector>

class vtkCamera;
class vtkLightCollection;
class vtkVolumeProperty;

namespace pdvr
{
namespace vtkglue
{
// Component 0's opacity and grey or RGB colour function. Linear segments
// only for opacity and grey; a colour function that is not linear RGB is
// tabulated in binary64 (1024 segments of its range). Returns "" or a
// message naming the problem.
std::string ConvertTransferFunctions(vtkVolumeProperty* property, TransferFunctions& tf);
// The interpolation type: VTK 9.2's vtkVolumeProperty keeps Nearest or
// Linear (it stores ParaView's Cubic as Linear).
SampleInterpolation ConvertInterpolation(vtkVolumeProperty* property);
// The iso-values Isosurface blending reads, in the property's order.
std::vector<double> ConvertIsoValues(vtkVolumeProperty* property);
// The camera as the ray setup takes it (docs/numerics.md 2.5): position,
// focal point, view up as stored, vertical view angle, projection, window
// centre. Horizontal view angles, off-axis and sheared projections are
// refused (""  or the message).
std::string ConvertCamera(vtkCamera* camera, CameraModel& cam);
// The lighting of Shade (component 0's material) by the switched-on lights
// of `lights` (docs/numerics.md 3.11), placed as the renderer placed them
// (GetTransformedPosition / FocalPoint); with none switched on and
// headlightWhenNone, the white headlight of intensity 1 a vtkRenderer makes
// when it has no light. worldToIndex gives the gradient matrix. Returns ""
// or a message naming the problem (a positional light, a light without a
// direction).
std::string ConvertLighting(vtkVolumeProperty* property, vtkLightCollection* lights, bool headlightWhenNone,
  bool twoSided, const double (&worldToIndex)[3][4], LightingSettings& lighting);
}
}
