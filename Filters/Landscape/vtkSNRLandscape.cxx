#include "vtkSNRLandscape.h"

#include "ContentHash.h"
#include "Landscape.h"
#include "LandscapeFeatures.h"
#include "NumericsRevision.h"
#include "NumberText.h"
#include "RenderCache.h"
#include "vtkFixedPointQuantizer.h"
#include "vtkPrecisionTransferFunction.h"
#include "vtkSNRLandscapeOutputs.h"
#include "vtkSNRLandscapePlan.h"
#include "vtkPrecisionCameraSettings.h"
#include "vtkPrecisionRenderSettings.h"
#include "vtkPrecisionSceneSettings.h"
#include "vtkPrecisionVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkDiscretizableColorTransferFunction.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkPolyData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMatrix3x3.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkWholeVolumeRequest.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

vtkStandardNewMacro(vtkSNRLandscape);

struct vtkSNRLandscape::Internals
{
  std::vector<std::array<double, 2>> OpacityNodes;
  std::vector<std::array<double, 4>> ColorNodes;
  // The hash of the last input's voxel values, and what it was taken of.
  std::string ScalarsHash;
  const vtkDataArray* HashedScalars = nullptr;
  vtkMTimeType HashedScalarsTime = 0;
};

namespace
{
std::string Exact(double v)
{
  return pdvr::FormatDouble(v, 17);
}
}

vtkSNRLandscape::vtkSNRLandscape()
  : CameraSettings(vtkSmartPointer<vtkPrecisionCameraSettings>::New())
  , SceneSettings(vtkSmartPointer<vtkPrecisionSceneSettings>::New())
  , RenderSettings(vtkSmartPointer<vtkPrecisionRenderSettings>::New())
  , Internal(new Internals)
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(5);
}

vtkSNRLandscape::~vtkSNRLandscape() = default;

vtkPrecisionRenderSettings* vtkSNRLandscape::GetRenderSettings()
{
  return this->RenderSettings;
}

void vtkSNRLandscape::SetRenderSettings(vtkPrecisionRenderSettings* settings)
{
  if (settings && settings != this->RenderSettings)
  {
    this->RenderSettings = settings;
    this->Modified();
  }
}

vtkPrecisionCameraSettings* vtkSNRLandscape::GetCameraSettings()
{
  return this->CameraSettings;
}

void vtkSNRLandscape::SetCameraSettings(vtkPrecisionCameraSettings* settings)
{
  if (settings && settings != this->CameraSettings)
  {
    this->CameraSettings = settings;
    this->Modified();
  }
}

vtkPrecisionSceneSettings* vtkSNRLandscape::GetSceneSettings()
{
  return this->SceneSettings;
}

void vtkSNRLandscape::SetSceneSettings(vtkPrecisionSceneSettings* settings)
{
  if (settings && settings != this->SceneSettings)
  {
    this->SceneSettings = settings;
    this->Modified();
  }
}

vtkMTimeType vtkSNRLandscape::GetMTime()
{
  return std::max({ this->Superclass::GetMTime(), this->RenderSettings->GetMTime(), this->CameraSettings->GetMTime(),
    this->SceneSettings->GetMTime() });
}

bool vtkSNRLandscape::UsesGrayscale() const
{
  return this->Grayscale && !*this->RenderSettings->GetRendererProfile();
}

namespace
{
// The landscape sweeps one p for every stage: settings that would set a
// stage apart are refused rather than overridden unseen.
std::string CheckSweptSettings(const pdvr::RenderSettings& s)
{
  if (!s.Format.empty())
  {
    return "the landscape sweeps p: Format must be custom (it is " + s.Format + ")";
  }
  for (int k = 0; k < pdvr::NumberOfStages; ++k)
  {
    if (s.StagePrecision(k) != 0 || !s.StageFormat(k).empty())
    {
      return std::string("the landscape sweeps one p for every stage: the ") +
        pdvr::StageName(static_cast<pdvr::Stage>(k)) + " stage's precision and format must be unset";
    }
  }
  return std::string();
}
} // namespace

void vtkSNRLandscape::AddOpacityNode(double x, double a)
{
  this->Internal->OpacityNodes.push_back({ x, a });
  this->Modified();
}

void vtkSNRLandscape::RemoveAllOpacityNodes()
{
  this->Internal->OpacityNodes.clear();
  this->Modified();
}

void vtkSNRLandscape::AddColorNode(double x, double r, double g, double b)
{
  this->Internal->ColorNodes.push_back({ x, r, g, b });
  this->Modified();
}

