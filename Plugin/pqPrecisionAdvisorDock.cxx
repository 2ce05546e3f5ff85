#include "pqPrecisionAdvisorDock.h"
#include "ui_pqPrecisionAdvisorDock.h"

#include "pqBackgroundStillFrames.h"
#include "pqPrecisionAdvisorChart.h"
#include "pqPrecisionAdvisorModel.h"
#include "pqPrecisionAuditJob.h"
#include "pqPrecisionAuditPanel.h"
#include "pqPrecisionCompareJob.h"
#include "pqPrecisionFitJob.h"
#include "pqPrecisionFrameCosts.h"
#include "pqPrecisionJobController.h"
#include "pqTestProbe.h"

#include "vtkPrecisionAdvisor.h"
#include "vtkPrecisionErrorModel.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqPipelineSource.h"
#include "pqServerManagerModel.h"
#include "pqView.h"
#include "vtkSMEnumerationDomain.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"

#include <QAction>
#include <QFileDialog>
#include <QJsonArray>
#include <QScrollArea>

#include <cmath>

struct pqPrecisionAdvisorDock::UI : public Ui::pqPrecisionAdvisorDock
{
};

namespace
{
// The Precision Volume's Format as its enumeration reads ("fp16", "custom").
QString RepresentationFormat(pqDataRepresentation* repr)
{
  vtkSMProxy* p = repr ? repr->getProxy() : nullptr;
  vtkSMProperty* prop = p ? p->GetProperty("Format") : nullptr;
  auto* domain = prop ? prop->FindDomain<vtkSMEnumerationDomain>() : nullptr;
  const int value = prop ? vtkSMPropertyHelper(prop).GetAsInt() : -1;
  for (unsigned int i = 0; domain && i < domain->GetNumberOfEntries(); ++i)
  {
    if (domain->GetEntryValue(i) == value)
    {
      return QString(domain->GetEntryText(i));
    }
  }
  return QString();
}

const char* const FormNames[] = { "octave", "paper" }; // the ModelForm combo's entries
} // namespace

