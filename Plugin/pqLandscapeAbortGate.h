/**
 * @class pqLandscapeAbortGate
 * @brief Makes the status bar's abort button stop an SNR landscape in
 * ParaView 5.11, where nothing else does: 5.11 neither processes events
 * during a filter's run (so no click arrives) nor connects the button's
 * abort signal to anything.
 *
 * During a landscape's run in the GUI's own process (builtin session), at
 * most ten times a second on its progress events, it enables the abort
 * button and lets Qt process events for 20 ms, with an application event
 * filter that drops every user input event (mouse, keys, wheel, touch,
 * drag) except those for the abort button, and holds back timers (one may
 * render a view, which would update the pipeline the run is in): the user
 * can click abort and
 * nothing else, as ParaView 5.12 later did itself. (5.11's progress
 * manager drops presses during progress even on their way to the abort
 * button, at the window: it is told to let them through meanwhile.) Renders stay deferred
 * (pqView::tryRender waits while progress is pending). A click sets the
 * landscape's AbortExecute; it stops after the render in progress.
 */
#ifndef pqLandscapeAbortGate_h
#define pqLandscapeAbortGate_h

#include <QElapsedTimer>
#include <QObject>
#include <QPointer>

class QWidget;
class vtkAlgorithm;
class vtkObject;

class pqLandscapeAbortGate : public QObject
{
  Q_OBJECT
public:
  explicit pqLandscapeAbortGate(QObject* parent = nullptr);
  ~pqLandscapeAbortGate() override;

  /** Watches this landscape's run (its client-side vtkSNRLandscape). */
  void watch(vtkAlgorithm* landscape);

protected:
  bool eventFilter(QObject* receiver, QEvent* event) override;

private Q_SLOTS:
  void onAbortPressed();

private:
  void onStart(vtkObject* caller);
  void onProgress(vtkObject* caller);
  void onEnd(vtkObject* caller);

  vtkAlgorithm* Running = nullptr;
  QPointer<QWidget> AbortButton;
  QElapsedTimer SinceEvents;
  bool InEvents = false;
};

#endif
