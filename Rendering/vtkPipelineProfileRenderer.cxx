#include "vtkPipelineProfileRenderer.h"

#include "GpuRayCaster.h"
#include "NumberText.h"
#include "PipelineProfile.h"
#include "FixedPointRayCaster.h"
#include "PrecisionFixedPointGlue.h"
#include "PrecisionFunctionConversion.h"
#include "PrecisionSceneSupport.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkTransform.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkPipelineProfileRenderer);

namespace pp = pdvr::pipeline;

struct vtkPipelineProfileRenderer::Inputs
{
  pp::PipelineProfile Profile;
  pp::RayModes Modes;
  pdvr::CameraModel Camera;
  pdvr::GridGeometry Grid;
  std::vector<double> Voxels;
  pp::ScalarKind Kind = pp::ScalarKind::Other;
  double Range[2] = { 0.0, 1.0 };
  double SampleDistance = 1.0;
};

namespace
{
pp::ScalarKind KindOf(int vtkType)
{
  switch (vtkType)
  {
    case VTK_UNSIGNED_CHAR: return pp::ScalarKind::UInt8;
    case VTK_SIGNED_CHAR: return pp::ScalarKind::Int8;
    case VTK_UNSIGNED_SHORT: return pp::ScalarKind::UInt16;
    case VTK_SHORT: return pp::ScalarKind::Int16;
    case VTK_FLOAT: return pp::ScalarKind::Float32;
    default: return pp::ScalarKind::Other;
  }
}

// A table as VTK's GPU mapper samples it: its own width rule unless the
// profile sets one, GetTable over the data range, float entries.
template <class F>
int SampleTable(F* f, const double range[2], int profileWidth, int channels, std::vector<float>& table)
{
  const int width = profileWidth > 0 ? profileWidth
                                     : pp::VtkGpuTableWidth(f->EstimateMinNumberOfSamples(range[0], range[1]));
  table.assign(static_cast<size_t>(width) * channels, 0.0f);
  f->GetTable(range[0], range[1], width, table.data());
  return width;
}

// vtkVolumeTexture's texture-to-dataset matrix of the image: the point
// bounds (LoadedBounds), DatasetStepSize = 1 / (b1 - b0), the direction
// over the step size and the extent's first point as the translation.
void TextureToDataset(vtkImageData* image, vtkMatrix4x4* texToData, double bounds[6])
{
  int extent[6];
  image->GetExtent(extent);
  const double* origin = image->GetOrigin();
  const double* spacing = image->GetSpacing();
  const double* direction = image->GetDirectionMatrix()->GetData();
  double blockOrigin[3];
  vtkImageData::TransformContinuousIndexToPhysicalPoint(
    extent[0], extent[2], extent[4], origin, spacing, direction, blockOrigin);
  double step[3];
  for (int k = 0; k < 3; ++k)
  {
    const int swap = spacing[k] < 0.0 ? 1 : 0;
    bounds[2 * k] = origin[k] + static_cast<double>(extent[2 * k + swap]) * spacing[k];
    bounds[2 * k + 1] = origin[k] + static_cast<double>(extent[2 * k + 1 - swap]) * spacing[k];
    step[k] = 1.0 / (bounds[2 * k + 1] - bounds[2 * k]);
  }
  texToData->Identity();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      texToData->SetElement(r, c, direction[3 * r + c] / step[c]);
    }
    texToData->SetElement(r, 3, blockOrigin[r]);
  }
}

// Cropping's uniforms (SetCroppingRegions: the planes clamped to the
// point bounds, as floats; in_inverseTextureDatasetMatrix, the inverse of
// the texture-to-dataset matrix in binary64, as floats).
void GpuCroppingOf(vtkImageData* image, const double planes[6], int flags, pp::GpuCropping& out)
{
  out = pp::GpuCropping();
  out.On = true;
  out.Flags = flags;
  vtkNew<vtkMatrix4x4> texToData;
  double bounds[6];
  TextureToDataset(image, texToData, bounds);
  texToData->Invert();
  for (int j = 0; j < 6; ++j)
  {
    const int k = j / 2;
    double p = planes[j] < bounds[2 * k] ? bounds[2 * k] : planes[j];
    p = p > bounds[2 * k + 1] ? bounds[2 * k + 1] : p;
    out.Planes[j] = static_cast<float>(p);
  }
  for (int k = 0; k < 3; ++k)
  {
    out.DatasetToTexture[k][0] = static_cast<float>(texToData->GetElement(k, k));
    out.DatasetToTexture[k][1] = static_cast<float>(texToData->GetElement(k, 3));
  }
}

