#include "pqPrecisionAdvisorChart.h"
#include "ui_pqPrecisionAdvisorChart.h"

#include "vtkPrecisionErrorModel.h"
#include "vtkPrecisionFrameCost.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkAxis.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDoubleArray.h"
#include "vtkStringArray.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkNew.h"
#include "vtkPen.h"
#include "vtkPlot.h"
#include "vtkPlotPoints.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"

#include <QComboBox>
#include <QJsonArray>
#include <QStringList>
#include <QLabel>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace
{
struct Colour
{
  unsigned char R, G, B;
};
const Colour Model{ 31, 119, 180 }, Target{ 214, 39, 40 }, Ridge{ 255, 127, 14 }, Operating{ 44, 160, 44 },
  Measured{ 227, 119, 194 }, Fit{ 20, 20, 20 }, Arithmetic{ 127, 127, 127 };
const Colour FormatColours[] = { { 31, 119, 180 }, { 255, 127, 14 }, { 44, 160, 44 }, { 214, 39, 40 },
  { 148, 103, 189 }, { 140, 86, 75 }, { 227, 119, 194 }, { 127, 127, 127 } };

vtkSmartPointer<vtkTable> Columns(const char* x, const char* y, const std::vector<double>& xs,
  const std::vector<double>& ys)
{
  auto table = vtkSmartPointer<vtkTable>::New();
  for (const char* name : { x, y })
  {
    vtkNew<vtkDoubleArray> column;
    column->SetName(name);
    table->AddColumn(column);
  }
  table->SetNumberOfRows(static_cast<vtkIdType>(xs.size()));
  for (size_t i = 0; i < xs.size(); ++i)
  {
    table->SetValue(static_cast<vtkIdType>(i), 0, xs[i]);
    table->SetValue(static_cast<vtkIdType>(i), 1, ys[i]);
  }
  return table;
}

// A line (or, with a marker, points) labelled for the legend; the table
// lives as long as the plot.
vtkPlot* Add(vtkChartXY* chart, const QString& label, const std::vector<double>& xs, const std::vector<double>& ys,
  const Colour& c, float width, int lineType, int marker = VTK_MARKER_NONE, float markerSize = 0)
{
  if (xs.empty())
  {
    return nullptr;
  }
  vtkPlot* plot = chart->AddPlot(marker == VTK_MARKER_NONE ? vtkChart::LINE : vtkChart::POINTS);
  plot->SetInputData(Columns("x", "y", xs, ys), 0, 1);
  plot->SetColor(c.R, c.G, c.B, 255);
  plot->SetWidth(width);
  plot->GetPen()->SetLineType(lineType);
  plot->SetLabel(label.toStdString());
  if (auto* points = vtkPlotPoints::SafeDownCast(plot))
  {
    points->SetMarkerStyle(marker);
    points->SetMarkerSize(markerSize);
  }
  return plot;
}

QString Db(double v)
{
  return std::isfinite(v) ? QString::number(v, 'f', 1) : QString(v > 0 ? "+inf" : "n/a");
}

double Top(std::initializer_list<double> values)
{
  double top = 20.0;
  for (double v : values)
  {
    if (std::isfinite(v))
    {
      top = std::max(top, v);
    }
  }
  // A little headroom above the data (the key is below the chart).
  return std::min(400.0, std::ceil(top / 0.9 / 10.0) * 10.0);
}

// What both model pages draw first, over x (p or s): the model, the model
// less the uncertainty, the same-s precision term, and the fit's images
// that lie on the page.
struct ModelSeries
{
  std::vector<double> X, Model, Lower, SameS, FitX, FitSNR;
  void AddPoint(double x, double model, double sameS, double uncertainty)
  {
    this->X.push_back(x);
    this->Model.push_back(model);
    this->Lower.push_back(std::max(0.0, model - uncertainty));
    this->SameS.push_back(sameS);
  }
};

// Draws them and the target line over [x0, x1]; returns the top of the SNR
// axis (above the model, the target, the fit's images and, when shown, the
// measured SNR).
double AddModelSeries(vtkChartXY* chart, const pqPrecisionAdvisorChartInputs& in, const ModelSeries& s, double x0,
  double x1, bool measured)
{
  Add(chart, QObject::tr("model"), s.X, s.Model, Model, 2.5f, vtkPen::SOLID_LINE);
  Add(chart, QObject::tr("model - %1 dB").arg(in.Uncertainty), s.X, s.Lower, Model, 1.0f, vtkPen::DASH_LINE);
  Add(chart, QObject::tr("model, same-s reference"), s.X, s.SameS, Arithmetic, 1.0f, vtkPen::DOT_LINE);
  Add(chart, QObject::tr("fit images"), s.FitX, s.FitSNR, Fit, 1.0f, vtkPen::NO_PEN, VTK_MARKER_CIRCLE, 6.0f);
  Add(chart, QObject::tr("target %1 dB").arg(in.Target), { x0, x1 }, { in.Target, in.Target }, Target, 1.5f,
    vtkPen::DASH_LINE);
  return Top({ *std::max_element(s.Model.begin(), s.Model.end()), in.Target,
    s.FitSNR.empty() ? 0.0 : *std::max_element(s.FitSNR.begin(), s.FitSNR.end()), measured ? in.MeasuredSNR : 0.0 });
}

// What a model page drew, for the tests' state file.
void DescribeModelPage(QJsonObject& d, const ModelSeries& s, int p, double snr, bool measured, vtkChartXY* chart)
{
  d["fit_points_shown"] = static_cast<int>(s.FitX.size());
  d["operating_p"] = p;
  d["operating_snr"] = snr;
  d["measured_shown"] = measured;
  d["plots"] = static_cast<int>(chart->GetNumberOfPlots());
}

// Both axes fixed: x over [x0, x1] (log or linear), SNR over [0, top].
void SetAxes(vtkChartXY* chart, const char* xTitle, double x0, double x1, bool logX, double top)
{
  vtkAxis* x = chart->GetAxis(vtkAxis::BOTTOM);
  x->SetCustomTickPositions(nullptr); // the frame-time page sets its own
  x->SetTitle(xTitle);
  x->SetBehavior(vtkAxis::FIXED);
  x->SetLogScale(logX);
  x->SetUnscaledRange(x0, x1);
  vtkAxis* y = chart->GetAxis(vtkAxis::LEFT);
  y->SetTitle("SNR (dB)");
  y->SetBehavior(vtkAxis::FIXED);
  y->SetRange(0, top);
}
// A few round ticks (1, 2, 5 times a power of ten) over [x0, x1] of a log
// axis, with labels of two significant digits: VTK's own ticks of a log
// axis over less than a decade ran into each other ("0.350.40.45").
void SetLogTicks(vtkAxis* axis, double x0, double x1)
{
  vtkNew<vtkDoubleArray> positions;
  vtkNew<vtkStringArray> labels;
  std::vector<double> candidates;
  for (int e = static_cast<int>(std::floor(std::log10(x0))) - 1; e <= static_cast<int>(std::ceil(std::log10(x1))) + 1; ++e)
  {
    for (const double m : { 1.0, 2.0, 5.0 })
    {
      const double v = m * std::pow(10.0, e);
      if (v >= x0 && v <= x1)
      {
        candidates.push_back(v);
      }
    }
  }
  // At most five: every second one while there are more.
  while (candidates.size() > 5)
  {
    std::vector<double> fewer;
    for (size_t i = 0; i < candidates.size(); i += 2)
    {
      fewer.push_back(candidates[i]);
    }
    candidates.swap(fewer);
  }
  if (candidates.size() < 2)
  {
    // Less than a 1-2-5 step apart: the two ends.
    candidates = { x0 * 1.05, x1 / 1.05 };
  }
  for (double v : candidates)
  {
    // A log axis takes its tick positions in its scaled (log10) coordinates.
    positions->InsertNextValue(std::log10(v));
    labels->InsertNextValue(QString::number(v, 'g', 2).toStdString());
  }
  axis->SetCustomTickPositions(positions, labels);
}
} // namespace

