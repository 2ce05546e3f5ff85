#include "pqEffectivePrecisionsWidget.h"

#include "pqCoreUtilities.h"
#include "pqPropertyWidgetDecorator.h"
#include "pqProxyWidget.h"
#include "vtkCommand.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"

#include <QFile>
#include <QHBoxLayout>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>
#include <QTimer>

#include <cstdlib>

pqEffectivePrecisionsWidget::pqEffectivePrecisionsWidget(
  vtkSMProxy* proxy, vtkSMProperty* property, QWidget* parent)
  : Superclass(proxy, parent)
{
  this->setProperty(property);
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  this->Text = new QLabel(this);
  this->Text->setObjectName("EffectivePrecisionsText");
  this->Text->setWordWrap(true);
  this->Text->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(this->Text);

  // One information pull per burst of property pushes (a change of Format
  // pushes several), after the burst.
  this->RefreshTimer = new QTimer(this);
  this->RefreshTimer->setSingleShot(true);
  this->RefreshTimer->setInterval(0);
  this->connect(this->RefreshTimer, SIGNAL(timeout()), SLOT(refresh()));
  // UpdatePropertyEvent: a property (exposed ones included) reached the
  // server, so the representation's answer is current.
  pqCoreUtilities::connect(proxy, vtkCommand::UpdatePropertyEvent, this, SLOT(scheduleRefresh()));
  this->scheduleRefresh();

  if (std::getenv("PDVR_PANEL_STATE") && *std::getenv("PDVR_PANEL_STATE"))
  {
    auto* stateTimer = new QTimer(this);
    stateTimer->setInterval(500);
    this->connect(stateTimer, SIGNAL(timeout()), SLOT(writeState()));
    stateTimer->start();
  }
}

pqEffectivePrecisionsWidget::~pqEffectivePrecisionsWidget() = default;

void pqEffectivePrecisionsWidget::scheduleRefresh()
{
  this->RefreshTimer->start();
}

void pqEffectivePrecisionsWidget::refresh()
{
  vtkSMProxy* proxy = this->proxy();
  vtkSMProperty* property = this->property();
  if (!proxy || !property)
  {
    return;
  }
  proxy->UpdatePropertyInformation(property);
  this->Text->setText(QString::fromUtf8(vtkSMPropertyHelper(property).GetAsString(0)));
}

void pqEffectivePrecisionsWidget::writeState()
{
  // So that the test's screenshot shows this part of the panel.
  for (QWidget* p = this->parentWidget(); p; p = p->parentWidget())
  {
    if (auto* scroll = qobject_cast<QScrollArea*>(p))
    {
      scroll->ensureWidgetVisible(this, 0, 40);
      scroll->horizontalScrollBar()->setValue(0); // keep the labels in view
      break;
    }
  }
  QWidget* panel = this->parentWidget();
  while (panel && !qobject_cast<pqProxyWidget*>(panel))
  {
    panel = panel->parentWidget();
  }
  QJsonObject widgets;
  const auto siblings = panel ? panel->findChildren<pqPropertyWidget*>() : QList<pqPropertyWidget*>();
  for (pqPropertyWidget* w : siblings)
  {
    bool decoratorsEnable = true;
    bool decoratorsShow = true;
    for (const pqPropertyWidgetDecorator* d : w->decorators())
    {
      decoratorsEnable = decoratorsEnable && (!d || d->enableWidget());
      decoratorsShow = decoratorsShow && (!d || d->canShowWidget(true));
    }
    QJsonObject o;
    o["enabled"] = w->isEnabled();
    o["visible"] = w->isVisible();
    o["decorators_enable"] = decoratorsEnable;
    o["decorators_show"] = decoratorsShow;
    widgets[w->objectName()] = o;
  }
  QJsonObject state;
  state["effective_precisions"] = this->Text->text();
  state["format"] =
    this->proxy()->GetProperty("Format") ? vtkSMPropertyHelper(this->proxy(), "Format").GetAsInt() : -1;
  state["widgets"] = widgets;
  const QByteArray json = QJsonDocument(state).toJson();
  if (json == this->LastState)
  {
    return;
  }
  const QString path = QString::fromLocal8Bit(std::getenv("PDVR_PANEL_STATE"));
  QFile file(path + ".tmp");
  if (file.open(QIODevice::WriteOnly) && file.write(json) == json.size())
  {
    file.close();
    QFile::remove(path);
    if (QFile::rename(path + ".tmp", path))
    {
      this->LastState = json;
    }
  }
}
