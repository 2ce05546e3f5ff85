#include "pqBackgroundStillFrames.h"
#include "pqTestProbe.h"

#include "pqApplicationCore.h"
#include "pqCoreUtilities.h"
#include "pqRepresentation.h"
#include "pqServerManagerModel.h"
#include "pqView.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"

#include <QDateTime>
#include <QHBoxLayout>
#include <QLabel>
#include <QMainWindow>
#include <QPoint>
#include <QProgressBar>
#include <QRect>
#include <QStatusBar>
#include <QJsonArray>
#include <QJsonObject>
#include <QToolButton>

#include <algorithm>

namespace
{
// The poll interval: short beside a still frame worth casting in the
// background (0.3 s or more), long beside one information round trip.
constexpr int PollMilliseconds = 100;

bool HasBackgroundFrames(vtkSMProxy* proxy)
{
  return proxy && proxy->GetProperty("StillFrameState") && proxy->GetProperty("BackgroundStillFrames");
}

// The representation's state (0 none, 1 being cast, 2 a level waits) and
// progress, fresh from the server: two requests for one property each
// (the proxy's update of all its information would ask each of the
// composite's sub-representations in turn).
int StateOf(vtkSMProxy* proxy, double* progress)
{
  proxy->UpdatePropertyInformation(proxy->GetProperty("StillFrameState"));
  proxy->UpdatePropertyInformation(proxy->GetProperty("StillFrameProgress"));
  *progress = vtkSMPropertyHelper(proxy, "StillFrameProgress").GetAsDouble();
  return vtkSMPropertyHelper(proxy, "StillFrameState").GetAsInt();
}
} // namespace

namespace
{
pqBackgroundStillFrames* TheInstance = nullptr;
}

pqBackgroundStillFrames* pqBackgroundStillFrames::instance()
{
  return TheInstance;
}

bool pqBackgroundStillFrames::previewShown(pqView* view)
{
  return TheInstance && view && TheInstance->Previews.contains(view);
}

pqBackgroundStillFrames::pqBackgroundStillFrames(QObject* parent)
  : QObject(parent)
{
  TheInstance = this;
  this->Poll.setInterval(PollMilliseconds);
  QObject::connect(&this->Poll, &QTimer::timeout, this, &pqBackgroundStillFrames::poll);
}

pqBackgroundStillFrames::~pqBackgroundStillFrames()
{
  if (TheInstance == this)
  {
    TheInstance = nullptr;
  }
}

void pqBackgroundStillFrames::onStartup()
{
  // The test probe (PDVR_TEST_PROBE), made before the first representation
  // so that it observes every Precision Volume's frames.
  if (pqTestProbe* probe = pqTestProbe::instance())
  {
    probe->watchWidgets({ "PrecisionStillFrameCancel", "PrecisionStillFramePreviewNotice" });
  }
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  QObject::connect(model, &pqServerManagerModel::representationAdded, this,
    &pqBackgroundStillFrames::onRepresentationAdded);
  QObject::connect(model, &pqServerManagerModel::viewAdded, this, &pqBackgroundStillFrames::onViewAdded);
  for (pqRepresentation* r : model->findItems<pqRepresentation*>())
  {
    this->onRepresentationAdded(r);
  }
  for (pqView* v : model->findItems<pqView*>())
  {
    this->onViewAdded(v);
  }
}

void pqBackgroundStillFrames::onShutdown()
{
  this->Poll.stop();
}

void pqBackgroundStillFrames::onRepresentationAdded(pqRepresentation* repr)
{
  vtkSMProxy* proxy = repr ? repr->getProxy() : nullptr;
  if (HasBackgroundFrames(proxy))
  {
    vtkSMPropertyHelper(proxy, "BackgroundStillFrames").Set(1);
    proxy->UpdateVTKObjects();
  }
}

void pqBackgroundStillFrames::onViewAdded(pqView* view)
{
  // After every render of a view: a still frame may have gone to a worker,
  // or an exact one replaced a preview.
  QObject::connect(view, &pqView::endRender, this, [this, view]() {
    this->viewRendered(view);
    if (!this->Poll.isActive())
    {
      this->Poll.start();
    }
  });
}

void pqBackgroundStillFrames::poll()
{
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  int pending = 0;
  double progress = 1.0;
  for (pqView* view : model->findItems<pqView*>())
  {
    bool draw = false, casting = false;
    for (pqRepresentation* r : view->getRepresentations())
    {
      vtkSMProxy* proxy = r->getProxy();
      if (!r->isVisible() || !HasBackgroundFrames(proxy))
      {
        continue;
      }
      double p = 1.0;
      const int state = StateOf(proxy, &p);
      if (state != 0)
      {
        ++pending;
        progress = std::min(progress, p);
      }
      draw = draw || state == 2;
      casting = casting || state == 1;
    }
    // A new still frame is being cast for it (a change since the cancel):
    // the preview is no longer the last word. (A level waiting to be drawn
    // right after a cancel is the preview itself.)
    if (casting && this->Previews.remove(view))
    {
      this->showPreviewNotice();
      Q_EMIT this->previewChanged();
    }
    if (draw)
    {
      view->render(); // the mapper draws the finished level
    }
  }
  this->logPoll(pending, progress);
  if (pending == 0)
  {
    this->Poll.stop();
    if (this->Status)
    {
      // The preview notice stays while a cancelled frame's preview is shown.
      this->Label->hide();
      this->Bar->hide();
      this->CancelButton->hide();
      this->Status->setVisible(!this->Previews.isEmpty());
    }
    return;
  }
  this->ensureStatusWidget();
  if (this->Status)
  {
    this->Bar->setValue(static_cast<int>(100.0 * progress));
    for (QWidget* w : { static_cast<QWidget*>(this->Label), static_cast<QWidget*>(this->Bar),
           static_cast<QWidget*>(this->CancelButton) })
    {
      w->show();
    }
    this->Status->show();
  }
}

