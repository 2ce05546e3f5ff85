#include "vtkPrecisionVolumeMapper.h"
#include "vtkPrecisionVolumeMapperInternals.h"
#include "vtkPrecisionRenderSettings.h"

#include "NumberText.h"
#include "FixedPointQuantizer.h"
#include "PrecisionFunctionConversion.h"
#include "PrecisionProfileCast.h"
#include "PrecisionSceneSupport.h"
#include "WorkerThreads.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <type_traits>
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
  : RenderSettings(vtkSmartPointer<vtkPrecisionRenderSettings>::New())
  , Internal(new Internals)
{
}

vtkPrecisionRenderSettings* vtkPrecisionVolumeMapper::GetRenderSettings()
{
  return this->RenderSettings;
}

void vtkPrecisionVolumeMapper::SetRenderSettings(vtkPrecisionRenderSettings* settings)
{
  if (settings && settings != this->RenderSettings)
  {
    this->RenderSettings = settings;
    this->Modified();
  }
}

vtkMTimeType vtkPrecisionVolumeMapper::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->RenderSettings->GetMTime());
}

vtkPrecisionVolumeMapper::~vtkPrecisionVolumeMapper()
{
  this->Internal->Background.Stop(); // its thread reads the voxels
}

bool vtkPrecisionVolumeMapper::Fail(const std::string& message)
{
  this->LastError = message;
  this->Internal->Display.ForgetFrameKey();
  // Once per failure, not once per render: a refused setting fails every
  // render of the view (ParaView raises its Output Messages window on each
  // error) until it is changed.
  if (message != this->ReportedError)
  {
    vtkErrorMacro(<< message);
    this->ReportedError = message;
  }
  return false;
}

