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
 *
 * After Cancel the view keeps the best level the frame finished, a coarser
 * preview: the status bar then says that the image on screen is a preview,
 * not the exact frame, until that view shows an exact still frame again
 * (the next change casts one); previewShown() tells the advisor dock, whose
 * chart marks its operating point so. With a test probe every poll is
 * logged there ("still_frames").
 */
#ifndef pqBackgroundStillFrames_h
#define pqBackgroundStillFrames_h

#include <QMap>
#include <QObject>
#include <QPointer>
#include <QTimer>

class QLabel;
class QProgressBar;
class QToolButton;
class QWidget;
class pqRepresentation;
#include "pqView.h" // QPointer keys need the whole type

class pqBackgroundStillFrames : public QObject
{
  Q_OBJECT
public:
  explicit pqBackgroundStillFrames(QObject* parent = nullptr);
  ~pqBackgroundStillFrames() override;

  void onStartup();
  void onShutdown();

  /** The one instance (the plugin's auto-start), or null before it starts. */
  static pqBackgroundStillFrames* instance();
  /** Whether the view shows a cancelled still frame's preview. */
  static bool previewShown(pqView* view);

Q_SIGNALS:
  void previewChanged();

private Q_SLOTS:
  void onRepresentationAdded(pqRepresentation* repr);
  void onViewAdded(pqView* view);
  void poll();
  void cancel();
  void viewRendered(pqView* view);

private:
  void ensureStatusWidget();
  void showPreviewNotice();
  // The exact still frame's seconds of the view's Precision Volumes (what
  // changes when an exact frame is drawn).
  static QString exactFrameMark(pqView* view);
  QMap<QPointer<pqView>, QString> Previews; // views showing a preview, and their mark at the cancel
  QTimer Poll;
  QPointer<QWidget> Status;
  QPointer<QLabel> Label;
  QPointer<QProgressBar> Bar;
  QPointer<QToolButton> CancelButton;
  QPointer<QLabel> PreviewNotice;
  // With a test probe: one entry per poll that saw a frame pending and one
  // when none is left: the progress shown, the time since the last poll
  // (the event loop's longest stall shows there) and whether a preview is
  // on screen.
  void logPoll(int pending, double progress);
  qint64 LastPoll = 0;
  bool LoggedIdle = true;
};

#endif