// The uniforms VTK's GPU mapper lights a shaded volume with
// (vtkOpenGLGPUVolumeRayCastMapper.cxx: SetLightingShaderParameters,
// BindTransformations, SetVolumeShaderParameters, SetCameraShaderParameters
// at VTK 66143ef), each computed as VTK computes it and rounded to float
// where VTK uploads it; and, for the profile's exact shading, the idealized
// pipeline's lighting. lights: the renderer's (nullptr: the headlight it
// makes when it has none). "" or the problem.
std::string GpuLightingOf(vtkImageData* image, vtkVolumeProperty* property, vtkCamera* camera,
  vtkLightCollection* lights, const pdvr::GridGeometry& grid, pp::GpuLighting& out)
{
  out = pp::GpuLighting();
  out.Shade = property->GetShade(0) != 0;
  if (!out.Shade)
  {
    return std::string();
  }
  std::string err = pdvr::vtkglue::ConvertLighting(property, lights, true, true, grid.WorldToIndex, out.Exact);
  if (!err.empty())
  {
    return err;
  }
  out.Ambient = static_cast<float>(property->GetAmbient(0));
  out.Diffuse = static_cast<float>(property->GetDiffuse(0));
  out.Specular = static_cast<float>(property->GetSpecular(0));
  out.SpecularPower = static_cast<float>(property->GetSpecularPower(0));
  out.TwoSided = true;
  vtkNew<vtkLight> made; // vtkRenderer::CreateLight's: a white headlight of intensity 1
  made->SetLightTypeToHeadlight();
  std::vector<vtkLight*> all;
  if (lights)
  {
    vtkCollectionSimpleIterator it;
    lights->InitTraversal(it);
    while (vtkLight* light = lights->GetNextLight(it))
    {
      all.push_back(light);
    }
  }
  if (all.empty())
  {
    all.push_back(made);
  }
  // vtkOpenGLGPUVolumeRayCastMapper::ReplaceShaderValues: default lighting
  // from the first switched-on light on, while every later light (switched
  // on or not) leaves it a lone headlight of intensity 1.
  int total = 0;
  bool headlight = false;
  for (vtkLight* light : all)
  {
    if (light->GetSwitch() > 0)
    {
      headlight = headlight || total == 0;
      ++total;
    }
    if (headlight && (total > 1 || light->GetIntensity() != 1.0 || light->GetLightType() != VTK_LIGHT_TYPE_HEADLIGHT))
    {
      headlight = false;
    }
  }
  out.Headlight = headlight;
  vtkTransform* view = camera->GetModelViewTransformObject();
  for (vtkLight* light : all)
  {
    if (light->GetSwitch() <= 0)
    {
      continue;
    }
    pp::GpuLight l;
    const double intensity = light->GetIntensity();
    double direction[3];
    vtkMath::Subtract(light->GetTransformedFocalPoint(), light->GetTransformedPosition(), direction);
    vtkMath::Normalize(direction);
    const double* eye = view->TransformNormal(direction);
    for (int c = 0; c < 3; ++c)
    {
      l.Ambient[c] = static_cast<float>(light->GetAmbientColor()[c] * intensity);
      l.Diffuse[c] = static_cast<float>(light->GetDiffuseColor()[c] * intensity);
      l.Specular[c] = static_cast<float>(light->GetSpecularColor()[c] * intensity);
      l.Direction[c] = static_cast<float>(eye[c]);
    }
    out.Lights.push_back(l);
  }
  const double* position = camera->GetPosition();
  for (int c = 0; c < 3; ++c)
  {
    out.CameraPosition[c] = static_cast<float>(position[c]);
  }
  // CellStep = 1.f / (extent length); CellSpacing the spacing.
  int extent[6];
  image->GetExtent(extent);
  const double* spacing = image->GetSpacing();
  for (int k = 0; k < 3; ++k)
  {
    out.CellStep[k] = 1.f / static_cast<float>(extent[2 * k + 1] - extent[2 * k]);
    out.CellSpacing[k] = static_cast<float>(spacing[k]);
  }
  vtkNew<vtkMatrix4x4> texToData;
  double bounds[6];
  TextureToDataset(image, texToData, bounds);
  // in_textureToEye: Multiply4x4(wcvc, volume x texToData) with wcvc the
  // camera's model-view matrix transposed for OpenGL, uploaded as it is,
  // so that the shader's matrix is that product transposed.
  vtkNew<vtkMatrix4x4> wcvc, texToEye;
  wcvc->DeepCopy(camera->GetModelViewTransformMatrix());
  wcvc->Transpose();
  vtkMatrix4x4::Multiply4x4(wcvc, texToData, texToEye);
  vtkMatrix4x4* modelView = camera->GetModelViewTransformMatrix();
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      if (r < 3 && c < 3)
      {
        out.TextureToEye[r][c] = static_cast<float>(texToEye->GetElement(c, r));
      }
      out.ModelView[r][c] = static_cast<float>(modelView->GetElement(r, c));
      out.TextureToDataset[r][c] = static_cast<float>(texToData->GetElement(r, c));
    }
  }
  // Index (from the extent's start) to world: the inverse of the grid's
  // world-to-index map, in binary64.
  vtkNew<vtkMatrix4x4> worldToIndex;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      worldToIndex->SetElement(r, c, grid.WorldToIndex[r][c]);
    }
  }
  worldToIndex->Invert();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      out.IndexToWorld[r][c] = worldToIndex->GetElement(r, c);
    }
  }
  return std::string();
}
} // namespace

