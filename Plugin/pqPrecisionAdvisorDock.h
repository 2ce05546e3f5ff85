/**
 * @class pqPrecisionAdvisorDock
 * @brief "Precision Advisor" dock: for the active representation's data,
 * transfer function and sampling rate, the error model's predicted SNR of
 * each named format, the smallest precision that reaches a target SNR, and
 * ridge IV, beyond which more precision buys nothing.
 *
 * The model is the paper's mean (Table 3) until the user loads one from a
 * file (`precision-dvr fit`) or fits an instance model to the active data
 * (a few small renders, through the render cache). "Apply" sets the
 * cheapest format that meets the target on a "Precision Volume"
 * representation. With PDVR_ADVISOR_STATE set, every update is also written
 * there as JSON (what the panel shows; used by the GUI test).
 */
#ifndef pqPrecisionAdvisorDock_h
#define pqPrecisionAdvisorDock_h

#include <QDockWidget>
#include <QPointer>

class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QTableWidget;
class pqDataRepresentation;
class vtkEventQtSlotConnect;
class vtkPrecisionErrorModel;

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
  void useMeanModel();
  void applyCheapest();

private:
  void build();
  void writeState();
  QString transferFunctionJSON() const;

  QPointer<pqDataRepresentation> Representation;
  vtkPrecisionErrorModel* Model;
  vtkEventQtSlotConnect* Links;
  QString ModelName;
  double SamplesPerVoxel = 2.0;
  QLabel* Scene = nullptr;
  QLabel* ModelLabel = nullptr;
  QLabel* Suggestion = nullptr;
  QDoubleSpinBox* Target = nullptr;
  QDoubleSpinBox* Uncertainty = nullptr;
  QTableWidget* Table = nullptr;
  QPushButton* Apply = nullptr;
};

#endif