void vtkSNRLandscape::RemoveAllColorNodes()
{
  this->Internal->ColorNodes.clear();
  this->Modified();
}

bool vtkSNRLandscape::Fail(const std::string& message)
{
  this->LastError = message;
  if (this->CancelFlag && *this->CancelFlag)
  {
    // A cancelled run is not an error: nothing is reported, and the
    // request succeeds (the caller asked for the stop and checks its flag).
    return true;
  }
  vtkErrorMacro(<< message);
  return false;
}

int vtkSNRLandscape::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkSNRLandscape::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkImageData" : port == 4 ? "vtkPolyData" : "vtkTable");
  return 1;
}

vtkImageData* vtkSNRLandscape::GetLandscape()
{
  return vtkImageData::SafeDownCast(this->GetOutputDataObject(0));
}

vtkTable* vtkSNRLandscape::GetTable()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

vtkTable* vtkSNRLandscape::GetFeatures()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(2));
}

vtkTable* vtkSNRLandscape::GetCurves()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(3));
}

vtkPolyData* vtkSNRLandscape::GetContours()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(4));
}

vtkTypeBool vtkSNRLandscape::ProcessRequest(
  vtkInformation* request, vtkInformationVector** in, vtkInformationVector* out)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_INFORMATION()))
  {
    return this->RequestInformation(request, in, out);
  }
  if (request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_UPDATE_EXTENT()))
  {
    return this->RequestUpdateExtent(request, in, out);
  }
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    return this->RequestData(request, in, out);
  }
  return this->Superclass::ProcessRequest(request, in, out);
}


using vtkSNRLandscapePlan::BuildSpec;
using vtkSNRLandscapePlan::DataBitsOf;
using vtkSNRLandscapePlan::Geometry;

int vtkSNRLandscape::RequestInformation(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out)
{
  pdvr::LandscapeSpec spec;
  pdvr::LandscapePlan plan;
  const int bits = DataBitsOf(in[0]->GetInformationObject(0));
  if (!BuildSpec(this, this->SweepKind, bits, spec, plan).empty())
  {
    // A one-point placeholder; RequestData reports the error.
    spec.P = { 2 };
    spec.Q = { 2 };
    spec.S = { 1 };
    pdvr::PlanLandscape(spec, &plan);
  }
  int extent[6];
  double origin[3], spacing[3];
  Geometry(spec, plan, extent, origin, spacing);
  vtkInformation* info = out->GetInformationObject(0);
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  info->Set(vtkDataObject::ORIGIN(), origin, 3);
  info->Set(vtkDataObject::SPACING(), spacing, 3);
  info->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 0);
  return 1;
}

int vtkSNRLandscape::RequestUpdateExtent(vtkInformation*, vtkInformationVector** in, vtkInformationVector*)
{
  // Every rank renders whole images, so every rank needs the whole volume.
  vtkRequestWholeVolume(in[0]->GetInformationObject(0));
  return 1;
}

// Everything one run renders with, built by RequestData's phases in turn.
struct vtkSNRLandscape::Scene
{
  pdvr::LandscapeSpec Spec;
  pdvr::LandscapePlan Plan;
  vtkDataArray* Scalars = nullptr;
  double Range[2] = { 0, 1 };
  vtkNew<vtkImageData> Volume; // a shallow copy: the pipeline's data is never modified
  vtkNew<vtkPiecewiseFunction> Opacity;
  vtkNew<vtkPiecewiseFunction> Gray;
  vtkNew<vtkDiscretizableColorTransferFunction> Color; // ParaView's colour maps step
  vtkNew<vtkVolumeProperty> Property;
  std::string TransferFunctionKey;
  vtkNew<vtkCamera> Camera;
  vtkNew<vtkPrecisionVolumeMapper> Mapper;
  vtkNew<vtkVolume> Actor;
  int Width = 0, Height = 0;
  std::chrono::steady_clock::time_point Start;
};

