/**
 * @class pqPrecisionJob
 * @brief One background job of the advisor dock (Fit, Compare, Audit): it
 * starts, is polled from the GUI's event loop until it ends, and can be
 * cancelled. pqPrecisionJobController runs one at a time.
 *
 * A job never blocks the GUI thread for its work: it runs on a worker
 * thread of this process or where the data is (a server-side proxy
 * polled through information properties).
 */
#ifndef pqPrecisionJob_h
#define pqPrecisionJob_h

#include <QObject>
#include <QString>

class pqPrecisionJob : public QObject
{
  Q_OBJECT
public:
  enum States
  {
    RUNNING,
    DONE,
    FAILED,
    CANCELLED
  };

  using QObject::QObject;
  ~pqPrecisionJob() override = default;

  /** "Fit", "Compare", "Audit": how the dock names it to the user. */
  virtual QString name() const = 0;
  /** Starts it; "" when it runs, else why it cannot. */
  virtual QString start() = 0;
  /** Where it stands (called about ten times a second while it runs). */
  virtual States poll() = 0;
  /** Asks it to stop; poll() then reports CANCELLED (or DONE if it was ahead). */
  virtual void cancel() = 0;
  /**
   * Once poll() said DONE: what the GUI thread does with the result (a
   * comparison's difference view, say). ParaView's own work, not the
   * job's: the event loop's stalls are no longer measured.
   */
  virtual void finish() {}
  /** What it does now, for the status line ("12 images so far."). */
  virtual QString progress() const = 0;
  /** The outcome in words, once it ended (the failure's reason included). */
  virtual QString outcome() const = 0;
  /**
   * How long after the start the event loop's stalls count: work ParaView
   * does for any new pipeline object comes first and is not the job's.
   */
  virtual int stallMeasureDelayMs() const { return 0; }
};

#endif
