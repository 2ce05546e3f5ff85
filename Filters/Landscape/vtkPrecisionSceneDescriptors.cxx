#include "vtkPrecisionSceneDescriptors.h"

#include "ColourMapJson.h"
#include "NumberText.h"
#include "SceneDescriptors.h"
#include "vtkFixedPointQuantizer.h"
#include "vtkWholeVolumeRequest.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <atomic>
#include <mutex>
#include <thread>
#include <vector>

vtkStandardNewMacro(vtkPrecisionSceneDescriptors);

namespace
{
std::mutex LastComputeErrorMutex;
std::string LastComputeError;

// What the computation needs, copied from the pipeline's data.
struct SceneCopy
{
  std::vector<double> Values;
  int Dims[3] = { 0, 0, 0 };
  int Bits = 0;
  std::string TransferFunction;
};

bool Copy(vtkImageData* volume, const std::string& arrayName, SceneCopy* out, std::string* error)
{
  vtkDataArray* array = !volume ? nullptr
    : arrayName.empty()          ? volume->GetPointData()->GetScalars()
                                 : volume->GetPointData()->GetArray(arrayName.c_str());
  if (!array)
  {
    *error = "the volume has no point array '" + arrayName + "'";
    return false;
  }
  volume->GetDimensions(out->Dims);
  const vtkIdType n = array->GetNumberOfTuples();
  out->Values.resize(static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    out->Values[static_cast<size_t>(i)] = array->GetComponent(i, 0);
  }
  out->Bits = vtkFixedPointQuantizer::ResolutionBits(array->GetDataType());
  return true;
}

// The descriptors as JSON, by the model's names; "" with *error.
std::string Describe(const SceneCopy& scene, bool normalized, std::string* error)
{
  pdvr::ColourMapPreset preset;
  const std::string why = pdvr::ParseColourMapJson(scene.TransferFunction, &preset);
  if (!why.empty())
  {
    *error = "transfer function: " + why;
    return std::string();
  }
  double lo = 0.0, hi = 0.0;
  for (size_t i = 0; i < scene.Values.size(); ++i)
  {
    lo = i ? std::min(lo, scene.Values[i]) : scene.Values[i];
    hi = i ? std::max(hi, scene.Values[i]) : scene.Values[i];
  }
  // The opacity nodes as the training read them: "Points" (x, a), linear
  // between nodes; none means opaque.
  std::vector<std::array<double, 2>> nodes;
  for (const auto& p : preset.Points)
  {
    nodes.push_back({ { normalized ? lo + p[0] * (hi - lo) : p[0], p[1] } });
  }
  pdvr::SceneDescriptors d;
  if (!pdvr::ComputeSceneDescriptors(scene.Values, scene.Dims, nodes, scene.Bits, &d, error))
  {
    return std::string();
  }
  pdvr::TextStream text;
  text << "{\"log2_l\": " << pdvr::FormatDouble(d.Log2L) << ", \"log2_depth\": " << pdvr::FormatDouble(d.Log2Depth)
       << ", \"coverage\": " << pdvr::FormatDouble(d.Coverage) << ", \"sharpness\": "
       << pdvr::FormatDouble(d.Sharpness) << ", \"tf_width\": " << pdvr::FormatDouble(d.TfWidth)
       << ", \"data_bits\": " << pdvr::FormatDouble(d.DataBits) << "}";
  return text.str();
}
} // namespace

// One computation on its worker thread.
struct vtkPrecisionSceneDescriptors::Work
{
  SceneCopy Scene;
  std::thread Worker;
  std::atomic<bool> Finished{ false };
  std::string Result, Error;
  ~Work()
  {
    if (this->Worker.joinable())
    {
      this->Worker.join();
    }
  }
};

vtkPrecisionSceneDescriptors::vtkPrecisionSceneDescriptors()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(0);
}

vtkPrecisionSceneDescriptors::~vtkPrecisionSceneDescriptors() = default;

int vtkPrecisionSceneDescriptors::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

std::string vtkPrecisionSceneDescriptors::Compute(
  vtkImageData* volume, const char* arrayName, const char* transferFunctionJSON, bool normalized)
{
  SceneCopy scene;
  std::string error;
  std::string result;
  scene.TransferFunction = transferFunctionJSON ? transferFunctionJSON : "";
  if (Copy(volume, arrayName ? arrayName : "", &scene, &error))
  {
    result = Describe(scene, normalized, &error);
  }
  std::lock_guard<std::mutex> guard(LastComputeErrorMutex);
  LastComputeError = error;
  return result;
}

std::string vtkPrecisionSceneDescriptors::GetLastComputeError()
{
  std::lock_guard<std::mutex> guard(LastComputeErrorMutex);
  return LastComputeError;
}

void vtkPrecisionSceneDescriptors::StartCompute()
{
  this->Running.reset(); // a running computation finishes first (it is short)
  this->DescriptorsJSON.clear();
  this->LastError.clear();
  this->State = IDLE;
  if (this->GetNumberOfInputConnections(0) < 1)
  {
    this->LastError = "no input";
    this->State = FAILED;
    return;
  }
  this->Starting = true;
  this->Modified();
  this->Update();
  this->Starting = false;
}

vtkTypeBool vtkPrecisionSceneDescriptors::ProcessRequest(
  vtkInformation* request, vtkInformationVector** in, vtkInformationVector* out)
{
  if (request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_UPDATE_EXTENT()))
  {
    vtkRequestWholeVolume(in[0]->GetInformationObject(0)); // the descriptors are of the whole volume
    return 1;
  }
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    if (!this->Starting)
    {
      return 1;
    }
    vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
    if (controller && controller->GetNumberOfProcesses() > 1 && controller->GetLocalProcessId() != 0)
    {
      return 1; // rank 0 computes; the client reads rank 0's properties
    }
    auto work = std::make_unique<Work>();
    work->Scene.TransferFunction = this->TransferFunctionJSON;
    if (!Copy(vtkImageData::GetData(in[0]), this->ArrayName, &work->Scene, &this->LastError))
    {
      this->State = FAILED;
      return 1;
    }
    Work* w = work.get();
    work->Worker = std::thread([w]() {
      w->Result = Describe(w->Scene, false, &w->Error);
      w->Finished = true;
    });
    this->Running = std::move(work);
    this->State = RUNNING;
    return 1;
  }
  return this->Superclass::ProcessRequest(request, in, out);
}

int vtkPrecisionSceneDescriptors::GetState()
{
  if (this->State != RUNNING || !this->Running || !this->Running->Finished)
  {
    return this->State;
  }
  this->Running->Worker.join();
  this->DescriptorsJSON = this->Running->Result;
  this->LastError = this->Running->Error;
  this->State = this->DescriptorsJSON.empty() ? FAILED : DONE;
  this->Running.reset();
  return this->State;
}
