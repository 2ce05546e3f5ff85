/**
 * @class pqPrecisionAdvisorDock
 * @brief "Precision Advisor" dock: for the active representation's data,
 * transfer function and sampling rate, the error model's predicted SNR of
 * each named format, the smallest precision that reaches a target SNR, and
 * ridge IV, beyond which more precision buys at most 3 dB (nothing in the
 * paper's form, where the terms meet in a corner).
 *
 * The model is the paper's mean (Table 3) until the user loads one from a
 * file (`precision-dvr fit`) or fits an instance model to the active data
 * (a few small renders, through the render cache). The fit runs in the
 * background (vtkPrecisionAdvisor) with its progress and a Cancel button in
 * the dock; the GUI stays usable. With a remote server it runs there
 * (vtkPrecisionRemoteFit through a proxy, polled), where the data is. A fitted model is used only while the
 * scene is the one it was fitted on (data set, array, transfer function,
 * q, camera kind): after a change the dock says what changed, shows the
 * mean model's advice, and Fit (now "Re-fit") fits again on one click;
 * there is no automatic re-fit, since editing a colour map changes the
 * scene many times a second. "Apply" sets the cheapest format that meets
 * the target on a "Precision Volume" representation. "Compare" renders the
 * active view at its format and at the reference (a Precision Reference
 * Comparison, kept in the pipeline, shown beside the view) and puts the
 * measured SNR beside the predicted one. The Chart tab draws the model
 * against p, against s, and the formats' SNR against their predicted frame
 * times (pqPrecisionAdvisorChart). With
 * PDVR_ADVISOR_STATE set, every update is also written there as JSON (what
 * the panel shows, the fit's progress, the longest event-loop stall during a
 * fit and the buttons' screen rectangles; used by the GUI tests); with
 * PDVR_STALL_LOG set, every event-loop stall over 50 ms while a fit or
 * compare runs is printed.
 *
 * For ParaView's stock "Volume" representation, "Audit this Volume"
 * (pqPrecisionAdvisorDockAudit.cxx) runs `precision-dvr audit` on the view's
 * scene (its data, transfer functions, camera, size, mapper mode, sample
 * and unit distance) in a separate process and shows the real renderer's
 * SNR, the simulation's, the attribution and the recommendations.
 */
#ifndef pqPrecisionAdvisorDock_h
#define pqPrecisionAdvisorDock_h

#include <QDockWidget>
#include <QPointer>

#include "vtkSmartPointer.h"

#include <QElapsedTimer>
#include <QJsonObject>
#include <QProcess>
#include <QTimer>

#include <future>
#include <map>
#include <string>

class QDoubleSpinBox;
class QLabel;
class QGroupBox;
class QProgressBar;
class QSpinBox;
class QPushButton;
class QTableWidget;
class QVBoxLayout;
class pqPrecisionAdvisorChart;
class pqView;
class pqDataRepresentation;
class pqOutputPort;
class pqPipelineSource;
class pqServer;
class vtkEventQtSlotConnect;
class vtkPrecisionAdvisor;
class vtkSMProxy;
class vtkSMSourceProxy;
class vtkImageData;
class vtkPrecisionReferenceComparison;

class pqPrecisionAdvisorDock : public QDockWidget
{
  Q_OBJECT
public:
  pqPrecisionAdvisorDock(const QString& title, QWidget* parent = nullptr);
  pqPrecisionAdvisorDock(QWidget* parent = nullptr);
  ~pqPrecisionAdvisorDock() override;

private Q_SLOTS:
  void setRepresentation(pqDataRepresentation* repr);
  void refresh();
  void loadModel();
  void fitModel();
  void cancelFit();
  void pollFit();
  void heartbeat();
  void useMeanModel();
  void applyCheapest();
  void forgetSource(pqPipelineSource* source);
  void compareWithReference(); // pqPrecisionAdvisorDockCompare.cxx
  void pollCompare();
  void showComparison();
  void updateChart(); // pqPrecisionAdvisorDockChart.cxx
  void frameRendered();
  void pollCosts();
  void forgetAll();
  void auditVolume(); // pqPrecisionAdvisorDockAudit.cxx
  void cancelAudit();
  void pollAudit();
  void auditFinished(int code, QProcess::ExitStatus status);
  void auditFailedToStart(QProcess::ProcessError error);

private:
  static bool isPrecisionVolume(pqDataRepresentation* repr);
  void build();
  void writeState(); // pqPrecisionAdvisorDockState.cxx
  QString updateScene();
  void linkProxies();
  bool startRemoteFit(pqOutputPort* port, const QString& tf); // pqPrecisionAdvisorDockFit.cxx
  void showComparisonView(); // pqPrecisionAdvisorDockCompare.cxx
  int pollRemoteFit();
  QString transferFunctionJSON() const;
  static QString representationFormat(pqDataRepresentation* repr); // "fp16", "custom" or ""
  void measureCosts(const QString& format, int p);
  static bool isStockVolume(pqDataRepresentation* repr); // pqPrecisionAdvisorDockAudit.cxx
  void buildAudit(QWidget* body, QVBoxLayout* layout);
  // Its phases before the command runs (pqPrecisionAdvisorDockAuditScene.cxx).
  struct AuditRequest;
  QString checkAuditedVolume(AuditRequest& r);
  QString frameAudit(AuditRequest& r);
  QString prepareAuditFiles(const AuditRequest& r);
  void writeAuditVolume(const AuditRequest& r);
  static QString auditLauncher(); // bin/precision-dvr of the build
  void refreshAudit();
  void startAuditProcess();
  void stopAudit();
  void showAudit(const QJsonObject& audit);
  void endAudit(const QString& message, bool failed);
  QJsonObject auditState() const;