pqPrecisionAdvisorDock::pqPrecisionAdvisorDock(const QString& title, QWidget* parent)
  : QDockWidget(title, parent)
  , Ui(new UI)
  , Model(new pqPrecisionAdvisorModel(this))
  , Jobs(new pqPrecisionJobController(this))
  , Costs(new pqPrecisionFrameCosts(this))
{
  this->setObjectName("pqPrecisionAdvisorDock");
  this->toggleViewAction()->setObjectName("actionPrecisionAdvisor"); // View > Precision Advisor
  QWidget* body = new QWidget(this);
  this->Ui->setupUi(body);
  // Scrolls rather than squeezes when the window is short: the chart (at
  // the bottom) keeps its height and nothing is drawn over it.
  auto* scroll = new QScrollArea(this);
  scroll->setObjectName("AdvisorScroll");
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(body);
  this->setWidget(scroll);
  this->Ui->StaleNotice->setVisible(false);
  this->Ui->RefusalNotice->setVisible(false);
  this->Ui->JobStatus->setTextFormat(Qt::RichText);
  this->Ui->ComparisonResult->setTextFormat(Qt::RichText);

  // The user's actions: the model's settings, and jobs for the controller.
  QObject::connect(this->Ui->TargetSNR, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this->Model,
    &pqPrecisionAdvisorModel::setTarget);
  QObject::connect(this->Ui->Uncertainty, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this->Model,
    &pqPrecisionAdvisorModel::setUncertainty);
  QObject::connect(this->Ui->ModelForm, QOverload<int>::of(&QComboBox::activated), this,
    &pqPrecisionAdvisorDock::chooseModelForm);
  QObject::connect(this->Ui->MeanButton, &QPushButton::clicked, this->Model, &pqPrecisionAdvisorModel::useMeanModel);
  QObject::connect(this->Ui->LoadButton, &QPushButton::clicked, this, &pqPrecisionAdvisorDock::loadModel);
  QObject::connect(this->Ui->FitButton, &QPushButton::clicked, this, &pqPrecisionAdvisorDock::fit);
  QObject::connect(this->Ui->ApplyButton, &QPushButton::clicked, this, &pqPrecisionAdvisorDock::applyCheapest);
  QObject::connect(this->Ui->CompareButton, &QPushButton::clicked, this, &pqPrecisionAdvisorDock::compare);
  QObject::connect(this->Ui->AuditPanel->auditButton(), &QPushButton::clicked, this, &pqPrecisionAdvisorDock::audit);
  QObject::connect(this->Ui->AuditPanel->sizeBox(), QOverload<int>::of(&QSpinBox::valueChanged), this,
    &pqPrecisionAdvisorDock::render);
  QObject::connect(this->Ui->CancelJobButton, &QPushButton::clicked, this->Jobs, &pqPrecisionJobController::cancel);
  QObject::connect(this->Ui->AdvisorChart, &pqPrecisionAdvisorChart::drawn, this, [this]() {
    if (pqTestProbe* probe = pqTestProbe::instance())
    {
      this->ProbeState = this->probeState(); // the chart's page, say
      probe->changed();
    }
  });

  // Every change of the model, a job or the frame times: the views again.
  QObject::connect(this->Model, &pqPrecisionAdvisorModel::changed, this, &pqPrecisionAdvisorDock::render);
  QObject::connect(this->Costs, &pqPrecisionFrameCosts::changed, this, &pqPrecisionAdvisorDock::render);
  QObject::connect(this->Jobs, &pqPrecisionJobController::started, this, &pqPrecisionAdvisorDock::render);
  QObject::connect(this->Jobs, &pqPrecisionJobController::progressed, this, &pqPrecisionAdvisorDock::renderJob);
  QObject::connect(this->Jobs, &pqPrecisionJobController::finished, this, &pqPrecisionAdvisorDock::jobFinished);
  QObject::connect(this->Jobs, &pqPrecisionJobController::refused, this, &pqPrecisionAdvisorDock::jobRefused);
  // Edit > Reset Session: the running job goes with the session.
  QObject::connect(pqApplicationCore::instance()->getServerManagerModel(), &pqServerManagerModel::serverRemoved,
    this->Jobs, &pqPrecisionJobController::cancel);
  if (auto* background = pqBackgroundStillFrames::instance())
  {
    QObject::connect(background, &pqBackgroundStillFrames::previewChanged, this, &pqPrecisionAdvisorDock::render);
  }

  if (pqTestProbe* probe = pqTestProbe::instance())
  {
    // What the dock last showed: the probe writes it during a landscape's
    // run too, when nothing may touch the pipeline.
    probe->setSection("advisor", this, [this]() { return this->ProbeState; });
    probe->watchWidgets({ "FitButton", "CancelJobButton", "ApplyButton", "CompareButton", "MeanButton", "ModelForm",
      "TargetSNR", "AuditButton", "AuditSize", "ChartPage" });
  }
  pqActiveObjects& active = pqActiveObjects::instance();
  QObject::connect(&active, QOverload<pqDataRepresentation*>::of(&pqActiveObjects::representationChanged),
    this->Model, &pqPrecisionAdvisorModel::setRepresentation);
  this->Model->setRepresentation(active.activeRepresentation());
}

pqPrecisionAdvisorDock::pqPrecisionAdvisorDock(QWidget* parent)
  : pqPrecisionAdvisorDock(QStringLiteral("Precision Advisor"), parent)
{
}

pqPrecisionAdvisorDock::~pqPrecisionAdvisorDock() = default; // the controller cancels and joins a running job

void pqPrecisionAdvisorDock::render()
{
  if (this->Rendering)
  {
    return; // reading information properties modifies them, which asks again
  }
  this->Rendering = true;
  this->Costs->follow(this->Model->scene().Kind == pqPrecisionAdvisorScene::PRECISION_VOLUME
      ? this->Model->scene().Representation.data()
      : nullptr);
  this->renderAdvice();
  this->renderComparison();
  this->renderAudit();
  this->renderChart();
  this->renderJob();
  this->Rendering = false;
}

