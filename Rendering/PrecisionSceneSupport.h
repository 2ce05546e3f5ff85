// Which settings of a VTK volume scene the precision ray caster reproduces.
// A setting it does not reproduce is refused by name, never ignored: an
// image drawn without it would be the image of another scene, and a
// precision study of it would answer the wrong question.
#pragma once

#include <array>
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
// Precision Volume without a renderer profile) and each renderer profile
// (Base/Pipeline, emulating one of VTK's own mappers, which differ in the
// blend modes they render) grow at their own pace.
struct SupportedSettings
{
  // Why Shade, Nearest interpolation and each of VTK's blend modes
  // Composite .. Isosurface (indexed by vtkVolumeMapper's number) are not
  // computed; empty where they are. Slice is computed by none yet.
  std::string ShadeRefusal;
  std::string NearestInterpolationRefusal;
  std::array<std::string, 6> BlendModeRefusals;
  // Why the mapper's cropping and clipping planes are not applied; empty
  // where they are (the idealized pipeline's sample region).
  std::string CroppingRefusal;
  std::string ClippingRefusal;

  static SupportedSettings IdealizedPipeline();
  // The emulation a renderer profile name ("vtk-gpu", "vtk-fixed-point",
  // "paraview-icet-N") stands for; an unknown name computes only the common
  // scene, and says why.
  static SupportedSettings RendererProfile(const std::string& profile);
  // What the precision study renders: the landscapes (vtkSNRLandscape),
  // the reference comparison and the advisor's fit take the scene's
  // lighting, blend mode, interpolation and region
  // (vtkPrecisionSceneSettings) and compute what the idealized pipeline
  // computes.
  static SupportedSettings Study();
  // What the audit renders: its exact reference and its simulation of
  // VTK's mappers (the renderer profiles) draw the composite scene, lit or
  // not, with trilinear sampling, as yet. A scene with more is refused
  // there: an audit of the plain scene would be another scene's.
  static SupportedSettings Audit();
};

// Every setting of the mapper (cropping, clipping planes), the blend mode
// (the mapper's, or a renderer profile's given with a property alone) and
// component 0 of the volume property (shading, interpolation, 2-D and
// gradient-opacity transfer functions, label maps, clipped-voxel
// intensity) that changes what VTK's own volume mappers draw and that the
// precision ray caster does not compute, in that order; empty when every
// setting is honoured. Settings that only change a lit image (ambient,
// diffuse, specular, anisotropy) count only through Shade. The mapper may
// be null.
std::vector<Refusal> FindRefusals(vtkVolumeMapper* mapper, int blendMode, vtkVolumeProperty* property,
  const SupportedSettings& supported);

// "Shade: <reason>; Blend Mode Isosurface: <reason>" (with that
// separator); empty for none.
std::string DescribeRefusals(const std::vector<Refusal>& refusals, const char* separator = "; ");

// The render error for refused settings: that nothing is drawn, and why.
std::string RefusalError(const std::vector<Refusal>& refusals);

} // namespace vtkglue
} // namespace pdvr
