/**
 * @class pqPrecisionCompareJob
 * @brief Compare with Reference: a Precision Reference Comparison of the
 * view as it is (pqReferenceComparison.h), kept in the pipeline, its
 * difference image shown in a view of its own below the volume's.
 *
 * With the built-in server a copy of the comparison renders both images on
 * a worker thread first (a copy of the volume, one core left to the GUI)
 * into this process's render cache; the pipeline's comparison then finds
 * them there and the difference image opens at once. With a remote server
 * it renders there, in the pipeline (the GUI waits, with ParaView's
 * progress bar). The filter joins the pipeline when the difference is
 * ready; Cancel stops the worker and leaves nothing behind.
 */
#ifndef pqPrecisionCompareJob_h
#define pqPrecisionCompareJob_h

#include "pqPrecisionAdvisorScene.h"
#include "pqPrecisionJob.h"

#include "vtkSmartPointer.h"

#include <QPointer>

#include <future>
#include <string>

#include "pqPipelineSource.h" // QPointer members need the whole type
#include "pqView.h"
class vtkImageData;
class vtkSMProxy;
class vtkPrecisionReferenceComparison;

class pqPrecisionCompareJob : public pqPrecisionJob
{
  Q_OBJECT
public:
  /** modelJSON: the model whose prediction the comparison shows beside its measurement. */
  pqPrecisionCompareJob(const pqPrecisionAdvisorScene& scene, const std::string& modelJSON, QObject* parent = nullptr);
  ~pqPrecisionCompareJob() override;

  QString name() const override { return tr("Compare"); }
  QString start() override;
  States poll() override;
  void cancel() override;
  void finish() override;
  QString progress() const override;
  QString outcome() const override { return this->Outcome; }
  int stallMeasureDelayMs() const override { return 300; }

  /** The comparison (once done), and the scene it compares. */
  pqPipelineSource* comparison() const { return this->Comparison; }
  const pqPrecisionAdvisorScene& scene() const { return this->Scene; }
  /** The view it shows the difference image in (once done). */
  pqView* differenceView() const { return this->DifferenceView; }
  /** What it measured, in words (once done). */
  const QString& result() const { return this->Result; }

private:
  void showDifference();
  void discard();
  pqPrecisionAdvisorScene Scene;
  std::string ModelJSON;
  vtkSmartPointer<vtkSMProxy> Pending; // made, configured, not yet registered
  QPointer<pqPipelineSource> Comparison;
  QPointer<pqView> DifferenceView;
  vtkSmartPointer<vtkPrecisionReferenceComparison> Prerender;
  vtkSmartPointer<vtkImageData> PrerenderVolume;
  std::future<std::string> Worker;
  bool Cancelled = false;
  QString Outcome, Result;
  double Seconds = 0.0;
};

#endif
