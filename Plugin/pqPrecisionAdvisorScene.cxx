#include "pqPrecisionAdvisorScene.h"
#include "pqPrecisionTransferFunction.h"
#include "pqReferenceComparison.h"

#include "pqDataRepresentation.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqServer.h"
#include "pqView.h"
#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkPrecisionSceneSettings.h"
#include "vtkRenderer.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkPVDataSetAttributesInformation.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMRenderViewProxy.h"

#include <QStringList>

#include <algorithm>
#include <vector>
#include <cstring>

namespace
{
// Locale-free numbers: 'g' with 17 digits round-trips a double.
QString Exact(double v)
{
  return QString::number(v, 'g', 17);
}

QString Triple(const double v[3])
{
  return Exact(v[0]) + "," + Exact(v[1]) + "," + Exact(v[2]);
}

// A key is lines "part\tvalue"; Difference names the parts that differ.
QString Part(const char* name, const QString& value)
{
  return QString::fromLatin1(name) + "\t" + QString(value).replace('\n', ' ') + "\n";
}

QString EnumerationText(vtkSMProxy* p, const char* name)
{
  return p && p->GetProperty(name) ? QString(vtkSMPropertyHelper(p, name).GetAsString()) : QString();
}

int IntOf(vtkSMProxy* p, const char* name, int otherwise)
{
  return p && p->GetProperty(name) ? vtkSMPropertyHelper(p, name).GetAsInt() : otherwise;
}

double DoubleOf(vtkSMProxy* p, const char* name, double otherwise)
{
  return p && p->GetProperty(name) ? vtkSMPropertyHelper(p, name).GetAsDouble() : otherwise;
}

// A repeated property's values (none: no element).
void SetDoubles(vtkSMProxy* proxy, const char* name, const std::vector<double>& values)
{
  vtkSMPropertyHelper helper(proxy, name);
  helper.SetNumberOfElements(0);
  if (!values.empty())
  {
    helper.Set(values.data(), static_cast<unsigned int>(values.size()));
  }
}

// The representation's Shade, material, blend mode, iso-values,
// interpolation and cropping (the planes as ParaView's image volume
// representation makes them: origin + data bounds x scale), and the
// switched-on lights of the view's renderer (its light kit, headlight and
// Light Inspector lights as they are).
void ReadSceneSettings(vtkSMProxy* p, pqDataRepresentation* repr, vtkPrecisionSceneSettings* s)
{
  s->SetShade(IntOf(p, "Shade", 0) != 0);
  s->SetAmbient(DoubleOf(p, "Ambient", 0.1));
  s->SetDiffuse(DoubleOf(p, "Diffuse", 0.7));
  s->SetSpecular(DoubleOf(p, "Specular", 0.2));
  s->SetSpecularPower(DoubleOf(p, "SpecularPower", 10.0));
  const int blend = IntOf(p, "BlendMode", 0);
  s->SetBlendMode(blend);
  s->RemoveAllIsoValues();
  if (blend == 5 && p->GetProperty("IsosurfaceValues"))
  {
    vtkSMPropertyHelper iso(p, "IsosurfaceValues");
    for (unsigned int i = 0; i < iso.GetNumberOfElements(); ++i)
    {
      s->AddIsoValue(iso.GetAsDouble(i));
    }
  }
  // ParaView's Cubic is VTK 9.2's Linear.
  s->SetInterpolationType(IntOf(p, "InterpolationType", 1) == 0 ? 0 : 1);
  s->SetCropping(IntOf(p, "UseCropping", 0) != 0);
  vtkPVDataInformation* info = repr ? repr->getInputDataInformation() : nullptr;
  if (s->GetCropping() && info && p->GetProperty("CroppingOrigin") && p->GetProperty("CroppingScale"))
  {
    double bounds[6], origin[3], scale[3], planes[6];
    info->GetBounds(bounds);
    vtkSMPropertyHelper(p, "CroppingOrigin").Get(origin, 3);
    vtkSMPropertyHelper(p, "CroppingScale").Get(scale, 3);
    for (int i = 0; i < 6; ++i)
    {
      planes[i] = origin[i / 2] + bounds[i] * scale[i / 2];
    }
    s->SetCroppingRegionPlanes(planes);
  }
  s->SetLighting(vtkPrecisionSceneSettings::EXPLICIT);
  s->RemoveAllLights();
  pqView* view = repr ? repr->getView() : nullptr;
  auto* rv = view ? vtkSMRenderViewProxy::SafeDownCast(view->getProxy()) : nullptr;
  vtkRenderer* renderer = rv ? rv->GetRenderer() : nullptr;
  if (renderer && renderer->GetLights())
  {
    vtkCollectionSimpleIterator it;
    renderer->GetLights()->InitTraversal(it);
    while (vtkLight* light = renderer->GetLights()->GetNextLight(it))
    {
      s->AddLightCopy(light); // leaves switched-off lights out
    }
  }
  if (!renderer)
  {
    // No renderer to ask: the headlight a renderer makes.
    s->SetLighting(vtkPrecisionSceneSettings::HEADLIGHT);
  }
  // A view without any light on stays explicit and without lights: a lit
  // study of it is refused by name (GetValidationError), since a render
  // without a view would light it by the headlight.
}
} // namespace

