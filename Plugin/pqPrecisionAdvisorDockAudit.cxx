// pqPrecisionAdvisorDock's "Audit this Volume": for ParaView's stock
// "Volume" representation of image data (built-in session), the view's
// scene as `precision-dvr audit` takes it (docs/audit.md, docs/plugin.md):
//   - the representation's input, its coloured point array as the active
//     scalars, written to a .vti by a worker thread (the GUI never waits);
//   - the colour map and opacity function as ParaView colour-map JSON in
//     data units (pqPrecisionTransferFunctionJSON, as the colour-map editor
//     saves them);
//   - the view's camera (position, focal point, view up, view angle) and
//     size (at its aspect, at most AuditSize pixels a side);
//   - the mapper (VolumeRenderingMode: "Ray Cast Only" is VTK's fixed-point
//     ray caster, "Smart" and "GPU Based" its GPU ray caster here), the
//     representation's ScalarOpacityUnitDistance and the sample distance a
//     still render uses (vtkVolumeMapper::SpacingAdjustedSampleDistance,
//     which vtkSmartVolumeMapper locks its mappers to);
//   - one rank (the built-in session).
// The audit runs as a QProcess (bin/precision-dvr of the source tree this
// plugin was built from, on its build), polled with its elapsed time and
// last line of output; Cancel terminates it. Its audit.json is shown as a
// summary and a table (attribution, recommendations). Nothing in the
// user's pipeline, view or colour map is changed.
#include "pqPrecisionAdvisorDock.h"
#include "pqPrecisionTransferFunction.h"

#include "pqActiveObjects.h"
#include "pqDataRepresentation.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqServer.h"
#include "pqView.h"
#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkPVDataInformation.h"
#include "vtkPointData.h"
#include "vtkSMEnumerationDomain.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMRenderViewProxy.h"
#include "vtkSmartPointer.h"
#include "vtkXMLImageDataWriter.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLabel>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QVBoxLayout>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>

#ifndef PRECISIONDVR_SOURCE_DIR
#define PRECISIONDVR_SOURCE_DIR ""
#endif
#ifndef PRECISIONDVR_BINARY_DIR
#define PRECISIONDVR_BINARY_DIR ""
#endif

namespace
{
QString dB(const QJsonValue& v)
{
  if (v.isString())
  {
    return v.toString(); // "inf", as json_safe writes an infinite SNR
  }
  return v.isDouble() ? QString::number(v.toDouble(), 'f', 2) : QStringLiteral("-");
}

QString signedDB(const QJsonValue& v)
{
  if (!v.isDouble())
  {
    return v.isString() ? v.toString() : QStringLiteral("-");
  }
  const double x = v.toDouble();
  return (x >= 0 ? QStringLiteral("+") : QString()) + QString::number(x, 'f', 2);
}

// bin/precision-dvr of the source tree this plugin was built from (or
// PDVR_AUDIT_LAUNCHER), and the build it runs on (PRECISIONDVR_BUILD, else
// this plugin's build).
QString findLauncher()
{
  const char* env = std::getenv("PDVR_AUDIT_LAUNCHER");
  if (env && *env)
  {
    return QString::fromLocal8Bit(env);
  }
  return QString(PRECISIONDVR_SOURCE_DIR) + "/bin/precision-dvr";
}

QString buildDir()
{
  const char* env = std::getenv("PRECISIONDVR_BUILD");
  return env && *env ? QString::fromLocal8Bit(env) : QString(PRECISIONDVR_BINARY_DIR);
}

QString tail(const QByteArray& text, int lines)
{
  QStringList all = QString::fromUtf8(text).split('\n', Qt::SkipEmptyParts);
  while (all.size() > lines)
  {
    all.removeFirst();
  }
  return all.join('\n');
}
} // namespace

QString pqPrecisionAdvisorDock::auditLauncher()
{
  return findLauncher();
}

bool pqPrecisionAdvisorDock::isStockVolume(pqDataRepresentation* repr)
{
  vtkSMProxy* p = repr ? repr->getProxy() : nullptr;
  return p && p->GetProperty("Representation") &&
    QString(vtkSMPropertyHelper(p, "Representation").GetAsString()) == QLatin1String("Volume");
}