// The widgets of pqPrecisionAdvisorChart.ui.
struct pqPrecisionAdvisorChart::UI : public Ui::pqPrecisionAdvisorChart
{
};

pqPrecisionAdvisorChart::pqPrecisionAdvisorChart(QWidget* parent)
  : QWidget(parent)
  , Ui(new UI)
  , View(vtkContextView::New())
  , Chart(vtkChartXY::New())
{
  this->setObjectName("AdvisorChart");
  this->Ui->setupUi(this);
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  this->Ui->AdvisorChartView->setRenderWindow(window);
  this->View->SetRenderWindow(window);
  this->View->SetInteractor(this->Ui->AdvisorChartView->interactor());
  this->View->GetRenderer()->SetBackground(1, 1, 1);
  this->View->GetScene()->AddItem(this->Chart);
  this->Chart->SetShowLegend(false); // the key is the label below the chart
  QObject::connect(this->Ui->ChartPage, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
    &pqPrecisionAdvisorChart::redraw);
}

pqPrecisionAdvisorChart::~pqPrecisionAdvisorChart()
{
  this->Chart->Delete();
  this->View->Delete();
}

std::string pqPrecisionAdvisorChart::CostKey(const QString& format, int p)
{
  return format.isEmpty() || format == "custom" ? "custom-" + std::to_string(p) : format.toStdString();
}

