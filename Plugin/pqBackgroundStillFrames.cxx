#include "pqBackgroundStillFrames.h"

#include "pqApplicationCore.h"
#include "pqCoreUtilities.h"
#include "pqRepresentation.h"
#include "pqServerManagerModel.h"
#include "pqView.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"

#include <QDateTime>
#include <QFile>
#include <QHBoxLayout>
#include <QLabel>
#include <QMainWindow>
#include <QPoint>
#include <QProgressBar>
#include <QRect>
#include <QStatusBar>
#include <QTextStream>
#include <QToolButton>

#include <algorithm>
#include <cstdlib>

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

pqBackgroundStillFrames::pqBackgroundStillFrames(QObject* parent)
  : QObject(parent)
{
  this->Poll.setInterval(PollMilliseconds);
  QObject::connect(&this->Poll, &QTimer::timeout, this, &pqBackgroundStillFrames::poll);
}

pqBackgroundStillFrames::~pqBackgroundStillFrames() = default;

void pqBackgroundStillFrames::onStartup()
{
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
  // After every render of a view: a still frame may have gone to a worker.
  QObject::connect(view, &pqView::endRender, this, [this]() {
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
    bool draw = false;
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
      this->Status->hide();
    }
    return;
  }
  this->ensureStatusWidget();
  if (this->Status)
  {
    this->Bar->setValue(static_cast<int>(100.0 * progress));
    this->Status->show();
  }
}

void pqBackgroundStillFrames::cancel()
{
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  for (pqRepresentation* r : model->findItems<pqRepresentation*>())
  {
    if (HasBackgroundFrames(r->getProxy()) && r->getProxy()->GetProperty("CancelStillFrame"))
    {
      r->getProxy()->InvokeCommand("CancelStillFrame");
      if (r->getView())
      {
        r->getView()->render(); // draws the best level the frame finished
      }
    }
  }
  this->poll();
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
  const char* path = std::getenv("PDVR_STILL_FRAME_LOG");
  if (!path || !*path || (pending == 0 && this->LoggedIdle))
  {
    return;
  }
  this->LoggedIdle = pending == 0;
  QFile file(QString::fromLocal8Bit(path));
  if (file.open(QIODevice::Append | QIODevice::Text))
  {
    QRect button;
    bool visible = false;
    if (this->CancelButton)
    {
      button = QRect(this->CancelButton->mapToGlobal(QPoint(0, 0)), this->CancelButton->size());
      visible = this->CancelButton->isVisible();
    }
    // QTextStream writes numbers in the C locale.
    QTextStream out(&file);
    out << "{\"pending\": " << pending << ", \"progress_percent\": " << static_cast<int>(100.0 * progress)
        << ", \"msecs\": " << now << ", \"gap_msecs\": " << gap << ", \"cancel\": [" << button.x() << ", "
        << button.y() << ", " << button.width() << ", " << button.height() << ", " << (visible ? 1 : 0)
        << "]}\n";
  }
}