vtkPipelineProfileRenderer::vtkPipelineProfileRenderer() = default;
vtkPipelineProfileRenderer::~vtkPipelineProfileRenderer() = default;

bool vtkPipelineProfileRenderer::Fail(const std::string& message)
{
  this->LastError = message;
  return false;
}

void vtkPipelineProfileRenderer::SetJitterTable(vtkDataArray* values)
{
  this->Jitter.clear();
  if (values)
  {
    for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
    {
      this->Jitter.push_back(static_cast<float>(values->GetComponent(i, 0)));
    }
  }
  this->Modified();
}

void vtkPipelineProfileRenderer::SetLights(vtkLightCollection* lights)
{
  if (this->Lights != lights)
  {
    this->Lights = lights;
    this->Modified();
  }
}

vtkLightCollection* vtkPipelineProfileRenderer::GetLights()
{
  return this->Lights;
}

std::string vtkPipelineProfileRenderer::ShadeRefusal(const char* profile)
{
  return pdvr::vtkglue::SupportedSettings::RendererProfile(profile ? profile : "").ShadeRefusal;
}

std::string vtkPipelineProfileRenderer::BlendModeRefusal(const char* profile, int blendMode)
{
  if (blendMode < 0 || blendMode > 5)
  {
    return "Blend Mode " + std::to_string(blendMode) + ": not a blend mode VTK 9.2 defines";
  }
  const std::string why =
    pdvr::vtkglue::SupportedSettings::RendererProfile(profile ? profile : "").BlendModeRefusals[blendMode];
  return why.empty() ? why : "Blend Mode " + std::to_string(blendMode) + ": " + why;
}

vtkImageData* vtkPipelineProfileRenderer::GetOutputImage()
{
  return this->Output;
}

