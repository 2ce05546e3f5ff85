#include "pqPrecisionAdvisorModel.h"

#include "vtkPrecisionAdvisor.h"
#include "vtkPrecisionErrorModel.h"

#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqServer.h"
#include "pqServerManagerModel.h"
#include "pqView.h"
#include "vtkCommand.h"
#include "vtkEventQtSlotConnect.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSourceProxy.h"

#include <algorithm>
#include <cmath>

pqPrecisionAdvisorModel::pqPrecisionAdvisorModel(QObject* parent)
  : QObject(parent)
  , Advisor(vtkPrecisionAdvisor::New())
  , Links(vtkEventQtSlotConnect::New())
{
  this->Soon.setSingleShot(true);
  this->Soon.setInterval(0);
  QObject::connect(&this->Soon, &QTimer::timeout, this, &pqPrecisionAdvisorModel::refresh);
  // The descriptors wait until the transfer function stops changing (a
  // dragged node changes it many times a second).
  this->DescriptorsDelay.setSingleShot(true);
  this->DescriptorsDelay.setInterval(250);
  QObject::connect(&this->DescriptorsDelay, &QTimer::timeout, this, &pqPrecisionAdvisorModel::requestDescriptors);
  this->DescriptorsPoll.setInterval(100);
  QObject::connect(&this->DescriptorsPoll, &QTimer::timeout, this, &pqPrecisionAdvisorModel::pollDescriptors);
  pqServerManagerModel* sm = pqApplicationCore::instance()->getServerManagerModel();
  QObject::connect(sm, &pqServerManagerModel::sourceRemoved, this, &pqPrecisionAdvisorModel::forgetSource);
  QObject::connect(sm, &pqServerManagerModel::serverRemoved, this, &pqPrecisionAdvisorModel::forgetAll);
}

pqPrecisionAdvisorModel::~pqPrecisionAdvisorModel()
{
  this->Links->Delete();
  this->Advisor->Delete(); // cancels and joins a running fit
}

vtkPrecisionErrorModel* pqPrecisionAdvisorModel::model() const
{
  vtkPrecisionErrorModel* m = this->Advisor->GetModel();
  if (this->Scene.RayLength > 0)
  {
    m->SetRayLength(this->Scene.RayLength);
  }
  return m;
}

void pqPrecisionAdvisorModel::setRepresentation(pqDataRepresentation* repr)
{
  this->Representation = repr;
  this->refresh();
}

void pqPrecisionAdvisorModel::propertyModified(vtkObject* caller, unsigned long, void*, void* name)
{
  // Reading an information property (the refused settings, the lowest
  // precision) modifies it: that is no change of the scene, and taking it
  // for one re-read the scene for ever.
  auto* proxy = vtkSMProxy::SafeDownCast(caller);
  vtkSMProperty* prop = proxy && name ? proxy->GetProperty(static_cast<const char*>(name)) : nullptr;
  if (prop && prop->GetInformationOnly())
  {
    return;
  }
  this->refreshSoon();
}

void pqPrecisionAdvisorModel::refreshSoon()
{
  if (!this->Soon.isActive())
  {
    this->Soon.start();
  }
}

