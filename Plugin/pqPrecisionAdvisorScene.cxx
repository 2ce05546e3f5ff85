#include "pqPrecisionAdvisorScene.h"
#include "pqPrecisionTransferFunction.h"
#include "pqReferenceComparison.h"

#include "pqDataRepresentation.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqServer.h"
#include "pqView.h"
#include "vtkCamera.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkPVDataSetAttributesInformation.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMRenderViewProxy.h"

#include <QStringList>

#include <algorithm>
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
  return s;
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
    Part("the camera kind", this->Parallel ? "parallel" : "perspective");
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
    Part("the unit distance", unit) + Part("the refused settings", this->Refusal) + this->CameraText() +
    Part("the audit's image size", QString::number(longestSide));
}

QString pqPrecisionAdvisorScene::OutcomeKey() const
{
  return this->Parts("result") + Part("the representation", QString::number(this->Kind)) +
    Part("the refused settings", this->Refusal);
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
