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
 * Its key is a list under the chart, not VTK's legend inside the plot area,
 * where it hid the rise and the key Pareto point; the frame-time page's
 * log axis gets a few round ticks of its own (VTK's overlapped). The
 * layout is pqPrecisionAdvisorChart.ui. describe() returns what is drawn,
 * as JSON, for the test probe.
 */
#ifndef pqPrecisionAdvisorChart_h
#define pqPrecisionAdvisorChart_h

#include <QJsonObject>
#include <QString>
#include <QWidget>

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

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
  bool PreviewShown = false;  // the view shows a cancelled still frame's preview, not this operating point's image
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

  /** Nothing drawn (no scene, or one the advice refuses), with why below it. */
  void clear(const QString& why);

Q_SIGNALS:
  /** After every redraw (a new page, new inputs). */
  void drawn();

private Q_SLOTS:
  void redraw();

private:
  void drawAgainstP(QJsonObject& d);
  void drawAgainstS(QJsonObject& d);
  void drawAgainstTime(QJsonObject& d);
  void showKey(QJsonObject& d);

  struct UI;
  std::unique_ptr<UI> Ui;
  vtkContextView* View = nullptr;
  vtkChartXY* Chart = nullptr;
  pqPrecisionAdvisorChartInputs Inputs;
  std::string InputsDrawn; // what the chart shows now (redrawn only when it changes)
  QJsonObject Description;
};

#endif
