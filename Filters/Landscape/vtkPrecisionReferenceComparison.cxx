#include "vtkPrecisionReferenceComparison.h"
#include "vtkPrecisionReferenceComparisonScene.h"

#include "ContentHash.h"
#include "ImageFidelity.h"
#include "Landscape.h"
#include "NumberFormat.h"
#include "NumberText.h"
#include "NumericsRevision.h"
#include "vtkPrecisionCameraSettings.h"
#include "vtkPrecisionErrorModel.h"
#include "vtkPrecisionRenderSettings.h"
#include "vtkPrecisionSceneSettings.h"
#include "vtkPrecisionTransferFunction.h"
#include "vtkPrecisionVolumeMapper.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkDiscretizableColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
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

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <list>
#include <mutex>
#include <vector>

vtkStandardNewMacro(vtkPrecisionReferenceComparison);

namespace
{
// "Where the error comes from, each stage alone in fp64: position +38.25 dB,
// interpolation +0.10 dB, ... (the position stage costs most: ...)": the
// stages by gain; one that buys 3 dB more than the next is named.
std::string DescribeStageGains(const std::vector<vtkPrecisionReferenceComparisonCache::StageGain>& unsorted,
  const std::string& note)
{
  if (unsorted.empty())
  {
    return "Stage attribution: " + note;
  }
  auto gains = unsorted;
  std::stable_sort(gains.begin(), gains.end(),
    [](const vtkPrecisionReferenceComparisonCache::StageGain& a,
      const vtkPrecisionReferenceComparisonCache::StageGain& b) { return a.GainDb > b.GainDb; });
  pdvr::TextStream text;
  text.setf(std::ios::fixed);
  text.precision(2);
  text << "Where the error comes from, each stage alone in fp64: ";
  for (size_t i = 0; i < gains.size(); ++i)
  {
    text << (i ? ", " : "") << gains[i].Stage << " " << (gains[i].GainDb >= 0 ? "+" : "") << gains[i].GainDb
         << " dB";
  }
  if (gains.front().GainDb >= 3.0 && (gains.size() == 1 || gains.front().GainDb >= gains[1].GainDb + 3.0))
  {
    text << " (the " << gains.front().Stage << " stage costs most: ";
    if (gains.front().Stage == "position" && gains.front().Precision < 24)
    {
      text << "keep the positions in fp32, as the fp16-fp32-addressing preset does)";
    }
    else
    {
      text << "give it more bits)";
    }
  }
  return text.str();
}
} // namespace

namespace
{
const double NaN = std::numeric_limits<double>::quiet_NaN();
} // namespace

vtkPrecisionReferenceComparison::vtkPrecisionReferenceComparison()
  : RenderSettings(vtkSmartPointer<vtkPrecisionRenderSettings>::New())
  , CameraSettings(vtkSmartPointer<vtkPrecisionCameraSettings>::New())
  , SceneSettings(vtkSmartPointer<vtkPrecisionSceneSettings>::New())
  , MeasuredSNR(NaN)
  , PredictedSNR(NaN)
  , Internal(new Internals)
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkPrecisionReferenceComparison::~vtkPrecisionReferenceComparison() = default;

vtkPrecisionRenderSettings* vtkPrecisionReferenceComparison::GetRenderSettings()
{
  return this->RenderSettings;
}

void vtkPrecisionReferenceComparison::SetRenderSettings(vtkPrecisionRenderSettings* settings)
{
  if (settings && settings != this->RenderSettings)
  {
    this->RenderSettings = settings;
    this->Modified();
  }
}

vtkPrecisionCameraSettings* vtkPrecisionReferenceComparison::GetCameraSettings()
{
  return this->CameraSettings;
}

void vtkPrecisionReferenceComparison::SetCameraSettings(vtkPrecisionCameraSettings* settings)
{
  if (settings && settings != this->CameraSettings)
  {
    this->CameraSettings = settings;
    this->Modified();
  }
}

vtkPrecisionSceneSettings* vtkPrecisionReferenceComparison::GetSceneSettings()
{
  return this->SceneSettings;
}