int vtkSNRLandscape::RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out)
{
  Scene scene;
  scene.Start = std::chrono::steady_clock::now();
  this->LastError.clear();
  // ParaView's abort button sets AbortExecute and nothing clears it: an
  // abort stops the run it was pressed in, not the next Apply.
  this->SetAbortExecute(0);
  this->LastWarnings.clear();
  this->FeaturesJSON.clear();
  this->LastImagesRendered = 0;
  this->LastCacheHits = 0;
  vtkImageData::GetData(out, 0)->Initialize();
  vtkTable::GetData(out, 1)->Initialize();
  vtkTable::GetData(out, 2)->Initialize();
  vtkTable::GetData(out, 3)->Initialize();
  vtkPolyData::GetData(out, 4)->Initialize();

  // Input and plan.
  vtkImageData* volumeIn = vtkImageData::GetData(in[0]);
  if (!volumeIn || volumeIn->GetNumberOfPoints() == 0 || !volumeIn->GetPointData()->GetScalars())
  {
    return this->Fail("the input must be a non-empty vtkImageData with point scalars") ? 1 : 0;
  }
  scene.Scalars = volumeIn->GetPointData()->GetScalars();
  const int dataBits = vtkFixedPointQuantizer::ResolutionBits(scene.Scalars->GetDataType());
  std::string err = BuildSpec(this, this->SweepKind, dataBits, scene.Spec, scene.Plan);
  const std::string profile = this->RenderSettings->GetRendererProfile();
  if (err.empty())
  {
    err = CheckSweptSettings(this->RenderSettings->GetValue());
  }
  if (err.empty() && !profile.empty() && scene.Spec.Kind != pdvr::SweepKind::PS)
  {
    err = "renderer profile '" + profile + "' fixes how the volume is stored: only p-s sweeps take a profile";
  }
  if (err.empty() &&
    (this->ImageSize[0] < 1 || this->ImageSize[1] < 1 || this->ImageSize[0] > 16384 || this->ImageSize[1] > 16384))
  {
    pdvr::TextStream msg;
    msg << "image size " << this->ImageSize[0] << "x" << this->ImageSize[1] << " must be 1..16384 pixels a side";
    err = msg.str();
  }
  if (!err.empty())
  {
    return this->Fail(err) ? 1 : 0;
  }
  scene.Width = this->ImageSize[0];
  scene.Height = this->ImageSize[1];
  scene.Volume->ShallowCopy(volumeIn);
  scene.Scalars->GetRange(scene.Range, 0);

  // Scene, key, renders on this rank's share, outputs on rank 0.
  err = this->PrepareTransferFunction(scene);
  if (err.empty() && !this->CameraSettings->PlaceCamera(scene.Volume, scene.Camera))
  {
    err = std::string("camera: ") + this->CameraSettings->GetLastError();
  }
  if (err.empty())
  {
    err = this->ConfigureMapper(scene);
  }
  if (!err.empty())
  {
    return this->Fail(err) ? 1 : 0;
  }
  this->LastSceneKey = this->ComposeSceneKey(scene);
  std::vector<double> gathered;
  bool holdsResult = false;
  err = this->RenderShare(scene, gathered, holdsResult);
  this->LastSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - scene.Start).count();
  return this->FinishRun(scene, err, gathered, holdsResult, out);
}

int vtkSNRLandscape::FinishRun(Scene& scene, const std::string& renderError, const std::vector<double>& gathered,
  bool holdsResult, vtkInformationVector* out)
{
  const bool aborted = renderError == "aborted";
  if (aborted && (this->CancelFlag && *this->CancelFlag))
  {
    this->LastError = "landscape cancelled";
    return 1; // a model fit's cancel: its caller discards the outputs
  }
  if (aborted && !holdsResult)
  {
    this->LastError = "landscape aborted";
    return 1;
  }
  if (!renderError.empty() && !aborted)
  {
    return this->Fail("landscape: " + renderError) ? 1 : 0;
  }
  if (!holdsResult)
  {
    return 1; // rank 0 holds the gathered landscape
  }
  const std::string err = this->WriteOutputs(scene, gathered, out, aborted);
  if (!err.empty())
  {
    return this->Fail(err) ? 1 : 0;
  }
  if (aborted)
  {
    // What was rendered is kept: in the outputs (the rest NaN, noted) and,
    // with a cache, on disk, so that Apply goes on from there.
    pdvr::TextStream msg;
    msg << "landscape aborted after " << this->LastImagesRendered << " renders and " << this->LastCacheHits
        << " cache hits; the points not reached are NaN (note \"not rendered\")"
        << (this->LastCacheDirectory.empty() ? "; no cache: a new run renders them all again"
                                             : "; Apply again to go on: the cache keeps the renders done");
    this->LastError = msg.str();
    this->LastWarnings += this->LastError + "\n";
    vtkWarningMacro(<< this->LastError);
  }
  this->UpdateProgress(1.0);
  return 1;
}

