#include "pqPrecisionAdvisorDock.h"

#include "vtkPrecisionErrorModel.h"
#include "vtkSNRLandscape.h"

#include "pqActiveObjects.h"
#include "pqDataRepresentation.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqServer.h"
#include "pqView.h"
#include "vtkAlgorithm.h"
#include "vtkCommand.h"
#include "vtkEventQtSlotConnect.h"
#include "vtkImageData.h"
#include "vtkPVDataInformation.h"
#include "vtkSMEnumerationDomain.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMTransferFunctionProxy.h"
#include "vtk_jsoncpp.h"

#include <QAction>
#include <QApplication>
#include <QCursor>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>
#include <cstdlib>

namespace
{
const char* const PrecisionVolume = "Precision Volume";

bool IsPrecisionVolume(pqDataRepresentation* repr)
{
  vtkSMProxy* p = repr ? repr->getProxy() : nullptr;
  return p && p->GetProperty("Representation") &&
    QString(vtkSMPropertyHelper(p, "Representation").GetAsString()) == PrecisionVolume;
}

}

pqPrecisionAdvisorDock::pqPrecisionAdvisorDock(const QString& title, QWidget* parent)
  : QDockWidget(title, parent)
  , Model(vtkPrecisionErrorModel::New())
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
  this->Links->Delete();
  this->Model->Delete();
}

void pqPrecisionAdvisorDock::build()
{
  this->setObjectName("pqPrecisionAdvisorDock");
  this->toggleViewAction()->setObjectName("actionPrecisionAdvisor"); // View > Precision Advisor
  this->ModelName = tr("paper's mean model (Table 3)");
  QWidget* body = new QWidget(this);
  body->setObjectName("AdvisorBody"); // object names: stable paths for recorded ParaView tests
  QVBoxLayout* v = new QVBoxLayout(body);
  this->Scene = new QLabel(body);
  this->Scene->setWordWrap(true);
  this->ModelLabel = new QLabel(body);
  this->ModelLabel->setWordWrap(true);
  v->addWidget(this->Scene);
  v->addWidget(this->ModelLabel);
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
    tr("Subtracted from every prediction: the validated error of the model's kind (docs/models.md): "
       "about 10 dB for the mean model, 2 dB for an instance model."));
  form->addRow(tr("Target SNR"), this->Target);
  form->addRow(tr("Uncertainty"), this->Uncertainty);
  v->addLayout(form);
  this->Table = new QTableWidget(0, 3, body);
  this->Table->setHorizontalHeaderLabels({ tr("format"), tr("p"), tr("predicted SNR") });
  this->Table->horizontalHeader()->setStretchLastSection(true);
  this->Table->verticalHeader()->setVisible(false);
  this->Table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  v->addWidget(this->Table);
  this->Suggestion = new QLabel(body);
  this->Suggestion->setWordWrap(true);
  v->addWidget(this->Suggestion);
  QHBoxLayout* buttons = new QHBoxLayout();
  QPushButton* mean = new QPushButton(tr("Mean"), body);
  mean->setToolTip(tr("Use the paper's mean model (Table 3)"));
  QPushButton* load = new QPushButton(tr("Load..."), body);
  load->setToolTip(tr("Load a model saved by 'precision-dvr fit'"));
  QPushButton* fit = new QPushButton(tr("Fit"), body);
  fit->setToolTip(tr("Fit an instance model to the active data and transfer function (about 15 renders "
                     "of 32x32 pixels, one a converged reference in MPFR; cached)"));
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
  v->addStretch(1);
  this->setWidget(body);

  QObject::connect(mean, &QPushButton::clicked, this, &pqPrecisionAdvisorDock::useMeanModel);
  QObject::connect(load, &QPushButton::clicked, this, &pqPrecisionAdvisorDock::loadModel);
  QObject::connect(fit, &QPushButton::clicked, this, &pqPrecisionAdvisorDock::fitModel);
  QObject::connect(this->Apply, &QPushButton::clicked, this, &pqPrecisionAdvisorDock::applyCheapest);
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
  this->Links->Disconnect();
  this->Representation = repr;
  if (repr && repr->getProxy())
  {
    // Any property change (s, format, the representation type) re-advises.
    this->Links->Connect(repr->getProxy(), vtkCommand::PropertyModifiedEvent, this, SLOT(refresh()));
  }
  this->refresh();
}

