/**
 * @class pqPrecisionJobController
 * @brief Runs the advisor dock's jobs one at a time, with one progress bar
 * and one Cancel: Cancel always stops the job that is running, whatever it
 * is. A second job asked for while one runs is refused with a message
 * (refused()) until the first ends or is cancelled.
 *
 * While a job runs it polls it ten times a second and measures the GUI's
 * event loop: the longest gap between two beats of a 10 ms timer, less
 * the interval (what a user feels as a frozen GUI); with a test probe,
 * every stall over 50 ms is logged there ("stalls").
 */
#ifndef pqPrecisionJobController_h
#define pqPrecisionJobController_h

#include <QElapsedTimer>
#include <QObject>
#include <QPointer>
#include <QTimer>

#include <memory>

class pqPrecisionJob;

class pqPrecisionJobController : public QObject
{
  Q_OBJECT
public:
  explicit pqPrecisionJobController(QObject* parent = nullptr);
  ~pqPrecisionJobController() override;

  /**
   * Runs job (the controller owns it from now on) unless one runs: then it
   * is refused (refused(), and false). A job that cannot start is
   * finished at once with its reason.
   */
  bool start(pqPrecisionJob* job);
  /** Cancels the running job (no-op when none runs). */
  void cancel();
  bool isRunning() const { return this->Current != nullptr; }
  /** The running job, else the last one (null before any). */
  pqPrecisionJob* job() const;
  /** The longest event-loop stall of the running (or last) job, ms. */
  double longestStallMs() const { return this->LongestStallMs; }
  /** Seconds the running (or last) job has taken. */
  double seconds() const;

Q_SIGNALS:
  void started(pqPrecisionJob* job);
  void progressed(pqPrecisionJob* job);
  /** The job ended (its state: DONE, FAILED or CANCELLED). */
  void finished(pqPrecisionJob* job, int state);
  /** A job asked for while another runs: what the dock says. */
  void refused(const QString& message);

private Q_SLOTS:
  void poll();
  void beat();

private:
  void end(int state);
  std::unique_ptr<pqPrecisionJob> Current;
  std::unique_ptr<pqPrecisionJob> Last;
  QTimer Poll, Heartbeat;
  QElapsedTimer SinceBeat, Clock;
  qint64 MeasureAfterMs = 0;
  double LongestStallMs = 0.0;
  double LastSeconds = 0.0;
  bool Cancelling = false;
};

#endif