void vtkPrecisionReferenceComparison::SetSceneSettings(vtkPrecisionSceneSettings* settings)
{
  if (settings && settings != this->SceneSettings)
  {
    this->SceneSettings = settings;
    this->Modified();
  }
}

vtkMTimeType vtkPrecisionReferenceComparison::GetMTime()
{
  return std::max({ this->Superclass::GetMTime(), this->RenderSettings->GetMTime(), this->CameraSettings->GetMTime(),
    this->SceneSettings->GetMTime() });
}

void vtkPrecisionReferenceComparison::CopySettings(vtkPrecisionReferenceComparison* from)
{
  if (!from || from == this)
  {
    return;
  }
  // Copies, not the same objects: the other comparison's may change while
  // this one renders on another thread.
  this->RenderSettings->DeepCopy(from->RenderSettings);
  this->CameraSettings->DeepCopy(from->CameraSettings);
  this->SceneSettings->DeepCopy(from->SceneSettings);
  this->ScalarOpacityUnitDistance = from->ScalarOpacityUnitDistance;
  this->ReferencePrecision = from->ReferencePrecision;
  this->ReferenceSamplesPerVoxel = from->ReferenceSamplesPerVoxel;
  this->ImageSize[0] = from->ImageSize[0];
  this->ImageSize[1] = from->ImageSize[1];
  this->TransferFunctionJSON = from->TransferFunctionJSON;
  this->Grayscale = from->Grayscale;
  this->ModelJSON = from->ModelJSON;
  this->Backend = from->Backend;
  this->NumberOfThreads = from->NumberOfThreads;
  this->StageAttribution = from->StageAttribution;
  this->Modified();
}

bool vtkPrecisionReferenceComparison::Fail(const std::string& message)
{
  this->LastError = message;
  vtkErrorMacro(<< message);
  return false;
}

int vtkPrecisionReferenceComparison::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkPrecisionReferenceComparison::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkImageData" : "vtkTable");
  return 1;
}

vtkImageData* vtkPrecisionReferenceComparison::GetDifference()
{
  return vtkImageData::SafeDownCast(this->GetOutputDataObject(0));
}

vtkTable* vtkPrecisionReferenceComparison::GetSummary()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

vtkTypeBool vtkPrecisionReferenceComparison::ProcessRequest(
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

int vtkPrecisionReferenceComparison::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* out)
{
  const int w = std::max(1, this->ImageSize[0]), h = std::max(1, this->ImageSize[1]);
  const int extent[6] = { 0, w - 1, 0, h - 1, 0, 0 };
  const double origin[3] = { 0, 0, 0 }, spacing[3] = { 1, 1, 1 };
  vtkInformation* info = out->GetInformationObject(0);
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  info->Set(vtkDataObject::ORIGIN(), origin, 3);
  info->Set(vtkDataObject::SPACING(), spacing, 3);
  info->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 0);
  return 1;
}

int vtkPrecisionReferenceComparison::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** in, vtkInformationVector*)
{
  // Whole images of the whole volume.
  vtkRequestWholeVolume(in[0]->GetInformationObject(0));
  return 1;
}

