#include "pqPrecisionJobController.h"
#include "pqPrecisionJob.h"
#include "pqTestProbe.h"

#include <QJsonObject>

#include <algorithm>

pqPrecisionJobController::pqPrecisionJobController(QObject* parent)
  : QObject(parent)
{
  this->Poll.setInterval(100);
  QObject::connect(&this->Poll, &QTimer::timeout, this, &pqPrecisionJobController::poll);
  this->Heartbeat.setInterval(10);
  QObject::connect(&this->Heartbeat, &QTimer::timeout, this, &pqPrecisionJobController::beat);
}

pqPrecisionJobController::~pqPrecisionJobController()
{
  if (this->Current)
  {
    this->Current->cancel(); // each job's destructor waits for its worker
  }
}

bool pqPrecisionJobController::start(pqPrecisionJob* job)
{
  std::unique_ptr<pqPrecisionJob> owned(job);
  if (this->Current)
  {
    Q_EMIT this->refused(tr("%1 refused: %2 is running. Cancel it, or wait until it ends.")
                           .arg(job->name(), this->Current->name()));
    return false;
  }
  this->Current = std::move(owned);
  this->Cancelling = false;
  this->LongestStallMs = 0.0;
  this->Clock.start();
  const QString why = this->Current->start();
  if (!why.isEmpty())
  {
    this->end(pqPrecisionJob::FAILED);
    return false;
  }
  Q_EMIT this->started(this->Current.get());
  this->poll();
  if (!this->Current)
  {
    return true; // it ended at once
  }
  // Stalls counted from here: what start() set off and the first poll
  // waited for (a remote fit's first answer comes once the server has
  // updated the pipeline that feeds it) and the job's own delay are the
  // start's work, not the run's.
  this->MeasureAfterMs = this->Clock.elapsed() + this->Current->stallMeasureDelayMs();
  this->SinceBeat.start();
  this->Heartbeat.start();
  this->Poll.start();
  return true;
}

void pqPrecisionJobController::cancel()
{
  if (!this->Current || this->Cancelling)
  {
    return;
  }
  this->Cancelling = true;
  this->Current->cancel();
  this->poll();
}

pqPrecisionJob* pqPrecisionJobController::job() const
{
  return this->Current ? this->Current.get() : this->Last.get();
}

double pqPrecisionJobController::seconds() const
{
  return this->Current ? this->Clock.elapsed() / 1000.0 : this->LastSeconds;
}

void pqPrecisionJobController::poll()
{
  if (!this->Current)
  {
    return;
  }
  const int state = this->Current->poll();
  if (state == pqPrecisionJob::RUNNING)
  {
    Q_EMIT this->progressed(this->Current.get());
    return;
  }
  this->end(state);
}

void pqPrecisionJobController::end(int state)
{
  this->Poll.stop();
  this->Heartbeat.stop();
  this->LastSeconds = this->Clock.elapsed() / 1000.0;
  if (state == pqPrecisionJob::DONE)
  {
    this->Current->finish();
  }
  this->Last = std::move(this->Current);
  Q_EMIT this->finished(this->Last.get(), state);
}

void pqPrecisionJobController::beat()
{
  const double gap = static_cast<double>(this->SinceBeat.restart());
  if (this->Clock.elapsed() < this->MeasureAfterMs)
  {
    return;
  }
  const double stall = gap - this->Heartbeat.interval();
  this->LongestStallMs = std::max(this->LongestStallMs, stall);
  if (gap > 50)
  {
    if (pqTestProbe* probe = pqTestProbe::instance())
    {
      probe->append("stalls",
        QJsonObject{ { "job", this->Current ? this->Current->name() : QString() }, { "gap_ms", gap },
          { "at_ms", static_cast<double>(this->Clock.elapsed()) } });
    }
  }
}