std::string vtkSNRLandscape::PrepareTransferFunction(Scene& scene)
{
  // One parser and validator for every transfer function (JSON or nodes).
  vtkNew<vtkPrecisionTransferFunction> tf;
  if (!this->TransferFunctionJSON.empty())
  {
    if (!tf->SetFromJSON(this->TransferFunctionJSON.c_str()))
    {
      return std::string("transfer function JSON: ") + tf->GetLastError();
    }
  }
  else
  {
    if (this->Internal->OpacityNodes.empty() || this->Internal->ColorNodes.empty())
    {
      return "no transfer function: set TransferFunctionJSON or add opacity and color nodes";
    }
    for (const auto& n : this->Internal->OpacityNodes)
    {
      tf->AddOpacityNode(n[0], n[1]);
    }
    for (const auto& n : this->Internal->ColorNodes)
    {
      tf->AddColorNode(n[0], n[1], n[2], n[3]);
    }
  }
  const bool normalized = this->NormalizedTransferFunction;
  if (!tf->Build(scene.Range[0], scene.Range[1], normalized, this->UsesGrayscale(), scene.Opacity, scene.Gray,
        scene.Color))
  {
    return std::string("transfer function: ") + tf->GetLastError();
  }
  scene.TransferFunctionKey = "|grey=" + std::string(this->UsesGrayscale() ? "1" : "0") +
    tf->NodesKeyText(scene.Range[0], scene.Range[1], normalized, this->UsesGrayscale());
  scene.Property->SetScalarOpacity(scene.Opacity);
  if (this->UsesGrayscale())
  {
    scene.Property->SetColor(scene.Gray);
  }
  else
  {
    scene.Property->SetColor(scene.Color);
  }
  scene.Property->SetInterpolationTypeToLinear();
  return std::string();
}

std::string vtkSNRLandscape::ConfigureMapper(Scene& scene)
{
  vtkPrecisionVolumeMapper* mapper = scene.Mapper;
  mapper->SetInputData(scene.Volume);
  mapper->GetRenderSettings()->DeepCopy(this->RenderSettings);
  mapper->SetBackend(this->Backend);
  mapper->SetNumberOfThreads(this->NumberOfThreads);
  mapper->SetAbortCallback([this]() { return this->Stopping(); });
  scene.Actor->SetMapper(mapper);
  scene.Actor->SetProperty(scene.Property);
  // The scene as the view draws it (after the camera: the lights follow it).
  if (!this->SceneSettings->Apply(mapper, scene.Property, scene.Camera))
  {
    return std::string("scene: ") + this->SceneSettings->GetLastError();
  }
  return std::string();
}

std::string vtkSNRLandscape::ComposeSceneKey(Scene& scene)
{
  // Everything but p, q, s that decides the bits. Threads, back-end and
  // skipping are left out: they never change a bit. The voxels are hashed
  // once per change of the scalars (a model fit updates this filter once
  // per image); the geometry every time.
  Internals& state = *this->Internal;
  vtkDataArray* scalars = scene.Scalars;
  if (state.HashedScalars != scalars || state.HashedScalarsTime != scalars->GetMTime())
  {
    pdvr::ContentHash values;
    values.Add(static_cast<long long>(scalars->GetDataType()));
    values.Add(static_cast<long long>(scalars->GetNumberOfComponents()));
    values.Add(scalars->GetVoidPointer(0), static_cast<size_t>(scalars->GetNumberOfValues()) * scalars->GetDataTypeSize());
    state.ScalarsHash = values.Hex();
    state.HashedScalars = scalars;
    state.HashedScalarsTime = scalars->GetMTime();
  }
  pdvr::ContentHash dataHash;
  int dims[3];
  double spacing[3], origin[3];
  scene.Volume->GetDimensions(dims);
  scene.Volume->GetSpacing(spacing);
  scene.Volume->GetOrigin(origin);
  dataHash.Add(dims, sizeof dims);
  dataHash.Add(spacing, sizeof spacing);
  dataHash.Add(origin, sizeof origin);
  dataHash.Add(scene.Volume->GetDirectionMatrix()->GetData(), 9 * sizeof(double));
  dataHash.Add(state.ScalarsHash);

  vtkCamera* camera = scene.Camera;
  const double* pos = camera->GetPosition();
  const double* fp = camera->GetFocalPoint();
  const double* up = camera->GetViewUp();
  pdvr::TextStream key;
  key << pdvr::NumericsRevision << "|data=" << dataHash.Hex() << scene.TransferFunctionKey;
  key << "|camera=" << Exact(pos[0]) << "," << Exact(pos[1]) << "," << Exact(pos[2]) << ";" << Exact(fp[0]) << ","
      << Exact(fp[1]) << "," << Exact(fp[2]) << ";" << Exact(up[0]) << "," << Exact(up[1]) << "," << Exact(up[2])
      << ";" << Exact(camera->GetViewAngle()) << ";" << camera->GetParallelProjection() << ";"
      << Exact(camera->GetParallelScale());
  // The settings of every render, the swept three marked 0 (the point's
  // key adds them).
  pdvr::RenderSettings swept = this->RenderSettings->GetValue();
  swept.Precision = 0;
  swept.Quantization = 0;
  swept.SamplesPerVoxel = 0.0;
  key << "|size=" << scene.Width << "x" << scene.Height << "|" << pdvr::KeyText(swept) << "|rgb-over-black";
  // The scene beyond the transfer function, the lights as placed for this
  // camera; nothing for the plain scene (whose renders were cached before).
  key << this->SceneSettings->GetKeyText(scene.Camera);
  return key.str();
}

