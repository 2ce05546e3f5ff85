#include "vtkPrecisionAuditJob.h"

#include "Json.h"
#include "PrecisionIceT.h"
#include "vtkPrecisionAudit.h"
#include "vtkWholeVolumeRequest.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <vector>

#include <unistd.h>

vtkStandardNewMacro(vtkPrecisionAuditJob);

// One audit on its worker thread, with what the client reads at the end.
struct vtkPrecisionAuditJob::Run
{
  vtkSmartPointer<vtkPrecisionAudit> Audit = vtkSmartPointer<vtkPrecisionAudit>::New();
  vtkSmartPointer<vtkImageData> Volume;
  std::thread Worker;
  std::atomic<bool> Finished{ false };
  bool Ok = false;
  std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();
  double Seconds = 0.0;

  ~Run()
  {
    if (this->Worker.joinable())
    {
      this->Audit->RequestCancel();
      this->Worker.join();
    }
  }
};

vtkPrecisionAuditJob::vtkPrecisionAuditJob()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(0);
}

vtkPrecisionAuditJob::~vtkPrecisionAuditJob()
{
  this->Stop();
}

int vtkPrecisionAuditJob::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

void vtkPrecisionAuditJob::Stop()
{
  this->Running.reset(); // cancels and joins a running audit
}

void vtkPrecisionAuditJob::StartAudit()
{
  this->Stop();
  this->ResultJSON.clear();
  this->LastError.clear();
  this->Message.clear();
  this->State = AUDIT_IDLE;
  if (this->GetNumberOfInputConnections(0) < 1)
  {
    this->LastError = "the audit has no input";
    this->State = AUDIT_FAILED;
    return;
  }
  // The audit starts in RequestData, with the whole volume this rank got.
  this->Starting = true;
  this->Modified();
  this->Update();
  this->Starting = false;
}

void vtkPrecisionAuditJob::CancelAudit()
{
  if (this->Running)
  {
    this->Running->Audit->RequestCancel();
  }
}

vtkTypeBool vtkPrecisionAuditJob::ProcessRequest(
  vtkInformation* request, vtkInformationVector** in, vtkInformationVector* out)
{
  if (request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_UPDATE_EXTENT()))
  {
    vtkRequestWholeVolume(in[0]->GetInformationObject(0)); // the audit renders whole images
    return 1;
  }
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    if (this->Starting && !this->Begin(in))
    {
      this->State = AUDIT_FAILED;
    }
    return 1;
  }
  return this->Superclass::ProcessRequest(request, in, out);
}

