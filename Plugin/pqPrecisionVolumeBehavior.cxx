#include "pqPrecisionVolumeBehavior.h"

#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqServerManagerModel.h"
#include "pqView.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkSMProperty.h"
#include "vtkEventQtSlotConnect.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkPVDataSetAttributesInformation.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"

#include <cstring>

pqPrecisionVolumeBehavior::pqPrecisionVolumeBehavior(QObject* parent)
  : QObject(parent)
  , Connections(vtkEventQtSlotConnect::New())
{
}

pqPrecisionVolumeBehavior::~pqPrecisionVolumeBehavior()
{
  this->Connections->Delete();
}

void pqPrecisionVolumeBehavior::onStartup()
{
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  QObject::connect(model, &pqServerManagerModel::representationAdded, this,
    &pqPrecisionVolumeBehavior::onRepresentationAdded);
  for (pqDataRepresentation* r : model->findItems<pqDataRepresentation*>())
  {
    this->onRepresentationAdded(r);
  }
}

void pqPrecisionVolumeBehavior::onShutdown()
{
  this->Connections->Disconnect();
}

void pqPrecisionVolumeBehavior::onRepresentationAdded(pqRepresentation* repr)
{
  auto* data = qobject_cast<pqDataRepresentation*>(repr);
  if (!data || !data->getProxy()->GetProperty("Representation"))
  {
    return;
  }
  this->Connections->Connect(data->getProxy()->GetProperty("Representation"),
    vtkCommand::ModifiedEvent, this,
    SLOT(onRepresentationTypeChanged(vtkObject*, unsigned long, void*)), data);
  if (ApplyVolumeDefaults(data))
  {
    data->renderViewEventually();
  }
}

void pqPrecisionVolumeBehavior::onRepresentationTypeChanged(
  vtkObject*, unsigned long, void* clientData)
{
  auto* data = qobject_cast<pqDataRepresentation*>(static_cast<QObject*>(clientData));
  if (data && ApplyVolumeDefaults(data))
  {
    data->renderViewEventually();
  }
}

bool pqPrecisionVolumeBehavior::ApplyVolumeDefaults(pqDataRepresentation* repr)
{
  vtkSMProxy* proxy = repr->getProxy();
  const char* type = vtkSMPropertyHelper(proxy, "Representation").GetAsString();
  if (!type || std::strcmp(type, RepresentationName()) != 0 ||
    vtkSMPVRepresentationProxy::GetUsingScalarColoring(proxy))
  {
    return false;
  }
  vtkPVDataInformation* info = repr->getInputDataInformation();
  vtkPVDataSetAttributesInformation* points = info ? info->GetPointDataInformation() : nullptr;
  if (!points)
  {
    return false;
  }
  // Prefer the active scalars, else the first single-component array.
  vtkPVArrayInformation* chosen = points->GetAttributeInformation(vtkDataSetAttributes::SCALARS);
  for (int i = 0; !chosen && i < points->GetNumberOfArrays(); ++i)
  {
    vtkPVArrayInformation* a = points->GetArrayInformation(i);
    if (a && a->GetNumberOfComponents() == 1)
    {
      chosen = a;
    }
  }
  if (!chosen || chosen->GetNumberOfComponents() != 1)
  {
    return false;
  }
  vtkSMPVRepresentationProxy::SetScalarColoring(
    proxy, chosen->GetName(), vtkDataObject::POINT);
  vtkSMPVRepresentationProxy::RescaleTransferFunctionToDataRange(proxy, false, true);
  if (pqView* view = repr->getView())
  {
    vtkSMPVRepresentationProxy::SetScalarBarVisibility(proxy, view->getProxy(), true);
  }
  proxy->UpdateVTKObjects();
  return true;
}
