// How a profiled renderer's rays take their samples and make their pixels,
// beyond its stages: the volume property's interpolation type and the
// mapper's blend mode with what that mode reads. The enums are Base/Render's
// (VTK's numbering), so that the idealized pipeline and the renderer
// profiles name a scene alike; what each emulation does with them is in
// docs/audit.md.
#pragma once

#include "PipelineProfile.h"
#include "ScenePreparation.h"

#include <limits>
#include <string>
#include <vector>

namespace pdvr
{
namespace pipeline
{

struct RayModes
{
  SampleInterpolation Interpolation = SampleInterpolation::Linear;
  BlendMode Blend = BlendMode::Composite;
  // Isosurface: vtkVolumeProperty::GetIsoSurfaceValues, data units, in any
  // order (the mappers sort them). None: the GPU mapper draws nothing.
  std::vector<double> IsoValues;
  // Average Intensity: vtkVolumeMapper::AverageIPScalarRange, data units
  // (VTK's default: every sample counts).
  double AverageRange[2] = { -std::numeric_limits<double>::max(), std::numeric_limits<double>::max() };
};

// "" when the emulation of this renderer family computes the blend mode,
// else why not, naming the mode: the fixed-point mapper renders neither
// Average Intensity nor Isosurface (it reports an error and draws nothing).
std::string BlendModeRefusal(PipelineProfile::Family family, BlendMode blend);

} // namespace pipeline
} // namespace pdvr