void pqPrecisionAdvisorDock::renderAdvice()
{
  const pqPrecisionAdvisorScene& scene = this->Model->scene();
  vtkPrecisionAdvisor* advisor = this->Model->advisor();
  UI& ui = *this->Ui;
  const bool none = scene.Kind == pqPrecisionAdvisorScene::NONE;
  const bool refused = !scene.Refusal.isEmpty();
  if (none)
  {
    ui.SceneLabel->setText(tr("No active representation: nothing to advise on."));
  }
  else
  {
    ui.SceneLabel->setText(tr("%1: %2 x %3 x %4 voxels (l = %5), s = %6%7")
                             .arg(scene.DataName)
                             .arg(scene.Dimensions[0])
                             .arg(scene.Dimensions[1])
                             .arg(scene.Dimensions[2])
                             .arg(scene.RayLength)
                             .arg(scene.StockSampling ? QString::number(scene.SamplesPerVoxel, 'g', 4)
                                                      : QString::number(scene.SamplesPerVoxel, 'g', 6))
                             .arg(scene.Kind != pqPrecisionAdvisorScene::PRECISION_VOLUME
                                 ? tr(" (s is the Precision Volume's; here the default)")
                                 : scene.StockSampling ? tr(" (the stock Volume's sample distance)") : QString()));
  }
  const QString form = this->Model->modelForm();
  ui.ModelForm->setCurrentIndex(form == QLatin1String("paper") ? 1 : 0);
  vtkPrecisionErrorModel* model = this->Model->model();
  const int state = advisor->GetModelState();
  const QString description = advisor->GetModelDescription();
  QString label = none ? QString()
    : description.contains(model->GetKind()) ? tr("Model: %1").arg(description)
                                              : tr("Model: %1 (%2)").arg(description, model->GetKind());
  if (!none && form == QLatin1String("octave") && state != vtkPrecisionAdvisor::FITTED &&
    state != vtkPrecisionAdvisor::LOADED && this->Model->descriptorsState() != QLatin1String("known"))
  {
    const QString why = this->Model->descriptorsState();
    label += why == QLatin1String("computing")
      ? tr(". The scene's descriptors are being computed; until then the constant mean model advises.")
      : why.isEmpty() ? QString() : tr(". No descriptor mean model for this scene (%1).").arg(why);
  }
  ui.ModelLabel->setText(label);
  const QString stale = none ? QString() : QString(advisor->GetStaleReason());
  ui.StaleNotice->setText(stale.isEmpty() ? QString()
                                          : tr("The instance model is stale: %1. The advice below is the mean "
                                               "model's; Re-fit fits again.")
                                              .arg(stale));
  ui.StaleNotice->setVisible(!stale.isEmpty());
  ui.RefusalNotice->setText(refused ? tr("Not advised: this scene has settings the precision study does not render, "
                                         "and advice for the plain scene would be another scene's:\n%1")
                                        .arg(scene.Refusal)
                                    : QString());
  ui.RefusalNotice->setVisible(refused);
  ui.FitButton->setText(state == vtkPrecisionAdvisor::STALE ? tr("Re-fit") : tr("Fit"));
  ui.FitButton->setEnabled(!none);
  ui.MeanButton->setEnabled(!none);
  ui.CompareButton->setEnabled(scene.Kind == pqPrecisionAdvisorScene::PRECISION_VOLUME);
  ui.TargetSNR->blockSignals(true);
  ui.TargetSNR->setValue(this->Model->target());
  ui.TargetSNR->blockSignals(false);
  ui.Uncertainty->blockSignals(true);
  ui.Uncertainty->setValue(this->Model->uncertainty());
  ui.Uncertainty->blockSignals(false);
  if (none || refused)
  {
    ui.FormatTable->setRowCount(0);
    ui.Suggestion->clear();
    ui.ApplyButton->setEnabled(false);
    return;
  }
  const double target = this->Model->target(), margin = this->Model->uncertainty();
  model->Advise(scene.SamplesPerVoxel, target, margin);
  const int n = model->GetNumberOfAdvisedFormats();
  ui.FormatTable->setRowCount(n);
  for (int i = 0; i < n; ++i)
  {
    const bool meets = model->GetAdvisedFormatMeetsTarget(i);
    auto* name = new QTableWidgetItem(model->GetAdvisedFormatName(i));
    auto* p = new QTableWidgetItem(QString::number(model->GetAdvisedFormatPrecision(i)));
    auto* snr = new QTableWidgetItem(
      QString("%1 dB%2").arg(model->GetAdvisedFormatSNR(i), 0, 'f', 1).arg(meets ? tr("  (meets)") : QString()));
    for (QTableWidgetItem* it : { name, p, snr })
    {
      it->setForeground(meets ? QBrush(Qt::darkGreen) : QBrush(Qt::darkRed));
    }
    ui.FormatTable->setItem(i, 0, name);
    ui.FormatTable->setItem(i, 1, p);
    ui.FormatTable->setItem(i, 2, snr);
  }
  const int smallest = model->GetAdvisedSmallestPrecision();
  const QString cheapest = model->GetAdvisedCheapestFormat();
  // "Reaches" and "meets" compare the prediction less the uncertainty with
  // the target: say so, or a prediction above the target reads as a
  // contradiction.
  const QString less = tr("with the %1 dB uncertainty taken off the prediction").arg(margin);
  QString text = smallest > 0
    ? tr("At s = %1: p >= %2 bits reaches %3 dB %4; the cheapest named format is %5.")
        .arg(scene.SamplesPerVoxel)
        .arg(smallest)
        .arg(target)
        .arg(less)
        .arg(cheapest.isEmpty() ? tr("none") : cheapest)
    : tr("At s = %1 no precision up to 53 bits reaches %2 dB %3 (sampling limits it: raise s).")
        .arg(scene.SamplesPerVoxel)
        .arg(target)
        .arg(less);
  const double ridge = model->GetAdvisedRidge();
  if (std::isfinite(ridge))
  {
    text += tr(" Beyond p = %1 more precision buys at most 3 dB (ridge IV).").arg(ridge, 0, 'f', 1);
  }
  ui.Suggestion->setText(text);
  ui.ApplyButton->setEnabled(scene.Kind == pqPrecisionAdvisorScene::PRECISION_VOLUME && !cheapest.isEmpty());
}

