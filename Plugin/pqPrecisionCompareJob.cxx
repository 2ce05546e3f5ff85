#include "pqPrecisionCompareJob.h"
#include "pqReferenceComparison.h"

#include "vtkPrecisionReferenceComparison.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqObjectBuilder.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqServer.h"
#include "pqServerManagerModel.h"
#include "pqView.h"
#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkSMParaViewPipelineController.h"
#include "vtkSMParaViewPipelineControllerWithRendering.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMViewLayoutProxy.h"
#include "vtkSMViewProxy.h"

#include <algorithm>
#include <chrono>
#include <thread>

pqPrecisionCompareJob::pqPrecisionCompareJob(
  const pqPrecisionAdvisorScene& scene, const std::string& modelJSON, QObject* parent)
  : pqPrecisionJob(parent)
  , Scene(scene)
  , ModelJSON(modelJSON)
{
}

pqPrecisionCompareJob::~pqPrecisionCompareJob()
{
  if (this->Worker.valid())
  {
    this->Prerender->SetAbortExecute(1);
    this->Worker.wait();
  }
}

QString pqPrecisionCompareJob::start()
{
  pqDataRepresentation* repr = this->Scene.Representation;
  pqOutputPort* port = this->Scene.Port();
  pqView* volumeView = this->Scene.View();
  if (this->Scene.Kind != pqPrecisionAdvisorScene::PRECISION_VOLUME || !port || !volumeView)
  {
    return this->Outcome = tr("Compare: show the volume as Precision Volume first.");
  }
  if (!this->Scene.Refusal.isEmpty())
  {
    return this->Outcome = tr("Compare refused: the scene has settings the reference comparison does not render "
                              "(%1).")
                             .arg(QString(this->Scene.Refusal).replace('\n', "; "));
  }
  // Made now, registered (shown in the pipeline browser) only when the
  // difference is ready (finish()): a new pipeline object sets ParaView's
  // panels to work on the GUI thread, which is the job's end's work, not
  // its run's; and a cancelled or failed Compare leaves nothing behind.
  vtkSMSessionProxyManager* pxm = port->getServer()->proxyManager();
  vtkSmartPointer<vtkSMProxy> comparison;
  comparison.TakeReference(pxm->NewProxy("filters", pqReferenceComparisonXMLName));
  if (!comparison)
  {
    return this->Outcome = tr("Compare: no %1 filter.").arg(pqReferenceComparisonXMLName);
  }
  vtkNew<vtkSMParaViewPipelineController> controller;
  controller->PreInitializeProxy(comparison);
  vtkSMPropertyHelper(comparison, "Input").Set(port->getSource()->getProxy(), port->getPortNumber());
  controller->PostInitializeProxy(comparison);
  const QString why = pqConfigureReferenceComparison(comparison, repr);
  if (!why.isEmpty())
  {
    return this->Outcome = tr("Compare: %1.").arg(why);
  }
  vtkSMPropertyHelper(comparison, "ModelJSON").Set(this->ModelJSON.c_str());
  // The dock also says which stage the error comes from (each stage alone
  // in fp64: a few renders at the cost of the one under test, next to the
  // p = 100 reference's).
  vtkSMPropertyHelper(comparison, "StageAttribution").Set(1);
  // The scene is this one: the comparison is not set again from the view
  // when it is registered (pqSNRLandscapeBehavior::onComparisonAdded).
  comparison->SetAnnotation(pqReferenceComparisonConfiguredAnnotation, "1");
  comparison->UpdateVTKObjects();
  this->Pending = comparison;
  auto* local = vtkPrecisionReferenceComparison::SafeDownCast(comparison->GetClientSideObject());
  auto* upstream = vtkAlgorithm::SafeDownCast(port->getSource()->getProxy()->GetClientSideObject());
  vtkImageData* volume =
    upstream ? vtkImageData::SafeDownCast(upstream->GetOutputDataObject(port->getPortNumber())) : nullptr;
  if (!local || !volume)
  {
    // A remote server renders it in the pipeline, where the data is
    // (finish(), at the first poll).
    return QString();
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
  for (vtkObject* o :
    { static_cast<vtkObject*>(this->Prerender), static_cast<vtkObject*>(this->Prerender->GetExecutive()) })
  {
    o->AddObserver(vtkCommand::ErrorEvent, quiet);
    o->AddObserver(vtkCommand::WarningEvent, quiet);
  }
  vtkPrecisionReferenceComparison* job = this->Prerender;
  this->Worker = std::async(std::launch::async, [job]() {
    job->Update();
    return std::string(job->GetLastError());
  });
  return QString();
}

pqPrecisionJob::States pqPrecisionCompareJob::poll()
{
  if (!this->Worker.valid())
  {
    // Remote: rendered in the pipeline when finish() shows it.
    return this->Cancelled ? CANCELLED : DONE;
  }
  if (this->Worker.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
  {
    return RUNNING;
  }
  const std::string error = this->Worker.get();
  const bool aborted =
    this->Cancelled || this->Prerender->GetAbortExecute() != 0 || error.find("aborted") != std::string::npos;
  this->Prerender = nullptr;
  this->PrerenderVolume = nullptr;
  if (aborted || !error.empty())
  {
    // Nothing was shown: the comparison goes again, and says why.
    this->discard();
    this->Outcome = aborted ? tr("Compare cancelled.") : tr("Compare: %1").arg(error.c_str());
    return aborted ? CANCELLED : FAILED;
  }
  return DONE; // finish() shows it
}

void pqPrecisionCompareJob::finish()
{
  if (this->Pending && !this->Scene.Port())
  {
    this->Outcome = tr("Compare: the volume was deleted meanwhile.");
    return;
  }
  if (this->Pending)
  {
    vtkNew<vtkSMParaViewPipelineController> controller;
    controller->RegisterPipelineProxy(this->Pending);
    this->Comparison =
      pqApplicationCore::instance()->getServerManagerModel()->findItem<pqPipelineSource*>(this->Pending.Get());
    this->Pending = nullptr;
    if (this->Comparison)
    {
      this->Comparison->setModifiedState(pqProxy::UNMODIFIED);
    }
  }
  this->showDifference();
}

void pqPrecisionCompareJob::cancel()
{
  this->Cancelled = true;
  if (this->Prerender)
  {
    this->Prerender->SetAbortExecute(1);
  }
}

QString pqPrecisionCompareJob::progress() const
{
  if (this->Cancelled)
  {
    return tr("Cancelling the comparison...");
  }
  return tr("Rendering the view and its reference at p = 100 in the background...");
}

void pqPrecisionCompareJob::discard()
{
  this->Pending = nullptr; // never registered: nothing to remove from the pipeline
}

void pqPrecisionCompareJob::showDifference()
{
  pqPipelineSource* comparison = this->Comparison;
  pqView* volumeView = this->Scene.View();
  pqOutputPort* port = this->Scene.Port();
  if (!comparison || !volumeView || !port)
  {
    this->Outcome = tr("Compare: the volume or its view was deleted meanwhile.");
    return;
  }
  pqObjectBuilder* builder = pqApplicationCore::instance()->getObjectBuilder();
  pqView* view = builder->createView("RenderView", port->getServer());
  vtkSMViewLayoutProxy* layout = vtkSMViewLayoutProxy::FindLayout(volumeView->getViewProxy());
  const int at = layout ? layout->GetViewLocation(volumeView->getViewProxy()) : -1;
  vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
  if (at >= 0)
  {
    // Below the volume's view, not beside it: the view angle is vertical,
    // so a view made lower keeps the whole volume in sight, where one made
    // narrower clips it at its sides.
    const int first = layout->SplitVertical(at, 0.5);
    layout->AssignView(first + 1, view->getViewProxy());
  }
  else
  {
    controller->AssignViewToLayout(view->getViewProxy());
  }
  controller->Show(vtkSMSourceProxy::SafeDownCast(comparison->getProxy()), 0, view->getViewProxy());
  view->render();
  this->DifferenceView = view;
  // The dock goes on advising on the volume.
  pqActiveObjects::instance().setActiveView(volumeView);
  pqActiveObjects::instance().setActivePort(port);
  pqReferenceComparisonNumbers numbers;
  if (!pqReferenceComparisonResult(comparison, &numbers))
  {
    vtkSMProxy* proxy = comparison->getProxy();
    proxy->UpdatePropertyInformation(proxy->GetProperty("LastError"));
    const QString error = vtkSMPropertyHelper(proxy, "LastError").GetAsString();
    this->Outcome = tr("Compare: %1").arg(error.isEmpty() ? tr("the comparison has no result") : error);
    return;
  }
  vtkSMProxy* proxy = comparison->getProxy();
  proxy->UpdatePropertyInformation(proxy->GetProperty("LastSummary"));
  this->Result =
    tr("%1: %2.").arg(comparison->getSMName()).arg(vtkSMPropertyHelper(proxy, "LastSummary").GetAsString());
  this->Outcome = tr("Compared: the difference image is in %1, below the volume's view.").arg(view->getSMName());
}
