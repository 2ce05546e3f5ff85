#include "vtkPrecisionVolumeMapper.h"
#include "vtkPrecisionVolumeMapperInternals.h"
#include "vtkPipelineProfileRenderer.h"

#include "NumberText.h"
#include "PrecisionFunctionConversion.h"
#include "PrecisionSceneSupport.h"
#include "FixedPointQuantizer.h"
#include "vtkFixedPointQuantizer.h"
#include "RayCastRenderer.h"
#include "WorkerThreads.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkPrecisionVolumeMapper);


namespace
{
// MPI ranks on this node, from the launcher's environment (see
// ThreadsForThisRank); 1 when no launcher set a positive count.
int RanksOnThisNode()
{
  for (const char* name : { "OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS", "SLURM_NTASKS_PER_NODE" })
  {
    const char* text = std::getenv(name);
    if (!text)
    {
      continue;
    }
    int ranks = 0;
    const char* end = text + std::strlen(text);
    // Locale-free; a trailing part (Slurm's "2(x3)") is ignored.
    const std::from_chars_result r = std::from_chars(text, end, ranks);
    if (r.ec == std::errc() && ranks > 0)
    {
      return ranks;
    }
  }
  return 1;
}
} // namespace

vtkPrecisionVolumeMapper::vtkPrecisionVolumeMapper()
  : Internal(new Internals)
{
}

vtkPrecisionVolumeMapper::~vtkPrecisionVolumeMapper()
{
  this->StopBackgroundFrame(); // its thread reads the voxels
}

bool vtkPrecisionVolumeMapper::Fail(const std::string& message)
{
  this->LastError = message;
  this->Internal->FrameKey.clear();
  vtkErrorMacro(<< message);
  return false;
}

int vtkPrecisionVolumeMapper::GetDataResolutionBits()
{
  return this->PrepareVolume() ? this->Internal->DataBits : 0;
}