void pqPrecisionAdvisorDock::renderComparison()
{
  QString stale;
  const pqPrecisionAdvisorModel::Comparison* c = this->Model->comparison(&stale);
  if (!c)
  {
    this->Ui->ComparisonResult->clear();
    return;
  }
  this->Ui->ComparisonResult->setText(stale.isEmpty()
      ? c->Text.toHtmlEscaped()
      : tr("<span style=\"color:#a04000\"><b>Stale</b>: %1 changed since this comparison; Compare again for this "
           "view.</span><br><span style=\"color:gray\">%2</span>")
          .arg(stale.toHtmlEscaped(), c->Text.toHtmlEscaped()));
}

void pqPrecisionAdvisorDock::renderAudit()
{
  const pqPrecisionAdvisorScene& scene = this->Model->scene();
  pqPrecisionAuditPanel* panel = this->Ui->AuditPanel;
  const int side = panel->longestSide();
  QString stale;
  const pqPrecisionAdvisorModel::Audit* a = this->Model->audit(side, &stale);
  // A failure speaks of its scene only (Shade on, say): once that changed
  // it is not shown; a result of another scene is, marked as such.
  if (a && a->Failed && !stale.isEmpty())
  {
    a = nullptr;
  }
  auto* running = this->Jobs->isRunning() ? qobject_cast<pqPrecisionAuditJob*>(this->Jobs->job()) : nullptr;
  const bool ofThisData = running && running->scene().Identity == scene.Identity;
  const bool stock = scene.Kind == pqPrecisionAdvisorScene::STOCK_VOLUME;
  // Shown for a stock Volume, and while this data's audit or its result is there.
  panel->setVisible(stock || ofThisData || a);
  panel->auditButton()->setEnabled(stock);
  if (ofThisData)
  {
    panel->setStatus(running->progress());
    panel->clearRecord();
    return;
  }
  if (a)
  {
    panel->setStatus(stale.isEmpty() ? a->Text : tr("Audited another scene of %1 (%2 changed since).")
                                                   .arg(scene.DataName, stale),
      a->Failed);
    if (a->Failed)
    {
      panel->clearRecord();
    }
    else
    {
      panel->showRecord(a->Record, stale);
    }
    return;
  }
  panel->clearRecord();
  const QString why = stock ? pqPrecisionAuditJob::Check(scene) : QString();
  panel->setStatus(!why.isEmpty() ? tr("Audit not possible here: %1").arg(why)
      : stock                     ? tr("Audits what ParaView's Volume mapper makes of this view against the exact image.")
                                  : QString(),
    !why.isEmpty());
}