std::string vtkSNRLandscape::RenderShare(Scene& scene, std::vector<double>& gathered, bool& holdsResult)
{
  pdvr::RenderCache cache;
  this->LastCacheDirectory = this->EffectiveCacheDirectory();
  std::string err = cache.Open(this->LastCacheDirectory);
  if (!err.empty())
  {
    return err;
  }
  const int width = scene.Width, height = scene.Height;
  pdvr::LandscapeRunner runner;
  runner.ImageValues = static_cast<size_t>(width) * height * 3;
  runner.Cache = cache.Enabled() ? &cache : nullptr;
  runner.SceneKey = this->LastSceneKey;
  runner.Render = [&](const pdvr::RenderParameters& r, std::vector<double>& rgb, pdvr::RenderOutcome& outcome) {
    vtkPrecisionVolumeMapper* mapper = scene.Mapper;
    pdvr::RenderSettings point = this->RenderSettings->GetValue();
    point.Precision = r.P;
    point.Quantization = r.Q;
    point.SamplesPerVoxel = r.S;
    if (!point.RendererProfile.empty())
    {
      // The profile's ray loop at p bits, in the swept exponent range.
      pdvr::TextStream overrides;
      overrides << point.RendererProfileSettings << (point.RendererProfileSettings.empty() ? "" : ",")
                << "arithmetic=" << r.P << ":" << point.ExponentMin << ":" << point.ExponentMax
                << (point.Subnormals ? ":sub" : "");
      point.RendererProfileSettings = overrides.str();
    }
    mapper->GetRenderSettings()->SetValue(point);
    if (!mapper->ComputeImage(scene.Actor, scene.Camera, width, height))
    {
      return std::string(mapper->GetLastError());
    }
    const double* src =
      static_cast<vtkDoubleArray*>(mapper->GetOutputImage()->GetPointData()->GetScalars())->GetPointer(0);
    for (size_t i = 0; i < static_cast<size_t>(width) * height; ++i)
    {
      rgb[3 * i] = src[4 * i];
      rgb[3 * i + 1] = src[4 * i + 1];
      rgb[3 * i + 2] = src[4 * i + 2];
    }
    outcome.Seconds = mapper->GetLastRenderSeconds();
    outcome.Backend = mapper->GetLastBackend();
    return std::string();
  };
  runner.Abort = [this]() { return this->Stopping(); };
  runner.Progress = [this](double f) { this->UpdateProgress(f); };
  runner.Warn = [this](const std::string& w) {
    this->LastWarnings += w + "\n";
    vtkWarningMacro(<< w);
  };

  // Whole reference groups per MPI rank; the rows gathered on rank 0.
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const int ranks = (this->DistributeOverRanks && controller) ? controller->GetNumberOfProcesses() : 1;
  const int rank = ranks > 1 ? controller->GetLocalProcessId() : 0;
  const std::vector<std::vector<size_t>> parts = pdvr::PartitionPlan(scene.Plan, ranks);
  std::vector<pdvr::LandscapeRow> rows;
  int rendered = 0;
  err = runner.Run(scene.Plan, parts[static_cast<size_t>(rank)], rows, &rendered);
  const std::vector<double> mine = vtkSNRLandscapeOutputs::PackRows(rows);
  int failed = err.empty() ? 0 : 1;
  this->LastImagesRendered = rendered;
  holdsResult = rank == 0;
  gathered = mine;
  if (ranks > 1)
  {
    int anyFailed = 0, totalRendered = 0;
    controller->AllReduce(&failed, &anyFailed, 1, vtkCommunicator::MAX_OP);
    controller->AllReduce(&rendered, &totalRendered, 1, vtkCommunicator::SUM_OP);
    if (anyFailed && !failed)
    {
      err = "another MPI rank failed (see its error)";
    }
    this->LastImagesRendered = totalRendered;
    vtkIdType length = static_cast<vtkIdType>(mine.size());
    std::vector<vtkIdType> lengths(static_cast<size_t>(ranks)), offsets(static_cast<size_t>(ranks));
    controller->Gather(&length, lengths.data(), 1, 0);
    vtkIdType total = 0;
    for (int r = 0; r < ranks; ++r)
    {
      offsets[r] = total;
      total += lengths[r];
    }
    gathered.assign(rank == 0 ? static_cast<size_t>(total) : 0, 0.0);
    controller->GatherV(mine.data(), gathered.data(), length, lengths.data(), offsets.data(), 0);
  }
  return err;
}