pqPrecisionAdvisorScene pqPrecisionAdvisorScene::Of(pqDataRepresentation* repr)
{
  pqPrecisionAdvisorScene s;
  pqOutputPort* port = repr ? repr->getOutputPortFromInput() : nullptr;
  if (!port || !port->getSource())
  {
    return s;
  }
  vtkSMProxy* p = repr->getProxy();
  s.Representation = repr;
  const QString type = EnumerationText(p, "Representation");
  s.Kind = type == QLatin1String("Precision Volume") ? PRECISION_VOLUME
    : type == QLatin1String("Volume")                ? STOCK_VOLUME
                                                     : OTHER;
  s.Identity = QString("%1:%2").arg(port->getSource()->getProxy()->GetGlobalIDAsString()).arg(port->getPortNumber());
  s.DataName = port->getSource()->getSMName();
  s.Array = p->GetProperty("ColorArrayName")
    ? QString(vtkSMPropertyHelper(p, "ColorArrayName").GetInputArrayNameToProcess())
    : QString();
  if (p->GetProperty("LookupTable"))
  {
    vtkSMProxy* opacity =
      p->GetProperty("ScalarOpacityFunction") ? vtkSMPropertyHelper(p, "ScalarOpacityFunction").GetAsProxy() : nullptr;
    s.TransferFunction = pqPrecisionTransferFunctionJSON(vtkSMPropertyHelper(p, "LookupTable").GetAsProxy(), opacity);
  }
  if (s.Kind == PRECISION_VOLUME)
  {
    s.Quantization = p->GetProperty("Quantization") ? vtkSMPropertyHelper(p, "Quantization").GetAsInt() : 0;
    s.SamplesPerVoxel =
      p->GetProperty("SamplesPerVoxel") ? vtkSMPropertyHelper(p, "SamplesPerVoxel").GetAsDouble() : 2.0;
    // With s = 0 the still frame samples at the stock Volume's distance: the
    // mapper says what that is in samples per voxel for this input.
    if (vtkSMProperty* still = p->GetProperty("StillSamplesPerVoxel"))
    {
      p->UpdatePropertyInformation(still);
      const double stillS = vtkSMPropertyHelper(still).GetAsDouble();
      if (stillS > 0.0)
      {
        s.StockSampling = s.SamplesPerVoxel == 0.0;
        s.SamplesPerVoxel = stillS;
      }
    }
  }
  vtkSMProxy* view = repr->getView() ? repr->getView()->getProxy() : nullptr;
  s.Parallel = view && view->GetProperty("CameraParallelProjection") &&
    vtkSMPropertyHelper(view, "CameraParallelProjection").GetAsInt() != 0;
  if (vtkPVDataInformation* info = repr->getInputDataInformation())
  {
    int ext[6];
    info->GetExtent(ext);
    for (int k = 0; k < 3; ++k)
    {
      s.Dimensions[k] = std::max(0, ext[2 * k + 1] - ext[2 * k] + 1);
    }
    s.RayLength = std::max(s.Dimensions[0], std::max(s.Dimensions[1], s.Dimensions[2]));
  }
  s.RemoteServer = repr->getServer() && repr->getServer()->isRemote();
  if (s.IsVolume() && p->GetProperty("StudyRefusedSettings"))
  {
    p->UpdatePropertyInformation(p->GetProperty("StudyRefusedSettings"));
    s.Refusal = QString::fromUtf8(vtkSMPropertyHelper(p, "StudyRefusedSettings").GetAsString());
  }
  if (s.IsVolume() && p->GetProperty("AuditRefusedSettings"))
  {
    p->UpdatePropertyInformation(p->GetProperty("AuditRefusedSettings"));
    s.AuditRefusal = QString::fromUtf8(vtkSMPropertyHelper(p, "AuditRefusedSettings").GetAsString());
  }
  if (s.IsVolume())
  {
    ReadSceneSettings(p, repr, s.Settings);
  }
  return s;
}

