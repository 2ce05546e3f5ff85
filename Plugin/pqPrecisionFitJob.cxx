#include "pqPrecisionFitJob.h"

#include "vtkPrecisionAdvisor.h"
#include "vtkSNRLandscape.h"

#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqServer.h"
#include "vtkAlgorithm.h"
#include "vtkImageData.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSourceProxy.h"

namespace
{
const int FitImageSize = 32; // pixels a side of the fit's renders
}

pqPrecisionFitJob::pqPrecisionFitJob(
  vtkPrecisionAdvisor* advisor, const pqPrecisionAdvisorScene& scene, QObject* parent)
  : pqPrecisionJob(parent)
  , Advisor(advisor)
  , Scene(scene)
{
}

pqPrecisionFitJob::~pqPrecisionFitJob()
{
  if (this->RemoteFit)
  {
    this->RemoteFit->InvokeCommand("CancelFit");
  }
  else if (this->Advisor->IsFitting())
  {
    this->Advisor->CancelFit();
    this->Advisor->WaitForFit(); // the dock goes: no fit outlives it
  }
}

QString pqPrecisionFitJob::start()
{
  pqOutputPort* port = this->Scene.Port();
  if (!port)
  {
    return this->Outcome = tr("Fit: select a representation of volume data first.");
  }
  if (this->Scene.TransferFunction.isEmpty())
  {
    return this->Outcome = tr("Fit: the active data has no transfer function (colour it by an array).");
  }
  if (!this->Scene.Refusal.isEmpty())
  {
    return this->Outcome = tr("Fit refused: the scene has settings the fit's renders do not have "
                              "(%1); a model fitted without them would be another scene's.")
                             .arg(QString(this->Scene.Refusal).replace('\n', "; "));
  }
  this->Remote = port->getServer() && port->getServer()->isRemote();
  if (this->Remote)
  {
    // Where the data is: a proxy of vtkPrecisionRemoteFit on the server,
    // not registered (no pipeline object), polled through its information.
    auto* fit = vtkSMSourceProxy::SafeDownCast(
      port->getServer()->proxyManager()->NewProxy("precision_dvr_helpers", "RemoteFit"));
    if (!fit)
    {
      return this->Outcome = tr("Fit: the server has no PrecisionDVR plugin (Tools > Manage Plugins, on the "
                                "server side).");
    }
    this->RemoteFit.TakeReference(fit);
    vtkSMPropertyHelper(fit, "Input").Set(port->getSource()->getProxy(), port->getPortNumber());
    vtkSMPropertyHelper(fit, "TransferFunctionJSON").Set(this->Scene.TransferFunction.toUtf8().constData());
    vtkSMPropertyHelper(fit, "FitQuantization").Set(this->Scene.Quantization);
    vtkSMPropertyHelper(fit, "ParallelProjection").Set(this->Scene.Parallel ? 1 : 0);
    vtkSMPropertyHelper(fit, "ImageSize").Set(FitImageSize);
    vtkSMPropertyHelper(fit, "ModelForm").Set(this->Advisor->GetModelForm());
    this->Scene.SetSceneProperties(fit); // the lighting, blend mode, interpolation and region
    fit->UpdateVTKObjects();
    this->Advisor->BeginExternalFit();
    fit->InvokeCommand("StartFit");
    return QString();
  }
  auto* alg = vtkAlgorithm::SafeDownCast(port->getSource()->getProxy()->GetClientSideObject());
  vtkImageData* image = alg ? vtkImageData::SafeDownCast(alg->GetOutputDataObject(port->getPortNumber())) : nullptr;
  if (!image)
  {
    return this->Outcome = tr("Fit: the active data is not image data.");
  }
  // The fit renders the scene's lighting, blend mode, interpolation and
  // region (the model's scene key holds them too: pqPrecisionAdvisorModel).
  this->Advisor->SetSceneSettings(this->Scene.Settings);
  // One cache rule for the fit, the landscape and the CLI.
  const std::string cache = vtkSNRLandscape::DefaultCacheDirectory();
  if (!this->Advisor->StartFit(image, FitImageSize, cache.c_str()))
  {
    return this->Outcome = tr("Fit: %1").arg(this->Advisor->GetLastError());
  }
  return QString();
}