void pqPrecisionAdvisorDock::renderChart()
{
  const pqPrecisionAdvisorScene& scene = this->Model->scene();
  pqPrecisionAdvisorChart* chart = this->Ui->AdvisorChart;
  if (scene.Kind == pqPrecisionAdvisorScene::NONE)
  {
    chart->clear(tr("Nothing loaded."));
    return;
  }
  if (!scene.Refusal.isEmpty())
  {
    chart->clear(tr("Not advised: see the settings above."));
    return;
  }
  vtkPrecisionAdvisor* advisor = this->Model->advisor();
  pqPrecisionAdvisorChartInputs in;
  in.Model = this->Model->model();
  in.S = scene.SamplesPerVoxel;
  in.Target = this->Model->target();
  in.Uncertainty = this->Model->uncertainty();
  if (scene.Kind == pqPrecisionAdvisorScene::PRECISION_VOLUME)
  {
    vtkSMProxy* p = scene.Representation->getProxy();
    p->UpdatePropertyInformation(p->GetProperty("LowestPrecision"));
    in.P = vtkSMPropertyHelper(p, "LowestPrecision").GetAsInt();
    in.Format = RepresentationFormat(scene.Representation);
    in.FrameSeconds = this->Costs->frameSeconds();
    in.PreviewShown = pqBackgroundStillFrames::previewShown(scene.View());
  }
  for (int i = 0; i < advisor->GetNumberOfFitImages(); ++i)
  {
    in.FitImages.push_back({ advisor->GetFitImage(i, 0), advisor->GetFitImage(i, 1), advisor->GetFitImage(i, 2),
      advisor->GetFitImage(i, 3) });
  }
  // The last comparison, when it belongs to this scene.
  QString stale;
  const pqPrecisionAdvisorModel::Comparison* c = this->Model->comparison(&stale);
  if (c && stale.isEmpty() && c->HasNumbers)
  {
    in.HasMeasured = true;
    in.MeasuredSNR = c->Numbers.Measured;
    in.MeasuredP = c->Numbers.P;
    in.MeasuredS = c->Numbers.S;
    in.MeasuredConverged = c->Numbers.ReferenceS != c->Numbers.S;
  }
  in.SecondsPerSample = this->Costs->secondsPerSample();
  if (scene.Kind == pqPrecisionAdvisorScene::PRECISION_VOLUME)
  {
    std::vector<std::pair<std::string, int>> wanted; // cost key, p
    for (int i = 0; i < in.Model->GetNumberOfAdvisedFormats(); ++i)
    {
      wanted.emplace_back(in.Model->GetAdvisedFormatName(i), in.Model->GetAdvisedFormatPrecision(i));
    }
    if (in.P > 0)
    {
      wanted.emplace_back(pqPrecisionAdvisorChart::CostKey(in.Format, in.P), in.P);
    }
    this->Costs->measure(wanted);
  }
  chart->setInputs(in);
}

void pqPrecisionAdvisorDock::renderJob()
{
  UI& ui = *this->Ui;
  const bool running = this->Jobs->isRunning();
  pqPrecisionJob* job = this->Jobs->job();
  // While it runs: its name and seconds, not Qt's busy animation, which
  // repaints the whole window (composed through OpenGL, as it holds GL
  // views) many times a second and took the GUI thread's time from the
  // jobs' polls; a job's share done is not known before its end.
  ui.JobProgress->setRange(0, 1);
  ui.JobProgress->setValue(0);
  ui.JobProgress->setTextVisible(running);
  ui.JobProgress->setFormat(running ? tr("%1: %2 s").arg(job->name()).arg(static_cast<int>(this->Jobs->seconds()))
                                    : QString());
  ui.CancelJobButton->setEnabled(running);
  if (!running)
  {
    this->Refusal.clear();
    // An outcome belongs to the scene it was made for: a refusal naming
    // Shade goes once Shade is off, "Audit done" once another data set is
    // active.
    if (!this->JobMessage.isEmpty() && this->JobMessageScene != this->Model->scene().OutcomeKey())
    {
      this->JobMessage.clear();
      this->JobMessageFailed = false;
    }
  }
  const QString refusal =
    this->Refusal.isEmpty() ? QString() : QString("<br><span style=\"color:#a00000\">%1</span>").arg(this->Refusal.toHtmlEscaped());
  if (running && qobject_cast<pqPrecisionAuditJob*>(job))
  {
    ui.JobStatus->setText(refusal); // the Audit panel shows its progress: not twice
  }
  else if (running)
  {
    ui.JobStatus->setText(job->progress().toHtmlEscaped().replace('\n', "<br>") + refusal);
  }
  else
  {
    ui.JobStatus->setText(this->JobMessage.toHtmlEscaped().replace('\n', "<br>"));
  }
  ui.JobStatus->setStyleSheet(!running && this->JobMessageFailed ? "color: #a00000;" : QString());
  if (running && qobject_cast<pqPrecisionAuditJob*>(job))
  {
    this->renderAudit(); // its progress line
  }
  if (pqTestProbe* probe = pqTestProbe::instance())
  {
    this->ProbeState = this->probeState();
    probe->changed();
  }
}

