#include "pqPrecisionAdvisorDock.h"
#include "pqPrecisionTransferFunction.h"
#include "pqPrecisionAdvisorChart.h"
#include "pqReferenceComparison.h"

#include "vtkPrecisionAdvisor.h"
#include "vtkPrecisionErrorModel.h"
#include "vtkPrecisionReferenceComparison.h"

#include "pqActiveObjects.h"
#include "pqDataRepresentation.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqApplicationCore.h"
#include "pqObjectBuilder.h"
#include "pqServer.h"
#include "pqServerManagerModel.h"
#include "pqView.h"
#include "vtkAlgorithm.h"
#include "vtkCommand.h"
#include "vtkEventQtSlotConnect.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPVDataInformation.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMParaViewPipelineControllerWithRendering.h"
#include "vtkSMViewLayoutProxy.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMTransferFunctionProxy.h"
#include "vtk_jsoncpp.h"

#include <QAction>
#include <QApplication>
#include <QCursor>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace
{
const char* const PrecisionVolume = "Precision Volume";
}

bool pqPrecisionAdvisorDock::isPrecisionVolume(pqDataRepresentation* repr)
{
  vtkSMProxy* p = repr ? repr->getProxy() : nullptr;
  return p && p->GetProperty("Representation") &&
    QString(vtkSMPropertyHelper(p, "Representation").GetAsString()) == PrecisionVolume;
}

pqPrecisionAdvisorDock::pqPrecisionAdvisorDock(const QString& title, QWidget* parent)
  : QDockWidget(title, parent)
  , Advisor(vtkPrecisionAdvisor::New())
  , Links(vtkEventQtSlotConnect::New())
{
  this->build();
}

pqPrecisionAdvisorDock::pqPrecisionAdvisorDock(QWidget* parent)
  : pqPrecisionAdvisorDock(QStringLiteral("Precision Advisor"), parent)
{
}

pqPrecisionAdvisorDock::~pqPrecisionAdvisorDock()
{
  this->stopAudit(); // kills and reaps a running audit process
  if (this->CompareJob.valid())
  {
    this->Prerender->SetAbortExecute(1);
    this->CompareJob.wait();
  }
  this->Links->Delete();
  this->Advisor->Delete(); // cancels and joins a running fit
}

