#include "pqSNRLandscapeBehavior.h"
#include "pqTestProbe.h"
#include "pqReferenceComparison.h"

#include "pqLandscapeAbortGate.h"
#include "pqPrecisionTransferFunction.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqCoreUtilities.h"
#include "pqDataRepresentation.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqProxy.h"
#include "pqServerManagerModel.h"
#include "pqView.h"
#include "vtkAlgorithm.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkPVDataSetAttributesInformation.h"
#include "vtkSMInputProperty.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMTransferFunctionProxy.h"

#include <QAbstractButton>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QPointer>
#include <QTimer>
#include <QWidget>

#include <cstdio>
#include <string>
#include <vector>
#include <cstdlib>
#include <cstring>

pqSNRLandscapeBehavior::pqSNRLandscapeBehavior(QObject* parent)
  : QObject(parent)
{
}

pqSNRLandscapeBehavior::~pqSNRLandscapeBehavior() = default;

void pqSNRLandscapeBehavior::onStartup()
{
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  QObject::connect(model, &pqServerManagerModel::sourceAdded, this, &pqSNRLandscapeBehavior::onSourceAdded);
  QObject::connect(
    model, &pqServerManagerModel::representationAdded, this, &pqSNRLandscapeBehavior::onRepresentationAdded);
  if (pqTestProbe* probe = pqTestProbe::instance())
  {
    // What the landscape GUI test clicks: ParaView's Apply, the status
    // bar's abort button, and the plan line.
    probe->watchWidgets({ "Accept", "AbortButton", "LandscapePlanText" });
  }
}

void pqSNRLandscapeBehavior::onShutdown() {}

void pqSNRLandscapeBehavior::onSourceAdded(pqPipelineSource* source)
{
  if (source && std::strcmp(source->getProxy()->GetXMLName(), pqReferenceComparisonXMLName) == 0)
  {
    this->onComparisonAdded(source);
    return;
  }
  if (!source || std::strcmp(source->getProxy()->GetXMLName(), "SNRLandscape") != 0)
  {
    return;
  }
  if (!pqApplicationCore::instance()->isLoadingState())
  {
    TakeInputTransferFunction(source);
  }
  QObject::connect(source, QOverload<pqPipelineSource*>::of(&pqPipelineSource::dataUpdated), this,
    &pqSNRLandscapeBehavior::onLandscapeUpdated);
  this->watchForAbort(source);
}

void pqSNRLandscapeBehavior::onComparisonAdded(pqPipelineSource* comparison)
{
  // Made from the Filters menu (the dock's Compare does the same): the scene
  // of the input's Precision Volume in the active view, else at least the
  // input's transfer function.
  if (!pqApplicationCore::instance()->isLoadingState())
  {
    vtkSMProxy* proxy = comparison->getProxy();
    auto* input = vtkSMInputProperty::SafeDownCast(proxy->GetProperty("Input"));
    vtkSMProxy* inputProxy = input && input->GetNumberOfProxies() > 0 ? input->GetProxy(0) : nullptr;
    pqPipelineSource* upstream =
      pqApplicationCore::instance()->getServerManagerModel()->findItem<pqPipelineSource*>(inputProxy);
    pqOutputPort* port = upstream
      ? upstream->getOutputPort(static_cast<int>(input->GetOutputPortForConnection(0)))
      : nullptr;
    pqDataRepresentation* shown = port ? port->getRepresentation(pqActiveObjects::instance().activeView()) : nullptr;
    if (!pqConfigureReferenceComparison(proxy, shown).isEmpty())
    {
      const QString json = pqPrecisionTransferFunctionOf(port);
      if (!json.isEmpty())
      {
        vtkSMPropertyHelper(proxy, "TransferFunctionJSON").Set(json.toUtf8().constData());
      }
    }
  }
  QObject::connect(comparison, QOverload<pqPipelineSource*>::of(&pqPipelineSource::dataUpdated), this,
    [](pqPipelineSource* updated) {
      for (pqDataRepresentation* shown : updated->getOutputPort(0)->getRepresentations(nullptr))
      {
        pqLabelReferenceComparison(shown, false);
      }
    });
  this->watchForAbort(comparison);
}