namespace
{
// What a chart of these inputs draws: the same text, the same chart. A
// redraw renders the chart's GL window and recomposes the whole main
// window (llvmpipe: tens of ms), so unchanged inputs draw nothing.
std::string InputsText(const pqPrecisionAdvisorChartInputs& in)
{
  if (!in.Model)
  {
    return std::string();
  }
  QStringList parts{ QString::fromStdString(in.Model->ToJSON()), QString::number(in.S, 'g', 17),
    QString::number(in.P), in.Format, QString::number(in.Target, 'g', 17), QString::number(in.Uncertainty, 'g', 17),
    QString::number(in.HasMeasured), QString::number(in.MeasuredSNR, 'g', 17), QString::number(in.MeasuredP, 'g', 17),
    QString::number(in.MeasuredS, 'g', 17), QString::number(in.MeasuredConverged), QString::number(in.FrameSeconds, 'g', 17),
    QString::number(in.PreviewShown) };
  for (const auto& image : in.FitImages)
  {
    for (double v : image)
    {
      parts << QString::number(v, 'g', 17);
    }
  }
  for (const auto& kv : in.SecondsPerSample)
  {
    parts << QString::fromStdString(kv.first) << QString::number(kv.second, 'g', 17);
  }
  return parts.join('|').toStdString();
}
} // namespace

void pqPrecisionAdvisorChart::setInputs(const pqPrecisionAdvisorChartInputs& inputs)
{
  const std::string text = InputsText(inputs);
  this->Inputs = inputs;
  if (text == this->InputsDrawn && !text.empty())
  {
    return;
  }
  this->InputsDrawn = text;
  this->redraw();
}

void pqPrecisionAdvisorChart::redraw()
{
  this->Chart->ClearPlots();
  QJsonObject d;
  d["page"] = this->Ui->ChartPage->currentIndex();
  if (this->Inputs.Model)
  {
    switch (this->Ui->ChartPage->currentIndex())
    {
      case 0:
        this->drawAgainstP(d);
        break;
      case 1:
        this->drawAgainstS(d);
        break;
      default:
        this->drawAgainstTime(d);
        break;
    }
  }
  else
  {
    this->Chart->SetTitle("");
  }
  this->showKey(d);
  this->Chart->GetTitleProperties()->SetFontSize(11);
  this->Ui->AdvisorChartView->renderWindow()->Render();
  this->Ui->AdvisorChartView->update();
  // The x axis' labels as drawn (the axis makes them when it renders).
  QJsonArray ticks;
  if (vtkStringArray* labels = this->Chart->GetAxis(vtkAxis::BOTTOM)->GetTickLabels())
  {
    for (vtkIdType i = 0; i < labels->GetNumberOfValues(); ++i)
    {
      ticks.append(QString::fromStdString(labels->GetValue(i)));
    }
  }
  d["x_tick_labels"] = ticks;
  this->Description = d;
  Q_EMIT this->drawn();
}