int vtkPrecisionReferenceComparison::RequestData(
  vtkInformation*, vtkInformationVector** in, vtkInformationVector* out)
{
  // ParaView's abort button sets AbortExecute and nothing clears it.
  this->SetAbortExecute(0);
  this->LastError.clear();
  this->LastSummary.clear();
  this->MeasuredSNR = NaN;
  this->PredictedSNR = NaN;
  this->LastStageGains.clear();
  vtkImageData::GetData(out, 0)->Initialize();
  vtkTable::GetData(out, 1)->Initialize();

  // Under MPI (pvserver, pvbatch) rank 0 renders and holds the images; the
  // other ranks output nothing, so ParaView shows one image, not one per rank.
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (controller && controller->GetNumberOfProcesses() > 1 && controller->GetLocalProcessId() != 0)
  {
    return 1;
  }
  Scene scene;
  std::string err = this->PrepareScene(vtkImageData::GetData(in[0]), in, scene);
  if (err.empty())
  {
    err = this->RenderBoth(scene);
  }
  if (err == "aborted")
  {
    this->LastError = "comparison aborted: nothing is output (Apply again to render it)";
    vtkWarningMacro(<< this->LastError);
    return 1;
  }
  if (err.empty() && this->StageAttribution)
  {
    err = this->AttributeStages(scene);
  }
  if (err == "aborted")
  {
    this->LastError = "comparison aborted: nothing is output (Apply again to render it)";
    vtkWarningMacro(<< this->LastError);
    return 1;
  }
  if (err.empty())
  {
    err = this->Predict(scene);
  }
  if (!err.empty())
  {
    return this->Fail(err) ? 1 : 0;
  }
  this->WriteOutputs(scene, out);
  this->UpdateProgress(1.0);
  return 1;
}

std::string vtkPrecisionReferenceComparison::PrepareScene(
  vtkImageData* input, vtkInformationVector** in, Scene& scene)
{
  // Input and the array rendered.
  vtkDataArray* scalars = input ? this->GetInputArrayToProcess(0, in) : nullptr;
  if (!scalars && input)
  {
    scalars = input->GetPointData()->GetScalars();
  }
  if (!input || input->GetNumberOfPoints() == 0 || !scalars)
  {
    return "the input must be a non-empty vtkImageData with a point array to render";
  }
  if (scalars->GetNumberOfComponents() != 1 || !input->GetPointData()->HasArray(scalars->GetName()))
  {
    return std::string("array '") + (scalars->GetName() ? scalars->GetName() : "") +
      "' is not a one-component point array of the input";
  }
  if (this->ImageSize[0] < 1 || this->ImageSize[1] < 1 || this->ImageSize[0] > 16384 || this->ImageSize[1] > 16384)
  {
    pdvr::TextStream msg;
    msg << "image size " << this->ImageSize[0] << "x" << this->ImageSize[1] << " must be 1..16384 pixels a side";
    return msg.str();
  }
  const std::string invalid = this->RenderSettings->GetValidationError();
  if (!invalid.empty())
  {
    return "render under test: " + invalid;
  }
  if (!(this->ReferenceSamplesPerVoxel >= 0) || !std::isfinite(this->ReferenceSamplesPerVoxel))
  {
    return "the reference's samples per voxel must be positive, or 0 for the same s";
  }
  scene.Width = this->ImageSize[0];
  scene.Height = this->ImageSize[1];
  scene.Volume->ShallowCopy(input);
  scene.Volume->GetPointData()->SetActiveScalars(scalars->GetName());
  scene.ArrayName = scalars->GetName() ? scalars->GetName() : "";
  scalars->GetRange(scene.Range, 0);
  int dims[3];
  input->GetDimensions(dims);
  scene.RayLength = std::max(dims[0], std::max(dims[1], dims[2]));

  // Transfer function.
  vtkNew<vtkPrecisionTransferFunction> tf;
  if (this->TransferFunctionJSON.empty())
  {
    return "no transfer function: set TransferFunctionJSON (ParaView colour-map JSON)";
  }
  if (!tf->SetFromJSON(this->TransferFunctionJSON.c_str()) ||
    !tf->Build(scene.Range[0], scene.Range[1], false, this->Grayscale, scene.Opacity, scene.Gray, scene.Color))
  {
    return std::string("transfer function: ") + tf->GetLastError();
  }
  scene.Property->SetScalarOpacity(scene.Opacity);
  if (this->Grayscale)
  {
    scene.Property->SetColor(scene.Gray);
  }
  else
  {
    scene.Property->SetColor(scene.Color);
  }
  scene.Property->SetInterpolationTypeToLinear();
  if (!(this->ScalarOpacityUnitDistance > 0))
  {
    return "scalar opacity unit distance must be positive";
  }
  scene.Property->SetScalarOpacityUnitDistance(this->ScalarOpacityUnitDistance);

  if (!this->CameraSettings->PlaceCamera(scene.Volume, scene.Camera))
  {
    return std::string("camera: ") + this->CameraSettings->GetLastError();
  }

  // The mapper with the numerics under test.
  vtkPrecisionVolumeMapper* mapper = scene.Mapper;
  mapper->SetInputData(scene.Volume);
  mapper->SetBackend(this->Backend);
  mapper->SetNumberOfThreads(this->NumberOfThreads);
  mapper->SetAbortCallback([this]() { return this->GetAbortExecute() != 0; });
  scene.Actor->SetMapper(mapper);
  scene.Actor->SetProperty(scene.Property);
  // The render under test samples as the view's still frame does (s, or the
  // stock Volume's distance); "the same s" for the reference is that one.
  mapper->GetRenderSettings()->DeepCopy(this->RenderSettings);
  scene.S = mapper->GetStillSamplesPerVoxel();
  if (!(scene.S > 0.0))
  {
    return "the input's spacing must be non-zero and finite";
  }
  scene.ReferenceS = this->ReferenceSamplesPerVoxel > 0 ? this->ReferenceSamplesPerVoxel : scene.S;
  // The scene as the view draws it (after the camera: the lights follow it).
  if (!this->SceneSettings->Apply(mapper, scene.Property, scene.Camera))
  {
    return std::string("scene: ") + this->SceneSettings->GetLastError();
  }

  this->ComposeKeys(input, scalars, scene);
  return std::string();
}