bool vtkPrecisionVolumeMapper::PrepareVolume()
{
  Internals& in = *this->Internal;
  vtkDataSet* data = this->GetInput();
  vtkImageData* input = vtkImageData::SafeDownCast(data);
  if (!data)
  {
    return this->Fail("no input: connect a vtkImageData");
  }
  if (!input)
  {
    return this->Fail(std::string("input is a ") + data->GetClassName() +
      ": the precision ray caster renders vtkImageData only");
  }
  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(
    input, this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
  if (!scalars)
  {
    return this->Fail("the input has no point scalars to render (select a point array)");
  }
  if (cellFlag)
  {
    return this->Fail(std::string("array '") + (scalars->GetName() ? scalars->GetName() : "") +
      "' is cell data: the ray caster interpolates point scalars only");
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    pdvr::TextStream msg;
    msg << "array '" << (scalars->GetName() ? scalars->GetName() : "") << "' has "
        << scalars->GetNumberOfComponents()
        << " components: only single-component scalars are supported";
    return this->Fail(msg.str());
  }
  int dims[3];
  input->GetDimensions(dims);
  const vtkIdType n = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
  if (n <= 0 || scalars->GetNumberOfTuples() != n)
  {
    pdvr::TextStream msg;
    msg << "the volume is empty or inconsistent: dimensions " << dims[0] << "x" << dims[1] << "x"
        << dims[2] << " but " << scalars->GetNumberOfTuples() << " scalars";
    return this->Fail(msg.str());
  }
  const int bits = vtkFixedPointQuantizer::ResolutionBits(scalars->GetDataType());
  if (bits == 0)
  {
    return this->Fail(std::string("scalar type ") + scalars->GetDataTypeAsString() +
      " is not supported");
  }
  const std::string arrayName = scalars->GetName() ? scalars->GetName() : "";
  if (in.Prepared && in.PreparedInput == input->GetMTime() &&
    in.PreparedScalars == scalars->GetMTime() && in.PreparedQuantization == this->Quantization &&
    in.PreparedArray == arrayName)
  {
    return true;
  }
  this->StopBackgroundFrame(); // it reads the voxels about to be rebuilt
  in.Prepared = false;
  if (this->Quantization != 0 && this->Quantization > bits)
  {
    pdvr::TextStream msg;
    msg << "quantization q=" << this->Quantization << " exceeds the data's own resolution: "
        << scalars->GetDataTypeAsString() << " data resolves " << bits << " bits";
    return this->Fail(msg.str());
  }
  if (this->Quantization < 0 || this->Quantization == 1)
  {
    return this->Fail("quantization q=" + std::to_string(this->Quantization) +
      " is below the minimum of 2 bits (0 keeps the data as it is)");
  }
  in.Values.resize(static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double v = scalars->GetComponent(i, 0);
    if (!std::isfinite(v))
    {
      int ijk[3] = { static_cast<int>(i % dims[0]), static_cast<int>((i / dims[0]) % dims[1]),
        static_cast<int>(i / (static_cast<vtkIdType>(dims[0]) * dims[1])) };
      pdvr::TextStream msg;
      msg << "voxel (" << ijk[0] << ", " << ijk[1] << ", " << ijk[2] << ") of array '"
          << arrayName << "' is " << v << ": non-finite data is rejected";
      in.Values.clear();
      return this->Fail(msg.str());
    }
    in.Values[static_cast<size_t>(i)] = v;
  }
  if (this->Quantization != 0 && this->Quantization < bits)
  {
    double range[2];
    scalars->GetRange(range, 0);
    const std::string err = pdvr::QuantizeFixedPoint(in.Values.data(), in.Values.size(), range[0],
      range[1], this->Quantization, bits, in.Values.data());
    if (!err.empty())
    {
      return this->Fail(err);
    }
  }
  std::copy(dims, dims + 3, in.Dimensions);
  in.DataBits = bits;
  in.PreparedInput = input->GetMTime();
  in.PreparedScalars = scalars->GetMTime();
  in.PreparedQuantization = this->Quantization;
  in.PreparedArray = arrayName;
  in.Prepared = true;
  ++in.ValuesVersion;
  return true;
}

bool vtkPrecisionVolumeMapper::ComputeImage(
  vtkVolume* volume, vtkCamera* camera, int width, int height)
{
  return this->RenderInternal(volume, camera, width, height, nullptr);
}


int vtkPrecisionVolumeMapper::ThreadsForThisRank(int requested)
{
  if (requested > 0)
  {
    return requested;
  }
  // Base's count for "every core", shared among this node's ranks.
  return std::max(1, pdvr::ResolveThreadCount(0) / RanksOnThisNode());
}

// ComputeImage's render: the image is zero after any failure or abort,
// never stale.
bool vtkPrecisionVolumeMapper::RenderInternal(
  vtkVolume* vol, vtkCamera* camera, int width, int height, vtkRenderer* ren)
{
  this->StopBackgroundFrame(); // one cast at a time uses the preparation cache
  vtkDoubleArray* rgba = ResetImage(this->Internal->Output, width, height);
  RenderInputs inputs;
  if (!this->GatherInputs(vol, camera, width, height, inputs))
  {
    return false;
  }
  if (!this->RunRenderJob(inputs, width, height, ren, rgba))
  {
    rgba->Fill(0.0); // partially cast tiles are not an image
    return false;
  }
  this->Internal->Output->Modified();
  return true;
}

bool vtkPrecisionVolumeMapper::GatherInputs(
  vtkVolume* vol, vtkCamera* camera, int width, int height, RenderInputs& inputs)
{
  this->LastError.clear();
  this->LastAborted = false;
  inputs.Property = vol ? vol->GetProperty() : nullptr;
  inputs.CameraObject = camera;
  return this->CheckRequest(vol, camera, width, height) && this->CheckSceneSettings(vol) && this->PrepareVolume() &&
    this->ConvertStageFormats(inputs) && this->ConvertTransferFunctions(vol->GetProperty(), inputs) &&
    this->ComputeGeometry(vol, camera, inputs);
}

vtkDoubleArray* vtkPrecisionVolumeMapper::ResetImage(vtkImageData* out, int width, int height)
{
  // Never leave a stale image behind: size and zero it first.
  out->Initialize();
  out->SetDimensions(std::max(width, 1), std::max(height, 1), 1);
  vtkNew<vtkDoubleArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(static_cast<vtkIdType>(std::max(width, 1)) * std::max(height, 1));
  rgba->Fill(0.0);
  out->GetPointData()->SetScalars(rgba);
  return rgba; // held by the output image
}

bool vtkPrecisionVolumeMapper::CheckRequest(
  vtkVolume* vol, vtkCamera* camera, int width, int height)
{
  if (!vol || !camera || !vol->GetProperty())
  {
    return this->Fail("a volume with a property and a camera are required");
  }
  if (width < 1 || height < 1)
  {
    pdvr::TextStream msg;
    msg << "image size " << width << "x" << height << " must be at least 1x1";
    return this->Fail(msg.str());
  }
  if (!(this->SamplesPerVoxel > 0.0) || !std::isfinite(this->SamplesPerVoxel))
  {
    pdvr::TextStream msg;
    msg << "sampling rate s=" << this->SamplesPerVoxel << " must be a positive number";
    return this->Fail(msg.str());
  }
  return true;
}

// A setting the ray caster does not compute fails the render: the image is
// not drawn as if it were honoured (PrecisionSceneSupport.h).
namespace
{
std::vector<pdvr::vtkglue::Refusal> AllRefusals(vtkPrecisionVolumeMapper* mapper,
  const std::vector<std::pair<std::string, std::string>>& host, vtkVolumeProperty* property)
{
  std::vector<pdvr::vtkglue::Refusal> refused;
  for (const auto& r : host)
  {
    refused.push_back({ r.first, r.second });
  }
  for (pdvr::vtkglue::Refusal& r : pdvr::vtkglue::FindRefusals(mapper, property))
  {
    refused.push_back(std::move(r));
  }
  return refused;
}
} // namespace

bool vtkPrecisionVolumeMapper::CheckSceneSettings(vtkVolume* vol)
{
  const std::vector<pdvr::vtkglue::Refusal> refused = AllRefusals(this, this->HostRefusals, vol->GetProperty());
  return refused.empty() || this->Fail(pdvr::vtkglue::RefusalError(refused));
}

const char* vtkPrecisionVolumeMapper::DescribeRefusedSettings(vtkVolumeProperty* property, const char* separator)
{
  this->RefusedSettingsText =
    pdvr::vtkglue::DescribeRefusals(AllRefusals(this, this->HostRefusals, property), separator);
  return this->RefusedSettingsText.c_str();
}

void vtkPrecisionVolumeMapper::AddHostRefusal(const char* setting, const char* reason)
{
  this->HostRefusals.emplace_back(setting ? setting : "", reason ? reason : "");
  this->Modified();
}

void vtkPrecisionVolumeMapper::RemoveAllHostRefusals()
{
  if (!this->HostRefusals.empty())
  {
    this->HostRefusals.clear();
    this->Modified();
  }
}

// Numeric formats per stage: the base format (named, or precision and
// exponent range), then each stage's precision override and named format.
bool vtkPrecisionVolumeMapper::ConvertStageFormats(RenderInputs& inputs)
{
  std::string bad;
  if (!this->ResolveStageFormats(inputs, bad))
  {
    return this->Fail(bad);
  }
  pdvr::IntegrationSettings& settings = inputs.Settings;
  settings.Arithmetic = static_cast<pdvr::Backend>(this->Backend);
  settings.EmptySpaceSkipping = this->EmptySpaceSkipping;
  settings.Vectorized = this->Vectorized;
  settings.EarlyTermination = this->EarlyRayTermination;
  return true;
}

// The one place the properties become stage formats (rendering and
// DescribeStagePrecisions): the base format (named, or precision and
// exponent range), then each stage's precision override and named format.
bool vtkPrecisionVolumeMapper::ResolveStageFormats(RenderInputs& inputs, std::string& error) const
{
  pdvr::NumberFormat base;
  base.Precision = this->Precision;
  base.EMin = this->ExponentMin;
  base.EMax = this->ExponentMax;
  base.Subnormals = this->Subnormals;
  if (!this->Format.empty() && this->Format != "custom" && !pdvr::FormatByName(this->Format, &base))
  {
    error = "unknown format '" + this->Format + "' (known: " + pdvr::FormatNames() + ", custom)";
    return false;
  }
  pdvr::StageFormats& formats = inputs.Settings.Formats;
  formats = pdvr::StageFormats::Uniform(base);
  const int overrides[5] = { this->PositionPrecision, this->InterpolationPrecision,
    this->ClassificationPrecision, this->CorrectionPrecision, this->CompositingPrecision };
  const std::string* stageFormats[5] = { &this->PositionFormat, &this->InterpolationFormat,
    &this->ClassificationFormat, &this->CorrectionFormat, &this->CompositingFormat };
  for (int k = 0; k < 5; ++k)
  {
    const char* stage = pdvr::StageName(static_cast<pdvr::Stage>(k));
    if (overrides[k] < 0)
    {
      error = std::string(stage) + " precision override " + std::to_string(overrides[k]) +
        " is negative (0 means none)";
      return false;
    }
    if (overrides[k] > 0)
    {
      formats.Formats[k].Precision = overrides[k];
    }
    const std::string& name = *stageFormats[k];
    if (!name.empty() && !pdvr::FormatByName(name, &formats.Formats[k]))
    {
      error = std::string("unknown ") + stage + " format '" + name + "' (known: " + pdvr::FormatNames() + ")";
      return false;
    }
  }
  error = pdvr::Validate(formats);
  return error.empty();
}

const char* vtkPrecisionVolumeMapper::DescribeStagePrecisions()
{
  RenderInputs inputs;
  std::string bad;
  if (!this->ResolveStageFormats(inputs, bad))
  {
    this->StagePrecisionsText = "not valid: " + bad;
    return this->StagePrecisionsText.c_str();
  }
  const pdvr::StageFormats& stages = inputs.Settings.Formats;
  std::string names[pdvr::NumberOfStages];
  bool uniform = true;
  for (int k = 0; k < pdvr::NumberOfStages; ++k)
  {
    names[k] = pdvr::FormatName(stages.Formats[k]);
    uniform = uniform && names[k] == names[0];
  }
  std::string text;
  for (int k = 0; k < pdvr::NumberOfStages; ++k)
  {
    text += std::string(k ? ", " : "") + pdvr::StageName(static_cast<pdvr::Stage>(k)) + " " +
      std::to_string(stages.Formats[k].Precision);
    if (!uniform && names[k] != "custom")
    {
      text += " (" + names[k] + ")";
    }
  }
  if (uniform && names[0] != "custom")
  {
    text += " (" + names[0] + ")";
  }
  this->StagePrecisionsText = text;
  return this->StagePrecisionsText.c_str();
}

const char* vtkPrecisionVolumeMapper::FormatNameOfIndex(int index)
{
  if (index == 0)
  {
    return "";
  }
  const char* name = pdvr::FormatNameAt(index - 1);
  return name ? name : "unknown-format-index";
}

int vtkPrecisionVolumeMapper::GetLowestStagePrecision()
{
  RenderInputs inputs;
  std::string bad;
  if (!this->ResolveStageFormats(inputs, bad))
  {
    return 0;
  }
  int lowest = inputs.Settings.Formats.Formats[0].Precision;
  for (int k = 1; k < pdvr::NumberOfStages; ++k)
  {
    lowest = std::min(lowest, inputs.Settings.Formats.Formats[k].Precision);
  }
  return lowest;
}

// Transfer functions from the property (component 0): opacity, then grey or
// RGB colour (linear RGB as is, any other colour space resampled).
bool vtkPrecisionVolumeMapper::ConvertTransferFunctions(
  vtkVolumeProperty* property, RenderInputs& inputs)
{
  const std::string err = pdvr::vtkglue::ConvertTransferFunctions(property, inputs.Functions);
  return err.empty() || this->Fail(err);
}

// Geometry: world -> data (inverse actor matrix) -> physical-to-index, minus
// the extent start; the step (the smallest spacing over s), the
// opacity-correction exponent and the camera.
bool vtkPrecisionVolumeMapper::ComputeGeometry(
  vtkVolume* vol, vtkCamera* camera, RenderInputs& inputs)
{
  const Internals& in = *this->Internal;
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  vtkNew<vtkMatrix4x4> worldToData;
  vtkMatrix4x4::Invert(vol->GetMatrix(), worldToData);
  vtkNew<vtkMatrix4x4> worldToIndex;
  vtkMatrix4x4::Multiply4x4(input->GetPhysicalToIndexMatrix(), worldToData, worldToIndex);
  int extent[6];
  input->GetExtent(extent);
  pdvr::GridGeometry& grid = inputs.Grid;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      grid.WorldToIndex[r][c] = worldToIndex->GetElement(r, c);
    }
    grid.WorldToIndex[r][3] -= extent[2 * r];
    grid.Dimensions[r] = in.Dimensions[r];
  }
  const double* spacing = input->GetSpacing();
  double voxel = std::fabs(spacing[0]);
  for (int k = 0; k < 3; ++k)
  {
    if (in.Dimensions[k] > 1)
    {
      voxel = std::min(voxel, std::fabs(spacing[k]));
    }
  }
  if (!(voxel > 0.0) || !std::isfinite(voxel))
  {
    pdvr::TextStream msg;
    msg << "spacing (" << spacing[0] << ", " << spacing[1] << ", " << spacing[2]
        << ") must be non-zero and finite";
    return this->Fail(msg.str());
  }
  // An interactive frame may sample more sparsely (FramePlan); every other
  // render at the property's s.
  const double s = inputs.SamplesPerVoxel > 0.0 ? inputs.SamplesPerVoxel : this->SamplesPerVoxel;
  grid.StepWorld = voxel / s;
  pdvr::IntegrationSettings& settings = inputs.Settings;
  if (this->VoxelOpacityUnitDistance)
  {
    settings.CorrectionNumerator = 1.0;
    settings.CorrectionDenominator = s;
  }
  else
  {
    settings.CorrectionNumerator = grid.StepWorld;
    settings.CorrectionDenominator = vol->GetProperty()->GetScalarOpacityUnitDistance(0);
  }

  const std::string err = pdvr::vtkglue::ConvertCamera(camera, inputs.Camera);
  inputs.Camera.Aspect = inputs.ViewAspect;
  return err.empty() || this->Fail(err);
}

