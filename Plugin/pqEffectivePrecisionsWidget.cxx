#include "pqEffectivePrecisionsWidget.h"
#include "pqTestProbe.h"

#include "pqCoreUtilities.h"
#include "pqPropertyWidgetDecorator.h"
#include "pqProxyWidget.h"
#include "vtkCommand.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"

#include <QHBoxLayout>
#include <QJsonArray>
#include <QJsonObject>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>
#include <QTimer>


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

  if (pqTestProbe* probe = pqTestProbe::instance())
  {
    // The panel, for the GUI tests: refreshed twice a second (a decorator
    // hides or shows its siblings without telling this widget).
    auto* stateTimer = new QTimer(this);
    stateTimer->setInterval(500);
    this->connect(stateTimer, SIGNAL(timeout()), SLOT(writeState()));
    stateTimer->start();
    probe->setSection("panel", this, [this]() { return this->State; });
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

namespace
{
// A widget's rectangle on the screen: x, y, width, height.
QJsonArray ScreenRect(const QWidget* w)
{
  const QPoint origin = w->mapToGlobal(QPoint(0, 0));
  return QJsonArray{ origin.x(), origin.y(), w->width(), w->height() };
}
} // namespace

void pqEffectivePrecisionsWidget::writeState()
{
  // So that the test's screenshot shows this part of the panel: once, so
  // that a test may then scroll the panel itself to reach other fields.
  QScrollArea* scroll = nullptr;
  for (QWidget* p = this->parentWidget(); p && !scroll; p = p->parentWidget())
  {
    scroll = qobject_cast<QScrollArea*>(p);
  }
  if (scroll && !this->ScrolledIntoView)
  {
    scroll->ensureWidgetVisible(this, 0, 40);
    scroll->horizontalScrollBar()->setValue(0); // keep the labels in view
    this->ScrolledIntoView = true;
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
    o["rect"] = ScreenRect(w);
    widgets[w->objectName()] = o;
  }
  QJsonObject state;
  state["effective_precisions"] = this->Text->text();
  // What the panel's visible part is, for a test that clicks into it.
  if (scroll)
  {
    state["panel_viewport"] = ScreenRect(scroll->viewport());
  }
  // The stock Volume settings' line (pqStockVolumeSettingsWidget).
  if (const auto* refused = panel ? panel->findChild<QLabel*>("RefusedSettingsText") : nullptr)
  {
    state["refused_settings"] = refused->text();
  }
  state["format"] =
    this->proxy()->GetProperty("Format") ? vtkSMPropertyHelper(this->proxy(), "Format").GetAsInt() : -1;
  state["widgets"] = widgets;
  if (state != this->State)
  {
    this->State = state;
    pqTestProbe::instance()->changed();
  }
}