void pqPrecisionAdvisorDock::buildAudit(QWidget* body, QVBoxLayout* layout)
{
  this->AuditBox = new QGroupBox(tr("Audit (stock Volume)"), body);
  this->AuditBox->setObjectName("AuditBox");
  QVBoxLayout* v = new QVBoxLayout(this->AuditBox);
  QHBoxLayout* row = new QHBoxLayout();
  this->Audit = new QPushButton(tr("Audit this Volume"), this->AuditBox);
  this->Audit->setObjectName("AuditButton");
  this->Audit->setToolTip(
    tr("Render this view's scene with the real VTK mapper (its mode, sample and unit distance), the exact "
       "reference and the simulation of that renderer, in a separate process (precision-dvr audit); "
       "show their SNR, which stage costs what and what would help. Nothing in the pipeline changes."));
  this->AuditCancel = new QPushButton(tr("Cancel"), this->AuditBox);
  this->AuditCancel->setObjectName("AuditCancelButton");
  this->AuditCancel->setEnabled(false);
  this->AuditSize = new QSpinBox(this->AuditBox);
  this->AuditSize->setObjectName("AuditSize");
  this->AuditSize->setRange(16, 4096);
  this->AuditSize->setValue(200);
  this->AuditSize->setSuffix(tr(" px"));
  this->AuditSize->setToolTip(tr("The audit renders the view's camera at the view's aspect, at most this many "
                                 "pixels a side (the exact reference costs a lot per pixel)"));
  row->addWidget(this->Audit, 1);
  row->addWidget(this->AuditCancel);
  v->addLayout(row);
  QHBoxLayout* size = new QHBoxLayout();
  size->addWidget(new QLabel(tr("Image: the view's aspect, at most"), this->AuditBox));
  size->addWidget(this->AuditSize);
  size->addStretch(1);
  v->addLayout(size);
  this->AuditStatus = new QLabel(this->AuditBox);
  this->AuditStatus->setObjectName("AuditStatus");
  this->AuditStatus->setWordWrap(true);
  this->AuditStatus->setTextInteractionFlags(Qt::TextSelectableByMouse);
  this->AuditSummary = new QLabel(this->AuditBox);
  this->AuditSummary->setObjectName("AuditSummary");
  this->AuditSummary->setWordWrap(true);
  this->AuditSummary->setTextInteractionFlags(Qt::TextSelectableByMouse);
  // Long words (a folder, the profile's description) must not widen the
  // dock: the labels take the width they are given and wrap in it.
  for (QLabel* label : { this->AuditStatus, this->AuditSummary })
  {
    label->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  }
  this->AuditTable = new QTableWidget(0, 3, this->AuditBox);
  this->AuditTable->setObjectName("AuditTable");
  // No header: its heading rows say what the columns are in each part.
  this->AuditTable->horizontalHeader()->setVisible(false);
  this->AuditTable->setWordWrap(true);
  this->AuditTable->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  this->AuditTable->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  this->AuditTable->horizontalHeader()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
  this->AuditTable->verticalHeader()->setVisible(false);
  this->AuditTable->verticalHeader()->setDefaultSectionSize(this->AuditTable->fontMetrics().height() + 4);
  // Long changes wrap: the rows follow the first column's width, and the
  // table is as tall as all its rows (the dock scrolls).
  QTableWidget* table = this->AuditTable;
  auto fit = [table]() {
    table->resizeRowsToContents();
    int height = 2 * table->frameWidth();
    for (int r = 0; r < table->rowCount(); ++r)
    {
      height += table->rowHeight(r);
    }
    table->setMinimumHeight(height);
    table->setMaximumHeight(height);
  };
  QObject::connect(table->horizontalHeader(), &QHeaderView::sectionResized, table, fit);
  this->AuditTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
  this->AuditTable->setVisible(false);
  v->addWidget(this->AuditStatus);
  v->addWidget(this->AuditSummary);
  v->addWidget(this->AuditTable);
  layout->addWidget(this->AuditBox);
  this->AuditBox->setVisible(false);
  this->AuditPoll.setInterval(200);
  QObject::connect(this->Audit, &QPushButton::clicked, this, &pqPrecisionAdvisorDock::auditVolume);
  QObject::connect(this->AuditCancel, &QPushButton::clicked, this, &pqPrecisionAdvisorDock::cancelAudit);
  QObject::connect(&this->AuditPoll, &QTimer::timeout, this, &pqPrecisionAdvisorDock::pollAudit);
}

