// pqPrecisionAdvisorDock's Fit: in the background, in this process with the
// built-in server, or where the data is with a remote one (a
// vtkPrecisionRemoteFit proxy, polled); Cancel; the event loop's stalls.
#include "pqPrecisionAdvisorDock.h"

#include "vtkPrecisionAdvisor.h"
#include "vtkPrecisionReferenceComparison.h"

#include "pqActiveObjects.h"
#include "pqDataRepresentation.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqServer.h"
#include "vtkAlgorithm.h"
#include "vtkImageData.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSourceProxy.h"

#include <QDir>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <QDateTime>

namespace
{
const int FitImageSize = 32; // pixels a side of the fit's renders
}

void pqPrecisionAdvisorDock::fitModel()
{
  pqDataRepresentation* repr = this->Representation;
  pqServer* server = pqActiveObjects::instance().activeServer();
  if (!repr || !repr->getOutputPortFromInput())
  {
    this->Suggestion->setText(tr("Fit: select a representation of volume data first."));
    return;
  }
  pqOutputPort* port = repr->getOutputPortFromInput();
  const QString tf = this->updateScene();
  if (tf.isEmpty())
  {
    this->Suggestion->setText(tr("Fit: the active data has no transfer function."));
    return;
  }
  if (server && server->isRemote())
  {
    if (!this->startRemoteFit(port, tf))
    {
      return;
    }
  }
  else
  {
    vtkAlgorithm* alg = vtkAlgorithm::SafeDownCast(port->getSource()->getProxy()->GetClientSideObject());
    vtkImageData* image =
      alg ? vtkImageData::SafeDownCast(alg->GetOutputDataObject(port->getPortNumber())) : nullptr;
    if (!image)
    {
      this->Suggestion->setText(tr("Fit: the active data is not image data."));
      return;
    }
    const QString cache = QDir::homePath() + "/.cache/precisiondvr/renders";
    if (!this->Advisor->StartFit(image, FitImageSize, cache.toUtf8().constData()))
    {
      this->Suggestion->setText(tr("Fit: %1").arg(this->Advisor->GetLastError()));
      return;
    }
  }
  this->FitMessage = tr("Fitting an instance model of %1...").arg(this->Advisor->GetFitDataName());
  this->LongestStallMs = 0.0;
  this->SinceBeat.start();
  this->Heartbeat.start();
  this->Poll.start();
  this->pollFit();
}

bool pqPrecisionAdvisorDock::startRemoteFit(pqOutputPort* port, const QString& tf)
{
  // Where the data is: a proxy of vtkPrecisionRemoteFit on the server, not
  // registered (no pipeline object), polled through its information.
  auto* fit = vtkSMSourceProxy::SafeDownCast(port->getServer()->proxyManager()->NewProxy(
    "precision_dvr_helpers", "RemoteFit"));
  if (!fit)
  {
    this->Suggestion->setText(tr("Fit: the server has no PrecisionDVR plugin (Tools > Manage Plugins, on the "
                                 "server side)."));
    return false;
  }
  this->RemoteFit.TakeReference(fit);
  vtkSMPropertyHelper(fit, "Input").Set(port->getSource()->getProxy(), port->getPortNumber());
  vtkSMPropertyHelper(fit, "TransferFunctionJSON").Set(tf.toUtf8().constData());
  vtkSMPropertyHelper(fit, "FitQuantization").Set(this->SceneQuantization);
  vtkSMPropertyHelper(fit, "ParallelProjection").Set(this->SceneParallel ? 1 : 0);
  vtkSMPropertyHelper(fit, "ImageSize").Set(FitImageSize);
  fit->UpdateVTKObjects();
  this->Advisor->BeginExternalFit();
  this->RemotePoints = 0;
  fit->InvokeCommand("StartFit");
  return true;
}

