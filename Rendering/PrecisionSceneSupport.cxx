#include "PrecisionSceneSupport.h"

#include "NumberText.h"
#include "PipelineProfile.h"
#include "RayModes.h"

#include "vtkPiecewiseFunction.h"
#include "vtkPlaneCollection.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

namespace pdvr
{
namespace vtkglue
{
namespace
{
// ParaView's names of the blend modes where it offers them (its image
// volume representation has Composite, Isosurface and Slice), VTK's for the
// rest.
const char* ParaViewBlendModeName(int mode)
{
  switch (mode)
  {
    case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND:
      return "Maximum Intensity";
    case vtkVolumeMapper::MINIMUM_INTENSITY_BLEND:
      return "Minimum Intensity";
    case vtkVolumeMapper::AVERAGE_INTENSITY_BLEND:
      return "Average Intensity";
    case vtkVolumeMapper::ADDITIVE_BLEND:
      return "Additive";
    case vtkVolumeMapper::ISOSURFACE_BLEND:
      return "Isosurface";
    case vtkVolumeMapper::SLICE_BLEND:
      return "Slice";
    default:
      return "unknown";
  }
}

// Null, or every node at value 1 (then the function is 1 everywhere,
// whatever its midpoints and sharpness).
bool IsConstantOne(vtkPiecewiseFunction* f)
{
  if (!f)
  {
    return true;
  }
  double node[4];
  for (int i = 0; i < f->GetSize(); ++i)
  {
    f->GetNodeValue(i, node);
    if (node[1] != 1.0)
    {
      return false;
    }
  }
  return true;
}
} // namespace

SupportedSettings SupportedSettings::IdealizedPipeline()
{
  return SupportedSettings();
}

SupportedSettings SupportedSettings::RendererProfile(const std::string& profile)
{
  SupportedSettings s;
  s.ShadeRefusal = "this renderer profile emulates unlit rendering only, as yet (lighting: gradients and the view's lights)";
  s.CroppingRefusal = "this renderer profile does not emulate cropping yet";
  s.ClippingRefusal = "the renderer profiles do not emulate clipping planes yet";
  pipeline::PipelineProfile resolved;
  std::string unknown;
  if (!pipeline::ProfileByName(profile, &resolved, &unknown))
  {
    s.NearestInterpolationRefusal = unknown;
    for (int mode = vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND; mode <= vtkVolumeMapper::ISOSURFACE_BLEND; ++mode)
    {
      s.BlendModeRefusals[mode] = unknown;
    }
    return s;
  }
  // Both emulations light as their mappers do (docs/audit.md: VTK's GPU
  // shader; the fixed-point mapper's encoded normals and shading tables,
  // FixedPointRayCaster.h); vtk-gpu also crops as VTK's shader does.
  s.ShadeRefusal.clear();
  if (resolved.Renderer == pipeline::PipelineProfile::Family::VtkGpu)
  {
    s.CroppingRefusal.clear(); // a test per sample in texture space, as VTK's shader crops
  }
  // Both emulations sample Nearest as their mapper does; the blend modes
  // differ between the mappers.
  for (int mode = vtkVolumeMapper::COMPOSITE_BLEND; mode <= vtkVolumeMapper::ISOSURFACE_BLEND; ++mode)
  {
    s.BlendModeRefusals[mode] = pipeline::BlendModeRefusal(resolved.Renderer, static_cast<BlendMode>(mode));
  }
  return s;
}

SupportedSettings SupportedSettings::Study()
{
  // The landscapes, the reference comparison and the fits render through
  // the idealized pipeline with the scene's settings
  // (vtkPrecisionSceneSettings): they compute what it computes.
  return IdealizedPipeline();
}

SupportedSettings SupportedSettings::Audit()
{
  // Shade and the blend modes are audited (the renderer profiles light and
  // blend as their mappers do, the reference exactly, all three alike; a
  // mode a mapper does not render is the audit's own refusal, per
  // renderer); Nearest and the sample region are not, as yet.
  SupportedSettings s;
  s.NearestInterpolationRefusal = "the audit's exact reference and simulation of VTK's mappers (the renderer "
                                  "profiles) sample trilinearly only, as yet";
  s.CroppingRefusal = "the audit's exact reference and simulation of VTK's mappers do not crop yet";
  s.ClippingRefusal = "the audit's exact reference and simulation of VTK's mappers do not clip yet";
  return s;
}

std::vector<Refusal> FindRefusals(vtkVolumeMapper* mapper, int blend, vtkVolumeProperty* property,
  const SupportedSettings& supported)
{
  std::vector<Refusal> refusals;
  if (property && property->GetShade(0) && !supported.ShadeRefusal.empty())
  {
    refusals.push_back({ "Shade", supported.ShadeRefusal });
  }
  if (blend == vtkVolumeMapper::SLICE_BLEND)
  {
    refusals.push_back({ std::string("Blend Mode ") + ParaViewBlendModeName(blend),
      "slicing through the volume is not computed yet" });
  }
  else if (blend < vtkVolumeMapper::COMPOSITE_BLEND || blend > vtkVolumeMapper::ISOSURFACE_BLEND)
  {
    TextStream what;
    what << "Blend Mode " << blend;
    refusals.push_back({ what.str(), "not a blend mode VTK 9.2 defines" });
  }
  else if (!supported.BlendModeRefusals[blend].empty())
  {
    refusals.push_back({ std::string("Blend Mode ") + ParaViewBlendModeName(blend), supported.BlendModeRefusals[blend] });
  }
  // VTK 9.2's vtkVolumeProperty keeps Nearest or Linear (it clamps
  // ParaView's Cubic, its default, to Linear): only Nearest differs.
  if (property && property->GetInterpolationType() == VTK_NEAREST_INTERPOLATION &&
    !supported.NearestInterpolationRefusal.empty())
  {
    refusals.push_back({ "Interpolation Type Nearest", supported.NearestInterpolationRefusal });
  }
  if (mapper && mapper->GetCropping() && !supported.CroppingRefusal.empty())
  {
    refusals.push_back({ "Use Cropping", supported.CroppingRefusal });
  }
  if (mapper && mapper->GetClippingPlanes() && mapper->GetClippingPlanes()->GetNumberOfItems() > 0 &&
    !supported.ClippingRefusal.empty())
  {
    TextStream what;
    what << "clipping planes (" << mapper->GetClippingPlanes()->GetNumberOfItems() << ")";
    refusals.push_back({ what.str(), supported.ClippingRefusal });
  }
  // VTK's GPU ray caster can give clipped samples a fixed intensity
  // instead of skipping them; the sample region skips them.
  if (mapper && mapper->GetClippingPlanes() && mapper->GetClippingPlanes()->GetNumberOfItems() > 0 && property &&
    property->GetUseClippedVoxelIntensity())
  {
    refusals.push_back({ "clipped voxel intensity",
      "clipped samples are skipped; a fixed intensity in their place is not computed" });
  }
  if (property && property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D)
  {
    refusals.push_back({ "Use Transfer 2D",
      "2-D transfer functions are not computed yet" });
  }
  // A stored gradient opacity that is not disabled multiplies every sample's
  // opacity in VTK's mappers; a disabled one counts as the constant 1, and
  // so does the constant 1 that vtkVolumeProperty::GetGradientOpacity
  // creates (VTK's fixed-point mapper asks for it on every render).
  else if (property && !property->GetDisableGradientOpacity(0) &&
    !IsConstantOne(property->GetStoredGradientOpacity(0)))
  {
    refusals.push_back(
      { "gradient opacity", "gradient-magnitude opacity is not computed yet" });
  }
  return refusals;
}

std::string DescribeRefusals(const std::vector<Refusal>& refusals, const char* separator)
{
  std::string text;
  for (const Refusal& r : refusals)
  {
    text += (text.empty() ? "" : separator) + r.Setting + ": " + r.Reason;
  }
  return text;
}

std::string RefusalError(const std::vector<Refusal>& refusals)
{
  return "not drawn: the Precision Volume does not honour these settings, and drawn without "
         "them its image would be another scene's: " +
    DescribeRefusals(refusals);
}

} // namespace vtkglue
} // namespace pdvr
