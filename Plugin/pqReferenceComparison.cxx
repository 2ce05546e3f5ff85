#include "pqReferenceComparison.h"
#include "pqPrecisionTransferFunction.h"

#include "pqDataRepresentation.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqView.h"
#include "vtkCamera.h"
#include "vtkDataObject.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkPVDataSetAttributesInformation.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMRenderViewProxy.h"
#include "vtkSMTransferFunctionProxy.h"

#include <algorithm>
#include <cmath>
#include <cstring>

const char* const pqReferenceComparisonXMLName = "PrecisionReferenceComparison";

namespace
{
// The render settings subproxy (PrecisionDVRSettings.xml) of a proxy that
// exposes its properties (the Precision Volume representation, a
// comparison), or nullptr: the proxy that owns its RendererProfile.
vtkSMProxy* RenderSettingsOf(vtkSMProxy* proxy)
{
  vtkSMProperty* exposed = proxy ? proxy->GetProperty("RendererProfile") : nullptr;
  vtkSMProxy* owner = exposed ? exposed->GetParent() : nullptr;
  return owner && owner->GetXMLGroup() && std::strcmp(owner->GetXMLGroup(), "precisiondvr_settings") == 0
    ? owner
    : nullptr;
}

bool FieldValue(vtkPVDataInformation* info, const char* name, double* value)
{
  vtkPVDataSetAttributesInformation* field = info ? info->GetFieldDataInformation() : nullptr;
  vtkPVArrayInformation* array = field ? field->GetArrayInformation(name) : nullptr;
  if (!array || array->GetNumberOfTuples() != 1)
  {
    return false;
  }
  *value = array->GetComponentRange(0)[0];
  return true;
}

QString Decibels(double v)
{
  return std::isinf(v) ? QString(v > 0 ? "+inf" : "-inf") : QString::number(v, 'f', 1);
}
} // namespace

QString pqConfigureReferenceComparison(vtkSMProxy* comparison, pqDataRepresentation* shown)
{
  vtkSMProxy* repr = shown ? shown->getProxy() : nullptr;
  auto* view = shown && shown->getView() ? vtkSMRenderViewProxy::SafeDownCast(shown->getView()->getProxy()) : nullptr;
  vtkSMProxy* settings = RenderSettingsOf(repr);
  vtkSMProxy* compared = RenderSettingsOf(comparison);
  if (!compared || !settings || !view)
  {
    return QObject::tr("show the volume as Precision Volume in a render view first");
  }
  // Every render setting, whatever settings there are: the one declaration
  // is the settings proxy (a renderer profile included).
  compared->Copy(settings);
  for (const char* name : { "ScalarOpacityUnitDistance", "Backend", "NumberOfThreads" })
  {
    comparison->GetProperty(name)->Copy(repr->GetProperty(name));
  }
  const char* array = vtkSMPropertyHelper(repr, "ColorArrayName").GetInputArrayNameToProcess();
  if (array && *array)
  {
    vtkSMPropertyHelper(comparison, "SelectInputScalars").SetInputArrayToProcess(vtkDataObject::POINT, array);
  }
  vtkSMProxy* opacity = repr->GetProperty("ScalarOpacityFunction")
    ? vtkSMPropertyHelper(repr, "ScalarOpacityFunction").GetAsProxy()
    : nullptr;
  const QString tf = pqPrecisionTransferFunctionJSON(vtkSMPropertyHelper(repr, "LookupTable").GetAsProxy(), opacity);
  if (tf.isEmpty())
  {
    return QObject::tr("the representation is not coloured by an array");
  }
  vtkSMPropertyHelper(comparison, "TransferFunctionJSON").Set(tf.toUtf8().constData());
  vtkCamera* camera = view->GetActiveCamera();
  vtkSMPropertyHelper(comparison, "UseExplicitCamera").Set(1);
  vtkSMPropertyHelper(comparison, "CameraPosition").Set(camera->GetPosition(), 3);
  vtkSMPropertyHelper(comparison, "CameraFocalPoint").Set(camera->GetFocalPoint(), 3);
  vtkSMPropertyHelper(comparison, "CameraViewUp").Set(camera->GetViewUp(), 3);
  vtkSMPropertyHelper(comparison, "ViewAngle").Set(camera->GetViewAngle());
  vtkSMPropertyHelper(comparison, "ParallelProjection").Set(camera->GetParallelProjection());
  vtkSMPropertyHelper(comparison, "ParallelScale").Set(camera->GetParallelScale());
  int size[2] = { 256, 256 };
  vtkSMPropertyHelper(view, "ViewSize").Get(size, 2);
  const double scale =
    std::min(1.0, static_cast<double>(pqReferenceComparisonLongestSide) / std::max(1, std::max(size[0], size[1])));
  const int pixels[2] = { std::max(1, static_cast<int>(std::lround(size[0] * scale))),
    std::max(1, static_cast<int>(std::lround(size[1] * scale))) };
  vtkSMPropertyHelper(comparison, "ImageSize").Set(pixels, 2);
  comparison->UpdateVTKObjects();
  return QString();
}