bool vtkPipelineProfileRenderer::GatherInputs(
  vtkImageData* image, vtkVolumeProperty* property, vtkCamera* camera, Inputs& in)
{
  std::string err;
  if (!pp::ProfileByName(this->Profile, &in.Profile, &err) ||
    !pp::ApplyOverrides(this->ProfileSettings, &in.Profile, &err))
  {
    return this->Fail(err);
  }
  if (!image || !property || !camera)
  {
    return this->Fail("ComputeImage needs an image, a volume property and a camera");
  }
  const pdvr::vtkglue::SupportedSettings supported = pdvr::vtkglue::SupportedSettings::RendererProfile(this->Profile);
  std::vector<pdvr::vtkglue::Refusal> refused =
    pdvr::vtkglue::FindRefusals(nullptr, this->BlendMode, property, supported);
  if (this->Cropping && !supported.CroppingRefusal.empty())
  {
    refused.push_back({ "Use Cropping", supported.CroppingRefusal });
  }
  if (!refused.empty())
  {
    return this->Fail(pdvr::vtkglue::RefusalError(refused));
  }
  in.Modes.Interpolation = pdvr::vtkglue::ConvertInterpolation(property);
  in.Modes.Blend = static_cast<pdvr::BlendMode>(this->BlendMode);
  if (in.Modes.Blend == pdvr::BlendMode::Isosurface)
  {
    in.Modes.IsoValues = pdvr::vtkglue::ConvertIsoValues(property);
  }
  in.Modes.AverageRange[0] = this->AverageIPScalarRange[0];
  in.Modes.AverageRange[1] = this->AverageIPScalarRange[1];
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars || scalars->GetNumberOfComponents() != 1)
  {
    return this->Fail("the image needs one-component point scalars (the renderers' common case)");
  }
  if (scalars->GetDataType() == VTK_CHAR)
  {
    return this->Fail("VTK_CHAR scalars: VTK's GPU mapper has no texture format for them (use signed char)");
  }
  const vtkIdType n = scalars->GetNumberOfTuples();
  in.Voxels.resize(static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    in.Voxels[i] = scalars->GetComponent(i, 0);
    if (!std::isfinite(in.Voxels[i]))
    {
      return this->Fail("the scalars hold a non-finite value at point " + std::to_string(i));
    }
  }
  in.Kind = KindOf(scalars->GetDataType());
  scalars->GetFiniteRange(in.Range, 0);
  err = pdvr::vtkglue::ConvertCamera(camera, in.Camera);
  if (!err.empty())
  {
    return this->Fail(err);
  }
  int extent[6];
  image->GetExtent(extent);
  const double* spacing = image->GetSpacing();
  double voxel = HUGE_VAL;
  for (int r = 0; r < 3; ++r)
  {
    in.Grid.Dimensions[r] = extent[2 * r + 1] - extent[2 * r] + 1;
    for (int c = 0; c < 4; ++c)
    {
      in.Grid.WorldToIndex[r][c] = image->GetPhysicalToIndexMatrix()->GetElement(r, c);
    }
    in.Grid.WorldToIndex[r][3] -= extent[2 * r];
    voxel = std::min(voxel, std::fabs(spacing[r]));
  }
  const double d = this->SampleDistance > 0.0 ? this->SampleDistance : voxel / in.Profile.SamplesPerVoxel;
  in.Profile.SamplesPerVoxel = voxel / d; // what the description reports
  // The mappers hold the distance as a float.
  in.SampleDistance = static_cast<double>(static_cast<float>(d));
  if (!(in.SampleDistance > 0.0) || !std::isfinite(in.SampleDistance))
  {
    return this->Fail("the sample distance must be positive and finite (check the spacing)");
  }
  in.Grid.StepWorld = in.SampleDistance;
  return true;
}

