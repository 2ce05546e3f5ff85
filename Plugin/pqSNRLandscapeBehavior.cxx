#include "pqSNRLandscapeBehavior.h"

#include "pqPrecisionTransferFunction.h"

#include "pqApplicationCore.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqServerManagerModel.h"
#include "vtkSMInputProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSourceProxy.h"

#include <cstring>

pqSNRLandscapeBehavior::pqSNRLandscapeBehavior(QObject* parent)
  : QObject(parent)
{
}

pqSNRLandscapeBehavior::~pqSNRLandscapeBehavior() = default;

void pqSNRLandscapeBehavior::onStartup()
{
  QObject::connect(pqApplicationCore::instance()->getServerManagerModel(), &pqServerManagerModel::sourceAdded, this,
    &pqSNRLandscapeBehavior::onSourceAdded);
}

void pqSNRLandscapeBehavior::onShutdown() {}

void pqSNRLandscapeBehavior::onSourceAdded(pqPipelineSource* source)
{
  if (!pqApplicationCore::instance()->isLoadingState())
  {
    TakeInputTransferFunction(source);
  }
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