// The render job on this rank's threads, and its statistics.
bool vtkPrecisionVolumeMapper::RunRenderJob(
  RenderInputs& inputs, int width, int height, vtkRenderer* ren, vtkDoubleArray* rgba)
{
  if (!this->Profile.empty())
  {
    return this->RunProfileJob(inputs, width, height, rgba);
  }
  Internals& in = *this->Internal;
  const pdvr::RayGenerator rays(inputs.Camera, inputs.Grid, width, height);
  pdvr::RenderJob job;
  job.Rays = &rays;
  job.Volume.Values = in.Values.data();
  std::copy(in.Dimensions, in.Dimensions + 3, job.Volume.Dimensions);
  job.Functions = &inputs.Functions;
  job.Settings = inputs.Settings;
  job.Width = width;
  job.Height = height;
  job.Threads = ThreadsForThisRank(this->NumberOfThreads);
  if (ren && ren->GetRenderWindow())
  {
    vtkRenderWindow* win = ren->GetRenderWindow();
    job.AbortCheck = [win]() { return win->CheckAbortStatus() != 0; };
  }
  else if (this->AbortCallback)
  {
    job.AbortCheck = this->AbortCallback;
  }
  job.Progress = [this](double f) { this->UpdateProgress(f); };
  job.Cache = &in.PreparedScene;
  job.VolumeVersion = in.ValuesVersion;

  pdvr::RenderStatistics stats;
  const std::string err = pdvr::RenderImage(job, rgba->GetPointer(0), &stats);
  this->ApplyStatistics(stats);
  if (stats.NonFinitePixels > 0 && !stats.Aborted && err.empty())
  {
    vtkWarningMacro(<< stats.NonFinitePixels << " of " << width * height
                    << " pixels are NaN or infinite: the format overflowed (data or transfer-function "
                       "nodes beyond its range; see GetLastKernel and the stage formats)");
  }
  if (!err.empty())
  {
    return this->Fail(err); // RenderImage left the image zeroed
  }
  if (stats.Aborted)
  {
    this->LastError = "render aborted";
    return false;
  }
  rgba->Modified();
  this->UpdateProgress(1.0); // the last tile may have been another thread's
  return true;
}