QString pqPrecisionAdvisorDock::transferFunctionJSON() const
{
  vtkSMProxy* p = this->Representation ? this->Representation->getProxy() : nullptr;
  if (!p || !p->GetProperty("LookupTable"))
  {
    return QString();
  }
  vtkSMProxy* lut = vtkSMPropertyHelper(p, "LookupTable").GetAsProxy();
  vtkSMProxy* opacity =
    p->GetProperty("ScalarOpacityFunction") ? vtkSMPropertyHelper(p, "ScalarOpacityFunction").GetAsProxy() : nullptr;
  if (!lut)
  {
    return QString();
  }
  // ParaView's own preset of the colour map (its real colour space, HSV
  // wrap, log scale) with the opacity function's points: what the colour-map
  // editor's Save would write, so the fit sees the representation's
  // transfer function exactly.
  Json::Value preset = vtkSMTransferFunctionProxy::GetStateAsPreset(lut);
  if (preset.isNull() || !preset.isObject())
  {
    return QString();
  }
  if (opacity)
  {
    const Json::Value points = vtkSMTransferFunctionProxy::GetStateAsPreset(opacity);
    if (points.isObject() && points.isMember("Points"))
    {
      preset["Points"] = points["Points"];
    }
  }
  preset["Name"] = "from ParaView";
  Json::Value list(Json::arrayValue);
  list.append(preset);
  Json::StreamWriterBuilder writer;
  writer["indentation"] = "";
  return QString::fromStdString(Json::writeString(writer, list));
}

void pqPrecisionAdvisorDock::refresh()
{
  pqDataRepresentation* repr = this->Representation;
  double l = this->Model->GetRayLength();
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
      this->Model->SetRayLength(l);
    }
    scene = tr("%1: %2 x %3 x %4 voxels (l = %5), s = %6%7")
              .arg(repr->getInput() ? repr->getInput()->getSMName() : QString("?"))
              .arg(dims[0])
              .arg(dims[1])
              .arg(dims[2])
              .arg(l)
              .arg(this->SamplesPerVoxel)
              .arg(IsPrecisionVolume(repr) ? QString() : tr(" (s is the Precision Volume's; here the default)"));
  }
  this->Scene->setText(scene);
  this->ModelLabel->setText(tr("Model: %1 (%2)").arg(this->ModelName).arg(this->Model->GetKind()));
  this->Model->Advise(this->SamplesPerVoxel, this->Target->value(), this->Uncertainty->value());
  const int n = this->Model->GetNumberOfAdvisedFormats();
  this->Table->setRowCount(n);
  for (int i = 0; i < n; ++i)
  {
    const bool meets = this->Model->GetAdvisedFormatMeetsTarget(i);
    auto* name = new QTableWidgetItem(this->Model->GetAdvisedFormatName(i));
    auto* p = new QTableWidgetItem(QString::number(this->Model->GetAdvisedFormatPrecision(i)));
    auto* snr = new QTableWidgetItem(
      QString("%1 dB%2").arg(this->Model->GetAdvisedFormatSNR(i), 0, 'f', 1).arg(meets ? tr("  (meets)") : QString()));
    for (QTableWidgetItem* it : { name, p, snr })
    {
      it->setForeground(meets ? QBrush(Qt::darkGreen) : QBrush(Qt::darkRed));
    }
    this->Table->setItem(i, 0, name);
    this->Table->setItem(i, 1, p);
    this->Table->setItem(i, 2, snr);
  }
  const int smallest = this->Model->GetAdvisedSmallestPrecision();
  const QString cheapest = this->Model->GetAdvisedCheapestFormat();
  QString text = smallest > 0
    ? tr("At s = %1: p >= %2 bits reaches %3 dB; the cheapest named format is %4.")
        .arg(this->SamplesPerVoxel)
        .arg(smallest)
        .arg(this->Target->value())
        .arg(cheapest.isEmpty() ? tr("none") : cheapest)
    : tr("At s = %1 no precision up to 53 bits reaches %2 dB (sampling limits it: raise s).")
        .arg(this->SamplesPerVoxel)
        .arg(this->Target->value());
  const double ridge = this->Model->GetAdvisedRidge();
  if (std::isfinite(ridge))
  {
    text += tr(" Beyond p = %1 more precision buys nothing (ridge IV).").arg(ridge, 0, 'f', 1);
  }
  this->Suggestion->setText(text);
  this->Apply->setEnabled(IsPrecisionVolume(repr) && !cheapest.isEmpty());
  this->writeState();
}

