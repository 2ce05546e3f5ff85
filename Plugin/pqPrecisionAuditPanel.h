/**
 * @class pqPrecisionAuditPanel
 * @brief The advisor dock's Audit this Volume view (pqPrecisionAuditPanel.ui):
 * its button and image size, a status line, and an audit's record shown as
 * a summary (the real renderer's SNR, the simulation's, their difference,
 * the share of identical pixels) and a table (the attribution: each stage
 * made exact in turn and alone; the recommendations with their predicted
 * and, where VTK can make the change, real gains). It shows what it is
 * given; the dock decides whether a record still belongs to the scene.
 */
#ifndef pqPrecisionAuditPanel_h
#define pqPrecisionAuditPanel_h

#include <QGroupBox>
#include <QJsonObject>

#include <memory>

class QPushButton;
class QSpinBox;

class pqPrecisionAuditPanel : public QGroupBox
{
  Q_OBJECT
public:
  explicit pqPrecisionAuditPanel(QWidget* parent = nullptr);
  ~pqPrecisionAuditPanel() override;

  QPushButton* auditButton() const;
  QSpinBox* sizeBox() const;
  /** The longest side of the audit's image (pixels). */
  int longestSide() const;

  /** The status line; failed shows it in red. */
  void setStatus(const QString& text, bool failed = false);
  /** An audit's record (audit.json); stale: it was made for another scene (why). */
  void showRecord(const QJsonObject& record, const QString& stale = QString());
  void clearRecord();
  /** What the panel shows, for the test probe. */
  QJsonObject describe() const;

private:
  void fitTableHeight();
  struct UI;
  std::unique_ptr<UI> Ui;
};

#endif