int pqPrecisionAdvisorDock::pollRemoteFit()
{
  vtkSMSourceProxy* fit = this->RemoteFit;
  fit->UpdatePropertyInformation();
  int state = vtkSMPropertyHelper(fit, "FitState").GetAsInt();
  this->RemotePoints = vtkSMPropertyHelper(fit, "FitPointsDone").GetAsInt();
  if (state == vtkPrecisionAdvisor::FIT_RUNNING)
  {
    return state;
  }
  fit->UpdatePropertyInformation(); // the results, set when the state above was read
  if (state == vtkPrecisionAdvisor::FIT_DONE &&
    !this->Advisor->InstallExternalFit(vtkSMPropertyHelper(fit, "ModelJSON").GetAsString(),
      vtkSMPropertyHelper(fit, "ImagesUsed").GetAsInt(), vtkSMPropertyHelper(fit, "FitSeconds").GetAsDouble(),
      vtkSMPropertyHelper(fit, "FitImagesText").GetAsString()))
  {
    state = vtkPrecisionAdvisor::FIT_FAILED;
    this->RemoteError = this->Advisor->GetLastError();
  }
  else if (state != vtkPrecisionAdvisor::FIT_DONE)
  {
    this->RemoteError = vtkSMPropertyHelper(fit, "LastError").GetAsString();
  }
  this->RemoteFit = nullptr;
  return state;
}

void pqPrecisionAdvisorDock::cancelFit()
{
  if (this->CompareJob.valid())
  {
    this->Prerender->SetAbortExecute(1); // Cancel stops a background Compare too
    return;
  }
  if (this->RemoteFit)
  {
    this->RemoteFit->InvokeCommand("CancelFit");
  }
  this->Advisor->CancelFit();
  this->FitMessage = tr("Cancelling the fit...");
  this->pollFit();
}

// The event loop's longest gap between two 10 ms beats while a fit runs:
// what a user would feel as a frozen GUI (written to the state file).
void pqPrecisionAdvisorDock::heartbeat()
{
  const double gap = static_cast<double>(this->SinceBeat.restart());
  if (std::getenv("PDVR_STALL_LOG") && gap > 50)
  {
    // For a test that fails on a stall: when, to line up with the log.
    std::fprintf(stderr, "PDVR stall %.0f ms at %lld ms\n", gap,
      static_cast<long long>(QDateTime::currentMSecsSinceEpoch() % 100000));
  }
  this->LongestStallMs = std::max(this->LongestStallMs, gap - this->Heartbeat.interval());
}

void pqPrecisionAdvisorDock::pollFit()
{
  const bool remote = this->RemoteFit != nullptr;
  const int state = remote ? this->pollRemoteFit() : this->Advisor->PollFit();
  const bool running = state == vtkPrecisionAdvisor::FIT_RUNNING;
  this->FitProgress->setRange(0, running ? 0 : 1);
  this->Cancel->setEnabled(running);
  this->Fit->setEnabled(!running);
  const int points = remote ? this->RemotePoints : this->Advisor->GetFitPointsDone();
  if (running)
  {
    this->FitStatus->setText(tr("%1 %2 images so far.").arg(this->FitMessage).arg(points));
    this->writeState();
    return;
  }
  this->Poll.stop();
  this->Heartbeat.stop();
  const QString seconds = QString::number(this->Advisor->GetLastFitSeconds(), 'f', 1);
  if (state == vtkPrecisionAdvisor::FIT_DONE)
  {
    this->FitMessage =
      tr("Fitted in %1 s (%2 images%3).").arg(seconds).arg(points).arg(remote ? tr(", on the server") : QString());
  }
  else if (state == vtkPrecisionAdvisor::FIT_CANCELLED)
  {
    this->FitMessage = tr("Fit cancelled after %1 images; they stay in the render cache.").arg(points);
  }
  else if (state == vtkPrecisionAdvisor::FIT_FAILED)
  {
    this->FitMessage = tr("Fit failed: %1").arg(remote ? this->RemoteError : QString(this->Advisor->GetLastError()));
  }
  this->FitStatus->setText(this->FitMessage);
  this->refresh();
}

