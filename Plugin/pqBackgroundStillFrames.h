/**
 * @class pqBackgroundStillFrames
 * @brief The GUI side of the Precision Volume's background still frames:
 * it turns BackgroundStillFrames on for every representation the GUI
 * shows, polls the views that have one being cast (StillFrameState and
 * StillFrameProgress, two one-property information requests per poll), renders a
 * view when a finished level waits to be drawn, and shows the progress in
 * the status bar with a Cancel button.
 *
 * Not ParaView's own progress bar: in 5.11 pqProgressManager swallows every
 * mouse and key press while it shows progress, and the point of a
 * background frame is that the view stays interactive.
 */
#ifndef pqBackgroundStillFrames_h
#define pqBackgroundStillFrames_h

#include <QObject>
#include <QPointer>
#include <QTimer>

class QLabel;
class QProgressBar;
class QToolButton;
class QWidget;
class pqRepresentation;
class pqView;

class pqBackgroundStillFrames : public QObject
{
  Q_OBJECT
public:
  explicit pqBackgroundStillFrames(QObject* parent = nullptr);
  ~pqBackgroundStillFrames() override;

  void onStartup();
  void onShutdown();

private Q_SLOTS:
  void onRepresentationAdded(pqRepresentation* repr);
  void onViewAdded(pqView* view);
  void poll();
  void cancel();

private:
  void ensureStatusWidget();
  QTimer Poll;
  QPointer<QWidget> Status;
  QPointer<QLabel> Label;
  QPointer<QProgressBar> Bar;
  QPointer<QToolButton> CancelButton;
  // With PDVR_STILL_FRAME_LOG set (GUI tests): one line per poll that saw a
  // frame pending and one when none is left: the progress shown, the time
  // since the last poll (the event loop's longest stall shows there) and
  // the Cancel button's place on the screen.
  void logPoll(int pending, double progress);
  qint64 LastPoll = 0;
  bool LoggedIdle = true;
};

#endif