void pqPrecisionAdvisorDock::fit()
{
  this->Jobs->start(new pqPrecisionFitJob(this->Model->advisor(), this->Model->scene()));
}

void pqPrecisionAdvisorDock::compare()
{
  // The advice's model predicts (the mean model while a fit is stale);
  // taken now: the new filter becomes the active source for a moment.
  const std::string model = this->Model->model()->ToJSON();
  this->Jobs->start(new pqPrecisionCompareJob(this->Model->scene(), model));
}

void pqPrecisionAdvisorDock::audit()
{
  this->Jobs->start(new pqPrecisionAuditJob(this->Model->scene(), this->Ui->AuditPanel->longestSide()));
}

void pqPrecisionAdvisorDock::jobFinished(pqPrecisionJob* job, int state)
{
  this->JobMessage = job->outcome();
  this->JobMessageScene = this->Model->scene().OutcomeKey();
  this->JobMessageFailed = state == pqPrecisionJob::FAILED;
  if (auto* compare = qobject_cast<pqPrecisionCompareJob*>(job))
  {
    if (state == pqPrecisionJob::DONE && compare->comparison() && !compare->result().isEmpty())
    {
      this->Model->setComparison(compare->scene(), compare->comparison(), compare->result());
    }
    else if (state == pqPrecisionJob::DONE)
    {
      this->JobMessageFailed = true; // the difference could not be shown: the outcome says why
    }
  }
  else if (auto* audit = qobject_cast<pqPrecisionAuditJob*>(job))
  {
    // A refused or failed audit's reason belongs to that scene too: it goes
    // when the scene changes (Shade turned off, say).
    if (state == pqPrecisionJob::DONE || state == pqPrecisionJob::FAILED)
    {
      this->Model->setAudit(audit->scene(), audit->longestSide(), audit->result(), job->outcome(), audit->folder(),
        state == pqPrecisionJob::FAILED);
      if (state == pqPrecisionJob::DONE)
      {
        // The panel above shows the outcome with its scene; not twice.
        this->JobMessage = tr("Audit done: its result is in the Audit panel above.");
      }
    }
  }
  this->Model->refreshSoon(); // a fit's model, a comparison's numbers
  this->render();
}

void pqPrecisionAdvisorDock::jobRefused(const QString& message)
{
  this->Refusal = message;
  this->renderJob();
}

void pqPrecisionAdvisorDock::applyCheapest()
{
  const pqPrecisionAdvisorScene& scene = this->Model->scene();
  vtkPrecisionErrorModel* model = this->Model->model();
  const QString cheapest = model->GetAdvisedCheapestFormat();
  if (scene.Kind != pqPrecisionAdvisorScene::PRECISION_VOLUME || !scene.Refusal.isEmpty() || cheapest.isEmpty())
  {
    return;
  }
  vtkSMProxy* p = scene.Representation->getProxy();
  // The Format enumeration: 0 custom, then the named formats in order.
  for (int i = 0; i < model->GetNumberOfAdvisedFormats(); ++i)
  {
    if (cheapest == model->GetAdvisedFormatName(i))
    {
      vtkSMPropertyHelper(p, "Format").Set(i + 1);
      p->UpdateVTKObjects();
      scene.Representation->renderViewEventually();
      break;
    }
  }
}

void pqPrecisionAdvisorDock::loadModel()
{
  const QString file =
    QFileDialog::getOpenFileName(this, tr("Load error model"), QString(), tr("Error models (*.json)"));
  QString error;
  if (!file.isEmpty() && !this->Model->loadModel(file, &error))
  {
    this->JobMessage = error;
    this->JobMessageScene = this->Model->scene().OutcomeKey();
    this->JobMessageFailed = true;
    this->renderJob();
  }
}