void pqBackgroundStillFrames::cancel()
{
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  for (pqRepresentation* r : model->findItems<pqRepresentation*>())
  {
    vtkSMProxy* proxy = r->getProxy();
    if (!HasBackgroundFrames(proxy) || !proxy->GetProperty("CancelStillFrame") || !r->getView())
    {
      continue;
    }
    double progress = 1.0;
    const bool pending = r->isVisible() && StateOf(proxy, &progress) != 0;
    proxy->InvokeCommand("CancelStillFrame");
    if (pending)
    {
      // The view keeps the best level it finished: a preview until an
      // exact still frame of it is drawn (its seconds change then).
      this->Previews[r->getView()] = exactFrameMark(r->getView());
    }
    r->getView()->render(); // draws the best level the frame finished
  }
  this->showPreviewNotice();
  Q_EMIT this->previewChanged();
  this->poll();
}

QString pqBackgroundStillFrames::exactFrameMark(pqView* view)
{
  QStringList marks;
  for (pqRepresentation* r : view ? view->getRepresentations() : QList<pqRepresentation*>())
  {
    vtkSMProxy* proxy = r->getProxy();
    if (r->isVisible() && proxy && proxy->GetProperty("LastStillFrameSeconds"))
    {
      proxy->UpdatePropertyInformation(proxy->GetProperty("LastStillFrameSeconds"));
      marks << QString::number(vtkSMPropertyHelper(proxy, "LastStillFrameSeconds").GetAsDouble(), 'g', 17);
    }
  }
  return marks.join(' ');
}

void pqBackgroundStillFrames::viewRendered(pqView* view)
{
  auto it = this->Previews.find(view);
  if (it == this->Previews.end() || exactFrameMark(view) == it.value())
  {
    return;
  }
  // An exact still frame was drawn since the cancel (a change that cast
  // one in the render, say): the view shows it, not the preview.
  this->Previews.erase(it);
  this->showPreviewNotice();
  Q_EMIT this->previewChanged();
}

void pqBackgroundStillFrames::showPreviewNotice()
{
  for (auto it = this->Previews.begin(); it != this->Previews.end();)
  {
    it = it.key() ? std::next(it) : this->Previews.erase(it);
  }
  this->ensureStatusWidget();
  if (!this->PreviewNotice)
  {
    return;
  }
  const bool shown = !this->Previews.isEmpty();
  this->PreviewNotice->setVisible(shown);
  if (shown)
  {
    this->Status->show();
  }
}

void pqBackgroundStillFrames::ensureStatusWidget()
{
  if (this->Status)
  {
    return;
  }
  auto* window = qobject_cast<QMainWindow*>(pqCoreUtilities::mainWidget());
  if (!window)
  {
    return;
  }
  this->Status = new QWidget(window);
  this->Status->setObjectName("PrecisionStillFrameProgress");
  auto* layout = new QHBoxLayout(this->Status);
  layout->setContentsMargins(0, 0, 0, 0);
  this->Label = new QLabel("Precision Volume: exact still frame", this->Status);
  this->Bar = new QProgressBar(this->Status);
  this->Bar->setRange(0, 100);
  this->Bar->setMaximumWidth(160);
  this->CancelButton = new QToolButton(this->Status);
  this->CancelButton->setObjectName("PrecisionStillFrameCancel");
  this->CancelButton->setText("Cancel");
  this->CancelButton->setToolTip(
    "Stop casting the exact still frame; the preview stays on screen until the next change");
  // Short: the status bar's widgets set the window's least width (a whole
  // sentence here widened the window past the screen). The why in its tip.
  this->PreviewNotice = new QLabel("Preview, not the exact image", this->Status);
  this->PreviewNotice->setToolTip("The Precision Volume's exact still frame was cancelled: a coarser preview is on "
                                  "screen. The next change of the view casts the exact frame again.");
  this->PreviewNotice->setObjectName("PrecisionStillFramePreviewNotice");
  this->PreviewNotice->setStyleSheet("QLabel { color: #a04000; }");
  this->PreviewNotice->hide();
  layout->addWidget(this->PreviewNotice);
  layout->addWidget(this->Label);
  layout->addWidget(this->Bar);
  layout->addWidget(this->CancelButton);
  QObject::connect(this->CancelButton, &QToolButton::clicked, this, &pqBackgroundStillFrames::cancel);
  window->statusBar()->addPermanentWidget(this->Status);
}

void pqBackgroundStillFrames::logPoll(int pending, double progress)
{
  const qint64 now = QDateTime::currentMSecsSinceEpoch();
  const qint64 gap = this->LastPoll > 0 ? now - this->LastPoll : 0;
  this->LastPoll = pending > 0 ? now : 0;
  pqTestProbe* probe = pqTestProbe::instance();
  if (!probe || (pending == 0 && this->LoggedIdle))
  {
    return;
  }
  this->LoggedIdle = pending == 0;
  QRect button;
  bool visible = false;
  if (this->CancelButton)
  {
    button = QRect(this->CancelButton->mapToGlobal(QPoint(0, 0)), this->CancelButton->size());
    visible = this->CancelButton->isVisible();
  }
  probe->append("still_frames",
    QJsonObject{ { "pending", pending }, { "progress_percent", static_cast<int>(100.0 * progress) },
      { "poll_msecs", now }, { "gap_msecs", gap },
      { "cancel", QJsonArray{ button.x(), button.y(), button.width(), button.height(), visible ? 1 : 0 } },
      { "preview_shown", !this->Previews.isEmpty() } });
}