std::string vtkSNRLandscape::WriteOutputs(
  Scene& scene, const std::vector<double>& gathered, vtkInformationVector* out, bool partial)
{
  vtkSNRLandscapeOutputs::Columns columns;
  std::string err = vtkSNRLandscapeOutputs::UnpackRows(scene.Plan, gathered, columns, partial);
  if (!err.empty())
  {
    return err;
  }
  vtkImageData* landscape = vtkImageData::GetData(out, 0);
  int extent[6];
  double origin[3], spacing[3];
  Geometry(scene.Spec, scene.Plan, extent, origin, spacing);
  landscape->SetExtent(extent);
  landscape->SetOrigin(origin);
  landscape->SetSpacing(spacing);
  vtkSNRLandscapeOutputs::FillLandscape(columns, landscape);
  vtkSNRLandscapeOutputs::FillTable(scene.Plan, columns, vtkTable::GetData(out, 1));
  vtkSNRLandscapeOutputs::FillCurves(scene.Spec, columns, vtkTable::GetData(out, 3));
  vtkSNRLandscapeOutputs::FillContours(scene.Spec, landscape, vtkPolyData::GetData(out, 4));
  for (int v : columns.FromCache)
  {
    this->LastCacheHits += v;
  }
  if (scene.Spec.Kind != pdvr::SweepKind::PQS)
  {
    // l: the lattice resolution along the view, as the paper's s*l.
    int dims[3];
    scene.Volume->GetDimensions(dims);
    const double l = std::max(dims[0], std::max(dims[1], dims[2]));
    this->FeaturesJSON = vtkSNRLandscapeOutputs::FillFeatures(scene.Spec, columns, l, vtkTable::GetData(out, 2));
  }
  return std::string();
}

std::string vtkSNRLandscape::EffectiveCacheDirectory() const
{
  if (!this->CacheDirectory.empty() || !this->UseDefaultCache)
  {
    return this->CacheDirectory;
  }
  return DefaultCacheDirectory();
}

std::string vtkSNRLandscape::DefaultCacheDirectory()
{
  // The CLI's (precisiondvr.landscape.default_cache_dir): one cache for both.
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  const std::string base = xdg && *xdg ? std::string(xdg) : home && *home ? std::string(home) + "/.cache" : "";
  return base.empty() ? std::string() : base + "/precisiondvr/renders";
}

void vtkSNRLandscape::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SweepKind: " << this->SweepKind << "\n";
  os << indent << "ReferenceKind: " << this->ReferenceKind << "\n";
  os << indent << "PrecisionRange: " << this->PrecisionRange[0] << " " << this->PrecisionRange[1] << "\n";
  os << indent << "QuantizationRange: " << this->QuantizationRange[0] << " " << this->QuantizationRange[1] << "\n";
  os << indent << "SamplesPerVoxelRange: " << this->SamplesPerVoxelRange[0] << " "
     << this->SamplesPerVoxelRange[1] << " step " << this->SamplesPerVoxelStep << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << "x" << this->ImageSize[1] << "\n";
  os << indent << "RenderSettings: " << this->RenderSettings->GetSettingsJSON() << "\n";
  os << indent << "Camera:" << this->CameraSettings->GetKeyText() << "\n";
  os << indent << "Scene: " << this->SceneSettings->GetDescription() << "\n";
  os << indent << "CacheDirectory: " << this->CacheDirectory << "\n";
  os << indent << "UseDefaultCache: " << this->UseDefaultCache << "\n";
}
