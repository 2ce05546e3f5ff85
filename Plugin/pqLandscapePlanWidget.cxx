#include "pqLandscapePlanWidget.h"

#include "vtkFixedPointQuantizer.h"
#include "vtkSNRLandscape.h"

#include "pqCoreUtilities.h"
#include "vtkCommand.h"
#include "vtkDataSetAttributes.h"
#include "vtkNew.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkPVDataSetAttributesInformation.h"
#include "vtkSMInputProperty.h"
#include "vtkSMProperty.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMUncheckedPropertyHelper.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QTimer>

#include <chrono>
#include <cmath>

namespace
{
QString Duration(double seconds)
{
  if (seconds < 90)
  {
    return QString("%1 s").arg(std::max(1.0, std::round(seconds)), 0, 'f', 0);
  }
  if (seconds < 5400)
  {
    return QString("%1 min").arg(std::round(seconds / 60), 0, 'f', 0);
  }
  return QString("%1 h").arg(seconds / 3600, 0, 'f', 1);
}

QString Samples(double n)
{
  return n >= 1e9 ? QString("%1 G").arg(n / 1e9, 0, 'f', 1) : QString("%1 M").arg(n / 1e6, 0, 'f', 0);
}

// The settings that decide the plan.
const char* const PlanProperties[] = { "SweepKind", "ReferenceKind", "PrecisionRange", "PrecisionStep",
  "QuantizationRange", "QuantizationStep", "SamplesPerVoxelRange", "SamplesPerVoxelStep", "FixedQuantization",
  "FixedSamplesPerVoxel", "ReferencePrecision", "ReferenceSamplesPerVoxel", "ImageSize", "Backend" };

// Their unchecked (shown, maybe not applied) values.
void CopySettings(vtkSMProxy* proxy, vtkSNRLandscape* planner)
{
  auto i = [proxy](const char* name, int k = 0) { return vtkSMUncheckedPropertyHelper(proxy, name).GetAsInt(k); };
  auto d = [proxy](const char* name, int k = 0) {
    return vtkSMUncheckedPropertyHelper(proxy, name).GetAsDouble(k);
  };
  planner->SetSweepKind(i("SweepKind"));
  planner->SetReferenceKind(i("ReferenceKind"));
  planner->SetPrecisionRange(i("PrecisionRange", 0), i("PrecisionRange", 1));
  planner->SetPrecisionStep(i("PrecisionStep"));
  planner->SetQuantizationRange(i("QuantizationRange", 0), i("QuantizationRange", 1));
  planner->SetQuantizationStep(i("QuantizationStep"));
  planner->SetSamplesPerVoxelRange(d("SamplesPerVoxelRange", 0), d("SamplesPerVoxelRange", 1));
  planner->SetSamplesPerVoxelStep(d("SamplesPerVoxelStep"));
  planner->SetFixedQuantization(i("FixedQuantization"));
  planner->SetFixedSamplesPerVoxel(d("FixedSamplesPerVoxel"));
  planner->SetReferencePrecision(i("ReferencePrecision"));
  planner->SetReferenceSamplesPerVoxel(d("ReferenceSamplesPerVoxel"));
  planner->SetImageSize(i("ImageSize", 0), i("ImageSize", 1));
  planner->SetBackend(i("Backend"));
}
}