void pqPrecisionAdvisorDock::chooseModelForm(int index)
{
  this->Model->setModelForm(FormNames[index == 1 ? 1 : 0]);
}

QJsonObject pqPrecisionAdvisorDock::probeState() const
{
  const pqPrecisionAdvisorScene& scene = this->Model->scene();
  vtkPrecisionAdvisor* advisor = this->Model->advisor();
  vtkPrecisionErrorModel* model = this->Model->model();
  UI& ui = *this->Ui;
  QJsonObject o;
  o["scene"] = ui.SceneLabel->text();
  o["scene_kind"] = static_cast<int>(scene.Kind);
  o["refusal"] = scene.Refusal;
  o["audit_refusal"] = scene.AuditRefusal;
  o["refusal_notice"] = ui.RefusalNotice->isVisible() ? ui.RefusalNotice->text() : QString();
  o["model_state"] = advisor->GetModelState();
  o["stale_reason"] = QString(advisor->GetStaleReason());
  o["model"] = QString(model->GetKind());
  o["model_form"] = this->Model->modelForm();
  o["model_label"] = ui.ModelLabel->text();
  o["descriptors"] = this->Model->descriptorsState();
  o["fit_button"] = ui.FitButton->text();
  o["images_used"] = model->GetImagesUsed();
  o["samples_per_voxel"] = scene.SamplesPerVoxel;
  o["ray_length"] = model->GetRayLength();
  o["target_db"] = this->Model->target();
  o["uncertainty_db"] = this->Model->uncertainty();
  o["smallest_p"] = model->GetAdvisedSmallestPrecision();
  o["cheapest"] = QString(model->GetAdvisedCheapestFormat());
  o["ridge_p"] = model->GetAdvisedRidge();
  o["formats"] = ui.FormatTable->rowCount();
  o["suggestion"] = ui.Suggestion->text();
  o["apply_enabled"] = ui.ApplyButton->isEnabled();
  o["transfer_function_json"] = scene.TransferFunction;
  o["comparison_result"] = ui.ComparisonResult->text();
  QString stale;
  const pqPrecisionAdvisorModel::Comparison* c = this->Model->comparison(&stale);
  o["comparison"] = c && c->Source ? c->Source->getSMName() : QString();
  o["comparison_stale"] = stale;
  QJsonObject job;
  pqPrecisionJob* j = this->Jobs->job();
  job["running"] = this->Jobs->isRunning();
  job["name"] = j ? j->name() : QString();
  job["status"] = ui.JobStatus->text();
  job["longest_stall_ms"] = this->Jobs->longestStallMs();
  job["seconds"] = this->Jobs->seconds();
  job["points"] = qobject_cast<pqPrecisionFitJob*>(j) ? static_cast<pqPrecisionFitJob*>(j)->points() : 0;
  job["message"] = this->JobMessage;
  job["refused"] = this->Refusal;
  o["job"] = job;
  o["last_fit_seconds"] = advisor->GetLastFitSeconds();
  o["representation_format"] = RepresentationFormat(scene.Kind == pqPrecisionAdvisorScene::PRECISION_VOLUME
      ? scene.Representation.data()
      : nullptr);
  o["chart"] = ui.AdvisorChart->describe();
  QJsonObject costs;
  for (const auto& kv : this->Costs->secondsPerSample())
  {
    costs[QString::fromStdString(kv.first)] = kv.second;
  }
  o["seconds_per_sample"] = costs;
  o["frame_seconds"] = this->Costs->frameSeconds();
  QJsonObject audit = ui.AuditPanel->describe();
  const pqPrecisionAdvisorModel::Audit* a = this->Model->audit(ui.AuditPanel->longestSide(), &stale);
  audit["stale"] = a ? stale : QString();
  if (a)
  {
    audit["folder"] = a->Folder;
    audit["failed"] = a->Failed;
    for (const char* key : { "real_snr_db", "simulated_snr_db", "difference_db", "pixels_identical", "renderer",
           "sample_distance", "scene" })
    {
      audit[key] = a->Record[key];
    }
  }
  o["audit"] = audit;
  return o;
}
