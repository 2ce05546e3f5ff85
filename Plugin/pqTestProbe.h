/**
 * @class pqTestProbe
 * @brief What the GUI tests read from a running ParaView: one JSON state,
 * written whole (a temporary file renamed) to the path in PDVR_TEST_PROBE
 * four times a second and soon after every change. Without that variable
 * there is no probe (instance() is null) and nothing is recorded.
 *
 * The state has:
 *  - "sections": what the plugin's parts show, each from a provider the
 *    part registered (the advisor dock's "advisor", the Precision Volume
 *    panel's "panel", ...), called on the GUI thread at every write;
 *  - "widgets": for each widget a part asked to be watched (its object
 *    name: ParaView's "Accept" and "AbortButton", the dock's buttons), its
 *    place on the screen, whether it is shown and enabled, and its text;
 *    tests click there with real input events;
 *  - "logs": what happened, in order: "frames" (every image a Precision
 *    Volume mapper of this process cast: vtkPrecisionVolumeMapper's
 *    FrameCastEvent), "still_frames" (the background still frames' polls),
 *    "stalls" (event-loop stalls over 50 ms while a dock job ran).
 * One probe for every hook the tests need, so that the plugin has no other
 * test-only environment variables.
 */
#ifndef pqTestProbe_h
#define pqTestProbe_h

#include <QJsonArray>
#include <QJsonObject>
#include <QMap>
#include <QObject>
#include <QPointer>
#include <QSet>
#include <QStringList>
#include <QTimer>

#include <functional>

class pqRepresentation;
class QWidget;
class vtkObject;

class pqTestProbe : public QObject
{
  Q_OBJECT
public:
  /** The probe (made on first use when PDVR_TEST_PROBE is set), else null. */
  static pqTestProbe* instance();

  /** A section of the state, from provider while owner lives. */
  void setSection(const QString& name, QObject* owner, std::function<QJsonObject()> provider);
  /** Widgets (object names, found under the main window) whose places go into the state. */
  void watchWidgets(const QStringList& names);
  /** An entry appended to a log. */
  void append(const QString& log, const QJsonObject& entry);
  /** A write soon (coalesced with others in the same turn of the event loop). */
  void changed();

private Q_SLOTS:
  void write();
  void onRepresentationAdded(pqRepresentation* repr);

private:
  explicit pqTestProbe(const QString& path);
  void observeMappers();

  struct Section
  {
    QPointer<QObject> Owner;
    std::function<QJsonObject()> Provider;
  };
  QString Path;
  QMap<QString, Section> Sections;
  QStringList Watched;
  QMap<QString, QPointer<QWidget>> Widgets;
  QSet<QString> Searched;
  QMap<QString, QJsonArray> Logs;
  QSet<vtkObject*> Observed;
  QTimer Timer, Soon;
  qint64 Sequence = 0;
};

#endif