void pqPrecisionAdvisorScene::SetSceneProperties(vtkSMProxy* proxy) const
{
  vtkPrecisionSceneSettings* s = this->Settings;
  vtkSMPropertyHelper(proxy, "Shade").Set(s->GetShade() ? 1 : 0);
  vtkSMPropertyHelper(proxy, "Ambient").Set(s->GetAmbient());
  vtkSMPropertyHelper(proxy, "Diffuse").Set(s->GetDiffuse());
  vtkSMPropertyHelper(proxy, "Specular").Set(s->GetSpecular());
  vtkSMPropertyHelper(proxy, "SpecularPower").Set(s->GetSpecularPower());
  vtkSMPropertyHelper(proxy, "Lighting").Set(s->GetLighting());
  std::vector<double> lights;
  for (int i = 0; i < s->GetNumberOfLights(); ++i)
  {
    double light[18];
    s->GetLight(i, light);
    lights.insert(lights.end(), light, light + 18);
  }
  SetDoubles(proxy, "SceneLights", lights);
  vtkSMPropertyHelper(proxy, "BlendMode").Set(s->GetBlendMode());
  std::vector<double> iso;
  for (int i = 0; i < s->GetNumberOfIsoValues(); ++i)
  {
    iso.push_back(s->GetIsoValue(i));
  }
  SetDoubles(proxy, "IsosurfaceValues", iso);
  vtkSMPropertyHelper(proxy, "InterpolationType").Set(s->GetInterpolationType());
  vtkSMPropertyHelper(proxy, "Cropping").Set(s->GetCropping() ? 1 : 0);
  vtkSMPropertyHelper(proxy, "CroppingRegionPlanes").Set(s->GetCroppingRegionPlanes(), 6);
  vtkSMPropertyHelper(proxy, "CroppingRegionFlags").Set(s->GetCroppingRegionFlags());
  SetDoubles(proxy, "ClippingPlanes", std::vector<double>()); // ParaView's representation has none
}

pqOutputPort* pqPrecisionAdvisorScene::Port() const
{
  return this->Representation ? this->Representation->getOutputPortFromInput() : nullptr;
}

pqView* pqPrecisionAdvisorScene::View() const
{
  return this->Representation ? this->Representation->getView() : nullptr;
}