  QPointer<pqDataRepresentation> Representation;
  vtkPrecisionAdvisor* Advisor;
  vtkEventQtSlotConnect* Links;
  // The proxies whose changes re-advise (representation, colour map,
  // opacity function, view): re-linked when one of them is replaced.
  vtkSMProxy* Linked[4] = { nullptr, nullptr, nullptr, nullptr };
  int LastState = -1;
  QString FitMessage;
  QTimer Poll;      // while a fit runs: its progress, and its end
  QTimer Heartbeat; // while a fit runs: the event loop's longest stall
  QElapsedTimer SinceBeat;
  double LongestStallMs = 0.0;
  double SamplesPerVoxel = 2.0;
  QLabel* Scene = nullptr;
  QLabel* ModelLabel = nullptr;
  QLabel* Suggestion = nullptr;
  QDoubleSpinBox* Target = nullptr;
  QDoubleSpinBox* Uncertainty = nullptr;
  QTableWidget* Table = nullptr;
  QLabel* Stale = nullptr;
  QLabel* FitStatus = nullptr;
  QProgressBar* FitProgress = nullptr;
  QPushButton* Fit = nullptr;
  QPushButton* Cancel = nullptr;
  QPushButton* Apply = nullptr;
  QPushButton* Compare = nullptr;
  QLabel* ComparisonResult = nullptr;
  QPointer<pqPipelineSource> Comparison; // the last one Compare made
  pqPrecisionAdvisorChart* Chart = nullptr;
  QPointer<pqView> FrameView;     // whose still frames give the frame times
  double FrameSeconds = 0.0;
  std::map<std::string, double> Costs; // seconds per sample, per format (vtkPrecisionFrameCost)
  std::future<std::map<std::string, double>> CostJob;
  QTimer CostPoll;
  bool Refreshing = false;
  int SceneQuantization = 0; // of the scene, as updateScene found it
  bool SceneParallel = false;
  vtkSmartPointer<vtkSMSourceProxy> RemoteFit; // a fit running on a remote server
  int RemotePoints = 0;
  QString RemoteError;
  // Compare's background renders (built-in server) and what they are for.
  vtkSmartPointer<vtkPrecisionReferenceComparison> Prerender;
  vtkSmartPointer<vtkImageData> PrerenderVolume;
  std::future<std::string> CompareJob;
  QTimer ComparePoll;
  QPointer<pqPipelineSource> PendingComparison;
  QPointer<pqView> PendingVolumeView;
  QPointer<pqOutputPort> PendingPort;
  double CompareStallMs = -1.0; // the event loop's longest stall during the last background compare
  // Audit this Volume: the scene written by a worker thread, then
  // `precision-dvr audit` as a separate process, polled.
  QGroupBox* AuditBox = nullptr;
  QPushButton* Audit = nullptr;
  QPushButton* AuditCancel = nullptr;
  QSpinBox* AuditSize = nullptr;
  QLabel* AuditStatus = nullptr;
  QLabel* AuditSummary = nullptr;
  QTableWidget* AuditTable = nullptr;
  QProcess* AuditProcess = nullptr;
  std::future<std::string> AuditWrite; // the input volume to .vti
  QTimer AuditPoll;
  QElapsedTimer AuditClock;
  QElapsedTimer AuditSincePoll;
  double AuditLongestGapMs = 0.0; // the event loop's longest stall while an audit ran (state file)
  QString AuditDir;       // this audit's folder (input, tf.json, out/)
  QStringList AuditArgs;  // the command's arguments once the volume is written
  QString AuditScene;     // what was audited, in words
  QString AuditError;     // the last failure, in words
  QJsonObject AuditResult; // the last audit.json
  bool AuditCancelled = false;
};

#endif