void pqPrecisionAdvisorDock::refreshAudit()
{
  if (!this->AuditBox)
  {
    return;
  }
  pqDataRepresentation* repr = this->Representation;
  const bool running = this->AuditProcess != nullptr || this->AuditWrite.valid();
  const bool stock = isStockVolume(repr);
  pqServer* server = repr ? repr->getServer() : nullptr;
  const bool remote = server && server->isRemote();
  // Shown for a stock Volume, and while an audit or its result is there.
  this->AuditBox->setVisible(stock || running || !this->AuditResult.isEmpty() || !this->AuditError.isEmpty());
  this->Audit->setEnabled(stock && !remote && !running);
  this->AuditCancel->setEnabled(running);
  if (!running && stock && remote)
  {
    this->AuditStatus->setText(tr("Auditing needs the built-in session: the audit renders the data in this "
                                  "process's machine with one rank, and this view's data is on a remote server. "
                                  "Open the data in a built-in session (File > Disconnect) to audit it."));
  }
  else if (!running && this->AuditArgs.isEmpty() && this->AuditError.isEmpty()) // nothing audited yet
  {
    this->AuditStatus->setText(stock
        ? tr("Audits what ParaView's Volume mapper makes of this view against the exact image.")
        : QString());
  }
}

void pqPrecisionAdvisorDock::startAuditProcess()
{
  this->AuditProcess = new QProcess(this);
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  if (!buildDir().isEmpty())
  {
    env.insert("PRECISIONDVR_BUILD", buildDir());
  }
  env.insert("PYTHONUNBUFFERED", "1"); // its progress lines as they come
  this->AuditProcess->setProcessEnvironment(env);
  this->AuditProcess->setWorkingDirectory(this->AuditDir);
  QObject::connect(this->AuditProcess, QOverload<int, QProcess::ExitStatus>::of(&QProcess::finished), this,
    &pqPrecisionAdvisorDock::auditFinished);
  QObject::connect(
    this->AuditProcess, &QProcess::errorOccurred, this, &pqPrecisionAdvisorDock::auditFailedToStart);
  this->AuditProcess->start(auditLauncher(), this->AuditArgs);
  QFile commandLine(this->AuditDir + "/command.txt"); // to run it again by hand
  if (commandLine.open(QIODevice::WriteOnly))
  {
    QStringList quoted{ auditLauncher() };
    for (const QString& a : this->AuditArgs)
    {
      quoted << "'" + a + "'";
    }
    commandLine.write(quoted.join(' ').toUtf8() + "\n");
  }
}