// A renderer profile's image of the same scene: the camera, size and
// sample distance of this cast, the volume property's functions.
bool vtkPrecisionVolumeMapper::RunProfileJob(RenderInputs& inputs, int width, int height, vtkDoubleArray* rgba)
{
  vtkNew<vtkPipelineProfileRenderer> renderer;
  renderer->SetProfile(this->Profile.c_str());
  renderer->SetProfileSettings(this->ProfileSettings.c_str());
  renderer->SetSampleDistance(inputs.Grid.StepWorld);
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  if (!renderer->ComputeImage(input, inputs.Property, inputs.CameraObject, width, height))
  {
    return this->Fail(std::string("profile ") + this->Profile + ": " + renderer->GetLastError());
  }
  vtkDataArray* out = renderer->GetOutputImage()->GetPointData()->GetScalars();
  std::copy(static_cast<vtkDoubleArray*>(out)->GetPointer(0),
    static_cast<vtkDoubleArray*>(out)->GetPointer(0) + 4 * static_cast<size_t>(width) * height,
    rgba->GetPointer(0));
  pdvr::RenderStatistics stats;
  stats.Seconds = renderer->GetLastSeconds();
  stats.Samples = renderer->GetLastSamples();
  this->ApplyStatistics(stats);
  rgba->Modified();
  return true;
}

