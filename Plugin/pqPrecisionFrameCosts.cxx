#include "pqPrecisionFrameCosts.h"

#include "vtkPrecisionFrameCost.h"

#include "pqDataRepresentation.h"
#include "pqView.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"

#include <chrono>

pqPrecisionFrameCosts::pqPrecisionFrameCosts(QObject* parent)
  : QObject(parent)
{
  this->Poll.setInterval(200);
  QObject::connect(&this->Poll, &QTimer::timeout, this, &pqPrecisionFrameCosts::poll);
}

pqPrecisionFrameCosts::~pqPrecisionFrameCosts()
{
  if (this->Job.valid())
  {
    this->Job.wait(); // about 0.2 s at most
  }
}

void pqPrecisionFrameCosts::follow(pqDataRepresentation* repr)
{
  pqView* view = repr ? repr->getView() : nullptr;
  this->Representation = repr;
  if (view == this->View)
  {
    return;
  }
  if (this->View)
  {
    QObject::disconnect(this->View, &pqView::endRender, this, &pqPrecisionFrameCosts::frameRendered);
  }
  this->View = view;
  this->FrameSeconds = 0.0;
  if (view)
  {
    QObject::connect(view, &pqView::endRender, this, &pqPrecisionFrameCosts::frameRendered);
  }
}

void pqPrecisionFrameCosts::frameRendered()
{
  vtkSMProxy* p = this->Representation ? this->Representation->getProxy() : nullptr;
  if (!p || !p->GetProperty("LastStillFrameSeconds"))
  {
    return;
  }
  p->UpdatePropertyInformation(p->GetProperty("LastStillFrameSeconds"));
  const double seconds = vtkSMPropertyHelper(p, "LastStillFrameSeconds").GetAsDouble();
  if (seconds > 0 && seconds != this->FrameSeconds)
  {
    this->FrameSeconds = seconds;
    Q_EMIT this->changed();
  }
}

void pqPrecisionFrameCosts::measure(const std::vector<std::pair<std::string, int>>& wanted)
{
  if (this->Job.valid())
  {
    return; // one measurement at a time; poll asks for the rest again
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
  this->Job = std::async(std::launch::async, [missing]() {
    std::map<std::string, double> costs;
    for (const auto& m : missing)
    {
      const bool custom = m.first.compare(0, 7, "custom-") == 0;
      costs[m.first] = vtkPrecisionFrameCost::MeasureSecondsPerSample(custom ? "" : m.first.c_str(), m.second, 1);
    }
    return costs;
  });
  this->Poll.start();
}

void pqPrecisionFrameCosts::poll()
{
  if (!this->Job.valid() || this->Job.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
  {
    return;
  }
  for (const auto& c : this->Job.get())
  {
    this->Costs[c.first] = c.second;
  }
  this->Poll.stop();
  Q_EMIT this->changed();
}