QString pqPrecisionAdvisorScene::Parts(const char* what) const
{
  // The data's extent and value range too: a source whose properties
  // changed is another data set for a measured result.
  QString data = this->Identity;
  if (this->Representation)
  {
    if (vtkPVDataInformation* info = this->Representation->getInputDataInformation())
    {
      int ext[6];
      info->GetExtent(ext);
      data += QString(" %1 %2 %3 %4 %5 %6").arg(ext[0]).arg(ext[1]).arg(ext[2]).arg(ext[3]).arg(ext[4]).arg(ext[5]);
      vtkPVArrayInformation* array = info->GetPointDataInformation()->GetArrayInformation(this->Array.toUtf8().constData());
      if (array)
      {
        data += " " + Exact(array->GetComponentRange(0)[0]) + " " + Exact(array->GetComponentRange(0)[1]);
      }
    }
  }
  QString text = Part("the data set", std::strcmp(what, "fit") == 0 ? this->Identity : data) +
    Part("the scalar array", this->Array) + Part("the transfer function", this->TransferFunction) +
    Part("the quantization q", QString::number(this->Quantization)) +
    Part("the camera kind", this->Parallel ? "parallel" : "perspective") +
    Part("the lighting, blend mode, interpolation or region", QString::fromUtf8(this->Settings->GetKeyText(nullptr)));
  return text;
}

QString pqPrecisionAdvisorScene::FitKey() const
{
  return this->Parts("fit");
}

QString pqPrecisionAdvisorScene::CameraText() const
{
  pqView* view = this->View();
  auto* rv = view ? vtkSMRenderViewProxy::SafeDownCast(view->getProxy()) : nullptr;
  vtkCamera* camera = rv ? rv->GetActiveCamera() : nullptr;
  if (!camera)
  {
    return QString();
  }
  int size[2] = { 0, 0 };
  vtkSMPropertyHelper(rv, "ViewSize").Get(size, 2);
  return Part("the camera", Triple(camera->GetPosition()) + " " + Triple(camera->GetFocalPoint()) + " " +
                Triple(camera->GetViewUp()) + " " + Exact(camera->GetViewAngle()) + " " +
                Exact(camera->GetParallelScale())) +
    Part("the view's size", QString("%1 x %2").arg(size[0]).arg(size[1]));
}

QString pqPrecisionAdvisorScene::ComparisonKey() const
{
  vtkSMProxy* p = this->Representation ? this->Representation->getProxy() : nullptr;
  return this->Parts("result") + Part("the representation's numerics", pqComparedSettingsText(p)) + this->CameraText();
}

QString pqPrecisionAdvisorScene::AuditKey(int longestSide) const
{
  vtkSMProxy* p = this->Representation ? this->Representation->getProxy() : nullptr;
  const QString unit = p && p->GetProperty("ScalarOpacityUnitDistance")
    ? Exact(vtkSMPropertyHelper(p, "ScalarOpacityUnitDistance").GetAsDouble())
    : QString();
  return this->Parts("result") + Part("the volume rendering mode", EnumerationText(p, "VolumeRenderingMode")) +
    Part("the unit distance", unit) + Part("the refused settings", this->AuditRefusal) + this->CameraText() +
    Part("the audit's image size", QString::number(longestSide));
}

QString pqPrecisionAdvisorScene::OutcomeKey() const
{
  return this->Parts("result") + Part("the representation", QString::number(this->Kind)) +
    Part("the refused settings", this->Refusal + "\n" + this->AuditRefusal);
}

QString pqPrecisionAdvisorScene::Difference(const QString& was, const QString& now)
{
  auto parse = [](const QString& key) {
    QStringList names, values;
    for (const QString& line : key.split('\n', Qt::SkipEmptyParts))
    {
      const int tab = line.indexOf('\t');
      names << line.left(tab);
      values << line.mid(tab + 1);
    }
    return std::make_pair(names, values);
  };
  const auto a = parse(was), b = parse(now);
  QStringList changed;
  for (int i = 0; i < a.first.size(); ++i)
  {
    const int j = b.first.indexOf(a.first[i]);
    if (j < 0 || b.second[j] != a.second[i])
    {
      changed << a.first[i];
    }
  }
  if (changed.size() > 1)
  {
    const QString last = changed.takeLast();
    return changed.join(", ") + " and " + last;
  }
  return changed.join(QString());
}
