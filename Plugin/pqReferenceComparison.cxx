#include "pqReferenceComparison.h"
#include "pqPrecisionAdvisorScene.h"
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
#include "vtkSMPropertyIterator.h"
#include "vtkSMStringVectorProperty.h"
#include "vtkSmartPointer.h"
#include "vtkSMProxy.h"
#include "vtkSMRenderViewProxy.h"
#include "vtkSMTransferFunctionProxy.h"
#include "vtkSMEnumerationDomain.h"

#include <QPointer>
#include <QTimer>
#include <QWidget>

#include <QStringList>

#include <algorithm>
#include <cmath>
#include <cstring>

const char* const pqReferenceComparisonXMLName = "PrecisionReferenceComparison";
const char* const pqReferenceComparisonConfiguredAnnotation = "PrecisionDVR.ConfiguredScene";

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

QString pqComparedSettingsText(vtkSMProxy* representation)
{
  // Every render setting, read from the one declaration (the settings
  // proxy, PrecisionDVRSettings.xml), but the ones that change no bit.
  QStringList values;
  vtkSMProxy* settings = RenderSettingsOf(representation);
  if (!settings)
  {
    return QString();
  }
  vtkSmartPointer<vtkSMPropertyIterator> it;
  it.TakeReference(settings->NewPropertyIterator());
  for (it->Begin(); !it->IsAtEnd(); it->Next())
  {
    const char* name = it->GetKey();
    vtkSMProperty* prop = it->GetProperty();
    if (!prop || prop->GetInformationOnly() || std::strcmp(name, "Backend") == 0 ||
      std::strcmp(name, "NumberOfThreads") == 0)
    {
      continue;
    }
    vtkSMPropertyHelper helper(prop);
    QStringList elements;
    for (unsigned int i = 0; i < helper.GetNumberOfElements(); ++i)
    {
      // Strings as they are; numbers with 17 digits: every double reads
      // back exactly, whatever the locale.
      elements << (vtkSMStringVectorProperty::SafeDownCast(prop) ? QString::fromUtf8(helper.GetAsString(i))
                                                                 : QString::number(helper.GetAsDouble(i), 'g', 17));
    }
    values << QString("%1=%2").arg(name, elements.join(','));
  }
  return values.join(' ');
}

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
  // The lighting, blend mode, interpolation and region the view draws.
  pqPrecisionAdvisorScene::Of(shown).SetSceneProperties(comparison);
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

namespace
{
// An enumeration property set by its entry's text ("Any Location").
void SetByText(vtkSMProxy* proxy, const char* name, const char* text)
{
  vtkSMProperty* prop = proxy ? proxy->GetProperty(name) : nullptr;
  auto* domain = prop ? prop->FindDomain<vtkSMEnumerationDomain>() : nullptr;
  for (unsigned int i = 0; domain && i < domain->GetNumberOfEntries(); ++i)
  {
    if (std::strcmp(domain->GetEntryText(i), text) == 0)
    {
      vtkSMPropertyHelper(prop).Set(domain->GetEntryValue(i));
      return;
    }
  }
}

// The difference image framed in the left of its view and the colour
// legend on the right, beside it, never over it: the view's camera looks
// at the image plane from the front (2-D), with the image's height or its
// width (whichever needs more) filling the part of the view left of the
// legend.
void FrameDifference(pqDataRepresentation* difference)
{
  pqView* view = difference ? difference->getView() : nullptr;
  vtkPVDataInformation* info = difference ? difference->getInputDataInformation() : nullptr;
  QWidget* widget = view ? view->widget() : nullptr;
  if (!view || !info || !widget || widget->width() < 2 || widget->height() < 2)
  {
    return;
  }
  double b[6];
  info->GetBounds(b);
  const double w = std::max(b[1] - b[0], 1e-9), h = std::max(b[3] - b[2], 1e-9);
  const double aspect = static_cast<double>(widget->width()) / widget->height();
  // Of the view's width (the rest, some 190 pixels, is the legend's: its
  // title's measured and predicted SNR were cut at 0.84 of a narrow view)
  // and of its height.
  const double imageShare = std::max(0.4, std::min(0.72, 1.0 - 190.0 / widget->width())), heightShare = 0.9;
  const double scale = std::max(h / (2.0 * heightShare), w / (2.0 * imageShare * aspect));
  // The image's centre at the middle of its share of the width.
  const double shift = (0.5 - imageShare / 2.0) * 2.0 * scale * aspect;
  const double focal[3] = { 0.5 * (b[0] + b[1]) + shift, 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double position[3] = { focal[0], focal[1], focal[2] + 10.0 * std::max(w, h) };
  const double up[3] = { 0.0, 1.0, 0.0 };
  vtkSMProxy* v = view->getProxy();
  vtkSMProxy* lut = vtkSMPropertyHelper(difference->getProxy(), "LookupTable", true).GetAsProxy();
  if (vtkSMProxy* bar = lut ? vtkSMTransferFunctionProxy::FindScalarBarRepresentation(lut, v) : nullptr)
  {
    const double at[2] = { imageShare + 40.0 / widget->width(), 0.06 };
    vtkSMPropertyHelper(bar, "Position").Set(at, 2);
    bar->UpdateVTKObjects();
  }
  vtkSMPropertyHelper(v, "CameraParallelProjection").Set(1);
  vtkSMPropertyHelper(v, "CameraFocalPoint").Set(focal, 3);
  vtkSMPropertyHelper(v, "CameraPosition").Set(position, 3);
  vtkSMPropertyHelper(v, "CameraViewUp").Set(up, 3);
  vtkSMPropertyHelper(v, "CameraParallelScale").Set(scale);
  v->UpdateVTKObjects();
  view->render();
}
} // namespace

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
      // A title of three short lines above the bar, which stands at the
      // view's right edge beside the framed image (FrameDifference).
      const QString title = pqReferenceComparisonResult(port->getSource(), &n)
        ? QObject::tr("log10 error\n%1 dB measured\n%2 dB predicted").arg(Decibels(n.Measured)).arg(Decibels(n.Predicted))
        : QObject::tr("log10 error\nagainst the reference");
      vtkSMPropertyHelper(bar, "Title").Set(title.toUtf8().constData());
      vtkSMPropertyHelper(bar, "ComponentTitle").Set("");
      if (firstShown)
      {
        vtkSMPropertyHelper(bar, "AutoOrient").Set(0);
        SetByText(bar, "Orientation", "Vertical");
        SetByText(bar, "WindowLocation", "Any Location");
        vtkSMPropertyHelper(bar, "ScalarBarLength").Set(0.62);
        vtkSMPropertyHelper(bar, "HorizontalTitle").Set(1);
      }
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
    // Framed once the new view has its size on the screen.
    QPointer<pqDataRepresentation> later = difference;
    QTimer::singleShot(0, [later]() { FrameDifference(later); });
  }
  difference->renderViewEventually();
}