void pqPrecisionAdvisorDock::build()
{
  this->setObjectName("pqPrecisionAdvisorDock");
  this->toggleViewAction()->setObjectName("actionPrecisionAdvisor"); // View > Precision Advisor
  QWidget* body = new QWidget(this);
  body->setObjectName("AdvisorBody"); // object names: stable paths for recorded ParaView tests
  QVBoxLayout* v = new QVBoxLayout(body);
  this->Scene = new QLabel(body);
  this->Scene->setWordWrap(true);
  this->ModelLabel = new QLabel(body);
  this->ModelLabel->setWordWrap(true);
  this->Stale = new QLabel(body);
  this->Stale->setWordWrap(true);
  this->Stale->setStyleSheet("color: #a04000;");
  this->Stale->setObjectName("StaleNotice");
  v->addWidget(this->Scene);
  v->addWidget(this->ModelLabel);
  v->addWidget(this->Stale);
  QFormLayout* form = new QFormLayout();
  this->Target = new QDoubleSpinBox(body);
  this->Target->setRange(0, 300);
  this->Target->setValue(40);
  this->Target->setSuffix(" dB");
  this->Uncertainty = new QDoubleSpinBox(body);
  this->Uncertainty->setRange(0, 50);
  this->Uncertainty->setValue(10);
  this->Uncertainty->setSuffix(" dB");
  this->Uncertainty->setToolTip(
    tr("Subtracted from every prediction: the validated error of the model's form and kind on held-out "
       "scenes (docs/models.md): about 10 dB for the mean model, 1 dB for an instance model of the octave form."));
  form->addRow(tr("Target SNR"), this->Target);
  form->addRow(tr("Uncertainty"), this->Uncertainty);
  v->addLayout(form);
  this->Table = new QTableWidget(0, 3, body);
  // "(meets)": the prediction less the uncertainty reaches the target.
  this->Table->setHorizontalHeaderLabels({ tr("format"), tr("p"), tr("predicted SNR (meets: less the uncertainty)") });
  this->Table->horizontalHeader()->setStretchLastSection(true);
  this->Table->verticalHeader()->setVisible(false);
  this->Table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  QTabWidget* tabs = new QTabWidget(body);
  tabs->setObjectName("AdvisorTabs");
  this->Chart = new pqPrecisionAdvisorChart(tabs);
  tabs->addTab(this->Chart, tr("Chart"));
  tabs->addTab(this->Table, tr("Formats"));
  this->Suggestion = new QLabel(body);
  this->Suggestion->setWordWrap(true);
  v->addWidget(this->Suggestion);
  QHBoxLayout* buttons = new QHBoxLayout();
  QPushButton* mean = new QPushButton(tr("Mean"), body);
  mean->setToolTip(tr("Use the mean model (no images): the octave form's, fitted to our training scenes"));
  QPushButton* load = new QPushButton(tr("Load..."), body);
  load->setToolTip(tr("Load a model saved by 'precision-dvr fit'"));
  QPushButton* fit = new QPushButton(tr("Fit"), body);
  fit->setToolTip(tr("Fit an instance model to the active data and transfer function in the background "
                     "(about 15 renders of 32x32 pixels, one a converged reference in MPFR; cached)"));
  this->Fit = fit;
  this->Cancel = new QPushButton(tr("Cancel"), body);
  this->Cancel->setObjectName("CancelFitButton");
  this->Cancel->setToolTip(tr("Stop the fit (within one render; the images rendered stay in the cache)"));
  this->Cancel->setEnabled(false);
  this->FitStatus = new QLabel(body);
  this->FitStatus->setWordWrap(true);
  this->FitProgress = new QProgressBar(body);
  this->FitProgress->setRange(0, 1); // busy (0, 0) while a fit runs: its image count is known at the end
  this->FitProgress->setValue(0);
  this->FitProgress->setTextVisible(false);
  this->Apply = new QPushButton(tr("Apply"), body);
  this->Apply->setToolTip(tr("Set the cheapest format that meets the target on the representation"));
  mean->setObjectName("MeanButton");
  load->setObjectName("LoadButton");
  fit->setObjectName("FitButton");
  this->Apply->setObjectName("ApplyButton");
  this->Target->setObjectName("TargetSNR");
  for (QPushButton* b : { mean, load, fit, this->Apply })
  {
    buttons->addWidget(b);
  }
  v->addLayout(buttons);
  this->Compare = new QPushButton(tr("Compare with Reference"), body);
  this->Compare->setObjectName("CompareButton");
  this->Compare->setToolTip(tr("Render this view at its format and at p = 100 (MPFR, same s) and show the difference "
                               "image beside it, with the measured SNR next to the prediction (a Precision Reference "
                               "Comparison in the pipeline: keep it, or change its Format to try another)"));
  this->ComparisonResult = new QLabel(body);
  this->ComparisonResult->setWordWrap(true);
  this->ComparisonResult->setObjectName("ComparisonResult");
  v->addWidget(this->Compare);
  v->addWidget(this->ComparisonResult);
  this->buildAudit(body, v); // Audit this Volume (stock Volume representation)
  QHBoxLayout* progress = new QHBoxLayout();
  progress->addWidget(this->FitProgress, 1);
  progress->addWidget(this->Cancel);
  v->addLayout(progress);
  v->addWidget(this->FitStatus);
  // The controls first, then the chart with the rest of the height.
  v->addWidget(tabs, 1);
  // Scrolls rather than squeezes when the window is short: the chart (at
  // the bottom) keeps its height and nothing is drawn over it.
  QScrollArea* scroll = new QScrollArea(this);
  scroll->setObjectName("AdvisorScroll");
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(body);
  this->setWidget(scroll);

  QObject::connect(mean, &QPushButton::clicked, this, &pqPrecisionAdvisorDock::useMeanModel);
  QObject::connect(load, &QPushButton::clicked, this, &pqPrecisionAdvisorDock::loadModel);
  QObject::connect(fit, &QPushButton::clicked, this, &pqPrecisionAdvisorDock::fitModel);
  QObject::connect(this->Cancel, &QPushButton::clicked, this, &pqPrecisionAdvisorDock::cancelFit);
  this->Poll.setInterval(100);
  QObject::connect(&this->Poll, &QTimer::timeout, this, &pqPrecisionAdvisorDock::pollFit);
  this->Heartbeat.setInterval(10);
  QObject::connect(&this->Heartbeat, &QTimer::timeout, this, &pqPrecisionAdvisorDock::heartbeat);
  this->ComparePoll.setInterval(100);
  QObject::connect(&this->ComparePoll, &QTimer::timeout, this, &pqPrecisionAdvisorDock::pollCompare);
  this->CostPoll.setInterval(200);
  QObject::connect(&this->CostPoll, &QTimer::timeout, this, &pqPrecisionAdvisorDock::pollCosts);
  if (std::getenv("PDVR_ADVISOR_STATE"))
  {
    // The state file also follows the layout (where the buttons are on the
    // screen), not only the advice.
    QTimer* layout = new QTimer(this);
    layout->setInterval(500);
    QObject::connect(layout, &QTimer::timeout, this, &pqPrecisionAdvisorDock::writeState);
    layout->start();
  }
  pqServerManagerModel* smModel = pqApplicationCore::instance()->getServerManagerModel();
  QObject::connect(smModel, &pqServerManagerModel::sourceRemoved, this, &pqPrecisionAdvisorDock::forgetSource);
  QObject::connect(smModel, &pqServerManagerModel::serverRemoved, this, &pqPrecisionAdvisorDock::forgetAll);
  QObject::connect(this->Apply, &QPushButton::clicked, this, &pqPrecisionAdvisorDock::applyCheapest);
  QObject::connect(this->Compare, &QPushButton::clicked, this, &pqPrecisionAdvisorDock::compareWithReference);
  QObject::connect(this->Target, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
    &pqPrecisionAdvisorDock::refresh);
  QObject::connect(this->Uncertainty, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
    &pqPrecisionAdvisorDock::refresh);
  pqActiveObjects& active = pqActiveObjects::instance();
  QObject::connect(&active, QOverload<pqDataRepresentation*>::of(&pqActiveObjects::representationChanged), this,
    &pqPrecisionAdvisorDock::setRepresentation);
  this->setRepresentation(active.activeRepresentation());
}

