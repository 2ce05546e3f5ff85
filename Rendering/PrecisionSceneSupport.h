// Which settings of a VTK volume scene the precision ray caster reproduces.
// A setting it does not reproduce is refused by name, never ignored: an
// image drawn without it would be the image of another scene, and a
// precision study of it would answer the wrong question.
#pragma once

#include <string>
#include <vector>

class vtkVolumeMapper;
class vtkVolumeProperty;

namespace pdvr
{
namespace vtkglue
{
// One setting the precision ray caster does not compute: its name as
// ParaView's properties panel and VTK's API give it, and why it is refused.
struct Refusal
{
  std::string Setting;
  std::string Reason;
};

// What a renderer computes beyond the unlit, composite, trilinear scene
// every renderer here computes: the idealized pipeline of Base/Render (the
// Precision Volume without a renderer profile) and the renderer profiles
// (Base/Pipeline, emulating VTK's own mappers) grow at their own pace.
struct SupportedSettings
{
  bool NearestInterpolation = false;
  // Maximum, Minimum and Average Intensity, Additive and Isosurface (Slice
  // is computed by neither yet).
  bool BlendModes = false;
  // Shade: gradients and the scene's directional lights.
  bool Shade = false;

  static SupportedSettings IdealizedPipeline();
  static SupportedSettings RendererProfiles();
};

// Every setting of the mapper (blend mode, cropping, clipping planes) and
// of component 0 of the volume property (shading, interpolation, 2-D and
// gradient-opacity transfer functions, label maps, clipped-voxel
// intensity) that changes what VTK's own volume mappers draw and that the
// precision ray caster does not compute, in that order; empty when every
// setting is honoured. Settings that only change a lit image (ambient,
// diffuse, specular, anisotropy) count only through Shade. The mapper may
// be null (a renderer profile given a property alone).
std::vector<Refusal> FindRefusals(
  vtkVolumeMapper* mapper, vtkVolumeProperty* property, const SupportedSettings& supported);

// "Shade: <reason>; Blend Mode Isosurface: <reason>" (with that
// separator); empty for none.
std::string DescribeRefusals(const std::vector<Refusal>& refusals, const char* separator = "; ");

// The render error for refused settings: that nothing is drawn, and why.
std::string RefusalError(const std::vector<Refusal>& refusals);

} // namespace vtkglue
} // namespace pdvr
