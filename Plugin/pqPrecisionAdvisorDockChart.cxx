// pqPrecisionAdvisorDock's chart: what it draws (the model in use, the fit's
// images, the operating point, the last comparison) and the frame times of
// the formats, from the representation's last still frame and the cost per
// sample of each format, measured on a worker thread (vtkPrecisionFrameCost).
#include "pqPrecisionAdvisorChart.h"
#include "pqPrecisionAdvisorDock.h"
#include "pqReferenceComparison.h"

#include "vtkPrecisionAdvisor.h"
#include "vtkPrecisionErrorModel.h"
#include "vtkPrecisionFrameCost.h"

#include "pqDataRepresentation.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqView.h"
#include "vtkSMEnumerationDomain.h"
#include "vtkSMInputProperty.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"

#include <QDoubleSpinBox>

#include <chrono>
#include <cmath>
#include <vector>

QString pqPrecisionAdvisorDock::representationFormat(pqDataRepresentation* repr)
{
  if (!isPrecisionVolume(repr))
  {
    return QString();
  }
  vtkSMProperty* prop = repr->getProxy()->GetProperty("Format");
  auto* domain = prop ? prop->FindDomain<vtkSMEnumerationDomain>() : nullptr;
  const int value = vtkSMPropertyHelper(repr->getProxy(), "Format").GetAsInt();
  for (unsigned int i = 0; domain && i < domain->GetNumberOfEntries(); ++i)
  {
    if (domain->GetEntryValue(i) == value)
    {
      return QString(domain->GetEntryText(i));
    }
  }
  return QString();
}

void pqPrecisionAdvisorDock::updateChart()
{
  pqDataRepresentation* repr = this->Representation;
  pqPrecisionAdvisorChartInputs in;
  in.Model = this->Advisor->GetModel();
  in.S = this->SamplesPerVoxel;
  in.Target = this->Target->value();
  in.Uncertainty = this->Uncertainty->value();
  if (isPrecisionVolume(repr))
  {
    vtkSMProxy* p = repr->getProxy();
    p->UpdatePropertyInformation(p->GetProperty("LowestPrecision"));
    in.P = vtkSMPropertyHelper(p, "LowestPrecision").GetAsInt();
    in.Format = representationFormat(repr);
    in.FrameSeconds = this->FrameSeconds;
    if (this->FrameView != repr->getView())
    {
      // The frame times follow this representation's view.
      if (this->FrameView)
      {
        QObject::disconnect(this->FrameView, &pqView::endRender, this, &pqPrecisionAdvisorDock::frameRendered);
      }
      this->FrameView = repr->getView();
      this->FrameSeconds = 0.0;
      if (this->FrameView)
      {
        QObject::connect(this->FrameView, &pqView::endRender, this, &pqPrecisionAdvisorDock::frameRendered);
      }
    }
  }
  for (int i = 0; i < this->Advisor->GetNumberOfFitImages(); ++i)
  {
    in.FitImages.push_back({ this->Advisor->GetFitImage(i, 0), this->Advisor->GetFitImage(i, 1),
      this->Advisor->GetFitImage(i, 2), this->Advisor->GetFitImage(i, 3) });
  }
  // The last comparison, when it is of this data set.
  pqReferenceComparisonNumbers numbers;
  pqOutputPort* port = repr ? repr->getOutputPortFromInput() : nullptr;
  if (this->Comparison && port && pqReferenceComparisonResult(this->Comparison, &numbers))
  {
    auto* input = vtkSMInputProperty::SafeDownCast(this->Comparison->getProxy()->GetProperty("Input"));
    if (input && input->GetNumberOfProxies() > 0 && input->GetProxy(0) == port->getSource()->getProxy())
    {
      in.HasMeasured = true;
      in.MeasuredSNR = numbers.Measured;
      in.MeasuredP = numbers.P;
      in.MeasuredS = numbers.S;
      in.MeasuredConverged = numbers.ReferenceS != numbers.S;
    }
  }
  in.SecondsPerSample = this->Costs;
  if (isPrecisionVolume(repr))
  {
    this->measureCosts(in.Format, in.P);
  }
  this->Chart->setInputs(in);
}

void pqPrecisionAdvisorDock::frameRendered()
{
  pqDataRepresentation* repr = this->Representation;
  if (!isPrecisionVolume(repr))
  {
    return;
  }
  vtkSMProxy* p = repr->getProxy();
  p->UpdatePropertyInformation(p->GetProperty("LastStillFrameSeconds"));
  const double seconds = vtkSMPropertyHelper(p, "LastStillFrameSeconds").GetAsDouble();
  if (seconds > 0 && seconds != this->FrameSeconds)
  {
    this->FrameSeconds = seconds;
    this->updateChart();
    this->writeState();
  }
}

void pqPrecisionAdvisorDock::measureCosts(const QString& format, int p)
{
  if (this->CostJob.valid())
  {
    return; // one measurement at a time; pollCosts asks again
  }
  vtkPrecisionErrorModel* model = this->Advisor->GetModel();
  std::vector<std::pair<std::string, int>> wanted; // cost key, p
  for (int i = 0; i < model->GetNumberOfAdvisedFormats(); ++i)
  {
    wanted.emplace_back(model->GetAdvisedFormatName(i), model->GetAdvisedFormatPrecision(i));
  }
  if (p > 0)
  {
    wanted.emplace_back(pqPrecisionAdvisorChart::CostKey(format, p), p);
  }
  std::vector<std::pair<std::string, int>> missing;
  for (const auto& w : wanted)
  {
    if (!this->Costs.count(w.first))
    {
      missing.push_back(w);
    }
  }
  if (missing.empty())
  {
    return;
  }
  // One thread: the GUI keeps the other cores, and a cost per sample is
  // what the chart scales the view's frame time by.
  this->CostJob = std::async(std::launch::async, [missing]() {
    std::map<std::string, double> costs;
    for (const auto& m : missing)
    {
      const bool custom = m.first.compare(0, 7, "custom-") == 0;
      costs[m.first] = vtkPrecisionFrameCost::MeasureSecondsPerSample(custom ? "" : m.first.c_str(), m.second, 1);
    }
    return costs;
  });
  this->CostPoll.start();
}

void pqPrecisionAdvisorDock::pollCosts()
{
  if (!this->CostJob.valid() ||
    this->CostJob.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
  {
    return;
  }
  for (const auto& c : this->CostJob.get())
  {
    this->Costs[c.first] = c.second;
  }
  this->CostPoll.stop();
  this->updateChart();
  this->writeState();
}