void pqSNRLandscapeBehavior::watchForAbort(pqPipelineSource* source)
{
  // The abort button, for runs in this process (builtin session).
  if (auto* local = vtkAlgorithm::SafeDownCast(source->getProxy()->GetClientSideObject()))
  {
    if (!this->AbortGate)
    {
      this->AbortGate = new pqLandscapeAbortGate(this);
    }
    this->AbortGate->watch(local);
  }
}

void pqSNRLandscapeBehavior::onLandscapeUpdated(pqPipelineSource* source)
{
  // After an abort nothing changed, so Apply would stay greyed: a new run
  // token lights it, and Apply then goes on where the run stopped. Set from
  // the event loop, once the Apply that ran the landscape has returned: the
  // properties panel marks its proxies unmodified when it is done, which
  // would grey Apply again.
  QPointer<pqPipelineSource> later = source;
  QTimer::singleShot(0, this, [later]() {
    if (!later || later->modifiedState() != pqProxy::UNMODIFIED)
    {
      return;
    }
    vtkSMProxy* proxy = later->getProxy();
    proxy->UpdatePropertyInformation(proxy->GetProperty("LastError"));
    const char* error = vtkSMPropertyHelper(proxy, "LastError").GetAsString();
    if (error && std::strncmp(error, "landscape aborted after", 23) == 0)
    {
      vtkSMPropertyHelper(proxy, "RunToken").Set(vtkSMPropertyHelper(proxy, "RunToken").GetAsInt() + 1);
      // A property without a widget does not mark its proxy modified.
      later->setModifiedState(pqProxy::MODIFIED);
    }
  });
}

bool pqSNRLandscapeBehavior::TakeInputTransferFunction(pqPipelineSource* landscape)
{
  vtkSMProxy* proxy = landscape ? landscape->getProxy() : nullptr;
  if (!proxy || std::strcmp(proxy->GetXMLName(), "SNRLandscape") != 0 ||
    !proxy->GetProperty("TransferFunctionJSON") ||
    std::strlen(vtkSMPropertyHelper(proxy, "TransferFunctionJSON").GetAsString()) != 0)
  {
    return false;
  }
  auto* input = vtkSMInputProperty::SafeDownCast(proxy->GetProperty("Input"));
  vtkSMProxy* inputProxy = input && input->GetNumberOfProxies() > 0 ? input->GetProxy(0) : nullptr;
  pqPipelineSource* upstream =
    pqApplicationCore::instance()->getServerManagerModel()->findItem<pqPipelineSource*>(inputProxy);
  pqOutputPort* port = upstream ? upstream->getOutputPort(static_cast<int>(input->GetOutputPortForConnection(0)))
                                : nullptr;
  const QString json = pqPrecisionTransferFunctionOf(port);
  if (json.isEmpty())
  {
    return false;
  }
  vtkSMPropertyHelper(proxy, "TransferFunctionJSON").Set(json.toUtf8().constData());
  vtkSMPropertyHelper(proxy, "NormalizedTransferFunction").Set(0);
  return true;
}

namespace
{
void SetIfPresent(vtkSMProxy* proxy, const char* name, const char* value)
{
  if (proxy->GetProperty(name))
  {
    vtkSMPropertyHelper(proxy, name).Set(value);
  }
}

void SetIfPresent(vtkSMProxy* proxy, const char* name, int value)
{
  if (proxy->GetProperty(name))
  {
    vtkSMPropertyHelper(proxy, name).Set(value);
  }
}
}

void pqSNRLandscapeBehavior::onRepresentationAdded(pqRepresentation* repr)
{
  // After ParaView has given the new representation its own defaults (the
  // chart's series visibility among them).
  QPointer<pqDataRepresentation> later = qobject_cast<pqDataRepresentation*>(repr);
  QTimer::singleShot(0, this, [this, later]() {
    if (later)
    {
      this->labelLandscapeOutput(later);
    }
  });
}