namespace
{
// A view of a contiguous single-component array in its own type, when Base
// reads that type (64-bit integers are not: they are rounded to binary64).
bool ViewScalars(vtkDataArray* scalars, pdvr::VolumeSamples* samples)
{
  const void* p = scalars->GetVoidPointer(0);
  switch (scalars->GetDataType())
  {
    case VTK_UNSIGNED_CHAR:
      samples->View(static_cast<const std::uint8_t*>(p));
      return true;
    case VTK_SIGNED_CHAR:
      samples->View(static_cast<const std::int8_t*>(p));
      return true;
    case VTK_CHAR:
      if (std::is_signed<char>::value)
      {
        samples->View(static_cast<const std::int8_t*>(p));
      }
      else
      {
        samples->View(static_cast<const std::uint8_t*>(p));
      }
      return true;
    case VTK_UNSIGNED_SHORT:
      samples->View(static_cast<const std::uint16_t*>(p));
      return true;
    case VTK_SHORT:
      samples->View(static_cast<const std::int16_t*>(p));
      return true;
    case VTK_UNSIGNED_INT:
      samples->View(static_cast<const std::uint32_t*>(p));
      return true;
    case VTK_INT:
      samples->View(static_cast<const std::int32_t*>(p));
      return true;
    case VTK_FLOAT:
      samples->View(static_cast<const float*>(p));
      return true;
    case VTK_DOUBLE:
      samples->View(static_cast<const double*>(p));
      return true;
    default:
      return false;
  }
}

// The index of the first non-finite voxel, or -1.
vtkIdType FirstNonFinite(const pdvr::VolumeSamples& samples, vtkIdType n)
{
  return pdvr::VisitVoxels(samples.Type, samples.Values, [n](auto* v) -> vtkIdType {
    using T = std::remove_const_t<std::remove_pointer_t<decltype(v)>>;
    if (std::is_floating_point<T>::value)
    {
      for (vtkIdType i = 0; i < n; ++i)
      {
        if (!std::isfinite(static_cast<double>(v[i])))
        {
          return i;
        }
      }
    }
    return -1;
  });
}
} // namespace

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
  const int type = scalars->GetDataType();
  const int bits = pdvr::ResolutionBits(type == VTK_FLOAT || type == VTK_DOUBLE, vtkDataArray::GetDataTypeSize(type));
  if (bits == 0)
  {
    return this->Fail(std::string("scalar type ") + scalars->GetDataTypeAsString() +
      " is not supported");
  }
  const int quantization = this->RenderSettings->GetQuantization();
  const std::string arrayName = scalars->GetName() ? scalars->GetName() : "";
  if (in.Prepared && in.PreparedInput == input->GetMTime() &&
    in.PreparedScalars == scalars->GetMTime() && in.PreparedQuantization == quantization &&
    in.PreparedArray == arrayName)
  {
    return true;
  }
  in.Background.Stop(); // it reads the voxels about to be rebuilt
  in.Prepared = false;
  if (quantization != 0 && quantization > bits)
  {
    pdvr::TextStream msg;
    msg << "quantization q=" << quantization << " exceeds the data's own resolution: "
        << scalars->GetDataTypeAsString() << " data resolves " << bits << " bits";
    return this->Fail(msg.str());
  }
  // The scalars are read where they are, in their own type (a render holds
  // the volume once: issue 29); a binary64 copy only where that cannot be.
  in.Scalars = nullptr;
  std::vector<double>().swap(in.Converted);
  in.Samples = pdvr::VolumeSamples();
  std::copy(dims, dims + 3, in.Samples.Dimensions);
  const bool quantized = quantization != 0 && quantization < bits;
  const bool viewed = !quantized && scalars->HasStandardMemoryLayout() && ViewScalars(scalars, &in.Samples);
  if (!viewed)
  {
    in.Converted.resize(static_cast<size_t>(n));
    for (vtkIdType i = 0; i < n; ++i)
    {
      in.Converted[static_cast<size_t>(i)] = scalars->GetComponent(i, 0);
    }
    in.Samples.View(in.Converted.data());
  }
  const vtkIdType bad = FirstNonFinite(in.Samples, n);
  if (bad >= 0)
  {
    const int ijk[3] = { static_cast<int>(bad % dims[0]), static_cast<int>((bad / dims[0]) % dims[1]),
      static_cast<int>(bad / (static_cast<vtkIdType>(dims[0]) * dims[1])) };
    pdvr::TextStream msg;
    msg << "voxel (" << ijk[0] << ", " << ijk[1] << ", " << ijk[2] << ") of array '" << arrayName << "' is "
        << scalars->GetComponent(bad, 0) << ": non-finite data is rejected";
    std::vector<double>().swap(in.Converted);
    in.Samples = pdvr::VolumeSamples();
    return this->Fail(msg.str());
  }
  if (quantized)
  {
    double range[2];
    scalars->GetRange(range, 0);
    const std::string err = pdvr::QuantizeFixedPoint(in.Converted.data(), in.Converted.size(), range[0],
      range[1], quantization, bits, in.Converted.data());
    if (!err.empty())
    {
      return this->Fail(err);
    }
  }
  in.Scalars = scalars;
  in.DataBits = bits;
  in.PreparedInput = input->GetMTime();
  in.PreparedScalars = scalars->GetMTime();
  in.PreparedQuantization = quantization;
  in.PreparedArray = arrayName;
  in.Prepared = true;
  ++in.ValuesVersion;
  return true;
}

void vtkPrecisionVolumeMapper::SetComputeImageLights(vtkLightCollection* lights)
{
  if (this->ComputeImageLights != lights)
  {
    this->ComputeImageLights = lights;
    this->Modified();
  }
}

