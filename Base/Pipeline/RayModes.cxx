#include "RayModes.h"

namespace pdvr
{
namespace pipeline
{

std::string BlendModeRefusal(PipelineProfile::Family family, BlendMode blend)
{
  const int mode = static_cast<int>(blend);
  if (mode < static_cast<int>(BlendMode::Composite) || mode > static_cast<int>(BlendMode::Isosurface))
  {
    return "blend mode " + std::to_string(mode) + " is not one the renderer profiles emulate (Slice is not, yet)";
  }
  // vtkFixedPointVolumeRayCastMapper::Render accepts Composite, Maximum and
  // Minimum Intensity and Additive; for any other mode it reports "Selected
  // blend mode not supported" and returns without drawing.
  if (family == PipelineProfile::Family::VtkFixedPoint &&
    (blend == BlendMode::AverageIntensity || blend == BlendMode::Isosurface))
  {
    return std::string("VTK's fixed-point ray caster does not render the ") + BlendModeName(blend) +
      " blend mode (it reports \"Selected blend mode not supported\" and draws nothing)";
  }
  return std::string();
}

} // namespace pipeline
} // namespace pdvr