void pqPrecisionAdvisorDock::setRepresentation(pqDataRepresentation* repr)
{
  this->Representation = repr;
  this->refresh();
}

// Re-advise on any change of the representation (s, format, array, q), its
// colour map and opacity function (the transfer function) and its view
// (the camera kind).
void pqPrecisionAdvisorDock::linkProxies()
{
  vtkSMProxy* want[4] = { nullptr, nullptr, nullptr, nullptr };
  if (this->Representation && this->Representation->getProxy())
  {
    vtkSMProxy* p = this->Representation->getProxy();
    want[0] = p;
    want[1] = p->GetProperty("LookupTable") ? vtkSMPropertyHelper(p, "LookupTable").GetAsProxy() : nullptr;
    want[2] =
      p->GetProperty("ScalarOpacityFunction") ? vtkSMPropertyHelper(p, "ScalarOpacityFunction").GetAsProxy() : nullptr;
    want[3] = this->Representation->getView() ? this->Representation->getView()->getProxy() : nullptr;
  }
  if (std::equal(want, want + 4, this->Linked))
  {
    return;
  }
  this->Links->Disconnect();
  for (int i = 0; i < 4; ++i)
  {
    this->Linked[i] = want[i];
    if (want[i])
    {
      this->Links->Connect(want[i], vtkCommand::PropertyModifiedEvent, this, SLOT(refresh()));
    }
  }
}