void vtkPrecisionVolumeMapper::ApplyStatistics(const pdvr::RenderStatistics& stats)
{
  this->LastRenderSeconds = stats.Seconds;
  this->LastSamples = stats.Samples;
  this->LastAborted = stats.Aborted;
  this->LastSamplesSkipped = stats.SamplesSkipped;
  this->LastFallbacks = stats.Fallbacks;
  this->LastLanes = stats.Lanes ? stats.Lanes : "scalar";
  this->LastBatchesRedone = stats.BatchesRedone;
  this->LastPrepareSeconds = stats.PrepareSeconds;
  this->LastPreparedFromCache = stats.PreparedFromCache;
  this->LastNonFinitePixels = stats.NonFinitePixels;
  this->LastThreads = stats.Threads;
  this->LastBackend = pdvr::BackendName(stats.Chosen);
  for (int k = 0; k < 5; ++k)
  {
    this->LastKernels[k] = pdvr::KernelName(stats.Kernels[k]);
  }
}

vtkImageData* vtkPrecisionVolumeMapper::GetOutputImage()
{
  return this->Internal->Output;
}

void vtkPrecisionVolumeMapper::ReleaseGraphicsResources(vtkWindow* win)
{
  this->Internal->Screen.ReleaseGraphicsResources(win);
}

