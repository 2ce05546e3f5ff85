/**
 * @class pqPrecisionFrameCosts
 * @brief What the advisor chart's frame-time page needs: the Precision
 * Volume's last exact still frame in seconds (read after each render of its
 * view) and each format's cost per sample on this machine
 * (vtkPrecisionFrameCost: a fixed 32^3 scene at 64 x 64, best of three,
 * measured once per format on a worker thread of one core, so the GUI
 * keeps the others). changed() when either is new.
 */
#ifndef pqPrecisionFrameCosts_h
#define pqPrecisionFrameCosts_h

#include <QObject>
#include <QPointer>
#include <QTimer>

#include <future>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "pqDataRepresentation.h" // QPointer members need the whole type
#include "pqView.h"

class pqPrecisionFrameCosts : public QObject
{
  Q_OBJECT
public:
  explicit pqPrecisionFrameCosts(QObject* parent = nullptr);
  ~pqPrecisionFrameCosts() override;

  /** Follows this Precision Volume's still frames (null: none). */
  void follow(pqDataRepresentation* repr);
  double frameSeconds() const { return this->FrameSeconds; }
  /** Measures the costs of these (cost key, p) not yet measured. */
  void measure(const std::vector<std::pair<std::string, int>>& wanted);
  const std::map<std::string, double>& secondsPerSample() const { return this->Costs; }

Q_SIGNALS:
  void changed();

private Q_SLOTS:
  void frameRendered();
  void poll();

private:
  QPointer<pqDataRepresentation> Representation;
  QPointer<pqView> View;
  double FrameSeconds = 0.0;
  std::map<std::string, double> Costs;
  std::future<std::map<std::string, double>> Job;
  QTimer Poll;
};

#endif