pqLandscapePlanWidget::pqLandscapePlanWidget(vtkSMProxy* proxy, vtkSMProperty* property, QWidget* parent)
  : Superclass(proxy, parent)
{
  this->setProperty(property);
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  this->Text = new QLabel(this);
  this->Text->setObjectName("LandscapePlanText");
  this->Text->setWordWrap(true);
  this->Text->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(this->Text);

  this->Costs = std::async(std::launch::async, []() {
    return std::make_pair(vtkSNRLandscape::GetFastSecondsPerSample(), vtkSNRLandscape::GetMpfrSecondsPerSample());
  }).share();
  this->RefreshTimer = new QTimer(this);
  this->RefreshTimer->setSingleShot(true);
  this->RefreshTimer->setInterval(0);
  this->connect(this->RefreshTimer, SIGNAL(timeout()), SLOT(refresh()));
  // Every edit in the panel (before Apply): the panel's widgets set the
  // properties' unchecked values, and a proxy does not pass on its
  // properties' UncheckedPropertyModifiedEvent (connected to the proxy, the
  // plan stayed the applied one until Apply). And every applied change.
  for (const char* name : PlanProperties)
  {
    if (vtkSMProperty* prop = proxy->GetProperty(name))
    {
      pqCoreUtilities::connect(prop, vtkCommand::UncheckedPropertyModifiedEvent, this, SLOT(scheduleRefresh()));
    }
  }
  pqCoreUtilities::connect(proxy, vtkCommand::PropertyModifiedEvent, this, SLOT(scheduleRefresh()));
  this->scheduleRefresh();
}

pqLandscapePlanWidget::~pqLandscapePlanWidget() = default;

void pqLandscapePlanWidget::scheduleRefresh()
{
  this->RefreshTimer->start();
}

void pqLandscapePlanWidget::refresh()
{
  const bool measured = this->Costs.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
  this->Text->setText(this->planText());
  if (!measured)
  {
    this->RefreshTimer->start(200); // again when the measurement is in
  }
}

QString pqLandscapePlanWidget::planText() const
{
  vtkSMProxy* proxy = this->proxy();
  auto* input = proxy ? vtkSMInputProperty::SafeDownCast(proxy->GetProperty("Input")) : nullptr;
  auto* source = input && input->GetNumberOfProxies() > 0 ? vtkSMSourceProxy::SafeDownCast(input->GetProxy(0)) : nullptr;
  vtkPVDataInformation* info =
    source ? source->GetDataInformation(input->GetOutputPortForConnection(0)) : nullptr;
  if (!info || info->GetNumberOfPoints() == 0)
  {
    return tr("No input data yet: the plan follows once the input is updated.");
  }
  const int* extent = info->GetExtent();
  int dims[3];
  for (int k = 0; k < 3; ++k)
  {
    dims[k] = std::max(1, extent[2 * k + 1] - extent[2 * k] + 1);
  }
  vtkPVArrayInformation* scalars =
    info->GetPointDataInformation()->GetAttributeInformation(vtkDataSetAttributes::SCALARS);
  const int bits = scalars ? vtkFixedPointQuantizer::ResolutionBits(scalars->GetDataType()) : 0;
  vtkNew<vtkSNRLandscape> planner;
  CopySettings(proxy, planner);
  if (!planner->PlanRenders(dims[0], dims[1], dims[2], bits))
  {
    return tr("Not a valid plan: %1.").arg(QString::fromUtf8(planner->GetPlanError()));
  }
  const int renders = planner->GetPlannedPoints() + planner->GetPlannedReferences();
  QString text = tr("%1 renders (%2 points, %3 references) at %4 x %5, at most %6 samples")
                   .arg(renders)
                   .arg(planner->GetPlannedPoints())
                   .arg(planner->GetPlannedReferences())
                   .arg(vtkSMUncheckedPropertyHelper(proxy, "ImageSize").GetAsInt(0))
                   .arg(vtkSMUncheckedPropertyHelper(proxy, "ImageSize").GetAsInt(1))
                   .arg(Samples(planner->GetPlannedFastSamples() + planner->GetPlannedMpfrSamples()));
  if (this->Costs.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
  {
    return text + tr(": measuring this machine's speed...");
  }
  const std::pair<double, double> cost = this->Costs.get();
  const double seconds = planner->GetPlannedFastSamples() * cost.first + planner->GetPlannedMpfrSamples() * cost.second;
  return text +
    tr(": about %1 here, less for renders already in the cache (measured %2 ns a sample on the exact fast path, "
       "%3 ns with MPFR). The abort button of the status bar stops it after the render in progress, "
       "keeping the points done.")
      .arg(Duration(seconds))
      .arg(cost.first * 1e9, 0, 'f', 1)
      .arg(cost.second * 1e9, 0, 'f', 0);
}
