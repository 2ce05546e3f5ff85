#include "vtkPrecisionVolumeMapper.h"

#include "NumberText.h"
#include "FixedPointQuantizer.h"
#include "vtkFixedPointQuantizer.h"
#include "RayCastRenderer.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRayCastImageDisplayHelper.h"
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
#include <thread>
#include <vector>

vtkStandardNewMacro(vtkPrecisionVolumeMapper);

struct vtkPrecisionVolumeMapper::Internals
{
  // Voxel values in data units after quantization, x fastest.
  std::vector<double> Values;
  int Dimensions[3] = { 0, 0, 0 };
  int DataBits = 0;
  vtkMTimeType PreparedInput = 0;
  vtkMTimeType PreparedScalars = 0;
  int PreparedQuantization = -1;
  std::string PreparedArray;
  bool Prepared = false;

  vtkNew<vtkImageData> Output;
  // What the displayed image was computed from, to redraw without re-casting.
  std::vector<vtkMTimeType> ImageKey;
  std::vector<unsigned char> Display;
  vtkSmartPointer<vtkRayCastImageDisplayHelper> Helper;
  bool WarnedColourSpace = false;
  // The last render's preparation, reused while data and formats stay.
  pdvr::PreparedSceneCache PreparedScene;
  unsigned long long ValuesVersion = 0; // bumped whenever Values is rebuilt
};