void pqPrecisionAdvisorChart::clear(const QString& why)
{
  if (!this->InputsDrawn.empty() || this->Ui->ChartNote->text() != why || this->Chart->GetNumberOfPlots() > 0)
  {
    this->Inputs = pqPrecisionAdvisorChartInputs();
    this->InputsDrawn.clear();
    this->redraw();
  }
  this->Ui->ChartNote->setText(why);
}

// The key: each plot's colour and label, below the chart.
void pqPrecisionAdvisorChart::showKey(QJsonObject& d)
{
  QStringList rows;
  QJsonArray entries;
  for (vtkIdType i = 0; i < this->Chart->GetNumberOfPlots(); ++i)
  {
    vtkPlot* plot = this->Chart->GetPlot(i);
    unsigned char rgb[3];
    plot->GetColor(rgb);
    auto* points = vtkPlotPoints::SafeDownCast(plot);
    const bool marker = points && points->GetMarkerStyle() != VTK_MARKER_NONE;
    const int line = plot->GetPen()->GetLineType();
    // A dot for markers, a dash for lines (dotted and dashed ones look alike here).
    const QString swatch = marker ? QStringLiteral("&#9679;") : line == vtkPen::SOLID_LINE ? QStringLiteral("&#9644;")
                                                                                         : QStringLiteral("&#8211;&#8211;");
    const QString label = QString::fromStdString(plot->GetLabel()).toHtmlEscaped();
    rows << QString("<span style=\"color:#%1%2%3\">%4</span>&nbsp;%5")
              .arg(rgb[0], 2, 16, QLatin1Char('0'))
              .arg(rgb[1], 2, 16, QLatin1Char('0'))
              .arg(rgb[2], 2, 16, QLatin1Char('0'))
              .arg(swatch, label);
    entries.append(label);
  }
  this->Ui->ChartLegend->setText(rows.join(QStringLiteral(" &nbsp; ")));
  this->Ui->ChartLegend->setVisible(!rows.isEmpty());
  d["key"] = entries;
  d["legend_inside"] = this->Chart->GetShowLegend();
}

void pqPrecisionAdvisorChart::drawAgainstP(QJsonObject& d)
{
  const pqPrecisionAdvisorChartInputs& in = this->Inputs;
  vtkPrecisionErrorModel* m = in.Model;
  ModelSeries series;
  for (int p = 2; p <= 53; ++p)
  {
    series.AddPoint(p, m->PredictPS(p, in.S), m->PredictSameS(p, 0, in.S), in.Uncertainty);
  }
  for (const auto& image : in.FitImages)
  {
    if (std::fabs(image[2] - in.S) < 1e-9 && std::isfinite(image[3]))
    {
      series.FitX.push_back(image[0]);
      series.FitSNR.push_back(image[3]);
    }
  }
  const double ridge = m->RidgeIV(in.S);
  const double operating = in.P > 0 ? m->PredictPS(in.P, in.S) : NAN;
  const bool measured = in.HasMeasured && std::fabs(in.MeasuredS - in.S) < 1e-9;
  const double top = AddModelSeries(this->Chart, in, series, 2.0, 53.0, measured);
  if (std::isfinite(ridge))
  {
    Add(this->Chart, tr("ridge IV, p = %1").arg(ridge, 0, 'f', 1), { ridge, ridge }, { 0.0, top }, Ridge, 1.5f,
      vtkPen::DASH_DOT_LINE);
  }
  if (in.P > 0)
  {
    // After a cancelled exact still frame the view shows a coarser preview:
    // the point is the representation's setting, not the image on screen.
    Add(this->Chart,
      tr("%1: p = %2, %3 dB%4")
        .arg(in.Format)
        .arg(in.P)
        .arg(Db(operating))
        .arg(in.PreviewShown ? tr(" (the view shows a preview, not this image)") : QString()),
      { double(in.P) }, { operating }, Operating, 1.0f, vtkPen::NO_PEN, VTK_MARKER_DIAMOND, 12.0f);
  }
  if (measured)
  {
    Add(this->Chart, tr("measured %1 dB (%2)").arg(Db(in.MeasuredSNR)).arg(in.MeasuredConverged ? tr("converged") : tr("same s")),
      { in.MeasuredP }, { std::min(in.MeasuredSNR, top) }, Measured, 1.0f, vtkPen::NO_PEN, VTK_MARKER_CROSS, 12.0f);
  }
  this->Chart->SetTitle(tr("Predicted SNR against p at s = %1").arg(in.S).toStdString());
  SetAxes(this->Chart, "p (bits)", 2, 53, false, top);
  this->Ui->ChartNote->setText(series.FitX.empty() && !in.FitImages.empty()
      ? tr("The fit rendered no image at s = %1: its points are on the s page.").arg(in.S)
      : QString());
  d["ridge_p"] = ridge;
  d["preview_shown"] = in.PreviewShown;
  DescribeModelPage(d, series, in.P, operating, measured, this->Chart);
}