// Re-read on any change of the representation (s, format, array, q), its
// colour map and opacity function and its view (camera, size).
void pqPrecisionAdvisorModel::linkProxies()
{
  pqDataRepresentation* repr = this->Representation;
  vtkSMProxy* want[4] = { nullptr, nullptr, nullptr, nullptr };
  if (repr && repr->getProxy())
  {
    vtkSMProxy* p = repr->getProxy();
    want[0] = p;
    want[1] = p->GetProperty("LookupTable") ? vtkSMPropertyHelper(p, "LookupTable").GetAsProxy() : nullptr;
    want[2] =
      p->GetProperty("ScalarOpacityFunction") ? vtkSMPropertyHelper(p, "ScalarOpacityFunction").GetAsProxy() : nullptr;
    want[3] = repr->getView() ? repr->getView()->getProxy() : nullptr;
  }
  if (std::equal(want, want + 4, this->Linked))
  {
    return;
  }
  this->Links->Disconnect();
  for (int i = 0; i < 4; ++i)
  {
    this->Linked[i] = want[i];
    if (want[i])
    {
      this->Links->Connect(want[i], vtkCommand::PropertyModifiedEvent, this,
        SLOT(propertyModified(vtkObject*, unsigned long, void*, void*)));
    }
  }
  // Camera moves (the comparison's and audit's camera) show after renders;
  // a source's new data after its update.
  if (repr && repr->getView())
  {
    QObject::connect(repr->getView(), &pqView::endRender, this, &pqPrecisionAdvisorModel::refreshSoon,
      Qt::UniqueConnection);
  }
  pqOutputPort* port = repr ? repr->getOutputPortFromInput() : nullptr;
  pqPipelineSource* source = port ? port->getSource() : nullptr;
  if (source != this->Source)
  {
    if (this->Source)
    {
      QObject::disconnect(this->Source, nullptr, this, nullptr);
    }
    this->Source = source;
    if (source)
    {
      QObject::connect(source, QOverload<pqPipelineSource*>::of(&pqPipelineSource::dataUpdated), this,
        &pqPrecisionAdvisorModel::refreshSoon);
    }
  }
}

void pqPrecisionAdvisorModel::refresh()
{
  this->linkProxies();
  const QString descriptorsBefore = this->Scene.Identity + "\n" + this->Scene.Array + "\n" + this->Scene.TransferFunction;
  this->Scene = pqPrecisionAdvisorScene::Of(this->Representation);
  const pqPrecisionAdvisorScene& s = this->Scene;
  this->Advisor->SetScene(s.Identity.toUtf8().constData(), s.DataName.toUtf8().constData(),
    s.Array.toUtf8().constData(), s.TransferFunction.toUtf8().constData(), s.Quantization, s.Parallel);
  this->Advisor->SetSceneSettings(s.Settings);
  // The descriptors of the new data, array or transfer function.
  const QString descriptorsNow = s.Identity + "\n" + s.Array + "\n" + s.TransferFunction;
  if (s.Kind == pqPrecisionAdvisorScene::NONE || s.TransferFunction.isEmpty())
  {
    this->DescriptorsState.clear();
    this->DescriptorsDelay.stop();
  }
  else if (descriptorsNow == this->DescriptorsKey)
  {
    // Known, or failed for this scene (the state says why): not again.
  }
  else if (descriptorsNow != descriptorsBefore || (!this->DescriptorsDelay.isActive() && !this->DescriptorsPoll.isActive()))
  {
    // (Re)started while the scene changes: computed once it stops.
    this->DescriptorsState = "computing";
    this->DescriptorsDelay.start();
  }
  // The uncertainty follows the form and kind of model in use: its
  // validated error on held-out scenes (docs/models.md), rounded up.
  const int state = this->Advisor->GetModelState();
  const double validated = std::ceil(this->model()->GetValidatedError() * 10.0) / 10.0;
  const std::string kind = this->model()->GetKind();
  const int stateKey = state * 16 + (kind == "descriptor" ? 1 : 0) + (this->modelForm() == "paper" ? 2 : 0);
  if (stateKey != this->LastState)
  {
    this->Uncertainty = validated;
    this->LastState = stateKey;
  }
  Q_EMIT this->changed();
}

void pqPrecisionAdvisorModel::setTarget(double db)
{
  if (db != this->Target)
  {
    this->Target = db;
    Q_EMIT this->changed();
  }
}

void pqPrecisionAdvisorModel::setUncertainty(double db)
{
  if (db != this->Uncertainty)
  {
    this->Uncertainty = db;
    Q_EMIT this->changed();
  }
}

