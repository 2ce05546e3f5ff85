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
#include "vtkNew.h"
#include "vtkSMParaViewPipelineControllerWithRendering.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMViewLayoutProxy.h"
#include "vtkSMViewProxy.h"

#include <QLabel>

#include <string>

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
  this->ComparisonResult->setText(tr("Rendering the view at p = 100 for %1...").arg(comparison->getSMName()));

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