vtkLightCollection* vtkPrecisionVolumeMapper::GetComputeImageLights()
{
  return this->ComputeImageLights;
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
  this->Internal->Background.Stop(); // one cast at a time uses the preparation cache
  vtkDoubleArray* rgba = ResetImage(this->Internal->Output, width, height);
  RenderInputs inputs;
  if (!this->GatherInputs(vol, camera, ren, width, height, inputs))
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
  vtkVolume* vol, vtkCamera* camera, vtkRenderer* ren, int width, int height, RenderInputs& inputs)
{
  this->LastError.clear();
  this->LastAborted = false;
  inputs.Property = vol ? vol->GetProperty() : nullptr;
  inputs.CameraObject = camera;
  const bool accepted = this->CheckRequest(vol, camera, width, height) && this->CheckSceneSettings(vol) && this->PrepareVolume() &&
    this->ConvertStageFormats(inputs) && this->ConvertVolumeProperty(vol->GetProperty(), inputs) &&
    this->ConvertBlendMode(vol->GetProperty(), inputs) && this->ComputeGeometry(vol, camera, inputs) &&
    this->ConvertLighting(vol->GetProperty(), ren, inputs) && this->ConvertSampleRegion(inputs);
  if (accepted)
  {
    this->ReportedError.clear(); // the next failure is news again
  }
  return accepted;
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
  const std::string bad = this->RenderSettings->GetValidationError();
  return bad.empty() || this->Fail(bad);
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
  // A renderer profile computes what its emulation of VTK's mapper covers.
  const std::string profile = mapper->GetRenderSettings()->GetRendererProfile();
  const pdvr::vtkglue::SupportedSettings supported = profile.empty()
    ? pdvr::vtkglue::SupportedSettings::IdealizedPipeline()
    : pdvr::vtkglue::SupportedSettings::RendererProfile(profile);
  for (pdvr::vtkglue::Refusal& r : pdvr::vtkglue::FindRefusals(mapper, mapper->GetBlendMode(), property, supported))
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

namespace
{
// This mapper's refusals and then those of a job's rule; a setting the
// mapper refuses itself is named once, with its reason.
std::string DescribeJobRefusals(vtkPrecisionVolumeMapper* mapper,
  const std::vector<std::pair<std::string, std::string>>& host, vtkVolumeProperty* property,
  const pdvr::vtkglue::SupportedSettings& job, const char* separator)
{
  std::vector<pdvr::vtkglue::Refusal> refused = AllRefusals(mapper, host, property);
  for (pdvr::vtkglue::Refusal& r : pdvr::vtkglue::FindRefusals(mapper, mapper->GetBlendMode(), property, job))
  {
    const bool named = std::any_of(refused.begin(), refused.end(),
      [&r](const pdvr::vtkglue::Refusal& known) { return known.Setting == r.Setting; });
    if (!named)
    {
      refused.push_back(std::move(r));
    }
  }
  return pdvr::vtkglue::DescribeRefusals(refused, separator);
}
} // namespace

const char* vtkPrecisionVolumeMapper::DescribeStudyRefusals(vtkVolumeProperty* property, const char* separator)
{
  this->StudyRefusalsText = DescribeJobRefusals(
    this, this->HostRefusals, property, pdvr::vtkglue::SupportedSettings::Study(), separator);
  return this->StudyRefusalsText.c_str();
}

const char* vtkPrecisionVolumeMapper::DescribeAuditRefusals(vtkVolumeProperty* property, const char* separator)
{
  this->AuditRefusalsText = DescribeJobRefusals(
    this, this->HostRefusals, property, pdvr::vtkglue::SupportedSettings::Audit(), separator);
  return this->AuditRefusalsText.c_str();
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

// Numeric formats per stage from the settings (Base/Settings), and the
// execution choices that change no bit.
bool vtkPrecisionVolumeMapper::ConvertStageFormats(RenderInputs& inputs)
{
  const std::string bad = pdvr::ResolveStageFormats(this->RenderSettings->GetValue(), &inputs.Cast.Settings.Formats);
  if (!bad.empty())
  {
    return this->Fail(bad);
  }
  pdvr::IntegrationSettings& settings = inputs.Cast.Settings;
  settings.Arithmetic = static_cast<pdvr::Backend>(this->Backend);
  settings.EmptySpaceSkipping = this->EmptySpaceSkipping;
  settings.Vectorized = this->Vectorized;
  settings.EarlyTermination = this->EarlyRayTermination;
  return true;
}

// From the property (component 0): the transfer functions (opacity, then
// grey or RGB colour: linear RGB as is, any other colour space resampled)
// and how samples are interpolated (VTK 9.2 keeps Nearest or Linear).
bool vtkPrecisionVolumeMapper::ConvertVolumeProperty(
  vtkVolumeProperty* property, RenderInputs& inputs)
{
  pdvr::IntegrationSettings& settings = inputs.Cast.Settings;
  settings.Interpolation = pdvr::vtkglue::ConvertInterpolation(property);
  const std::string err = pdvr::vtkglue::ConvertTransferFunctions(property, inputs.Cast.Functions);
  return err.empty() || this->Fail(err);
}

// The blend mode and what it reads: the mapper's mode (CheckSceneSettings
// refused the ones not computed), the property's iso-values, the scalars'
// finite range (component 0) over which VTK's GPU mapper normalizes values,
// and the mapper's average-intensity range.
bool vtkPrecisionVolumeMapper::ConvertBlendMode(vtkVolumeProperty* property, RenderInputs& inputs)
{
  pdvr::IntegrationSettings& settings = inputs.Cast.Settings;
  settings.Blend = static_cast<pdvr::BlendMode>(this->GetBlendMode());
  settings.IsoValues.clear();
  if (settings.Blend == pdvr::BlendMode::Isosurface)
  {
    settings.IsoValues = pdvr::vtkglue::ConvertIsoValues(property);
  }
  vtkDataArray* scalars = this->GetInput() ? this->GetInput()->GetPointData()->GetScalars() : nullptr;
  if (scalars)
  {
    scalars->GetFiniteRange(settings.NormalizationRange, 0);
  }
  this->GetAverageIPScalarRange(settings.AverageRange);
  return true;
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
  pdvr::GridGeometry& grid = inputs.Cast.Grid;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      grid.WorldToIndex[r][c] = worldToIndex->GetElement(r, c);
    }
    grid.WorldToIndex[r][3] -= extent[2 * r];
    grid.Dimensions[r] = in.Samples.Dimensions[r];
  }
  double voxel = 0.0;
  const double still = this->StillSampleDistance(input, &voxel);
  if (!(voxel > 0.0))
  {
    const double* spacing = input->GetSpacing();
    pdvr::TextStream msg;
    msg << "spacing (" << spacing[0] << ", " << spacing[1] << ", " << spacing[2]
        << ") must be non-zero and finite";
    return this->Fail(msg.str());
  }
  // An interactive frame may sample more sparsely (FramePlan); every other
  // render at the still frame's distance.
  const bool planned = inputs.SamplesPerVoxel > 0.0;
  grid.StepWorld = planned ? voxel / inputs.SamplesPerVoxel : still;
  this->LastSampleDistance = grid.StepWorld;
  this->LastSamplesPerVoxel = voxel / grid.StepWorld;
  pdvr::IntegrationSettings& settings = inputs.Cast.Settings;
  if (this->RenderSettings->GetVoxelOpacityUnitDistance())
  {
    // Exponent d / voxel: (1, s) exactly when d is voxel / s.
    const bool perVoxel = planned || this->RenderSettings->GetSamplesPerVoxel() > 0.0;
    settings.CorrectionNumerator = perVoxel ? 1.0 : grid.StepWorld;
    settings.CorrectionDenominator =
      perVoxel ? (planned ? inputs.SamplesPerVoxel : this->RenderSettings->GetSamplesPerVoxel()) : voxel;
  }
  else
  {
    settings.CorrectionNumerator = grid.StepWorld;
    settings.CorrectionDenominator = vol->GetProperty()->GetScalarOpacityUnitDistance(0);
  }

  const std::string err = pdvr::vtkglue::ConvertCamera(camera, inputs.Cast.Camera);
  inputs.Cast.Camera.Aspect = inputs.ViewAspect;
  return err.empty() || this->Fail(err);
}

