// pqPrecisionAdvisorDock's state file (PDVR_ADVISOR_STATE): what the dock
// shows, the fit's progress, the longest event-loop stall during a fit and
// where its buttons are on the screen, as JSON, for the GUI tests
// (Testing/GUI/test_gui.sh, test_gui_advisor.sh). Written atomically.
#include "pqPrecisionAdvisorDock.h"

#include "vtkPrecisionAdvisor.h"
#include "vtkPrecisionErrorModel.h"

#include "pqPrecisionAdvisorChart.h"
#include "pqDataRepresentation.h"
#include "pqPipelineSource.h"
#include "vtkSMSourceProxy.h"

#include <QDoubleSpinBox>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>

#include <cstdlib>

void pqPrecisionAdvisorDock::writeState()
{
  const char* path = std::getenv("PDVR_ADVISOR_STATE");
  if (!path || !*path)
  {
    return;
  }
  vtkPrecisionErrorModel* model = this->Advisor->GetModel();
  QJsonObject o;
  o["scene"] = this->Scene->text();
  o["model_state"] = this->Advisor->GetModelState();
  o["stale_reason"] = QString(this->Advisor->GetStaleReason());
  o["fit_running"] = this->Advisor->IsFitting() || this->RemoteFit != nullptr;
  o["fit_remote"] = this->RemoteFit != nullptr;
  o["fit_points"] = this->RemoteFit ? this->RemotePoints : this->Advisor->GetFitPointsDone();
  o["fit_message"] = this->FitMessage;
  o["fit_button"] = this->Fit->text();
  o["last_fit_seconds"] = this->Advisor->GetLastFitSeconds();
  o["longest_stall_ms"] = this->LongestStallMs;
  // Screen rectangles of the buttons, for tests that click them.
  QJsonObject rects;
  for (QPushButton* b : { this->Fit, this->Cancel, this->Apply, this->Compare, this->Audit, this->AuditCancel })
  {
    const QPoint at = b->mapToGlobal(QPoint(0, 0));
    // Visible: shown, enabled and not scrolled out of the dock.
    const bool shown = b->isVisible() && b->isEnabled() && !b->visibleRegion().isEmpty();
    rects[b->objectName()] = QJsonArray{ at.x(), at.y(), b->width(), b->height(), shown };
  }
  // The chart's page chooser (a combo box), for tests that switch pages.
  if (QWidget* page = this->Chart->findChild<QWidget*>("ChartPage"))
  {
    const QPoint at = page->mapToGlobal(QPoint(0, 0));
    rects["ChartPage"] =
      QJsonArray{ at.x(), at.y(), page->width(), page->height(), page->isVisible() && !page->visibleRegion().isEmpty() };
  }
  o["buttons"] = rects;
  o["model"] = QString(model->GetKind());
  o["model_label"] = this->ModelLabel->text();
  o["images_used"] = model->GetImagesUsed();
  o["samples_per_voxel"] = this->SamplesPerVoxel;
  o["ray_length"] = model->GetRayLength();
  o["target_db"] = this->Target->value();
  o["smallest_p"] = model->GetAdvisedSmallestPrecision();
  o["cheapest"] = QString(model->GetAdvisedCheapestFormat());
  o["ridge_p"] = model->GetAdvisedRidge();
  o["formats"] = this->Table->rowCount();
  o["suggestion"] = this->Suggestion->text();
  o["apply_enabled"] = this->Apply->isEnabled();
  o["transfer_function_json"] = this->transferFunctionJSON();
  o["comparison_result"] = this->ComparisonResult->text();
  o["compare_running"] = this->CompareJob.valid();
  o["compare_stall_ms"] = this->CompareStallMs;
  o["comparison"] = this->Comparison ? this->Comparison->getSMName() : QString();
  // What Apply changed: the representation's format, as its enumeration reads.
  o["representation_format"] = representationFormat(this->Representation);
  o["chart"] = this->Chart->describe();
  QJsonObject costs;
  for (const auto& c : this->Costs)
  {
    costs[QString::fromStdString(c.first)] = c.second;
  }
  o["seconds_per_sample"] = costs;
  o["frame_seconds"] = this->FrameSeconds;
  o["audit"] = this->auditState();
  QFile f(QString(path) + ".tmp");
  if (f.open(QIODevice::WriteOnly))
  {
    f.write(QJsonDocument(o).toJson());
    f.close();
    QFile::remove(path);
    QFile::rename(QString(path) + ".tmp", path);
  }
}