bool vtkPrecisionAuditJob::Begin(vtkInformationVector** in)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (controller && controller->GetNumberOfProcesses() > 1 && controller->GetLocalProcessId() != 0)
  {
    return true; // rank 0 audits; the client reads rank 0's properties
  }
  vtkImageData* volume = vtkImageData::GetData(in[0]);
  vtkDataArray* array = volume ? volume->GetPointData()->GetArray(this->ArrayName.c_str()) : nullptr;
  if (!array || array->GetNumberOfComponents() != 1)
  {
    this->LastError = "the colour array '" + this->ArrayName + "' is not a one-component point array of image data";
    return false;
  }
  vtkMatrix3x3* direction = volume->GetDirectionMatrix();
  if (direction && !direction->IsIdentity())
  {
    this->LastError = "the image has a direction matrix; the audit takes axis-aligned images";
    return false;
  }
  const std::string why = vtkPrecisionAudit::CheckRenderer(this->Renderer.c_str());
  if (!why.empty())
  {
    this->LastError = why;
    return false;
  }
  // This audit's folder; the previous one's goes.
  if (!this->Folder.empty())
  {
    vtksys::SystemTools::RemoveADirectory(this->Folder);
    this->Folder.clear();
  }
  const char* tmp = std::getenv("TMPDIR");
  const std::string base = tmp && *tmp ? tmp : "/tmp";
  std::string pattern = base + "/precisiondvr-audit-XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  if (!mkdtemp(name.data()))
  {
    this->LastError = "cannot make a folder in " + base;
    return false;
  }
  this->Folder = name.data();

  auto run = std::make_unique<Run>();
  // A volume of its own: the structure and the coloured array as the
  // scalars, copied now so that the pipeline may go on meanwhile.
  run->Volume = vtkSmartPointer<vtkImageData>::New();
  run->Volume->CopyStructure(volume);
  vtkSmartPointer<vtkDataArray> scalars;
  scalars.TakeReference(array->NewInstance());
  scalars->DeepCopy(array);
  scalars->SetName(array->GetName());
  run->Volume->GetPointData()->SetScalars(scalars);
  vtkNew<vtkCamera> camera;
  // In ParaView's order (vtkSMCameraProxy): no orthogonalization, so the
  // camera is the view's, bit for bit.
  camera->SetPosition(this->CameraPosition);
  camera->SetFocalPoint(this->CameraFocalPoint);
  camera->SetViewUp(this->CameraViewUp);
  camera->SetViewAngle(this->CameraViewAngle);
  vtkPrecisionAudit* audit = run->Audit;
  audit->SetInputData(run->Volume);
  audit->SetTransferFunctionJSON(this->TransferFunctionJSON.c_str());
  audit->SetNormalizedTransferFunction(false);
  audit->SetCamera(camera);
  audit->SetImageSize(this->ImageSize);
  audit->SetRenderer(this->Renderer.c_str());
  // The still render's sample distance of ParaView's stock Volume unless
  // one is given: vtkSmartVolumeMapper locks it to the input's spacing.
  double sampleDistance = this->SampleDistance;
  if (!(sampleDistance > 0))
  {
    double spacing[3];
    int extent[6];
    volume->GetSpacing(spacing);
    volume->GetExtent(extent);
    sampleDistance = pdvr::audit::StillSampleDistance(
      spacing, { extent[0], extent[1], extent[2], extent[3], extent[4], extent[5] });
  }
  audit->SetSampleDistance(sampleDistance);
  audit->SetUnitDistance(this->UnitDistance);
  audit->SetJitter(this->Jitter);
  audit->SetShade(this->Shade);
  audit->SetLightKit(this->LightKit);
  audit->SetMaterial(this->Material);
  audit->SetBlendMode(this->BlendMode);
  audit->RemoveAllIsoValues();
  for (double v : this->IsoValues)
  {
    audit->AddIsoValue(v);
  }
  audit->SetOutputDirectory((this->Folder + "/out").c_str());
  // One core for the GUI (builtin session) or the server's own work.
  const unsigned cores = std::thread::hardware_concurrency();
  audit->SetNumberOfThreads(static_cast<int>(cores > 1 ? cores - 1 : 1));
  pdvr::json::Value scene = pdvr::json::Value::MakeObject();
  scene.Set("source", pdvr::json::Value::MakeString(this->Source));
  auto triple = [](const double v[3]) {
    pdvr::json::Value a = pdvr::json::Value::MakeArray();
    for (int k = 0; k < 3; ++k)
    {
      a.Append(pdvr::json::Value::MakeNumber(v[k]));
    }
    return a;
  };
  scene.Set("camera_position", triple(this->CameraPosition));
  scene.Set("focal_point", triple(this->CameraFocalPoint));
  scene.Set("view_up", triple(this->CameraViewUp));
  scene.Set("view_angle", pdvr::json::Value::MakeNumber(this->CameraViewAngle));
  pdvr::json::Value size = pdvr::json::Value::MakeArray();
  size.Append(pdvr::json::Value::MakeNumber(this->ImageSize[0])).Append(pdvr::json::Value::MakeNumber(this->ImageSize[1]));
  scene.Set("size", size);
  scene.Set("sample_distance", pdvr::json::Value::MakeNumber(sampleDistance));
  scene.Set("unit_distance", pdvr::json::Value::MakeNumber(this->UnitDistance));
  scene.Set("jitter", pdvr::json::Value::MakeBool(this->Jitter));
  scene.Set("array", pdvr::json::Value::MakeString(this->ArrayName));
  audit->SetSceneRecordJSON(pdvr::json::Write(scene, 0).c_str());
  // The worker must not print: in the GUI, VTK's messages go to a Qt
  // widget of the GUI thread; the audit's own error is its LastError.
  vtkNew<vtkCallbackCommand> quiet;
  audit->AddObserver(vtkCommand::ErrorEvent, quiet);
  audit->AddObserver(vtkCommand::WarningEvent, quiet);
  Run* r = run.get();
  run->Worker = std::thread([r]() {
    r->Ok = r->Audit->Run();
    r->Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - r->Start).count();
    r->Finished = true;
  });
  this->Running = std::move(run);
  this->State = AUDIT_RUNNING;
  return true;
}

int vtkPrecisionAuditJob::GetAuditState()
{
  if (this->State != AUDIT_RUNNING || !this->Running || !this->Running->Finished)
  {
    return this->State;
  }
  Run& r = *this->Running;
  r.Worker.join();
  if (r.Ok)
  {
    this->ResultJSON = r.Audit->GetResultJSON();
    this->State = AUDIT_DONE;
  }
  else
  {
    this->LastError = r.Audit->GetLastError();
    this->State = r.Audit->GetCancelRequested() ? AUDIT_CANCELLED : AUDIT_FAILED;
  }
  this->Message = r.Audit->GetLastMessage();
  // The input copy goes; the record and the files stay.
  r.Volume = nullptr;
  return this->State;
}

const char* vtkPrecisionAuditJob::GetAuditMessage()
{
  if (this->Running && this->State == AUDIT_RUNNING)
  {
    this->Message = this->Running->Audit->GetLastMessage();
  }
  return this->Message.c_str();
}

double vtkPrecisionAuditJob::GetElapsedSeconds()
{
  if (!this->Running)
  {
    return 0.0;
  }
  return this->Running->Finished
    ? this->Running->Seconds
    : std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Running->Start).count();
}

const char* vtkPrecisionAuditJob::GetResultJSON()
{
  return this->ResultJSON.c_str();
}

const char* vtkPrecisionAuditJob::GetLastError()
{
  return this->LastError.c_str();
}