// The scene the advice is for, as vtkPrecisionAdvisor compares it with a
// fit's: the data set (its source proxy and port), array, transfer
// function, q and camera kind. Returns the transfer function's JSON.
QString pqPrecisionAdvisorDock::updateScene()
{
  pqDataRepresentation* repr = this->Representation;
  pqOutputPort* port = repr ? repr->getOutputPortFromInput() : nullptr;
  if (!port || !port->getSource())
  {
    this->Advisor->SetScene("", "", "", "", 0, false);
    return QString();
  }
  vtkSMProxy* p = repr->getProxy();
  const QString identity =
    QString("%1:%2").arg(port->getSource()->getProxy()->GetGlobalIDAsString()).arg(port->getPortNumber());
  const QString array = p->GetProperty("ColorArrayName")
    ? QString(vtkSMPropertyHelper(p, "ColorArrayName").GetInputArrayNameToProcess())
    : QString();
  const int q = p->GetProperty("Quantization") ? vtkSMPropertyHelper(p, "Quantization").GetAsInt() : 0;
  vtkSMProxy* view = repr->getView() ? repr->getView()->getProxy() : nullptr;
  const bool parallel = view && view->GetProperty("CameraParallelProjection") &&
    vtkSMPropertyHelper(view, "CameraParallelProjection").GetAsInt() != 0;
  const QString tf = this->transferFunctionJSON();
  this->SceneQuantization = q;
  this->SceneParallel = parallel;
  this->Advisor->SetScene(identity.toUtf8().constData(), port->getSource()->getSMName().toUtf8().constData(),
    array.toUtf8().constData(), tf.toUtf8().constData(), q, parallel);
  return tf;
}

QString pqPrecisionAdvisorDock::transferFunctionJSON() const
{
  vtkSMProxy* p = this->Representation ? this->Representation->getProxy() : nullptr;
  if (!p || !p->GetProperty("LookupTable"))
  {
    return QString();
  }
  // The colour map as the colour-map editor's Save would write it, so the
  // fit sees the representation's transfer function exactly.
  vtkSMProxy* opacity =
    p->GetProperty("ScalarOpacityFunction") ? vtkSMPropertyHelper(p, "ScalarOpacityFunction").GetAsProxy() : nullptr;
  return pqPrecisionTransferFunctionJSON(vtkSMPropertyHelper(p, "LookupTable").GetAsProxy(), opacity);
}

void pqPrecisionAdvisorDock::refresh()
{
  if (this->Refreshing)
  {
    return; // reading the representation's information properties modifies them
  }
  this->Refreshing = true;
  pqDataRepresentation* repr = this->Representation;
  this->linkProxies();
  this->updateScene();
  vtkPrecisionErrorModel* model = this->Advisor->GetModel();
  double l = model->GetRayLength();
  QString scene = tr("No active representation.");
  if (repr)
  {
    vtkSMProxy* p = repr->getProxy();
    if (p->GetProperty("SamplesPerVoxel"))
    {
      this->SamplesPerVoxel = vtkSMPropertyHelper(p, "SamplesPerVoxel").GetAsDouble();
    }
    vtkPVDataInformation* info = repr->getInputDataInformation();
    int ext[6] = { 0, -1, 0, -1, 0, -1 };
    if (info)
    {
      info->GetExtent(ext);
    }
    const int dims[3] = { ext[1] - ext[0] + 1, ext[3] - ext[2] + 1, ext[5] - ext[4] + 1 };
    if (dims[0] > 0 && dims[1] > 0 && dims[2] > 0)
    {
      l = std::max(dims[0], std::max(dims[1], dims[2]));
      model->SetRayLength(l);
    }
    scene = tr("%1: %2 x %3 x %4 voxels (l = %5), s = %6%7")
              .arg(repr->getInput() ? repr->getInput()->getSMName() : QString("?"))
              .arg(dims[0])
              .arg(dims[1])
              .arg(dims[2])
              .arg(l)
              .arg(this->SamplesPerVoxel)
              .arg(isPrecisionVolume(repr) ? QString() : tr(" (s is the Precision Volume's; here the default)"));
  }
  this->Scene->setText(scene);
  // The uncertainty follows the form and kind of model in use: its
  // validated error on held-out scenes (docs/models.md), rounded up to the
  // box's step.
  const int state = this->Advisor->GetModelState();
  if (state != this->LastState)
  {
    this->Uncertainty->blockSignals(true);
    this->Uncertainty->setValue(std::ceil(model->GetValidatedError() * 10.0) / 10.0);
    this->Uncertainty->blockSignals(false);
    this->LastState = state;
  }
  this->ModelLabel->setText(tr("Model: %1 (%2)").arg(this->Advisor->GetModelDescription()).arg(model->GetKind()));
  const QString stale = this->Advisor->GetStaleReason();
  this->Stale->setText(stale.isEmpty() ? QString()
                                       : tr("The instance model is stale: %1. The advice below is the mean "
                                            "model's; Re-fit fits again.")
                                           .arg(stale));
  this->Stale->setVisible(!stale.isEmpty());
  this->Fit->setText(state == vtkPrecisionAdvisor::STALE ? tr("Re-fit") : tr("Fit"));
  model->Advise(this->SamplesPerVoxel, this->Target->value(), this->Uncertainty->value());
  const int n = model->GetNumberOfAdvisedFormats();
  this->Table->setRowCount(n);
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
    this->Table->setItem(i, 0, name);
    this->Table->setItem(i, 1, p);
    this->Table->setItem(i, 2, snr);
  }
  const int smallest = model->GetAdvisedSmallestPrecision();
  const QString cheapest = model->GetAdvisedCheapestFormat();
  // "Reaches" and "meets" compare the prediction less the uncertainty with
  // the target: say so, or a prediction above the target reads as a
  // contradiction.
  const QString margin = tr("with the %1 dB uncertainty taken off the prediction").arg(this->Uncertainty->value());
  QString text = smallest > 0
    ? tr("At s = %1: p >= %2 bits reaches %3 dB %4; the cheapest named format is %5.")
        .arg(this->SamplesPerVoxel)
        .arg(smallest)
        .arg(this->Target->value())
        .arg(margin)
        .arg(cheapest.isEmpty() ? tr("none") : cheapest)
    : tr("At s = %1 no precision up to 53 bits reaches %2 dB %3 (sampling limits it: raise s).")
        .arg(this->SamplesPerVoxel)
        .arg(this->Target->value())
        .arg(margin);
  const double ridge = model->GetAdvisedRidge();
  if (std::isfinite(ridge))
  {
    text += tr(" Beyond p = %1 more precision buys at most 3 dB (ridge IV).").arg(ridge, 0, 'f', 1);
  }
  this->Suggestion->setText(text);
  this->Apply->setEnabled(isPrecisionVolume(repr) && !cheapest.isEmpty());
  this->Compare->setEnabled(isPrecisionVolume(repr) && !this->CompareJob.valid());
  this->refreshAudit();
  this->updateChart();
  this->writeState();
  this->Refreshing = false;
}