pqPrecisionJob::States pqPrecisionFitJob::pollRemote()
{
  vtkSMSourceProxy* fit = this->RemoteFit;
  fit->UpdatePropertyInformation();
  const int state = vtkSMPropertyHelper(fit, "FitState").GetAsInt();
  this->Points = vtkSMPropertyHelper(fit, "FitPointsDone").GetAsInt();
  if (state == vtkPrecisionAdvisor::FIT_RUNNING)
  {
    return RUNNING;
  }
  fit->UpdatePropertyInformation(); // the results, set when the state above was read
  const double seconds = vtkSMPropertyHelper(fit, "FitSeconds").GetAsDouble();
  States result = FAILED;
  if (state == vtkPrecisionAdvisor::FIT_DONE)
  {
    if (this->Advisor->InstallExternalFit(vtkSMPropertyHelper(fit, "ModelJSON").GetAsString(),
          vtkSMPropertyHelper(fit, "ImagesUsed").GetAsInt(), seconds,
          vtkSMPropertyHelper(fit, "FitImagesText").GetAsString()))
    {
      result = DONE;
      this->Outcome = tr("Fitted in %1 s (%2 images, on the server).").arg(seconds, 0, 'f', 1).arg(this->Points);
    }
    else
    {
      this->Outcome = tr("Fit failed: %1").arg(this->Advisor->GetLastError());
    }
  }
  else if (state == vtkPrecisionAdvisor::FIT_CANCELLED)
  {
    result = CANCELLED;
    this->Outcome = tr("Fit cancelled after %1 images; they stay in the server's render cache.").arg(this->Points);
  }
  else
  {
    this->Outcome = tr("Fit failed: %1").arg(vtkSMPropertyHelper(fit, "LastError").GetAsString());
  }
  this->RemoteFit = nullptr;
  return result;
}

pqPrecisionJob::States pqPrecisionFitJob::poll()
{
  if (this->RemoteFit)
  {
    return this->pollRemote();
  }
  const int state = this->Advisor->PollFit();
  this->Points = this->Advisor->GetFitPointsDone();
  switch (state)
  {
    case vtkPrecisionAdvisor::FIT_RUNNING:
      return RUNNING;
    case vtkPrecisionAdvisor::FIT_DONE:
      this->Outcome = tr("Fitted in %1 s (%2 images).").arg(this->Advisor->GetLastFitSeconds(), 0, 'f', 1).arg(this->Points);
      return DONE;
    case vtkPrecisionAdvisor::FIT_CANCELLED:
      this->Outcome = this->Points == 0
        ? tr("Fit cancelled before its first image; what was rendered stays in the render cache.")
        : tr("Fit cancelled after %1 images; they stay in the render cache.").arg(this->Points);
      return CANCELLED;
    default:
      this->Outcome = tr("Fit failed: %1").arg(this->Advisor->GetLastError());
      return FAILED;
  }
}

void pqPrecisionFitJob::cancel()
{
  this->Cancelled = true;
  if (this->RemoteFit)
  {
    this->RemoteFit->InvokeCommand("CancelFit");
  }
  else
  {
    this->Advisor->CancelFit();
  }
}

QString pqPrecisionFitJob::progress() const
{
  if (this->Cancelled)
  {
    return tr("Cancelling the fit...");
  }
  // The first image waits for the exact references (p = 100, one per
  // sampling rate), most of a cold fit's time.
  if (this->Points == 0)
  {
    return tr("Fitting an instance model of %1 (%2 form)... rendering the exact references (p = 100) first.")
      .arg(this->Scene.DataName, this->Advisor->GetModelForm());
  }
  return tr("Fitting an instance model of %1 (%2 form)... %3 images so far.")
    .arg(this->Scene.DataName, this->Advisor->GetModelForm())
    .arg(this->Points);
}