QString pqPrecisionAdvisorModel::modelForm() const
{
  return QString::fromUtf8(this->Advisor->GetModelForm());
}

bool pqPrecisionAdvisorModel::setModelForm(const QString& form)
{
  if (!this->Advisor->SetModelForm(form.toUtf8().constData()))
  {
    return false;
  }
  this->refresh();
  return true;
}

void pqPrecisionAdvisorModel::useMeanModel()
{
  this->Advisor->UseMeanModel();
  this->refresh();
}

bool pqPrecisionAdvisorModel::loadModel(const QString& path, QString* error)
{
  if (!this->Advisor->LoadModel(path.toUtf8().constData()))
  {
    *error = this->Advisor->GetLastError();
    return false;
  }
  this->refresh();
  return true;
}

void pqPrecisionAdvisorModel::requestDescriptors()
{
  const pqPrecisionAdvisorScene& s = this->Scene;
  pqOutputPort* port = s.Port();
  if (!port || s.TransferFunction.isEmpty() || s.Array.isEmpty())
  {
    this->DescriptorsState.clear();
    return;
  }
  if (this->DescriptorsPoll.isActive())
  {
    this->DescriptorsDelay.start(); // one at a time: again when this one is in
    return;
  }
  // Where the data is: a helper proxy on the data's server (this process
  // with the built-in one), not registered, polled through its information.
  auto* helper = vtkSMSourceProxy::SafeDownCast(
    port->getServer()->proxyManager()->NewProxy("precision_dvr_helpers", "SceneDescriptors"));
  if (!helper)
  {
    this->DescriptorsState = tr("the server has no PrecisionDVR plugin");
    Q_EMIT this->changed();
    return;
  }
  this->Descriptors.TakeReference(helper);
  vtkSMPropertyHelper(helper, "Input").Set(port->getSource()->getProxy(), port->getPortNumber());
  vtkSMPropertyHelper(helper, "ArrayName").Set(s.Array.toUtf8().constData());
  vtkSMPropertyHelper(helper, "TransferFunctionJSON").Set(s.TransferFunction.toUtf8().constData());
  helper->UpdateVTKObjects();
  helper->InvokeCommand("StartCompute");
  this->DescriptorsWanted = s.Identity + "\n" + s.Array + "\n" + s.TransferFunction;
  this->DescriptorsPoll.start();
  this->pollDescriptors();
}

void pqPrecisionAdvisorModel::pollDescriptors()
{
  vtkSMSourceProxy* helper = this->Descriptors;
  if (!helper)
  {
    this->DescriptorsPoll.stop();
    return;
  }
  helper->UpdatePropertyInformation(helper->GetProperty("State"));
  const int state = vtkSMPropertyHelper(helper, "State").GetAsInt();
  if (state == 1)
  {
    return;
  }
  this->DescriptorsPoll.stop();
  helper->UpdatePropertyInformation();
  const QString now = this->Scene.Identity + "\n" + this->Scene.Array + "\n" + this->Scene.TransferFunction;
  if (this->DescriptorsWanted != now)
  {
    return; // another scene's: the delay timer asks for this one's
  }
  if (state == 2)
  {
    this->Advisor->SetSceneDescriptors(vtkSMPropertyHelper(helper, "DescriptorsJSON").GetAsString());
    this->DescriptorsKey = now;
    this->DescriptorsState = "known";
  }
  else
  {
    this->Advisor->SetSceneDescriptors("");
    this->DescriptorsKey = now;
    this->DescriptorsState = QString::fromUtf8(vtkSMPropertyHelper(helper, "LastError").GetAsString());
  }
  this->refresh();
}

