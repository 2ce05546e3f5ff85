#include "pqPrecisionAuditPanel.h"
#include "ui_pqPrecisionAuditPanel.h"

#include <QHeaderView>
#include <QJsonArray>

struct pqPrecisionAuditPanel::UI : public Ui::pqPrecisionAuditPanel
{
};

namespace
{
QString Db(const QJsonValue& v)
{
  if (v.isString())
  {
    return v.toString(); // "inf", as audit.json writes an infinite SNR
  }
  return v.isDouble() ? QString::number(v.toDouble(), 'f', 2) : QStringLiteral("-");
}

QString SignedDb(const QJsonValue& v)
{
  if (!v.isDouble())
  {
    return v.isString() ? v.toString() : QStringLiteral("-");
  }
  const double x = v.toDouble();
  return (x >= 0 ? QStringLiteral("+") : QString()) + QString::number(x, 'f', 2);
}
} // namespace

pqPrecisionAuditPanel::pqPrecisionAuditPanel(QWidget* parent)
  : QGroupBox(parent)
  , Ui(new UI)
{
  this->Ui->setupUi(this);
  QTableWidget* t = this->Ui->AuditTable;
  t->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  t->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  t->horizontalHeader()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
  t->verticalHeader()->setDefaultSectionSize(t->fontMetrics().height() + 4);
  // Long changes wrap: the rows follow the first column's width, and the
  // table is as tall as all its rows (the dock scrolls).
  QObject::connect(t->horizontalHeader(), &QHeaderView::sectionResized, this, [this]() { this->fitTableHeight(); });
  t->setVisible(false);
}

pqPrecisionAuditPanel::~pqPrecisionAuditPanel() = default;

QPushButton* pqPrecisionAuditPanel::auditButton() const
{
  return this->Ui->AuditButton;
}

QSpinBox* pqPrecisionAuditPanel::sizeBox() const
{
  return this->Ui->AuditSize;
}

int pqPrecisionAuditPanel::longestSide() const
{
  return this->Ui->AuditSize->value();
}

void pqPrecisionAuditPanel::setStatus(const QString& text, bool failed)
{
  this->Ui->AuditStatus->setText(text);
  this->Ui->AuditStatus->setStyleSheet(failed ? "color: #a00000;" : QString());
}

void pqPrecisionAuditPanel::fitTableHeight()
{
  QTableWidget* t = this->Ui->AuditTable;
  t->resizeRowsToContents();
  int height = 2 * t->frameWidth();
  for (int r = 0; r < t->rowCount(); ++r)
  {
    height += t->rowHeight(r);
  }
  t->setMinimumHeight(height);
  t->setMaximumHeight(height);
}

void pqPrecisionAuditPanel::clearRecord()
{
  this->Ui->AuditSummary->clear();
  this->Ui->AuditTable->setRowCount(0);
  this->Ui->AuditTable->setVisible(false);
}

void pqPrecisionAuditPanel::showRecord(const QJsonObject& audit, const QString& stale)
{
  const double identical = audit["pixels_identical"].toDouble(-1);
  QString summary = tr("<b>Real</b> %1 (%2): <b>%3 dB</b>; <b>simulated</b> <b>%4 dB</b> (difference %5 dB); %6% of "
                       "pixels identical. Against the exact image (p = 53, s = %7).")
                      .arg(audit["renderer"].toString(), audit["real"].toObject()["opengl_renderer"].toString())
                      .arg(Db(audit["real_snr_db"]), Db(audit["simulated_snr_db"]), SignedDb(audit["difference_db"]))
                      .arg(identical >= 0 ? QString::number(100.0 * identical, 'f', 2) : QString("-"))
                      .arg(audit["reference"].toObject()["s"].toDouble());
  if (!stale.isEmpty())
  {
    summary = tr("<span style=\"color:#a04000\"><b>Stale</b>: %1 changed since this audit; Audit again for this "
                 "view.</span><br>")
                .arg(stale.toHtmlEscaped()) +
      summary;
  }
  this->Ui->AuditSummary->setText(summary);
  QTableWidget* t = this->Ui->AuditTable;
  t->setRowCount(0);
  auto add = [t, &stale](const QString& a, const QString& b, const QString& c, bool heading) {
    const int r = t->rowCount();
    t->insertRow(r);
    int column = 0;
    for (const QString& text : { a, b, c })
    {
      auto* item = new QTableWidgetItem(text);
      QFont f = item->font();
      f.setBold(heading);
      item->setFont(f);
      item->setToolTip(text);
      if (!stale.isEmpty())
      {
        item->setForeground(QBrush(Qt::gray)); // another scene's numbers
      }
      if (column > 0)
      {
        item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      }
      t->setItem(r, column++, item);
    }
  };
  add(tr("made exact in turn (dB)"), tr("gain"), tr("alone"), true);
  for (const QJsonValue& s : audit["attribution"].toArray())
  {
    const QJsonObject o = s.toObject();
    add(o["stage"].toString(), SignedDb(o["gain_db"]), SignedDb(o["gain_alone_db"]), false);
  }
  add(tr("recommendation (dB)"), tr("predicted"), tr("real"), true);
  for (const QJsonValue& r : audit["recommendations"].toArray())
  {
    const QJsonObject o = r.toObject();
    add(o["change"].toString(), SignedDb(o["predicted_gain_db"]),
      o.contains("real_gain_db") ? SignedDb(o["real_gain_db"]) : QStringLiteral("-"), false);
  }
  t->setVisible(true);
  this->fitTableHeight();
}

QJsonObject pqPrecisionAuditPanel::describe() const
{
  QJsonObject o;
  o["visible"] = this->isVisible();
  o["enabled"] = this->Ui->AuditButton->isEnabled();
  o["status"] = this->Ui->AuditStatus->text();
  o["summary"] = this->Ui->AuditSummary->text();
  o["size"] = this->Ui->AuditSize->value();
  o["table_rows"] = this->Ui->AuditTable->isVisible() ? this->Ui->AuditTable->rowCount() : 0;
  QJsonArray rows;
  for (int r = 0; this->Ui->AuditTable->isVisible() && r < this->Ui->AuditTable->rowCount(); ++r)
  {
    QJsonArray row;
    for (int c = 0; c < 3; ++c)
    {
      row.append(this->Ui->AuditTable->item(r, c) ? this->Ui->AuditTable->item(r, c)->text() : QString());
    }
    rows.append(row);
  }
  o["table"] = rows;
  return o;
}