void pqPrecisionAdvisorDock::useMeanModel()
{
  this->Advisor->UseMeanModel();
  this->refresh();
}

void pqPrecisionAdvisorDock::loadModel()
{
  const QString file =
    QFileDialog::getOpenFileName(this, tr("Load error model"), QString(), tr("Error models (*.json)"));
  if (file.isEmpty())
  {
    return;
  }
  if (!this->Advisor->LoadModel(file.toUtf8().constData()))
  {
    this->Suggestion->setText(this->Advisor->GetLastError());
    return;
  }
  this->refresh();
}

void pqPrecisionAdvisorDock::forgetSource(pqPipelineSource* source)
{
  for (int port = 0; source && port < source->getNumberOfOutputPorts(); ++port)
  {
    const QString identity = QString("%1:%2").arg(source->getProxy()->GetGlobalIDAsString()).arg(port);
    this->Advisor->Forget(identity.toUtf8().constData());
  }
}

void pqPrecisionAdvisorDock::forgetAll()
{
  // Edit > Reset Session and disconnects: the new session's proxies may
  // reuse the old global ids.
  this->Advisor->CancelFit();
  this->Advisor->ForgetAll();
  this->refresh();
}

void pqPrecisionAdvisorDock::applyCheapest()
{
  pqDataRepresentation* repr = this->Representation;
  vtkPrecisionErrorModel* model = this->Advisor->GetModel();
  const QString cheapest = model->GetAdvisedCheapestFormat();
  if (!isPrecisionVolume(repr) || cheapest.isEmpty())
  {
    return;
  }
  vtkSMProxy* p = repr->getProxy();
  // The Format enumeration: 0 custom, then the named formats in order.
  for (int i = 0; i < model->GetNumberOfAdvisedFormats(); ++i)
  {
    if (cheapest == model->GetAdvisedFormatName(i))
    {
      vtkSMPropertyHelper(p, "Format").Set(i + 1);
      p->UpdateVTKObjects();
      repr->renderViewEventually();
      break;
    }
  }
}
