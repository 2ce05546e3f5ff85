#include "pqPrecisionTransferFunction.h"

#include "pqActiveObjects.h"
#include "pqDataRepresentation.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqServer.h"
#include "vtkDataSetAttributes.h"
#include "vtkNew.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkPVDataSetAttributesInformation.h"
#include "vtkSMCoreUtilities.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMTransferFunctionManager.h"
#include "vtkSMTransferFunctionProxy.h"

#include "vtk_jsoncpp.h"

#include <string>

QString pqPrecisionTransferFunctionJSON(vtkSMProxy* lut, vtkSMProxy* opacity)
{
  if (!lut)
  {
    return QString();
  }
  Json::Value preset = vtkSMTransferFunctionProxy::GetStateAsPreset(lut);
  if (preset.isNull() || !preset.isObject())
  {
    return QString();
  }
  if (opacity)
  {
    const Json::Value points = vtkSMTransferFunctionProxy::GetStateAsPreset(opacity);
    if (points.isObject() && points.isMember("Points"))
    {
      preset["Points"] = points["Points"];
    }
  }
  // What the view colours with: ParaView's lookup table steps (Discretize,
  // NumberOfTableValues) are not in its presets (vtkPrecisionTransferFunction).
  for (const char* key : { "Discretize", "NumberOfTableValues" })
  {
    if (lut->GetProperty(key))
    {
      preset[key] = vtkSMPropertyHelper(lut, key).GetAsInt();
    }
  }
  preset["Name"] = "from ParaView";
  Json::Value list(Json::arrayValue);
  list.append(preset);
  Json::StreamWriterBuilder writer;
  writer["indentation"] = "";
  return QString::fromStdString(Json::writeString(writer, list));
}

QString pqPrecisionTransferFunctionOf(pqOutputPort* port)
{
  if (!port)
  {
    return QString();
  }
  pqDataRepresentation* repr = port->getRepresentation(pqActiveObjects::instance().activeView());
  vtkSMProxy* shown = repr ? repr->getProxy() : nullptr;
  if (shown && shown->GetProperty("LookupTable") && vtkSMPVRepresentationProxy::GetUsingScalarColoring(shown))
  {
    vtkSMProxy* opacity = shown->GetProperty("ScalarOpacityFunction")
      ? vtkSMPropertyHelper(shown, "ScalarOpacityFunction").GetAsProxy()
      : nullptr;
    return pqPrecisionTransferFunctionJSON(vtkSMPropertyHelper(shown, "LookupTable").GetAsProxy(), opacity);
  }
  vtkPVDataInformation* info = port->getDataInformation();
  vtkPVDataSetAttributesInformation* points = info ? info->GetPointDataInformation() : nullptr;
  vtkPVArrayInformation* scalars = points ? points->GetAttributeInformation(vtkDataSetAttributes::SCALARS) : nullptr;
  if (!scalars || !scalars->GetName() || scalars->GetNumberOfComponents() != 1)
  {
    return QString();
  }
  vtkSMSessionProxyManager* pxm = port->getServer()->proxyManager();
  const std::string registered = vtkSMCoreUtilities::SanitizeName(scalars->GetName()) + ".PVLookupTable";
  const bool existed = pxm->GetProxy("lookup_tables", registered.c_str()) != nullptr;
  vtkNew<vtkSMTransferFunctionManager> manager;
  vtkSMProxy* lut = manager->GetColorTransferFunction(scalars->GetName(), pxm);
  vtkSMProxy* opacity = manager->GetOpacityTransferFunction(scalars->GetName(), pxm);
  if (lut && !existed)
  {
    // A colour map made just now spans its preset's range: fit it to the
    // data, as colouring by the array would.
    double range[2];
    scalars->GetComponentRange(0, range);
    vtkSMTransferFunctionProxy::RescaleTransferFunction(lut, range[0], range[1], false);
    if (opacity)
    {
      vtkSMTransferFunctionProxy::RescaleTransferFunction(opacity, range[0], range[1], false);
    }
  }
  return pqPrecisionTransferFunctionJSON(lut, opacity);
}
