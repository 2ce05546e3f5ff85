// pqPrecisionAdvisorDock's Compare with Reference: a Precision Reference
// Comparison of the active view (pqReferenceComparison.h), shown in a view
// beside it, its measured SNR in the dock and on the chart.
#include "pqPrecisionAdvisorDock.h"
#include "pqReferenceComparison.h"

#include "vtkPrecisionAdvisor.h"
#include "vtkPrecisionErrorModel.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqObjectBuilder.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqServer.h"
#include "pqView.h"
#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPrecisionReferenceComparison.h"
#include "vtkSMParaViewPipelineControllerWithRendering.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMViewLayoutProxy.h"
#include "vtkSMViewProxy.h"

#include <QLabel>
#include <QProgressBar>
#include <QPushButton>

#include <algorithm>
#include <chrono>
#include <string>
#include <thread>

void pqPrecisionAdvisorDock::compareWithReference()
{
  pqDataRepresentation* repr = this->Representation;
  pqOutputPort* port = repr ? repr->getOutputPortFromInput() : nullptr;
  pqView* volumeView = repr ? repr->getView() : nullptr;
  if (!isPrecisionVolume(repr) || !port || !volumeView)
  {
    this->ComparisonResult->setText(tr("Compare: show the volume as Precision Volume first."));
    return;
  }
  // The advice's model predicts (the mean model while a fit is stale); taken
  // now: the new filter becomes the active source, and the dock follows it.
  const std::string model = this->Advisor->GetModel()->ToJSON();
  pqObjectBuilder* builder = pqApplicationCore::instance()->getObjectBuilder();
  pqPipelineSource* comparison =
    builder->createFilter("filters", pqReferenceComparisonXMLName, port->getSource(), port->getPortNumber());
  const QString why = comparison ? pqConfigureReferenceComparison(comparison->getProxy(), repr) : tr("not created");
  if (!why.isEmpty())
  {
    this->ComparisonResult->setText(tr("Compare: %1.").arg(why));
    if (comparison)
    {
      builder->destroy(comparison);
    }
    return;
  }
  vtkSMPropertyHelper(comparison->getProxy(), "ModelJSON").Set(model.c_str());
  comparison->getProxy()->UpdateVTKObjects();
  comparison->setModifiedState(pqProxy::UNMODIFIED);
  this->Comparison = comparison;
  QObject::connect(comparison, QOverload<pqPipelineSource*>::of(&pqPipelineSource::dataUpdated), this,
    &pqPrecisionAdvisorDock::showComparison, Qt::UniqueConnection);
  // With the built-in server its images render on a worker thread first,
  // on a copy of the volume, into this process's render cache; the
  // pipeline's run then finds them there and the GUI never waits. With a
  // remote server it renders there, in the pipeline (the GUI waits).
  auto* local = vtkPrecisionReferenceComparison::SafeDownCast(comparison->getProxy()->GetClientSideObject());
  auto* upstream = vtkAlgorithm::SafeDownCast(port->getSource()->getProxy()->GetClientSideObject());
  vtkImageData* volume =
    upstream ? vtkImageData::SafeDownCast(upstream->GetOutputDataObject(port->getPortNumber())) : nullptr;
  this->PendingComparison = comparison;
  this->PendingVolumeView = volumeView;
  this->PendingPort = port;
  // The volume stays the active source: the dock goes on advising on it,
  // and the properties panel is not rebuilt for the new filter.
  pqActiveObjects::instance().setActivePort(port);
  if (!local || !volume)
  {
    this->ComparisonResult->setText(tr("Rendering the view at p = 100 for %1 on the server...").arg(comparison->getSMName()));
    this->showComparisonView();
    return;
  }
  this->Prerender = vtkSmartPointer<vtkPrecisionReferenceComparison>::New();
  this->Prerender->CopySettings(local);
  this->PrerenderVolume = vtkSmartPointer<vtkImageData>::New();
  this->PrerenderVolume->DeepCopy(volume);
  this->Prerender->SetInputDataObject(this->PrerenderVolume);
  this->Prerender->SetInputArrayToProcess(0, local->GetInputArrayInformation(0));
  // One core for the GUI; no messages from the worker (VTK's go to a widget
  // of the GUI thread): its error is its LastError.
  this->Prerender->SetNumberOfThreads(std::max(1, static_cast<int>(std::thread::hardware_concurrency()) - 1));
  vtkNew<vtkCallbackCommand> quiet;
  for (vtkObject* o : { static_cast<vtkObject*>(this->Prerender), static_cast<vtkObject*>(this->Prerender->GetExecutive()) })
  {
    o->AddObserver(vtkCommand::ErrorEvent, quiet);
    o->AddObserver(vtkCommand::WarningEvent, quiet);
  }
  vtkPrecisionReferenceComparison* job = this->Prerender;
  this->CompareJob = std::async(std::launch::async, [job]() {
    job->Update();
    return std::string(job->GetLastError());
  });
  this->ComparisonResult->setText(tr("Rendering the view at p = 100 for %1 in the background...").arg(comparison->getSMName()));
  this->FitProgress->setRange(0, 0);
  this->Cancel->setEnabled(true);
  this->Compare->setEnabled(false);
  this->ComparePoll.start();
  // The stalls are measured from 0.3 s after the click: what ParaView does
  // for any new pipeline object (pipeline browser, properties panel; about
  // 150 ms here) comes before, and is not the render's.
  QTimer::singleShot(300, this, [this]() {
    this->LongestStallMs = 0.0;
    this->SinceBeat.start();
    this->Heartbeat.start();
  });
}