void pqPrecisionAdvisorModel::setComparison(
  const pqPrecisionAdvisorScene& scene, pqPipelineSource* source, const QString& text)
{
  Comparison c;
  c.Key = scene.ComparisonKey();
  c.DataName = scene.DataName;
  c.Text = text;
  c.Source = source;
  c.HasNumbers = source && pqReferenceComparisonResult(source, &c.Numbers);
  this->Comparisons[scene.Identity] = c;
  if (source)
  {
    // The comparison re-run from its panel (another Format, say): its own
    // numbers, still of the scene it was made for.
    const QString identity = scene.Identity;
    QObject::connect(source, QOverload<pqPipelineSource*>::of(&pqPipelineSource::dataUpdated), this,
      [this, identity](pqPipelineSource* updated) {
        auto it = this->Comparisons.find(identity);
        if (it == this->Comparisons.end() || it->Source != updated)
        {
          return;
        }
        it->HasNumbers = pqReferenceComparisonResult(updated, &it->Numbers);
        vtkSMProxy* proxy = updated->getProxy();
        proxy->UpdatePropertyInformation();
        const QString summary = vtkSMPropertyHelper(proxy, "LastSummary").GetAsString();
        const QString error = vtkSMPropertyHelper(proxy, "LastError").GetAsString();
        it->Text = error.isEmpty() ? tr("%1: %2.").arg(updated->getSMName(), summary)
                                   : tr("%1: %2").arg(updated->getSMName(), error);
        Q_EMIT this->changed();
      });
  }
  Q_EMIT this->changed();
}

const pqPrecisionAdvisorModel::Comparison* pqPrecisionAdvisorModel::comparison(QString* stale) const
{
  auto it = this->Comparisons.find(this->Scene.Identity);
  if (this->Scene.Kind == pqPrecisionAdvisorScene::NONE || it == this->Comparisons.end())
  {
    return nullptr;
  }
  if (stale)
  {
    *stale = pqPrecisionAdvisorScene::Difference(it->Key, this->Scene.ComparisonKey());
  }
  return &it.value();
}

void pqPrecisionAdvisorModel::setAudit(const pqPrecisionAdvisorScene& scene, int longestSide,
  const QJsonObject& record, const QString& text, const QString& folder, bool failed)
{
  Audit a;
  a.Key = scene.AuditKey(longestSide);
  a.Record = record;
  a.Text = text;
  a.Folder = folder;
  a.Failed = failed;
  this->Audits[scene.Identity] = a;
  Q_EMIT this->changed();
}

const pqPrecisionAdvisorModel::Audit* pqPrecisionAdvisorModel::audit(int longestSide, QString* stale) const
{
  auto it = this->Audits.find(this->Scene.Identity);
  if (this->Scene.Kind == pqPrecisionAdvisorScene::NONE || it == this->Audits.end())
  {
    return nullptr;
  }
  if (stale)
  {
    *stale = pqPrecisionAdvisorScene::Difference(it->Key, this->Scene.AuditKey(longestSide));
  }
  return &it.value();
}

void pqPrecisionAdvisorModel::forgetSource(pqPipelineSource* source)
{
  for (int port = 0; source && port < source->getNumberOfOutputPorts(); ++port)
  {
    const QString identity = QString("%1:%2").arg(source->getProxy()->GetGlobalIDAsString()).arg(port);
    this->Advisor->Forget(identity.toUtf8().constData());
    this->Comparisons.remove(identity);
    this->Audits.remove(identity);
  }
  // A deleted comparison's measurement goes with it.
  for (auto it = this->Comparisons.begin(); it != this->Comparisons.end();)
  {
    it = (!it->Source || it->Source == source) ? this->Comparisons.erase(it) : std::next(it);
  }
  this->refreshSoon();
}

void pqPrecisionAdvisorModel::forgetAll()
{
  // Edit > Reset Session and disconnects: the new session's proxies may
  // reuse the old global ids.
  this->Advisor->ForgetAll();
  this->Advisor->SetSceneDescriptors("");
  this->Comparisons.clear();
  this->Audits.clear();
  this->Descriptors = nullptr;
  this->DescriptorsPoll.stop();
  this->DescriptorsKey.clear();
  this->DescriptorsState.clear();
  this->refresh();
}