double vtkPrecisionVolumeMapper::GetStillSamplesPerVoxel()
{
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  double voxel = 0.0;
  const double d = input ? this->StillSampleDistance(input, &voxel) : 0.0;
  return d > 0.0 ? voxel / d : 0.0;
}

double vtkPrecisionVolumeMapper::StillSampleDistance(vtkImageData* input, double* voxel)
{
  *voxel = 0.0;
  double spacing[3];
  input->GetSpacing(spacing);
  int dims[3];
  input->GetDimensions(dims);
  double smallest = std::fabs(spacing[0]);
  for (int k = 0; k < 3; ++k)
  {
    if (dims[k] > 1)
    {
      smallest = std::min(smallest, std::fabs(spacing[k]));
    }
  }
  if (!(smallest > 0.0) || !std::isfinite(smallest))
  {
    return 0.0;
  }
  *voxel = smallest;
  if (this->RenderSettings->GetSamplesPerVoxel() > 0.0)
  {
    return smallest / this->RenderSettings->GetSamplesPerVoxel();
  }
  // As vtkOpenGLGPUVolumeRayCastMapper (VTK 9.2) takes it for a still frame
  // with LockSampleDistanceToInputSpacing, which vtkSmartVolumeMapper turns
  // on: VTK's own function of the spacing and extent, rounded to a float.
  int extent[6];
  input->GetExtent(extent);
  const double d = static_cast<float>(this->SpacingAdjustedSampleDistance(spacing, extent));
  if (!(d > 0.0) || !std::isfinite(d))
  {
    *voxel = 0.0; // (negative spacing: refused as the spacing above)
    return 0.0;
  }
  return d;
}