bool pqReferenceComparisonResult(pqPipelineSource* comparison, pqReferenceComparisonNumbers* n)
{
  pqOutputPort* port = comparison ? comparison->getOutputPort(0) : nullptr;
  vtkPVDataInformation* info = port ? port->getDataInformation() : nullptr;
  return FieldValue(info, "MeasuredSNR_dB", &n->Measured) && FieldValue(info, "PredictedSNR_dB", &n->Predicted) &&
    FieldValue(info, "Precision", &n->P) && FieldValue(info, "SamplesPerVoxel", &n->S) &&
    FieldValue(info, "ReferenceSamplesPerVoxel", &n->ReferenceS);
}

void pqLabelReferenceComparison(pqDataRepresentation* difference, bool firstShown)
{
  pqOutputPort* port = difference ? difference->getOutputPortFromInput() : nullptr;
  if (!port || port->getPortNumber() != 0 || !difference->getView())
  {
    return;
  }
  vtkSMProxy* proxy = difference->getProxy();
  vtkSMProxy* view = difference->getView()->getProxy();
  if (firstShown)
  {
    vtkSMPVRepresentationProxy::SetScalarColoring(proxy, "Log10Error", vtkDataObject::POINT);
  }
  vtkSMProxy* lut = vtkSMPropertyHelper(proxy, "LookupTable", true).GetAsProxy();
  pqReferenceComparisonNumbers n;
  if (lut && firstShown)
  {
    vtkSMTransferFunctionProxy::ApplyPreset(lut, "Inferno (matplotlib)", true);
    // Exact pixels are -20; the scale starts where errors become visible,
    // and stays there (comparisons of other formats on one scale).
    vtkSMTransferFunctionProxy::RescaleTransferFunction(lut, -8.0, 0.0, false);
    if (lut->GetProperty("AutomaticRescaleRangeMode"))
    {
      vtkSMPropertyHelper(lut, "AutomaticRescaleRangeMode").Set(-1); // never
    }
    lut->UpdateVTKObjects();
    vtkSMPVRepresentationProxy::SetScalarBarVisibility(proxy, view, true);
  }
  if (lut)
  {
    if (vtkSMProxy* bar = vtkSMTransferFunctionProxy::FindScalarBarRepresentation(lut, view))
    {
      const QString title = pqReferenceComparisonResult(port->getSource(), &n)
        ? QObject::tr("log10 |error|: %1 dB measured, %2 dB predicted").arg(Decibels(n.Measured)).arg(Decibels(n.Predicted))
        : QObject::tr("log10 |error| against the reference");
      vtkSMPropertyHelper(bar, "Title").Set(title.toUtf8().constData());
      vtkSMPropertyHelper(bar, "ComponentTitle").Set("");
      bar->UpdateVTKObjects();
    }
  }
  if (firstShown)
  {
    if (view->GetProperty("InteractionMode"))
    {
      vtkSMPropertyHelper(view, "InteractionMode").Set("2D");
    }
    proxy->UpdateVTKObjects();
    view->UpdateVTKObjects();
    difference->getView()->resetDisplay();
  }
  difference->renderViewEventually();
}
