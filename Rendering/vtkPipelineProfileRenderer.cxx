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
#include "vtkLightCollection.h"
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
  const std::vector<pdvr::vtkglue::Refusal> refused = pdvr::vtkglue::FindRefusals(
    nullptr, this->BlendMode, property, pdvr::vtkglue::SupportedSettings::RendererProfile(this->Profile));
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

bool vtkPipelineProfileRenderer::RenderGpu(
  vtkImageData* image, vtkVolumeProperty* property, Inputs& in, int width, int height, double* rgba)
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
    ? this->RenderGpu(image, property, in, width, height, rgba)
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