const char* vtkPrecisionVolumeMapper::GetLastKernel(int stage) const
{
  return stage >= 0 && stage < 5 ? this->LastKernels[stage].c_str() : "";
}

void vtkPrecisionVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Format: " << (this->Format.empty() ? "custom" : this->Format) << "\n";
  os << indent << "Backend: " << this->Backend << "\n";
  os << indent << "EmptySpaceSkipping: " << this->EmptySpaceSkipping << "\n";
  os << indent << "Vectorized: " << this->Vectorized << "\n";
  os << indent << "Precision: " << this->Precision << "\n";
  os << indent << "Stage overrides: " << this->PositionPrecision << " "
     << this->InterpolationPrecision << " " << this->ClassificationPrecision << " "
     << this->CorrectionPrecision << " " << this->CompositingPrecision << "\n";
  os << indent << "Exponent range: [" << this->ExponentMin << ", " << this->ExponentMax
     << "] subnormals " << this->Subnormals << "\n";
  os << indent << "Quantization: " << this->Quantization << "\n";
  os << indent << "SamplesPerVoxel: " << this->SamplesPerVoxel << "\n";
  os << indent << "VoxelOpacityUnitDistance: " << this->VoxelOpacityUnitDistance << "\n";
  os << indent << "EarlyRayTermination: " << this->EarlyRayTermination << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "ImageSampleDistance: " << this->ImageSampleDistance << "\n";
  os << indent << "AutoAdjustSampleDistances: " << this->AutoAdjustSampleDistances << "\n";
  os << indent << "MaximumImageSampleDistance: " << this->MaximumImageSampleDistance << "\n";
  os << indent << "InteractiveUpdateRate: " << this->InteractiveUpdateRate << "\n";
  os << indent << "InteractiveFrameRate: " << this->InteractiveFrameRate << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