// Shade and its material (component 0 of the property), and the lights:
// the renderer's switched-on lights (ComputeImage: SetComputeImageLights',
// else the headlight a vtkRenderer creates when it has none). VTK's GPU ray
// caster lights a lone headlight of intensity 1 by its own model (its
// "default lighting"), any other set of lights light by light; positional
// lights are refused (not computed yet).
bool vtkPrecisionVolumeMapper::ConvertSampleRegion(RenderInputs& inputs)
{
  pdvr::SampleRegion& region = inputs.Cast.Settings.Region;
  region = pdvr::SampleRegion();
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  int extent[6];
  input->GetExtent(extent);
  // Clipping planes are in world coordinates: n . (w - o) >= 0 keeps a
  // point (VTK's side). With w = IW x + t, the index-space plane is
  // a_c = sum_r n_r IW[r][c], d = sum_r n_r (t_r - o_r), in binary64 in
  // that order (docs/numerics.md 3.12).
  vtkPlaneCollection* planes = this->GetClippingPlanes();
  if (planes && planes->GetNumberOfItems() > 0)
  {
    vtkNew<vtkMatrix4x4> worldToIndex;
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 4; ++c)
      {
        worldToIndex->SetElement(r, c, inputs.Cast.Grid.WorldToIndex[r][c]);
      }
    }
    vtkNew<vtkMatrix4x4> indexToWorld;
    vtkMatrix4x4::Invert(worldToIndex, indexToWorld);
    vtkCollectionSimpleIterator it;
    planes->InitTraversal(it);
    while (vtkPlane* plane = planes->GetNextPlane(it))
    {
      double n[3], o[3];
      plane->GetNormal(n);
      plane->GetOrigin(o);
      std::array<double, 4> p = { 0.0, 0.0, 0.0, 0.0 };
      for (int c = 0; c < 4; ++c)
      {
        for (int r = 0; r < 3; ++r)
        {
          const double term = c < 3 ? indexToWorld->GetElement(r, c) : indexToWorld->GetElement(r, 3) - o[r];
          p[c] = p[c] + n[r] * term;
        }
      }
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]) || !std::isfinite(p[3]))
      {
        return this->Fail("a clipping plane with a non-finite origin or normal cannot be applied");
      }
      region.Planes.push_back(p);
    }
  }
  // Cropping planes are in the volume's data coordinates, clamped to its
  // bounds as VTK's GPU ray caster clamps them; per axis the index is
  // RN(RN(RN(M_kk * p) + M_k3) - e_k) with M the image's physical-to-index
  // matrix, which must keep the axes apart (no rotated direction).
  if (this->GetCropping())
  {
    vtkMatrix4x4* m = input->GetPhysicalToIndexMatrix();
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        if (r != c && m->GetElement(r, c) != 0.0)
        {
          return this->Fail("cropping of an image whose direction matrix turns its axes is not computed");
        }
      }
    }
    double bounds[6], planesXYZ[6];
    input->GetBounds(bounds);
    this->GetCroppingRegionPlanes(planesXYZ);
    region.Cropping = true;
    region.CropFlags = this->GetCroppingRegionFlags();
    for (int k = 0; k < 3; ++k)
    {
      double index[2];
      for (int j = 0; j < 2; ++j)
      {
        const double p = std::min(std::max(planesXYZ[2 * k + j], bounds[2 * k]), bounds[2 * k + 1]);
        double t = m->GetElement(k, k) * p;
        t = t + m->GetElement(k, 3);
        index[j] = t - extent[2 * k];
      }
      region.CropLo[k] = index[0];
      region.CropHi[k] = index[1];
    }
  }
  return true;
}

bool vtkPrecisionVolumeMapper::ConvertLighting(vtkVolumeProperty* property, vtkRenderer* ren, RenderInputs& inputs)
{
  const std::string err = pdvr::vtkglue::ConvertLighting(property,
    ren ? ren->GetLights() : this->ComputeImageLights.GetPointer(), !ren, ren ? ren->GetTwoSidedLighting() != 0 : true,
    inputs.Cast.Grid.WorldToIndex, inputs.Cast.Settings.Lighting);
  return err.empty() || this->Fail(err);
}