namespace
{
// Opacity: only linear segments (midpoint 0.5, sharpness 0) are ray cast
// exactly; anything else is reported rather than silently approximated.
std::string ToPiecewise(vtkPiecewiseFunction* f, const char* what, pdvr::PiecewiseLinear& out)
{
  out.X.clear();
  out.Y.clear();
  if (!f || f->GetSize() == 0)
  {
    return std::string("the volume property has no ") + what + " transfer function nodes";
  }
  double node[4];
  for (int i = 0; i < f->GetSize(); ++i)
  {
    f->GetNodeValue(i, node);
    if (node[2] != 0.5 || node[3] != 0.0)
    {
      pdvr::TextStream msg;
      msg << what << " transfer function node " << i << " has midpoint " << node[2]
          << " and sharpness " << node[3]
          << ": only linear segments (midpoint 0.5, sharpness 0) are supported";
      return msg.str();
    }
    out.X.push_back(node[0]);
    out.Y.push_back(node[1]);
  }
  return pdvr::Validate(out, what);
}

bool IsLinearRGB(vtkColorTransferFunction* ctf)
{
  if (ctf->GetColorSpace() != VTK_CTF_RGB)
  {
    return false;
  }
  double node[6];
  for (int i = 0; i < ctf->GetSize(); ++i)
  {
    ctf->GetNodeValue(i, node);
    if (node[4] != 0.5 || node[5] != 0.0)
    {
      return false;
    }
  }
  return true;
}

// A linear-RGB colour function's nodes as three piecewise-linear functions.
void LinearRGBNodes(vtkColorTransferFunction* ctf, pdvr::TransferFunctions& tf)
{
  double node[6];
  for (int i = 0; i < ctf->GetSize(); ++i)
  {
    ctf->GetNodeValue(i, node);
    for (int c = 0; c < 3; ++c)
    {
      tf.Colour[c].X.push_back(node[0]);
      tf.Colour[c].Y.push_back(node[1 + c]);
    }
  }
}

// Any other colour function sampled in binary64 at 257 points of its range.
void ResampledRGBNodes(vtkColorTransferFunction* ctf, pdvr::TransferFunctions& tf)
{
  double range[2];
  ctf->GetRange(range);
  const int samples = range[1] > range[0] ? 257 : 1;
  for (int i = 0; i < samples; ++i)
  {
    const double x = samples == 1 ? range[0] : range[0] + (range[1] - range[0]) * i / 256.0;
    double rgb[3];
    ctf->GetColor(x, rgb);
    for (int c = 0; c < 3; ++c)
    {
      tf.Colour[c].X.push_back(x);
      tf.Colour[c].Y.push_back(std::min(1.0, std::max(0.0, rgb[c])));
    }
  }
}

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

vtkPrecisionVolumeMapper::~vtkPrecisionVolumeMapper() = default;

bool vtkPrecisionVolumeMapper::Fail(const std::string& message)
{
  this->LastError = message;
  this->Internal->ImageKey.clear();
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

// What the phases of RenderInternal build for the render job.
struct vtkPrecisionVolumeMapper::RenderInputs
{
  pdvr::IntegrationSettings Settings;
  pdvr::TransferFunctions Functions;
  pdvr::GridGeometry Grid;
  pdvr::CameraModel Camera;
};

int vtkPrecisionVolumeMapper::ThreadsForThisRank(int requested)
{
  if (requested > 0)
  {
    return requested;
  }
  const unsigned hardware = std::thread::hardware_concurrency();
  const int cores = hardware > 0 ? static_cast<int>(hardware) : 1;
  return std::max(1, cores / RanksOnThisNode());
}

bool vtkPrecisionVolumeMapper::RenderInternal(
  vtkVolume* vol, vtkCamera* camera, int width, int height, vtkRenderer* ren)
{
  this->LastError.clear();
  this->LastAborted = false;
  vtkDoubleArray* rgba = this->ResetOutputImage(width, height);
  if (!this->CheckRequest(vol, camera, width, height) || !this->PrepareVolume())
  {
    return false;
  }
  RenderInputs inputs;
  return this->ConvertStageFormats(inputs) &&
    this->ConvertTransferFunctions(vol->GetProperty(), inputs) &&
    this->ComputeGeometry(vol, camera, inputs) &&
    this->RunRenderJob(inputs, width, height, ren, rgba);
}

vtkDoubleArray* vtkPrecisionVolumeMapper::ResetOutputImage(int width, int height)
{
  vtkImageData* out = this->Internal->Output;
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

// Numeric formats per stage: the base format (named, or precision and
// exponent range), then each stage's precision override and named format.
bool vtkPrecisionVolumeMapper::ConvertStageFormats(RenderInputs& inputs)
{
  pdvr::NumberFormat base;
  base.Precision = this->Precision;
  base.EMin = this->ExponentMin;
  base.EMax = this->ExponentMax;
  base.Subnormals = this->Subnormals;
  if (!this->Format.empty() && this->Format != "custom" &&
    !pdvr::FormatByName(this->Format, &base))
  {
    return this->Fail("unknown format '" + this->Format + "' (known: " + pdvr::FormatNames() +
      ", custom)");
  }
  pdvr::IntegrationSettings& settings = inputs.Settings;
  settings.Formats = pdvr::StageFormats::Uniform(base);
  settings.Arithmetic = static_cast<pdvr::Backend>(this->Backend);
  settings.EmptySpaceSkipping = this->EmptySpaceSkipping;
  settings.Vectorized = this->Vectorized;
  const int overrides[5] = { this->PositionPrecision, this->InterpolationPrecision,
    this->ClassificationPrecision, this->CorrectionPrecision, this->CompositingPrecision };
  for (int k = 0; k < 5; ++k)
  {
    if (overrides[k] < 0)
    {
      return this->Fail(std::string(pdvr::StageName(static_cast<pdvr::Stage>(k))) +
        " precision override " + std::to_string(overrides[k]) + " is negative (0 means none)");
    }
    if (overrides[k] > 0)
    {
      settings.Formats.Formats[k].Precision = overrides[k];
    }
  }
  const std::string* stageFormats[5] = { &this->PositionFormat, &this->InterpolationFormat,
    &this->ClassificationFormat, &this->CorrectionFormat, &this->CompositingFormat };
  for (int k = 0; k < 5; ++k)
  {
    const std::string& name = *stageFormats[k];
    if (!name.empty() && !pdvr::FormatByName(name, &settings.Formats.Formats[k]))
    {
      return this->Fail(std::string("unknown ") + pdvr::StageName(static_cast<pdvr::Stage>(k)) +
        " format '" + name + "' (known: " + pdvr::FormatNames() + ")");
    }
  }
  settings.EarlyTermination = this->EarlyRayTermination;
  const std::string bad = pdvr::Validate(settings.Formats);
  return bad.empty() || this->Fail(bad);
}

// Transfer functions from the property (component 0): opacity, then grey or
// RGB colour (linear RGB as is, any other colour space resampled).
bool vtkPrecisionVolumeMapper::ConvertTransferFunctions(
  vtkVolumeProperty* property, RenderInputs& inputs)
{
  pdvr::TransferFunctions& tf = inputs.Functions;
  std::string err = ToPiecewise(property->GetScalarOpacity(0), "opacity", tf.Opacity);
  if (!err.empty())
  {
    return this->Fail(err);
  }
  if (property->GetColorChannels(0) == 1)
  {
    tf.Colour.resize(1);
    err = ToPiecewise(property->GetGrayTransferFunction(0), "grey", tf.Colour[0]);
    return err.empty() || this->Fail(err);
  }
  vtkColorTransferFunction* ctf = property->GetRGBTransferFunction(0);
  tf.Colour.resize(3);
  if (!ctf || ctf->GetSize() == 0)
  {
    return this->Fail("the volume property has no colour transfer function nodes");
  }
  if (IsLinearRGB(ctf))
  {
    LinearRGBNodes(ctf, tf);
  }
  else
  {
    // Lab/diverging/HSV or curved segments are not linear in RGB: resample
    // in binary64 into 256 linear RGB segments (documented approximation).
    if (!this->Internal->WarnedColourSpace)
    {
      vtkWarningMacro("colour transfer function is not linear RGB; it is resampled into "
                      "256 linear RGB segments before rounding");
      this->Internal->WarnedColourSpace = true;
    }
    ResampledRGBNodes(ctf, tf);
  }
  for (int c = 0; c < 3 && err.empty(); ++c)
  {
    err = pdvr::Validate(tf.Colour[c], "colour");
  }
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
  grid.StepWorld = voxel / this->SamplesPerVoxel;
  pdvr::IntegrationSettings& settings = inputs.Settings;
  if (this->VoxelOpacityUnitDistance)
  {
    settings.CorrectionNumerator = 1.0;
    settings.CorrectionDenominator = this->SamplesPerVoxel;
  }
  else
  {
    settings.CorrectionNumerator = grid.StepWorld;
    settings.CorrectionDenominator = vol->GetProperty()->GetScalarOpacityUnitDistance(0);
  }

  pdvr::CameraModel& cam = inputs.Camera;
  camera->GetPosition(cam.Position);
  camera->GetFocalPoint(cam.FocalPoint);
  camera->GetViewUp(cam.ViewUp);
  cam.ViewAngleDegrees = camera->GetViewAngle();
  cam.Parallel = camera->GetParallelProjection() != 0;
  cam.ParallelScale = camera->GetParallelScale();
  if (camera->GetUseHorizontalViewAngle())
  {
    return this->Fail("cameras with a horizontal view angle are not supported");
  }
  return true;
}

// The render job on this rank's threads, and its statistics.
bool vtkPrecisionVolumeMapper::RunRenderJob(
  RenderInputs& inputs, int width, int height, vtkRenderer* ren, vtkDoubleArray* rgba)
{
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
  if (stats.NonFinitePixels > 0 && !stats.Aborted && err.empty())
  {
    vtkWarningMacro(<< stats.NonFinitePixels << " of " << width * height
                    << " pixels are NaN or infinite: the format overflowed (data or transfer-function "
                       "nodes beyond its range; see GetLastKernel and the stage formats)");
  }
  this->LastBackend = pdvr::BackendName(stats.Chosen);
  for (int k = 0; k < 5; ++k)
  {
    this->LastKernels[k] = pdvr::KernelName(stats.Kernels[k]);
  }
  if (!err.empty())
  {
    return this->Fail(err); // RenderImage left the image zeroed
  }
  if (stats.Aborted)
  {
    rgba->Fill(0.0); // partially cast rows are not an image
    this->LastError = "render aborted";
    in.ImageKey.clear();
    return false;
  }
  rgba->Modified();
  in.Output->Modified();
  return true;
}

vtkImageData* vtkPrecisionVolumeMapper::GetOutputImage()
{
  return this->Internal->Output;
}

void vtkPrecisionVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  Internals& in = *this->Internal;
  int* size = ren->GetSize();
  const int vpW = size[0], vpH = size[1];
  if (vpW < 1 || vpH < 1)
  {
    return;
  }
  const int w = std::max(1, (vpW + this->ImageSampleDistance - 1) / this->ImageSampleDistance);
  const int h = std::max(1, (vpH + this->ImageSampleDistance - 1) / this->ImageSampleDistance);
  vtkCamera* camera = ren->GetActiveCamera();
  vtkDataSet* input = this->GetInput();

  // Re-cast only when something that affects the bits changed.
  std::vector<vtkMTimeType> key = { this->GetMTime(), vol->GetMTime(),
    vol->GetProperty() ? vol->GetProperty()->GetMTime() : 0, camera->GetMTime(),
    input ? input->GetMTime() : 0, static_cast<vtkMTimeType>(w),
    static_cast<vtkMTimeType>(h) };
  if (key != in.ImageKey)
  {
    if (!this->RenderInternal(vol, camera, w, h, ren))
    {
      return; // error already reported; nothing stale is drawn
    }
    in.ImageKey = key;
    this->UpdateDisplayImage(w, h);
  }
  if (in.ImageKey.empty())
  {
    return;
  }
  this->DrawImage(ren, vol, w, h);
}

// 8-bit copy for display only; the double image keeps full precision.
void vtkPrecisionVolumeMapper::UpdateDisplayImage(int width, int height)
{
  Internals& in = *this->Internal;
  vtkDoubleArray* rgba = vtkDoubleArray::SafeDownCast(in.Output->GetPointData()->GetScalars());
  in.Display.resize(static_cast<size_t>(width) * height * 4);
  const double* src = rgba->GetPointer(0);
  for (size_t i = 0; i < in.Display.size(); ++i)
  {
    const double v = std::min(1.0, std::max(0.0, src[i]));
    in.Display[i] = static_cast<unsigned char>(std::lround(v * 255.0));
  }
}

void vtkPrecisionVolumeMapper::DrawImage(vtkRenderer* ren, vtkVolume* vol, int width, int height)
{
  Internals& in = *this->Internal;
  if (!in.Helper)
  {
    in.Helper = vtkSmartPointer<vtkOpenGLRayCastImageDisplayHelper>::New();
    in.Helper->PreMultipliedColorsOn();
    in.Helper->SetPixelScale(1.0);
  }
  int memory[2] = { width, height };
  int viewport[2] = { width, height };
  int inUse[2] = { width, height };
  int origin[2] = { 0, 0 };
  in.Helper->RenderTexture(vol, ren, memory, viewport, inUse, origin, -1.0f, in.Display.data());
}

void vtkPrecisionVolumeMapper::ReleaseGraphicsResources(vtkWindow* win)
{
  if (this->Internal->Helper)
  {
    this->Internal->Helper->ReleaseGraphicsResources(win);
  }
  this->Superclass::ReleaseGraphicsResources(win);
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
  os << indent << "LastError: " << this->LastError << "\n";
}