void pqPrecisionAdvisorDock::pollCompare()
{
  if (!this->CompareJob.valid() || this->CompareJob.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
  {
    return;
  }
  const std::string error = this->CompareJob.get();
  this->ComparePoll.stop();
  this->Heartbeat.stop();
  this->CompareStallMs = this->LongestStallMs;
  this->FitProgress->setRange(0, 1);
  this->Cancel->setEnabled(false);
  this->Compare->setEnabled(isPrecisionVolume(this->Representation));
  const bool aborted = this->Prerender->GetAbortExecute() != 0 || error.find("aborted") != std::string::npos;
  this->Prerender = nullptr;
  this->PrerenderVolume = nullptr;
  if (aborted || !error.empty())
  {
    // Nothing was shown: the comparison goes again, and says why.
    this->ComparisonResult->setText(aborted ? tr("Compare cancelled.") : tr("Compare: %1").arg(error.c_str()));
    if (this->PendingComparison)
    {
      pqApplicationCore::instance()->getObjectBuilder()->destroy(this->PendingComparison);
    }
    this->writeState();
    return;
  }
  this->showComparisonView();
}

void pqPrecisionAdvisorDock::showComparisonView()
{
  pqPipelineSource* comparison = this->PendingComparison;
  pqView* volumeView = this->PendingVolumeView;
  pqOutputPort* port = this->PendingPort;
  if (!comparison || !volumeView || !port)
  {
    return; // deleted meanwhile
  }
  pqObjectBuilder* builder = pqApplicationCore::instance()->getObjectBuilder();
  // A render view beside the volume's for the difference image.
  pqView* view = builder->createView("RenderView", port->getServer());
  vtkSMViewLayoutProxy* layout = vtkSMViewLayoutProxy::FindLayout(volumeView->getViewProxy());
  const int at = layout ? layout->GetViewLocation(volumeView->getViewProxy()) : -1;
  vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
  if (at >= 0)
  {
    const int first = layout->SplitHorizontal(at, 0.5);
    layout->AssignView(first + 1, view->getViewProxy());
  }
  else
  {
    controller->AssignViewToLayout(view->getViewProxy());
  }
  controller->Show(vtkSMSourceProxy::SafeDownCast(comparison->getProxy()), 0, view->getViewProxy());
  view->render();
  // The dock goes on advising on the volume.
  pqActiveObjects::instance().setActiveView(volumeView);
  pqActiveObjects::instance().setActivePort(port);
  this->showComparison();
}

void pqPrecisionAdvisorDock::showComparison()
{
  pqPipelineSource* comparison = this->Comparison;
  pqReferenceComparisonNumbers numbers;
  if (!comparison || !pqReferenceComparisonResult(comparison, &numbers))
  {
    if (comparison)
    {
      vtkSMProxy* proxy = comparison->getProxy();
      proxy->UpdatePropertyInformation(proxy->GetProperty("LastError"));
      const QString error = vtkSMPropertyHelper(proxy, "LastError").GetAsString();
      if (!error.isEmpty())
      {
        this->ComparisonResult->setText(tr("%1: %2").arg(comparison->getSMName()).arg(error));
      }
    }
    this->writeState();
    return;
  }
  vtkSMProxy* proxy = comparison->getProxy();
  proxy->UpdatePropertyInformation(proxy->GetProperty("LastSummary"));
  this->ComparisonResult->setText(
    tr("%1: %2.").arg(comparison->getSMName()).arg(vtkSMPropertyHelper(proxy, "LastSummary").GetAsString()));
  this->updateChart();
  this->writeState();
}
