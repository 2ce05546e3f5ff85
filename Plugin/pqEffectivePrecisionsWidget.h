/**
 * @class pqEffectivePrecisionsWidget
 * @brief Read-only panel line with the precision p each of the five stages
 * of a "Precision Volume" computes in ("position 11, ..., compositing 11
 * (fp16)"), from the representation's information-only property
 * EffectivePrecisions, refreshed whenever a property reaches the server.
 *
 * With a test probe (pqTestProbe), the text and the enabled state of every
 * property widget of the same panel (as the panel shows it, and as its
 * decorators decide it, which also covers hidden advanced widgets), with
 * its rectangle on the screen, the panel's visible rectangle and the stock
 * Volume settings' line are its "panel" section, read twice a second, and
 * the panel is scrolled to this line once (for the GUI tests and their
 * screenshots).
 */
#ifndef pqEffectivePrecisionsWidget_h
#define pqEffectivePrecisionsWidget_h

#include "pqPropertyWidget.h"

#include <QJsonObject>

class QLabel;
class QTimer;

class pqEffectivePrecisionsWidget : public pqPropertyWidget
{
  Q_OBJECT
  typedef pqPropertyWidget Superclass;

public:
  pqEffectivePrecisionsWidget(vtkSMProxy* proxy, vtkSMProperty* property, QWidget* parent = nullptr);
  ~pqEffectivePrecisionsWidget() override;

private Q_SLOTS:
  void scheduleRefresh();
  void refresh();
  void writeState(); // the probe's section

private:
  QLabel* Text = nullptr;
  QTimer* RefreshTimer = nullptr;
  QJsonObject State; // what the panel shows, for the test probe
  bool ScrolledIntoView = false;
};

#endif