bool vtkPipelineProfileRenderer::RenderGpu(vtkImageData* image, vtkVolumeProperty* property, vtkCamera* camera,
  Inputs& in, int width, int height, double* rgba)
{
  if (property->GetColorChannels(0) != 3 || !property->GetRGBTransferFunction(0))
  {
    return this->Fail("the GPU profile needs an RGB colour transfer function (VTK's GPU mapper tables RGB)");
  }
  pp::GpuJob job;
  pdvr::RayGenerator rays(in.Camera, in.Grid, width, height);
  job.Rays = &rays;
  job.Volume.Values = in.Voxels.data();
  for (int k = 0; k < 3; ++k)
  {
    job.Volume.Dimensions[k] = in.Grid.Dimensions[k];
  }
  job.Volume.Kind = in.Kind;
  job.Volume.Range[0] = in.Range[0];
  job.Volume.Range[1] = in.Range[1];
  pdvr::TransferFunctions functions;
  if (in.Profile.TableWidth < 0)
  {
    const std::string err = pdvr::vtkglue::ConvertTransferFunctions(property, functions);
    if (!err.empty())
    {
      return this->Fail(err);
    }
    job.Functions = &functions;
    this->LastTableWidths[0] = this->LastTableWidths[1] = 0;
  }
  else
  {
    // vtkVolumeTexture caches the range as float; the tables span it.
    const double range[2] = { static_cast<float>(in.Range[0]), static_cast<float>(in.Range[1]) };
    this->LastTableWidths[0] =
      SampleTable(property->GetScalarOpacity(0), range, in.Profile.TableWidth, 1, job.Tables.Opacity);
    this->LastTableWidths[1] =
      SampleTable(property->GetRGBTransferFunction(0), range, in.Profile.TableWidth, 3, job.Tables.Colour);
  }
  job.SampleDistance = in.SampleDistance;
  job.UnitDistance = property->GetScalarOpacityUnitDistance(0);
  job.Profile = in.Profile;
  job.Modes = in.Modes;
  const std::string lit = GpuLightingOf(image, property, camera, this->Lights, in.Grid, job.Lighting);
  if (!lit.empty())
  {
    return this->Fail(lit);
  }
  if (this->Cropping)
  {
    GpuCroppingOf(image, this->CroppingRegionPlanes, this->CroppingRegionFlags, job.Cropping);
  }
  job.Width = width;
  job.Height = height;
  if (!this->Jitter.empty())
  {
    const int n = static_cast<int>(std::lround(std::sqrt(static_cast<double>(this->Jitter.size()))));
    if (static_cast<size_t>(n) * n != this->Jitter.size())
    {
      return this->Fail("the jitter table must be square (64 x 64 values for VTK's)");
    }
    job.Jitter = this->Jitter;
    job.JitterSize = n;
    job.WindowOffset[0] = this->WindowOffset[0];
    job.WindowOffset[1] = this->WindowOffset[1];
  }
  pp::GpuStatistics stats;
  const std::string err = pp::RenderGpuImage(job, rgba, &stats);
  if (!err.empty())
  {
    return this->Fail(err);
  }
  in.Profile.Storage = stats.Storage;
  in.Profile.Filter = stats.Filter;
  this->LastSamples = stats.Samples;
  (void)image;
  return true;
}

namespace
{
// The profile's stages as the fixed-point emulation's switches: each stage
// is the mapper's own (storage=native, table=auto, arithmetic=fp32 for its
// 15-bit loop, output=8) or exact; anything else has no meaning for it.
std::string FixedPointStagesOf(const pp::PipelineProfile& p, pp::FixedPointStages* st)
{
  const std::string prefix = "profile '" + p.Name + "': ";
  if (p.Filter != pp::TextureFilter::Native)
  {
    return prefix + "filter=" + pp::TextureFilterName(p.Filter) +
      " has no meaning for the fixed-point mapper (it interpolates in its own 15-bit arithmetic, no "
      "texture unit); use storage=exact or arithmetic=fp64";
  }
  if (p.TableWidth > 0)
  {
    return prefix + "table=" + pdvr::FormatDouble(p.TableWidth) +
      ": the fixed-point mapper's table size follows the data (one entry per integer value, or 32768); "
      "use table=auto or table=exact";
  }
  if (p.Storage != pp::VolumeStorage::Native && p.Storage != pp::VolumeStorage::Exact)
  {
    return prefix + "storage=" + pp::VolumeStorageName(p.Storage) +
      ": the fixed-point mapper stores no texture; use storage=native or storage=exact";
  }
  const std::string arithmetic = pdvr::FormatName(p.RayLoop);
  if (arithmetic != "fp32" && arithmetic != "fp64")
  {
    return prefix + "arithmetic=" + arithmetic +
      ": the fixed-point mapper's loop is 15-bit integer arithmetic; use arithmetic=fp32 (the mapper's "
      "own) or arithmetic=fp64 (exact)";
  }
  if (p.Ranks != 1 || p.CompositingBits != 8)
  {
    return prefix + "ranks and compositing have no meaning for the fixed-point mapper (one rank)";
  }
  st->ExactTables = p.TableWidth < 0;
  st->ExactScalars = p.Storage == pp::VolumeStorage::Exact;
  st->ExactArithmetic = arithmetic == "fp64";
  st->FloatOutput = p.OutputBits == 0;
  return std::string();
}
} // namespace