// The render job on this rank's threads, and its statistics: the
// idealized pipeline, or the renderer profile the settings name.
bool vtkPrecisionVolumeMapper::RunRenderJob(
  RenderInputs& inputs, int width, int height, vtkRenderer* ren, vtkDoubleArray* rgba)
{
  Internals& in = *this->Internal;
  pdvr::RenderStatistics stats;
  std::string err;
  if (*this->RenderSettings->GetRendererProfile())
  {
    pdvr::vtkglue::ProfileCropping cropping;
    this->GetCroppingRegionPlanes(cropping.Planes);
    cropping.Flags = this->GetCroppingRegionFlags();
    err = pdvr::vtkglue::CastThroughProfile(this->RenderSettings->GetValue(), vtkImageData::SafeDownCast(this->GetInput()),
      inputs.Property, inputs.CameraObject, width, height, inputs.Cast.Grid.StepWorld, this->GetBlendMode(),
      this->GetAverageIPScalarRange(), rgba->GetPointer(0), &stats,
      ren ? ren->GetLights() : this->ComputeImageLights.GetPointer(), this->GetCropping() ? &cropping : nullptr);
    if (!err.empty())
    {
      return this->Fail(err);
    }
    this->ApplyStatistics(stats);
    rgba->Modified();
    return true;
  }
  std::function<bool()> abort;
  if (ren && ren->GetRenderWindow())
  {
    vtkRenderWindow* win = ren->GetRenderWindow();
    abort = [win]() { return win->CheckAbortStatus() != 0; };
  }
  else if (this->AbortCallback)
  {
    abort = this->AbortCallback;
  }
  err = pdvr::vtkglue::CastImage(inputs.Cast, in.Volume(), width, height, ThreadsForThisRank(this->NumberOfThreads),
    abort, [this](double f) { this->UpdateProgress(f); }, rgba->GetPointer(0), &stats);
  this->ApplyStatistics(stats);
  if (stats.NonFinitePixels > 0 && !stats.Aborted && err.empty())
  {
    vtkWarningMacro(<< stats.NonFinitePixels << " of " << width * height
                    << " pixels are NaN or infinite: the format overflowed (data or transfer-function "
                       "nodes beyond its range; see GetLastKernel and the stage formats)");
  }
  if (!err.empty())
  {
    return this->Fail(err); // the cast left the image zeroed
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

void vtkPrecisionVolumeMapper::ApplyStatistics(const pdvr::RenderStatistics& stats)
{
  this->LastRenderSeconds = stats.Seconds;
  this->LastSamples = stats.Samples;
  this->LastAborted = stats.Aborted;
  this->LastSamplesSkipped = stats.SamplesSkipped;
  this->LastFallbacks = stats.Fallbacks;
  this->LastLanes = stats.Lanes ? stats.Lanes : "scalar";
  this->LastBatchesRedone = stats.BatchesRedone;
  this->LastPowLanes = stats.PowLanes;
  this->LastPowLanesDeclined = stats.PowLanesDeclined;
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
  this->Internal->Display.ReleaseGraphicsResources(win);
}

const char* vtkPrecisionVolumeMapper::GetLastKernel(int stage) const
{
  return stage >= 0 && stage < 5 ? this->LastKernels[stage].c_str() : "";
}

void vtkPrecisionVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Backend: " << this->Backend << "\n";
  os << indent << "EmptySpaceSkipping: " << this->EmptySpaceSkipping << "\n";
  os << indent << "Vectorized: " << this->Vectorized << "\n";
  os << indent << "RenderSettings: " << this->RenderSettings->GetSettingsJSON() << "\n";
  os << indent << "EarlyRayTermination: " << this->EarlyRayTermination << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "ImageSampleDistance: " << this->ImageSampleDistance << "\n";
  os << indent << "AutoAdjustSampleDistances: " << this->AutoAdjustSampleDistances << "\n";
  os << indent << "MaximumImageSampleDistance: " << this->MaximumImageSampleDistance << "\n";
  os << indent << "InteractiveUpdateRate: " << this->InteractiveUpdateRate << "\n";
  os << indent << "InteractiveFrameRate: " << this->InteractiveFrameRate << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