void pqPrecisionAdvisorChart::drawAgainstS(QJsonObject& d)
{
  const pqPrecisionAdvisorChartInputs& in = this->Inputs;
  vtkPrecisionErrorModel* m = in.Model;
  const int p = in.P > 0 ? in.P : 24;
  const double last = std::max(8.0, 2.0 * in.S);
  ModelSeries series;
  for (double s = 0.25; s <= last + 1e-9; s += 0.25)
  {
    series.AddPoint(s, m->PredictPS(p, s), m->PredictSameS(p, 0, s), in.Uncertainty);
  }
  for (const auto& image : in.FitImages)
  {
    if (static_cast<int>(image[0]) == p && std::isfinite(image[3]))
    {
      series.FitX.push_back(image[2]);
      series.FitSNR.push_back(image[3]);
    }
  }
  const double operating = m->PredictPS(p, in.S);
  const bool measured = in.HasMeasured && static_cast<int>(in.MeasuredP) == p;
  const double top = AddModelSeries(this->Chart, in, series, 0.25, last, measured);
  Add(this->Chart, tr("%1: s = %2, %3 dB").arg(in.Format).arg(in.S).arg(Db(operating)), { in.S }, { operating },
    Operating, 1.0f, vtkPen::NO_PEN, VTK_MARKER_DIAMOND, 12.0f);
  if (measured)
  {
    Add(this->Chart, tr("measured %1 dB").arg(Db(in.MeasuredSNR)), { in.MeasuredS },
      { std::min(in.MeasuredSNR, top) }, Measured, 1.0f, vtkPen::NO_PEN, VTK_MARKER_CROSS, 12.0f);
  }
  this->Chart->SetTitle(tr("Predicted SNR against s at p = %1").arg(p).toStdString());
  SetAxes(this->Chart, "s (samples per voxel)", 0, last, false, top);
  this->Ui->ChartNote->setText(QString());
  DescribeModelPage(d, series, p, operating, measured, this->Chart);
}

