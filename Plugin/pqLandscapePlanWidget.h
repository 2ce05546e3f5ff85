/**
 * @class pqLandscapePlanWidget
 * @brief The SNR Error Landscape's panel line saying, before Apply, how many
 * renders the current (not yet applied) settings plan and about how long
 * they take here: the plan is vtkSNRLandscape::PlanRenders on the input's
 * size and type, the time its planned samples at the costs per sample this
 * machine measured once (vtkSNRLandscape::Get*SecondsPerSample, in the
 * background when the panel first opens).
 */
#ifndef pqLandscapePlanWidget_h
#define pqLandscapePlanWidget_h

#include "pqPropertyWidget.h"

#include <future>
#include <utility>

class QLabel;
class QTimer;

class pqLandscapePlanWidget : public pqPropertyWidget
{
  Q_OBJECT
  typedef pqPropertyWidget Superclass;

public:
  pqLandscapePlanWidget(vtkSMProxy* proxy, vtkSMProperty* property, QWidget* parent = nullptr);
  ~pqLandscapePlanWidget() override;

  /** The text for these settings (also for the GUI test's state). */
  QString planText() const;

private Q_SLOTS:
  void scheduleRefresh();
  void refresh();

private:
  QLabel* Text = nullptr;
  QTimer* RefreshTimer = nullptr;
  // Seconds per sample (fast path, MPFR), measured on a worker thread.
  std::shared_future<std::pair<double, double>> Costs;
};

#endif