void pqSNRLandscapeBehavior::labelLandscapeOutput(pqDataRepresentation* data)
{
  pqOutputPort* port = data ? data->getOutputPortFromInput() : nullptr;
  vtkSMProxy* producer = port && port->getSource() ? port->getSource()->getProxy() : nullptr;
  if (producer && std::strcmp(producer->GetXMLName(), pqReferenceComparisonXMLName) == 0)
  {
    pqLabelReferenceComparison(data, true);
    return;
  }
  if (!producer || std::strcmp(producer->GetXMLName(), "SNRLandscape") != 0 || !data->getView())
  {
    return;
  }
  vtkSMProxy* proxy = data->getProxy();
  vtkSMProxy* view = data->getView()->getProxy();
  const int kind = vtkSMPropertyHelper(producer, "SweepKind").GetAsInt();
  const char* across = kind == 0 ? "q (bits)" : "s (samples per voxel)";
  switch (port->getPortNumber())
  {
    case 0: // the heat map: SNR_dB over p and s (or q), 2-D, labelled axes
      vtkSMPVRepresentationProxy::SetScalarColoring(proxy, "SNR_dB", vtkDataObject::POINT);
      if (vtkSMProxy* lut = vtkSMPropertyHelper(proxy, "LookupTable", true).GetAsProxy())
      {
        vtkSMTransferFunctionProxy::ApplyPreset(lut, "Viridis (matplotlib)", true);
      }
      vtkSMPVRepresentationProxy::SetScalarBarVisibility(proxy, view, true);
      SetIfPresent(view, "InteractionMode", "2D");
      if (vtkSMProxy* grid = vtkSMPropertyHelper(proxy, "DataAxesGrid", true).GetAsProxy())
      {
        vtkSMPropertyHelper(grid, "GridAxesVisibility").Set(1);
        vtkSMPropertyHelper(grid, "XTitle").Set("p (bits)");
        vtkSMPropertyHelper(grid, "YTitle").Set(across);
        grid->UpdateVTKObjects();
      }
      // The view looked at the volume; the landscape lies in the p-s plane.
      proxy->UpdateVTKObjects();
      view->UpdateVTKObjects();
      data->getView()->resetDisplay();
      break;
    case 4: // the contours over it, in one plain colour
      vtkSMPVRepresentationProxy::SetScalarColoring(proxy, nullptr, vtkDataObject::POINT);
      {
        const double white[3] = { 1, 1, 1 };
        vtkSMPropertyHelper(proxy, "AmbientColor").Set(white, 3);
        vtkSMPropertyHelper(proxy, "DiffuseColor").Set(white, 3);
      }
      SetIfPresent(proxy, "LineWidth", 2);
      break;
    case 3: // SNR against p, one line per s (or q)
      SetIfPresent(proxy, "UseIndexForXAxis", 0);
      SetIfPresent(proxy, "XArrayName", "p");
      if (vtkPVDataInformation* info = port->getDataInformation())
      {
        // Every SNR column a line; p is the axis, not a series.
        vtkPVDataSetAttributesInformation* rows = info->GetRowDataInformation();
        vtkSMPropertyHelper visibility(proxy, "SeriesVisibility", true);
        std::vector<std::string> values;
        for (int i = 0; rows && i < rows->GetNumberOfArrays(); ++i)
        {
          const std::string name = rows->GetArrayInformation(i)->GetName();
          values.push_back(name);
          values.push_back(name == "p" ? "0" : "1");
        }
        if (proxy->GetProperty("SeriesVisibility") && !values.empty())
        {
          visibility.SetNumberOfElements(static_cast<unsigned int>(values.size()));
          for (unsigned int k = 0; k < values.size(); ++k)
          {
            visibility.Set(k, values[k].c_str());
          }
        }
      }
      SetIfPresent(view, "ChartTitle", kind == 0 ? "SNR against p, one line per q" : "SNR against p, one line per s");
      SetIfPresent(view, "BottomAxisTitle", "p (bits)");
      SetIfPresent(view, "LeftAxisTitle", "SNR (dB)");
      break;
    default:
      return;
  }
  proxy->UpdateVTKObjects();
  view->UpdateVTKObjects();
  data->renderViewEventually();
}

