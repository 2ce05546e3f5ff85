/**
 * @class pqPrecisionAdvisorDock
 * @brief "Precision Advisor" dock: for the active representation's data,
 * transfer function and sampling rate, the error model's predicted SNR of
 * each named format, the smallest precision that reaches a target SNR, and
 * ridge IV; Fit, Compare with Reference and (for ParaView's stock Volume)
 * Audit this Volume.
 *
 * Model, view and controller: pqPrecisionAdvisorModel holds the scene, the
 * models (the descriptor mean model of the scene in the octave form until
 * a fit or a loaded model; the form chosen here) and the results with the
 * scene each was made for; the views are laid out in .ui files
 * (pqPrecisionAdvisorDock.ui, with pqPrecisionAdvisorChart and
 * pqPrecisionAuditPanel); pqPrecisionJobController runs Fit, Compare and
 * Audit one at a time, with one progress bar and one Cancel that stops the
 * job that runs; a second job is refused with a message until the first
 * ends. This class connects them: the user's actions to the model and the
 * controller, and every change of the model to the views. A scene with
 * settings the precision ray caster does not compute (Shade, other blend
 * modes, cropping...) is not advised on, fitted or compared: the dock says
 * which settings. With a test probe (pqTestProbe) it reports what it shows
 * as the "advisor" section.
 */
#ifndef pqPrecisionAdvisorDock_h
#define pqPrecisionAdvisorDock_h

#include <QDockWidget>
#include <QJsonObject>

#include <memory>

class pqDataRepresentation;
class pqPrecisionAdvisorModel;
class pqPrecisionFrameCosts;
class pqPrecisionJob;
class pqPrecisionJobController;

class pqPrecisionAdvisorDock : public QDockWidget
{
  Q_OBJECT
public:
  pqPrecisionAdvisorDock(const QString& title, QWidget* parent = nullptr);
  pqPrecisionAdvisorDock(QWidget* parent = nullptr);
  ~pqPrecisionAdvisorDock() override;

private Q_SLOTS:
  void render();
  void fit();
  void compare();
  void audit();
  void applyCheapest();
  void loadModel();
  void chooseModelForm(int index);
  void jobFinished(pqPrecisionJob* job, int state);
  void jobRefused(const QString& message);

private:
  void renderAdvice();
  void renderChart();
  void renderComparison();
  void renderAudit();
  void renderJob();
  QJsonObject probeState() const;
  QJsonObject ProbeState; // what render() last showed, for the probe's writes

  struct UI;
  std::unique_ptr<UI> Ui;
  pqPrecisionAdvisorModel* Model;
  pqPrecisionJobController* Jobs;
  pqPrecisionFrameCosts* Costs;
  QString JobMessage; // the last job's outcome
  QString JobMessageScene; // the OutcomeKey of the scene it speaks of
  bool JobMessageFailed = false;
  QString Refusal; // why a job asked for while one ran was refused (shown until that one ends)
  bool Rendering = false;
};

#endif