void pqPrecisionAdvisorChart::drawAgainstTime(QJsonObject& d)
{
  const pqPrecisionAdvisorChartInputs& in = this->Inputs;
  vtkPrecisionErrorModel* m = in.Model;
  // The advice (the dock's Advise) lists the formats; the SNRs drawn are
  // the model's own, as on the other pages.
  const auto own = in.SecondsPerSample.find(CostKey(in.Format, in.P));
  const double ownCost = own == in.SecondsPerSample.end() ? NAN : own->second;
  const bool seconds = in.FrameSeconds > 0 && std::isfinite(ownCost);
  struct Candidate
  {
    QString Name;
    int P;
    double Time, SNR;
    bool Front = false;
  };
  std::vector<Candidate> candidates;
  QStringList unmeasured;
  for (int i = 0; i < m->GetNumberOfAdvisedFormats(); ++i)
  {
    const QString name = m->GetAdvisedFormatName(i);
    const auto cost = in.SecondsPerSample.find(name.toStdString());
    if (cost == in.SecondsPerSample.end() || !std::isfinite(cost->second))
    {
      unmeasured << name;
      continue;
    }
    const double t = seconds ? vtkPrecisionFrameCost::PredictFrameSeconds(in.FrameSeconds, ownCost, cost->second)
                             : cost->second * 1e9;
    const int p = m->GetAdvisedFormatPrecision(i);
    candidates.push_back({ name, p, t, m->PredictPS(p, in.S) });
  }
  // The front: no other format is at least as good in SNR and cheaper.
  std::vector<double> frontT, frontSNR;
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.Time < b.Time; });
  double best = -1.0;
  for (Candidate& c : candidates)
  {
    if (c.SNR > best)
    {
      c.Front = true;
      best = c.SNR;
      frontT.push_back(c.Time);
      frontSNR.push_back(c.SNR);
    }
  }
  Add(this->Chart, tr("Pareto front"), frontT, frontSNR, Arithmetic, 1.5f, vtkPen::SOLID_LINE);
  QJsonArray list;
  double top = in.Target;
  size_t k = 0;
  for (const Candidate& c : candidates)
  {
    const Colour& colour = FormatColours[k++ % (sizeof(FormatColours) / sizeof(FormatColours[0]))];
    const bool mine = c.Name == in.Format;
    Add(this->Chart,
      tr("%1%2: %3 dB, %4").arg(c.Name).arg(mine ? tr(" (view)") : QString()).arg(Db(c.SNR))
        .arg(seconds ? tr("%1 s").arg(c.Time, 0, 'g', 2) : tr("%1 ns/sample").arg(c.Time, 0, 'g', 2)),
      { c.Time }, { c.SNR }, colour, 1.0f, vtkPen::NO_PEN, mine ? VTK_MARKER_DIAMOND : VTK_MARKER_CIRCLE,
      mine ? 12.0f : 8.0f);
    top = std::max(top, c.SNR);
    list.append(QJsonObject{ { "format", c.Name }, { "p", c.P }, { "time", c.Time }, { "snr", c.SNR },
      { "front", c.Front } });
  }
  double tmin = 1e300, tmax = 0.0;
  for (const Candidate& c : candidates)
  {
    tmin = std::min(tmin, c.Time);
    tmax = std::max(tmax, c.Time);
  }
  // A custom precision is not among the named formats: the view's own point.
  const bool named = std::any_of(candidates.begin(), candidates.end(),
    [&in](const Candidate& c) { return c.Name == in.Format; });
  if (!named && in.P > 0 && std::isfinite(ownCost))
  {
    const double t = seconds ? in.FrameSeconds : ownCost * 1e9;
    const double snr = m->PredictPS(in.P, in.S);
    Add(this->Chart, tr("%1 p = %2 (view): %3 dB, %4").arg(in.Format).arg(in.P).arg(Db(snr))
        .arg(seconds ? tr("%1 s").arg(t, 0, 'g', 2) : tr("%1 ns/sample").arg(t, 0, 'g', 2)),
      { t }, { snr }, Operating, 1.0f, vtkPen::NO_PEN, VTK_MARKER_DIAMOND, 12.0f);
    tmin = std::min(tmin, t);
    tmax = std::max(tmax, t);
    d["view_time"] = t;
  }
  if (tmax > 0)
  {
    Add(this->Chart, tr("target %1 dB").arg(in.Target), { tmin / 1.5, tmax * 1.5 }, { in.Target, in.Target }, Target,
      1.5f, vtkPen::DASH_LINE);
  }
  this->Chart->SetTitle(tr("Predicted SNR against frame time at s = %1").arg(in.S).toStdString());
  const double x0 = tmax > 0 ? tmin / 1.5 : 0.1, x1 = tmax > 0 ? tmax * 1.5 : 1.0;
  SetAxes(this->Chart, seconds ? "predicted frame time (s)" : "cost (ns per sample)", x0, x1, true, Top({ top }));
  SetLogTicks(this->Chart->GetAxis(vtkAxis::BOTTOM), x0, x1);
  QString note = seconds ? tr("The view's still frame (%1 s) times each format's measured cost per sample.")
                             .arg(in.FrameSeconds, 0, 'g', 3)
                         : tr("No still frame yet: each format's measured cost per sample.");
  if (!unmeasured.isEmpty())
  {
    note += tr(" Not measured: %1.").arg(unmeasured.join(", "));
  }
  this->Ui->ChartNote->setText(note);
  d["pareto"] = list;
  d["frame_seconds"] = in.FrameSeconds;
  d["unmeasured"] = unmeasured.join(",");
  d["plots"] = static_cast<int>(this->Chart->GetNumberOfPlots());
}