bool vtkPipelineProfileRenderer::RenderFixedPoint(vtkImageData* image, vtkVolumeProperty* property,
  vtkCamera* camera, Inputs& in, int width, int height, double* rgba)
{

  pp::FixedPointJob job;
  pdvr::TransferFunctions functions;
  pp::FixedPointStages stages;
  std::string err = FixedPointStagesOf(in.Profile, &stages);
  if (err.empty())
  {
    err = pp::FixedPointJobFromVTK(image, property, camera, width, height, in.SampleDistance, &job);
  }
  if (err.empty())
  {
    err = pp::FixedPointLightingFromVTK(property, camera, this->Lights, &job.Lighting);
  }
  if (err.empty() && stages.ExactTables)
  {
    err = pdvr::vtkglue::ConvertTransferFunctions(property, functions);
    job.Functions = &functions;
  }
  if (err.empty())
  {
    job.Stages = stages;
    job.Modes = in.Modes;
    err = pp::RenderFixedPointImage(job, rgba);
  }
  return err.empty() || this->Fail(err);
}

bool vtkPipelineProfileRenderer::ComputeImage(
  vtkImageData* image, vtkVolumeProperty* property, vtkCamera* camera, int width, int height)
{
  this->LastError.clear();
  this->LastDescription.clear();
  this->LastSamples = 0;
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
  {
    return this->Fail("image size must be 1..16384 pixels per side");
  }
  this->Output->SetDimensions(width, height, 1);
  vtkNew<vtkDoubleArray> pixels;
  pixels->SetName("RGBA");
  pixels->SetNumberOfComponents(4);
  pixels->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  pixels->Fill(0.0);
  this->Output->GetPointData()->SetScalars(pixels);
  Inputs in;
  if (!this->GatherInputs(image, property, camera, in))
  {
    return false;
  }
  if (in.Profile.Ranks != 1 && in.Profile.Renderer == pp::PipelineProfile::Family::VtkGpu)
  {
    return this->Fail("profile '" + in.Profile.Name + "': compositing of several ranks is simulated by "
      "`precision-dvr audit`, not by one renderer");
  }
  double* rgba = pixels->GetPointer(0);
  const auto t0 = std::chrono::steady_clock::now();
  const bool ok = in.Profile.Renderer == pp::PipelineProfile::Family::VtkGpu
    ? this->RenderGpu(image, property, camera, in, width, height, rgba)
    : this->RenderFixedPoint(image, property, camera, in, width, height, rgba);
  if (!ok)
  {
    pixels->Fill(0.0);
    return false;
  }
  this->LastSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  this->LastSampleDistance = in.SampleDistance;
  this->LastDescription = pp::Describe(in.Profile);
  this->Modified();
  return true;
}

void vtkPipelineProfileRenderer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Profile: " << this->Profile << "\n";
  os << indent << "ProfileSettings: " << this->ProfileSettings << "\n";
  os << indent << "SampleDistance: " << pdvr::FormatDouble(this->SampleDistance) << "\n";
  os << indent << "BlendMode: " << pdvr::FormatDouble(this->BlendMode) << "\n";
}