void pqPrecisionAdvisorDock::pollAudit()
{
  const QString seconds = QString::number(this->AuditClock.elapsed() / 1000.0, 'f', 0);
  if (this->AuditWrite.valid())
  {
    if (this->AuditWrite.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
    {
      this->AuditStatus->setText(tr("Writing the volume... %1 s").arg(seconds));
      this->writeState();
      return;
    }
    const std::string error = this->AuditWrite.get();
    if (this->AuditCancelled)
    {
      return this->endAudit(tr("Audit cancelled."), false);
    }
    if (!error.empty())
    {
      return this->endAudit(tr("Audit failed: %1").arg(QString::fromStdString(error)), true);
    }
    this->startAuditProcess();
    this->refreshAudit();
  }
  if (!this->AuditProcess)
  {
    this->AuditPoll.stop();
    return;
  }
  // The event loop's longest gap between two polls while the audit runs.
  this->AuditLongestGapMs =
    std::max(this->AuditLongestGapMs, static_cast<double>(this->AuditSincePoll.restart()) - this->AuditPoll.interval());
  // The process's last line of output says what it does (real, simulated,
  // reference...); its comma lists get spaces to wrap at.
  QString out = tail(this->AuditProcess->peek(1 << 20), 1);
  out.replace(QRegularExpression(",(?=\\S)"), ", ");
  this->AuditStatus->setText(tr("Auditing %1... %2 s%3")
                               .arg(this->AuditScene)
                               .arg(seconds)
                               .arg(out.isEmpty() ? QString() : "\n" + out.left(200)));
  this->writeState();
}

void pqPrecisionAdvisorDock::cancelAudit()
{
  if (this->AuditWrite.valid())
  {
    this->AuditCancelled = true; // pollAudit ends it when the writer is done
    return;
  }
  if (this->AuditProcess)
  {
    this->AuditCancelled = true;
    this->AuditProcess->terminate();
    // A process that ignores SIGTERM: killed after 3 s; finished() then ends it.
    QPointer<QProcess> process = this->AuditProcess;
    QTimer::singleShot(3000, this, [process]() {
      if (process && process->state() != QProcess::NotRunning)
      {
        process->kill();
      }
    });
    this->AuditStatus->setText(tr("Cancelling the audit..."));
    this->writeState();
  }
}

// The dock goes (ParaView exits): no audit outlives it.
void pqPrecisionAdvisorDock::stopAudit()
{
  this->AuditPoll.stop();
  if (this->AuditWrite.valid())
  {
    this->AuditWrite.wait();
  }
  if (this->AuditProcess)
  {
    this->AuditProcess->disconnect(this);
    this->AuditProcess->kill();
    this->AuditProcess->waitForFinished(3000);
    delete this->AuditProcess;
    this->AuditProcess = nullptr;
  }
}

void pqPrecisionAdvisorDock::auditFailedToStart(QProcess::ProcessError error)
{
  if (error != QProcess::FailedToStart || !this->AuditProcess)
  {
    return; // crashes and exits come through finished()
  }
  this->endAudit(tr("Audit failed: %1 did not start (%2).").arg(auditLauncher(), this->AuditProcess->errorString()), true);
}

void pqPrecisionAdvisorDock::auditFinished(int code, QProcess::ExitStatus status)
{
  if (!this->AuditProcess)
  {
    return;
  }
  const QString seconds = QString::number(this->AuditClock.elapsed() / 1000.0, 'f', 1);
  const QString errors = tail(this->AuditProcess->readAllStandardError(), 6);
  if (this->AuditCancelled)
  {
    return this->endAudit(tr("Audit cancelled after %1 s.").arg(seconds), false);
  }
  if (status != QProcess::NormalExit || code != 0)
  {
    return this->endAudit(tr("Audit failed after %1 s (%2):\n%3")
                            .arg(seconds)
                            .arg(status == QProcess::NormalExit ? tr("exit code %1").arg(code) : tr("crashed"))
                            .arg(errors.isEmpty() ? tr("no message") : errors),
      true);
  }
  QFile file(this->AuditDir + "/out/audit.json");
  QJsonParseError parse;
  const QJsonDocument doc =
    file.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(file.readAll(), &parse) : QJsonDocument();
  if (!doc.isObject())
  {
    return this->endAudit(tr("Audit failed: no readable %1 after %2 s.").arg(file.fileName(), seconds), true);
  }
  this->showAudit(doc.object());
  this->endAudit(tr("Audited %1 in %2 s. Images: %3/out").arg(this->AuditScene, seconds, this->AuditDir), false);
}

void pqPrecisionAdvisorDock::endAudit(const QString& message, bool failed)
{
  this->AuditPoll.stop();
  if (this->AuditProcess)
  {
    this->AuditProcess->disconnect(this);
    if (this->AuditProcess->state() != QProcess::NotRunning)
    {
      this->AuditProcess->kill();
      this->AuditProcess->waitForFinished(1000);
    }
    this->AuditProcess->deleteLater();
    this->AuditProcess = nullptr;
  }
  QFile::remove(this->AuditDir + "/volume.vti"); // the input copy: as large as the data
  this->AuditError = failed ? message : QString();
  this->AuditStatus->setText(message);
  this->AuditStatus->setStyleSheet(failed ? "color: #a00000;" : QString());
  this->refreshAudit();
  this->writeState();
}

void pqPrecisionAdvisorDock::showAudit(const QJsonObject& audit)
{
  this->AuditResult = audit;
  const double identical = audit["pixels_identical"].toDouble(-1);
  this->AuditSummary->setText(
    tr("<b>Real</b> %1 (%2): <b>%3 dB</b>; <b>simulated</b> <b>%4 dB</b> (difference %5 dB); %6% of pixels "
       "identical. Against the exact image (p = 53, s = %7).")
      .arg(audit["renderer"].toString(), audit["real"].toObject()["opengl_renderer"].toString())
      .arg(dB(audit["real_snr_db"]), dB(audit["simulated_snr_db"]), signedDB(audit["difference_db"]))
      .arg(identical >= 0 ? QString::number(100.0 * identical, 'f', 2) : QString("-"))
      .arg(audit["reference"].toObject()["s"].toDouble()));
  const QJsonArray steps = audit["attribution"].toArray();
  const QJsonArray recs = audit["recommendations"].toArray();
  QTableWidget* t = this->AuditTable;
  t->setRowCount(0);
  auto add = [t](const QString& a, const QString& b, const QString& c, bool heading) {
    const int r = t->rowCount();
    t->insertRow(r);
    int column = 0;
    for (const QString& text : { a, b, c })
    {
      auto* item = new QTableWidgetItem(text);
      if (heading)
      {
        QFont f = item->font();
        f.setBold(true);
        item->setFont(f);
      }
      item->setToolTip(text);
      if (column > 0)
      {
        item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      }
      t->setItem(r, column++, item);
    }
  };
  add(tr("made exact in turn (dB)"), tr("gain"), tr("alone"), true);
  for (const QJsonValue& s : steps)
  {
    const QJsonObject o = s.toObject();
    add(o["stage"].toString(), signedDB(o["gain_db"]), signedDB(o["gain_alone_db"]), false);
  }
  add(tr("recommendation (dB)"), tr("predicted"), tr("real"), true);
  for (const QJsonValue& r : recs)
  {
    const QJsonObject o = r.toObject();
    add(o["change"].toString(), signedDB(o["predicted_gain_db"]),
      o.contains("real_gain_db") ? signedDB(o["real_gain_db"]) : QStringLiteral("-"), false);
  }
  t->setVisible(true);
  Q_EMIT t->horizontalHeader()->sectionResized(0, 0, t->columnWidth(0)); // rows and height to the contents
}

QJsonObject pqPrecisionAdvisorDock::auditState() const
{
  QJsonObject o;
  o["running"] = this->AuditProcess != nullptr || this->AuditWrite.valid();
  o["visible"] = this->AuditBox && this->AuditBox->isVisible();
  o["enabled"] = this->Audit && this->Audit->isEnabled();
  o["status"] = this->AuditStatus ? this->AuditStatus->text() : QString();
  o["summary"] = this->AuditSummary ? this->AuditSummary->text() : QString();
  o["error"] = this->AuditError;
  o["scene"] = this->AuditScene;
  o["arguments"] = QJsonArray::fromStringList(this->AuditArgs);
  o["folder"] = this->AuditDir;
  o["longest_poll_gap_ms"] = this->AuditLongestGapMs;
  o["seconds"] = this->AuditClock.isValid() ? this->AuditClock.elapsed() / 1000.0 : 0.0;
  o["table_rows"] = this->AuditTable ? this->AuditTable->rowCount() : 0;
  if (this->AuditSize)
  {
    o["size"] = this->AuditSize->value();
    const QPoint at = this->AuditSize->mapToGlobal(QPoint(0, 0));
    o["size_rect"] = QJsonArray{ at.x(), at.y(), this->AuditSize->width(), this->AuditSize->height(),
      this->AuditSize->isVisible() && !this->AuditSize->visibleRegion().isEmpty() };
  }
  QJsonArray rows;
  for (int r = 0; this->AuditTable && r < this->AuditTable->rowCount(); ++r)
  {
    QJsonArray row;
    for (int c = 0; c < 3; ++c)
    {
      row.append(this->AuditTable->item(r, c) ? this->AuditTable->item(r, c)->text() : QString());
    }
    rows.append(row);
  }
  o["table"] = rows;
  if (!this->AuditResult.isEmpty())
  {
    for (const char* key : { "real_snr_db", "simulated_snr_db", "difference_db", "pixels_identical", "renderer",
           "sample_distance", "scene" })
    {
      o[key] = this->AuditResult[key];
    }
  }
  return o;
}