std::string vtkPrecisionReferenceComparison::Predict(Scene& scene)
{
  vtkNew<vtkPrecisionErrorModel> model;
  if (!this->ModelJSON.empty() && !model->FromJSON(this->ModelJSON.c_str()))
  {
    return std::string("model JSON: ") + model->GetLastError();
  }
  model->SetRayLength(scene.RayLength);
  const double p = scene.LowestPrecision;
  // Like with like: a same-s reference measures the arithmetic (and q),
  // a converged one the sampling error as well.
  const double s = scene.S;
  const int q = this->RenderSettings->GetQuantization();
  const bool converged = this->ReferenceSamplesPerVoxel > 0 && this->ReferenceSamplesPerVoxel != s;
  if (converged)
  {
    this->PredictedSNR = q > 0 ? model->PredictPQS(p, q, s) : model->PredictPS(p, s);
  }
  else
  {
    this->PredictedSNR = model->PredictSameS(p, q, s);
  }
  scene.ModelKind = model->GetKind();
  this->MeasuredSNR = pdvr::ClampedSNR(scene.Fid);
  return std::string();
}

void vtkPrecisionReferenceComparison::WriteOutputs(Scene& scene, vtkInformationVector* out)
{
  const std::vector<double>& referenceRGB = scene.Reference.RGB;
  const vtkIdType n = static_cast<vtkIdType>(scene.Width) * scene.Height;
  vtkImageData* image = vtkImageData::GetData(out, 0);
  image->SetExtent(0, scene.Width - 1, 0, scene.Height - 1, 0, 0);
  image->SetOrigin(0, 0, 0);
  image->SetSpacing(1, 1, 1);
  auto rgbArray = [n](const char* name) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfComponents(3);
    a->SetNumberOfTuples(n);
    return a;
  };
  auto rendered = rgbArray("Rendered");
  auto reference = rgbArray("Reference");
  auto difference = rgbArray("Difference");
  vtkNew<vtkDoubleArray> error, logError;
  error->SetName("Error");
  error->SetNumberOfTuples(n);
  logError->SetName("Log10Error");
  logError->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double e2 = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      const double t = scene.TestRGB[3 * i + c], r = referenceRGB[3 * i + c];
      rendered->SetComponent(i, c, t);
      reference->SetComponent(i, c, r);
      difference->SetComponent(i, c, t - r);
      e2 += (t - r) * (t - r);
    }
    const double e = std::sqrt(e2);
    error->SetValue(i, e);
    logError->SetValue(i, e > 0 ? std::max(-20.0, std::log10(e)) : -20.0);
  }
  vtkPointData* pd = image->GetPointData();
  pd->AddArray(rendered);
  pd->AddArray(reference);
  pd->AddArray(difference);
  pd->AddArray(logError);
  pd->SetScalars(error);

  struct Number
  {
    const char* Name;
    double Value;
  };
  const Number numbers[] = { { "MeasuredSNR_dB", this->MeasuredSNR }, { "PredictedSNR_dB", this->PredictedSNR },
    { "Precision", static_cast<double>(scene.LowestPrecision) },
    { "SamplesPerVoxel", scene.S },
    { "Quantization", static_cast<double>(this->RenderSettings->GetQuantization()) },
    { "ReferencePrecision", static_cast<double>(this->ReferencePrecision) },
    { "ReferenceSamplesPerVoxel", scene.ReferenceS }, { "MaxAbsError", scene.Fid.MaxAbs },
    { "RenderSeconds", this->LastRenderSeconds }, { "ReferenceSeconds", this->LastReferenceSeconds } };
  vtkTable* table = vtkTable::GetData(out, 1);
  for (const Number& v : numbers)
  {
    vtkNew<vtkDoubleArray> field;
    field->SetName(v.Name);
    field->InsertNextValue(v.Value);
    image->GetFieldData()->AddArray(field);
    vtkNew<vtkDoubleArray> column;
    column->SetName(v.Name);
    column->InsertNextValue(v.Value);
    table->AddColumn(column);
  }
  for (const auto& g : scene.StageGains)
  {
    std::string name = g.Stage;
    name[0] = static_cast<char>(std::toupper(name[0]));
    vtkNew<vtkDoubleArray> column;
    column->SetName((name + "AloneInFp64Gain_dB").c_str());
    column->InsertNextValue(g.GainDb);
    table->AddColumn(column);
  }
  const std::string model = this->ModelJSON.empty() ? "mean (paper, Table 3)" : scene.ModelKind;
  const std::pair<const char*, std::string> texts[] = { { "Stages", scene.StagePrecisions }, { "Model", model },
    { "Backend", scene.Backend }, { "ReferenceBackend", scene.Reference.Backend },
    { "ReferenceReused", this->LastReferenceReused ? "yes" : "no" }, { "Array", scene.ArrayName } };
  for (const auto& t : texts)
  {
    vtkNew<vtkStringArray> column;
    column->SetName(t.first);
    column->InsertNextValue(t.second);
    table->AddColumn(column);
  }
  pdvr::TextStream summary;
  summary << "measured " << pdvr::FormatDouble(this->MeasuredSNR, 4) << " dB, predicted "
          << pdvr::FormatDouble(this->PredictedSNR, 4) << " dB (" << model << ") at p = " << scene.LowestPrecision
          << ", s = " << pdvr::FormatDouble(scene.S, 6)
          << (this->RenderSettings->GetSamplesPerVoxel() > 0.0 ? "" : " (the stock Volume's sample distance)")
          << " against p = " << this->ReferencePrecision
          << ", s = " << pdvr::FormatDouble(scene.ReferenceS, 6);
  // A reference at the same s measures the arithmetic's error alone; the
  // advice's figures (a converged reference) add the sampling error.
  if (scene.ReferenceS == scene.S)
  {
    summary << " (the same s: the arithmetic's error alone; the advice's figures add the sampling error)";
  }
  if (this->StageAttribution)
  {
    summary << ". " << DescribeStageGains(scene.StageGains, scene.AttributionNote);
  }
  this->LastSummary = summary.str();
}

void vtkPrecisionReferenceComparison::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RenderSettings: " << this->RenderSettings->GetSettingsJSON() << "\n";
  os << indent << "Camera:" << this->CameraSettings->GetKeyText() << "\n";
  os << indent << "ReferencePrecision: " << this->ReferencePrecision
     << " ReferenceSamplesPerVoxel: " << this->ReferenceSamplesPerVoxel << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << "x" << this->ImageSize[1] << "\n";
}
