#include "pqTestProbe.h"

#include "vtkPrecisionVolumeMapper.h"
#include "vtkPrecisionVolumeRepresentation.h"

#include "pqApplicationCore.h"
#include "pqCoreUtilities.h"
#include "pqRepresentation.h"
#include "pqServerManagerModel.h"
#include "vtkCallbackCommand.h"
#include "vtkNew.h"
#include "vtkSMProperty.h"
#include "vtkSMProxy.h"

#include <QAbstractButton>
#include <QComboBox>
#include <QDateTime>
#include <QFile>
#include <QJsonDocument>
#include <QLabel>
#include <QWidget>

#include <cstdio>
#include <cstdlib>

namespace
{
pqTestProbe* TheProbe = nullptr;
bool Looked = false;

// The mapper of a representation of this process that can draw a Precision
// Volume (its sub-proxy's object, whichever type is shown now).
vtkPrecisionVolumeMapper* PrecisionMapperOf(pqRepresentation* repr)
{
  vtkSMProxy* proxy = repr ? repr->getProxy() : nullptr;
  // Its exposed RefusedSettings belongs to the Precision Volume's sub-proxy
  // (GetSubProxy itself is not public in 5.11).
  vtkSMProperty* exposed = proxy ? proxy->GetProperty("RefusedSettings") : nullptr;
  vtkSMProxy* sub = exposed ? exposed->GetParent() : nullptr;
  auto* precision = vtkPrecisionVolumeRepresentation::SafeDownCast(sub ? sub->GetClientSideObject() : nullptr);
  return precision ? precision->GetPrecisionMapper() : nullptr;
}
} // namespace

pqTestProbe* pqTestProbe::instance()
{
  if (!Looked)
  {
    Looked = true;
    const char* path = std::getenv("PDVR_TEST_PROBE");
    if (path && *path && pqApplicationCore::instance())
    {
      TheProbe = new pqTestProbe(QString::fromLocal8Bit(path));
    }
  }
  return TheProbe;
}

pqTestProbe::pqTestProbe(const QString& path)
  : QObject(pqApplicationCore::instance())
  , Path(path)
{
  this->setObjectName("pqTestProbe");
  this->Timer.setObjectName("pdvrTestProbeTimer"); // runs during a landscape (pqLandscapeAbortGate)
  this->Timer.setInterval(250);
  QObject::connect(&this->Timer, &QTimer::timeout, this, &pqTestProbe::write);
  this->Timer.start();
  // Soon after a change, but not more than ten times a second: a write
  // walks the widgets and the logs.
  this->Soon.setSingleShot(true);
  this->Soon.setInterval(100);
  QObject::connect(&this->Soon, &QTimer::timeout, this, &pqTestProbe::write);
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  QObject::connect(model, &pqServerManagerModel::representationAdded, this, &pqTestProbe::onRepresentationAdded);
  for (pqRepresentation* r : model->findItems<pqRepresentation*>())
  {
    this->onRepresentationAdded(r);
  }
}

void pqTestProbe::setSection(const QString& name, QObject* owner, std::function<QJsonObject()> provider)
{
  this->Sections[name] = Section{ owner, std::move(provider) };
  this->changed();
}

void pqTestProbe::watchWidgets(const QStringList& names)
{
  for (const QString& name : names)
  {
    if (!this->Watched.contains(name))
    {
      this->Watched << name;
    }
  }
}

void pqTestProbe::append(const QString& log, const QJsonObject& entry)
{
  QJsonObject stamped = entry;
  stamped["msecs"] = QDateTime::currentMSecsSinceEpoch();
  this->Logs[log].append(stamped);
  this->changed();
}

void pqTestProbe::changed()
{
  if (!this->Soon.isActive())
  {
    this->Soon.start();
  }
}

void pqTestProbe::onRepresentationAdded(pqRepresentation* repr)
{
  // A Precision Volume's mapper exists once its representation does (in
  // this process: the built-in session).
  vtkPrecisionVolumeMapper* mapper = PrecisionMapperOf(repr);
  if (!mapper || this->Observed.contains(mapper))
  {
    return;
  }
  this->Observed.insert(mapper);
  vtkNew<vtkCallbackCommand> frame;
  frame->SetClientData(this);
  frame->SetCallback([](vtkObject*, unsigned long, void* self, void* callData) {
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray(static_cast<const char*>(callData)));
    static_cast<pqTestProbe*>(self)->append("frames", doc.object());
  });
  mapper->AddObserver(vtkPrecisionVolumeMapper::FrameCastEvent, frame);
  // A later mapper may take a deleted one's address.
  vtkNew<vtkCallbackCommand> gone;
  gone->SetClientData(this);
  gone->SetCallback([](vtkObject* caller, unsigned long, void* self, void*) {
    static_cast<pqTestProbe*>(self)->Observed.remove(caller);
  });
  mapper->AddObserver(vtkCommand::DeleteEvent, gone);
}

void pqTestProbe::write()
{
  QJsonObject sections;
  for (auto it = this->Sections.begin(); it != this->Sections.end();)
  {
    if (!it.value().Owner)
    {
      it = this->Sections.erase(it);
      continue;
    }
    sections[it.key()] = it.value().Provider();
    ++it;
  }
  QJsonObject widgets;
  QWidget* main = pqCoreUtilities::mainWidget();
  for (const QString& name : this->Watched)
  {
    // Looked up once (a search of the whole window), then kept; one not
    // there yet (a landscape's plan line) is looked for again every 2 s.
    QPointer<QWidget>& w = this->Widgets[name];
    if (!w && main && (this->Sequence % 8 == 0 || !this->Searched.contains(name)))
    {
      w = main->findChild<QWidget*>(name);
      this->Searched.insert(name);
    }
    if (!w)
    {
      continue;
    }
    const QPoint at = w->mapToGlobal(QPoint(0, 0));
    QString text;
    if (auto* label = qobject_cast<QLabel*>(w))
    {
      text = label->text();
    }
    else if (auto* button = qobject_cast<QAbstractButton*>(w))
    {
      text = button->text();
    }
    else if (auto* combo = qobject_cast<QComboBox*>(w))
    {
      text = combo->currentText();
    }
    // Shown: visible and not scrolled out of its scroll area.
    widgets[name] = QJsonObject{ { "rect", QJsonArray{ at.x(), at.y(), w->width(), w->height() } },
      { "visible", w->isVisible() && !w->visibleRegion().isEmpty() }, { "enabled", w->isEnabled() },
      { "text", text } };
  }
  QJsonObject logs;
  for (auto it = this->Logs.begin(); it != this->Logs.end(); ++it)
  {
    logs[it.key()] = it.value();
  }
  QJsonObject state{ { "sequence", ++this->Sequence }, { "msecs", QDateTime::currentMSecsSinceEpoch() },
    { "sections", sections }, { "widgets", widgets }, { "logs", logs } };
  QFile file(this->Path + ".tmp");
  if (file.open(QIODevice::WriteOnly))
  {
    file.write(QJsonDocument(state).toJson(QJsonDocument::Compact));
    file.close();
    // rename(2) replaces the old state at once: a reader never sees none.
    std::rename((this->Path + ".tmp").toLocal8Bit().constData(), this->Path.toLocal8Bit().constData());
  }
}
