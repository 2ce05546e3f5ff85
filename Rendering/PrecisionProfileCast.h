// Private to vtkPrecisionVolumeMapper: its image when the render settings
// name a renderer profile: vtkPipelineProfileRenderer's image of the same
// scene (the volume property's functions and interpolation, the mapper's
// blend mode, this camera, size and sample distance), in place of the
// idealized pipeline's.
#pragma once

#include <string>

class vtkCamera;
class vtkImageData;
class vtkLightCollection;
class vtkVolumeProperty;

namespace pdvr
{
struct RenderSettings;
struct RenderStatistics;

namespace vtkglue
{

// Fills rgba (width x height premultiplied RGBA doubles) and stats' time
// and samples; empty on success, else "profile NAME: why" (rgba untouched).
// blendMode and averageRange are the mapper's (vtkVolumeMapper's
// numbering, AverageIPScalarRange); lights the renderer's, for a shaded
// volume (nullptr: the headlight a renderer makes when it has none).
std::string CastThroughProfile(const RenderSettings& settings, vtkImageData* input, vtkVolumeProperty* property,
  vtkCamera* camera, int width, int height, double sampleDistance, int blendMode, const double averageRange[2],
  double* rgba, RenderStatistics* stats, vtkLightCollection* lights = nullptr);

} // namespace vtkglue
} // namespace pdvr
