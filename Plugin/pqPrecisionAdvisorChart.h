/**
 * @class pqPrecisionAdvisorChart
 * @brief The advisor dock's chart (VTK's vtkChartXY in a context view): the
 * model in use drawn against what was measured.
 *
 * Three pages, chosen in a combo box:
 *  - SNR against p at the representation's s: the model's prediction, the
 *    prediction less the uncertainty (what the advice uses), the images the
 *    fit rendered at that s with their measured SNR, the target line, ridge
 *    IV, the operating point (the representation's lowest stage p) and the
 *    last reference comparison's measured SNR;
 *  - SNR against s at the operating p: the same, along s;
 *  - SNR against frame time: every named format at its predicted SNR and
 *    frame time (the representation's last still frame scaled by the cost
 *    per sample of each format measured on this machine,
 *    vtkPrecisionFrameCost), and the Pareto front (the formats no other
 *    beats in both).
 * describe() returns what is drawn, as JSON, for the dock's state file.
 */
#ifndef pqPrecisionAdvisorChart_h
#define pqPrecisionAdvisorChart_h

#include <QJsonObject>
#include <QString>
#include <QWidget>

#include <array>
#include <map>
#include <string>
#include <vector>

class QComboBox;
class QLabel;
class QVTKOpenGLNativeWidget;
class vtkChartXY;
class vtkContextView;
class vtkPrecisionErrorModel;

struct pqPrecisionAdvisorChartInputs
{
  vtkPrecisionErrorModel* Model = nullptr; // its RayLength set
  double S = 2.0;
  int P = 0;                  // the operating point's p (0: none)
  QString Format;             // the operating point's named format, or "custom"
  double Target = 40.0;
  double Uncertainty = 10.0;
  std::vector<std::array<double, 4>> FitImages; // p, q, s, SNR of the fit's renders
  double MeasuredSNR = 0.0;   // the last comparison's, when HasMeasured
  double MeasuredP = 0.0, MeasuredS = 0.0;
  bool HasMeasured = false;
  bool MeasuredConverged = false; // against a converged reference (else same s)
  double FrameSeconds = 0.0;  // the representation's last still frame (0: unknown)
  std::map<std::string, double> SecondsPerSample; // measured per format ("custom-<p>" for custom)
};

class pqPrecisionAdvisorChart : public QWidget
{
  Q_OBJECT
public:
  explicit pqPrecisionAdvisorChart(QWidget* parent = nullptr);
  ~pqPrecisionAdvisorChart() override;

  void setInputs(const pqPrecisionAdvisorChartInputs& inputs);
  QJsonObject describe() const { return this->Description; }
  /** The cost key of a format (a named one, or custom at p). */
  static std::string CostKey(const QString& format, int p);

private Q_SLOTS:
  void redraw();

private:
  void drawAgainstP(QJsonObject& d);
  void drawAgainstS(QJsonObject& d);
  void drawAgainstTime(QJsonObject& d);

  QComboBox* Page = nullptr;
  QLabel* Note = nullptr;
  QVTKOpenGLNativeWidget* Widget = nullptr;
  vtkContextView* View = nullptr;
  vtkChartXY* Chart = nullptr;
  pqPrecisionAdvisorChartInputs Inputs;
  QJsonObject Description;
};

#endif
