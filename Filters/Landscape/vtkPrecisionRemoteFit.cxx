#include "vtkPrecisionRemoteFit.h"

#include "NumberText.h"
#include "vtkPrecisionAdvisor.h"
#include "vtkPrecisionErrorModel.h"
#include "vtkPrecisionSceneSettings.h"
#include "vtkSNRLandscape.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkWholeVolumeRequest.h"


vtkStandardNewMacro(vtkPrecisionRemoteFit);

vtkPrecisionRemoteFit::vtkPrecisionRemoteFit()
  : Advisor(vtkPrecisionAdvisor::New())
  , SceneSettings(vtkSmartPointer<vtkPrecisionSceneSettings>::New())
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(0);
}

vtkPrecisionRemoteFit::~vtkPrecisionRemoteFit()
{
  this->Advisor->Delete(); // cancels and joins a running fit
}

vtkPrecisionSceneSettings* vtkPrecisionRemoteFit::GetSceneSettings()
{
  return this->SceneSettings;
}

void vtkPrecisionRemoteFit::SetSceneSettings(vtkPrecisionSceneSettings* settings)
{
  if (settings && settings != this->SceneSettings)
  {
    this->SceneSettings = settings;
    this->Modified();
  }
}

int vtkPrecisionRemoteFit::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

void vtkPrecisionRemoteFit::StartFit()
{
  if (this->Advisor->IsFitting())
  {
    this->Advisor->CancelFit();
    this->Advisor->WaitForFit();
  }
  this->ModelJSON.clear();
  this->FitImagesText.clear();
  this->LastError.clear();
  this->ImagesUsed = 0;
  this->State = vtkPrecisionAdvisor::FIT_IDLE;
  // The fit starts in RequestData, with the whole volume this rank got.
  this->Starting = true;
  this->Modified();
  if (this->GetNumberOfInputConnections(0) < 1)
  {
    this->LastError = "the fit has no input";
    this->State = vtkPrecisionAdvisor::FIT_FAILED;
    this->Starting = false;
    return;
  }
  this->Update();
  this->Starting = false;
}

void vtkPrecisionRemoteFit::CancelFit()
{
  this->Advisor->CancelFit();
}

vtkTypeBool vtkPrecisionRemoteFit::ProcessRequest(
  vtkInformation* request, vtkInformationVector** in, vtkInformationVector* out)
{
  if (request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_UPDATE_EXTENT()))
  {
    // The fit renders whole images of the whole volume.
    vtkRequestWholeVolume(in[0]->GetInformationObject(0));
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
      return 1; // rank 0 fits; the client reads rank 0's properties
    }
    vtkImageData* volume = vtkImageData::GetData(in[0]);
    vtkDataArray* scalars = volume ? volume->GetPointData()->GetScalars() : nullptr;
    if (!this->Advisor->SetModelForm(this->ModelForm.c_str()))
    {
      this->LastError = this->Advisor->GetLastError();
      this->State = vtkPrecisionAdvisor::FIT_FAILED;
      return 1;
    }
    this->Advisor->SetScene("remote", "remote", scalars && scalars->GetName() ? scalars->GetName() : "",
      this->TransferFunctionJSON.c_str(), this->FitQuantization, this->ParallelProjection);
    this->Advisor->SetSceneSettings(this->SceneSettings);
    // The CLI's and the landscape filter's cache, on the server.
    const std::string cache =
      this->CacheDirectory.empty() ? vtkSNRLandscape::DefaultCacheDirectory() : this->CacheDirectory;
    if (!this->Advisor->StartFit(volume, this->ImageSize, cache.c_str()))
    {
      this->LastError = this->Advisor->GetLastError();
      this->State = vtkPrecisionAdvisor::FIT_FAILED;
      return 1;
    }
    this->State = vtkPrecisionAdvisor::FIT_RUNNING;
    return 1;
  }
  return this->Superclass::ProcessRequest(request, in, out);
}

int vtkPrecisionRemoteFit::GetFitState()
{
  if (this->State != vtkPrecisionAdvisor::FIT_RUNNING)
  {
    return this->State;
  }
  const int state = this->Advisor->PollFit();
  if (state == vtkPrecisionAdvisor::FIT_RUNNING)
  {
    return state;
  }
  this->State = state;
  this->FitSeconds = this->Advisor->GetLastFitSeconds();
  if (state == vtkPrecisionAdvisor::FIT_DONE)
  {
    vtkPrecisionErrorModel* model = this->Advisor->GetModel();
    this->ModelJSON = model->ToJSON();
    this->ImagesUsed = model->GetImagesUsed();
    pdvr::TextStream text;
    for (int i = 0; i < this->Advisor->GetNumberOfFitImages(); ++i)
    {
      for (int c = 0; c < 4; ++c)
      {
        text << (c ? " " : "") << pdvr::FormatDouble(this->Advisor->GetFitImage(i, c), 17);
      }
      text << "\n";
    }
    this->FitImagesText = text.str();
  }
  else
  {
    this->LastError = this->Advisor->GetLastError();
  }
  return state;
}

int vtkPrecisionRemoteFit::GetFitPointsDone()
{
  return this->Advisor->GetFitPointsDone();
}