void pqPrecisionAdvisorDock::writeState()
{
  const char* path = std::getenv("PDVR_ADVISOR_STATE");
  if (!path || !*path)
  {
    return;
  }
  QJsonObject o;
  o["scene"] = this->Scene->text();
  o["model"] = QString(this->Model->GetKind());
  o["model_label"] = this->ModelLabel->text();
  o["images_used"] = this->Model->GetImagesUsed();
  o["samples_per_voxel"] = this->SamplesPerVoxel;
  o["ray_length"] = this->Model->GetRayLength();
  o["target_db"] = this->Target->value();
  o["smallest_p"] = this->Model->GetAdvisedSmallestPrecision();
  o["cheapest"] = QString(this->Model->GetAdvisedCheapestFormat());
  o["ridge_p"] = this->Model->GetAdvisedRidge();
  o["formats"] = this->Table->rowCount();
  o["suggestion"] = this->Suggestion->text();
  o["apply_enabled"] = this->Apply->isEnabled();
  o["transfer_function_json"] = this->transferFunctionJSON();
  // What Apply changed: the representation's format, as its enumeration reads.
  o["representation_format"] = QString();
  if (IsPrecisionVolume(this->Representation))
  {
    vtkSMProperty* prop = this->Representation->getProxy()->GetProperty("Format");
    auto* domain = prop ? prop->FindDomain<vtkSMEnumerationDomain>() : nullptr;
    const int value = vtkSMPropertyHelper(this->Representation->getProxy(), "Format").GetAsInt();
    if (domain)
    {
      for (unsigned int i = 0; i < domain->GetNumberOfEntries(); ++i)
      {
        if (domain->GetEntryValue(i) == value)
        {
          o["representation_format"] = QString(domain->GetEntryText(i));
          break;
        }
      }
    }
  }
  QFile f(QString(path) + ".tmp");
  if (f.open(QIODevice::WriteOnly))
  {
    f.write(QJsonDocument(o).toJson());
    f.close();
    QFile::remove(path);
    QFile::rename(QString(path) + ".tmp", path);
  }
}

void pqPrecisionAdvisorDock::useMeanModel()
{
  this->Model->ResetToPaperMean();
  this->ModelName = tr("paper's mean model (Table 3)");
  this->Uncertainty->setValue(10);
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
  if (!this->Model->Load(file.toUtf8().constData()))
  {
    this->Suggestion->setText(tr("Could not load %1: %2").arg(file).arg(this->Model->GetLastError()));
    return;
  }
  this->ModelName = file;
  this->Uncertainty->setValue(QString(this->Model->GetKind()) == "instance" ? 2.0 : 10.0);
  this->refresh();
}

void pqPrecisionAdvisorDock::fitModel()
{
  pqDataRepresentation* repr = this->Representation;
  pqServer* server = pqActiveObjects::instance().activeServer();
  if (!repr || !repr->getOutputPortFromInput())
  {
    this->Suggestion->setText(tr("Fit: select a representation of volume data first."));
    return;
  }
  if (server && server->isRemote())
  {
    this->Suggestion->setText(tr("Fit needs the data in this process (built-in server); with a remote server use "
                                 "'precision-dvr fit' there and Load the model."));
    return;
  }
  pqOutputPort* port = repr->getOutputPortFromInput();
  vtkAlgorithm* alg = vtkAlgorithm::SafeDownCast(port->getSource()->getProxy()->GetClientSideObject());
  vtkImageData* image = alg ? vtkImageData::SafeDownCast(alg->GetOutputDataObject(port->getPortNumber())) : nullptr;
  const QString tf = this->transferFunctionJSON();
  if (!image || tf.isEmpty())
  {
    this->Suggestion->setText(tr("Fit: the active data is not image data with a transfer function."));
    return;
  }
  QApplication::setOverrideCursor(QCursor(Qt::WaitCursor));
  this->Model->SetInputData(image);
  vtkSNRLandscape* L = this->Model->GetLandscapeFilter();
  L->SetTransferFunctionJSON(tf.toUtf8().constData());
  L->SetNormalizedTransferFunction(false);
  L->SetImageSize(32, 32);
  const QString cache = QDir::homePath() + "/.cache/precisiondvr/renders";
  L->SetCacheDirectory(cache.toUtf8().constData());
  const bool ok = this->Model->FitInstancePS();
  QApplication::restoreOverrideCursor();
  if (!ok)
  {
    this->Suggestion->setText(tr("Fit failed: %1").arg(this->Model->GetLastError()));
    this->Model->ResetToPaperMean();
    return;
  }
  this->ModelName = tr("instance model of %1 (%2 images)")
                      .arg(port->getSource()->getSMName())
                      .arg(this->Model->GetImagesUsed());
  this->Uncertainty->setValue(2.0);
  this->refresh();
}

void pqPrecisionAdvisorDock::applyCheapest()
{
  pqDataRepresentation* repr = this->Representation;
  const QString cheapest = this->Model->GetAdvisedCheapestFormat();
  if (!IsPrecisionVolume(repr) || cheapest.isEmpty())
  {
    return;
  }
  vtkSMProxy* p = repr->getProxy();
  // The Format enumeration: 0 custom, then the named formats in order.
  for (int i = 0; i < this->Model->GetNumberOfAdvisedFormats(); ++i)
  {
    if (cheapest == this->Model->GetAdvisedFormatName(i))
    {
      vtkSMPropertyHelper(p, "Format").Set(i + 1);
      p->UpdateVTKObjects();
      repr->renderViewEventually();
      break;
    }
  }
}
