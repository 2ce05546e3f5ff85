#include "vtkSNRLandscapePlan.h"

#include "NumberText.h"
#include "vtkFixedPointQuantizer.h"
#include "vtkSNRLandscape.h"

#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkMarschnerLobbSource.h"
#include "vtkNew.h"
#include "vtkTable.h"

#include <algorithm>
#include <mutex>

namespace vtkSNRLandscapePlan
{

std::string BuildSpec(
  const vtkSNRLandscape* self, int kind, int dataBits, pdvr::LandscapeSpec& spec, pdvr::LandscapePlan& plan)
{
  spec = pdvr::LandscapeSpec();
  spec.Kind = static_cast<pdvr::SweepKind>(kind);
  spec.Reference = static_cast<pdvr::ReferenceKind>(const_cast<vtkSNRLandscape*>(self)->GetReferenceKind());
  auto* s = const_cast<vtkSNRLandscape*>(self);
  const int* pr = s->GetPrecisionRange();
  spec.P = pdvr::IntegerRange(pr[0], pr[1], s->GetPrecisionStep());
  if (spec.P.empty())
  {
    pdvr::TextStream msg;
    msg << "precision range " << pr[0] << ".." << pr[1] << " step " << s->GetPrecisionStep() << " is empty";
    return msg.str();
  }
  if (kind != vtkSNRLandscape::SWEEP_PS)
  {
    const int* qr = s->GetQuantizationRange();
    int hi = qr[1];
    if (dataBits > 0 && hi > dataBits)
    {
      hi = dataBits; // the data resolves no more
    }
    spec.Q = pdvr::IntegerRange(qr[0], hi, s->GetQuantizationStep());
    if (spec.Q.empty())
    {
      pdvr::TextStream msg;
      msg << "quantization range " << qr[0] << ".." << qr[1] << " (capped at the data's " << dataBits
          << " bits) step " << s->GetQuantizationStep() << " is empty";
      return msg.str();
    }
  }
  if (kind != vtkSNRLandscape::SWEEP_PQ)
  {
    const double* sr = s->GetSamplesPerVoxelRange();
    spec.S = pdvr::RealRange(sr[0], sr[1], s->GetSamplesPerVoxelStep());
    if (spec.S.empty())
    {
      pdvr::TextStream msg;
      msg << "sampling-rate range " << sr[0] << ".." << sr[1] << " step " << s->GetSamplesPerVoxelStep()
          << " is empty";
      return msg.str();
    }
  }
  spec.FixedQ = s->GetFixedQuantization();
  if (dataBits > 0 && spec.FixedQ > dataBits)
  {
    pdvr::TextStream msg;
    msg << "fixed quantization q=" << spec.FixedQ << " exceeds the data's own resolution of " << dataBits
        << " bits";
    return msg.str();
  }
  spec.FixedS = s->GetFixedSamplesPerVoxel();
  spec.ReferenceP = s->GetReferencePrecision();
  spec.ReferenceQ = 0;
  spec.ReferenceS = s->GetReferenceSamplesPerVoxel();
  return pdvr::PlanLandscape(spec, &plan);
}

int DataBitsOf(vtkInformation* inInfo)
{
  vtkInformation* scalars =
    vtkDataObject::GetActiveFieldInformation(inInfo, vtkDataObject::FIELD_ASSOCIATION_POINTS,
      vtkDataSetAttributes::SCALARS);
  if (scalars && scalars->Has(vtkDataObject::FIELD_ARRAY_TYPE()))
  {
    return vtkFixedPointQuantizer::ResolutionBits(scalars->Get(vtkDataObject::FIELD_ARRAY_TYPE()));
  }
  return 0;
}

void Geometry(const pdvr::LandscapeSpec& spec, const pdvr::LandscapePlan& plan, int extent[6], double origin[3],
  double spacing[3])
{
  for (int k = 0; k < 3; ++k)
  {
    extent[2 * k] = 0;
    extent[2 * k + 1] = std::max(plan.Dimensions[k], 1) - 1;
    origin[k] = 0.0;
    spacing[k] = 1.0;
  }
  auto axis = [&](int k, double first, double step) {
    origin[k] = first;
    spacing[k] = step;
  };
  axis(0, spec.P.empty() ? 0 : spec.P[0], spec.P.size() > 1 ? spec.P[1] - spec.P[0] : 1);
  if (spec.Kind == pdvr::SweepKind::PS)
  {
    axis(1, spec.S.empty() ? 0 : spec.S[0], spec.S.size() > 1 ? spec.S[1] - spec.S[0] : 1);
  }
  else
  {
    axis(1, spec.Q.empty() ? 0 : spec.Q[0], spec.Q.size() > 1 ? spec.Q[1] - spec.Q[0] : 1);
    if (spec.Kind == pdvr::SweepKind::PQS)
    {
      axis(2, spec.S.empty() ? 0 : spec.S[0], spec.S.size() > 1 ? spec.S[1] - spec.S[0] : 1);
    }
  }
}

} // namespace vtkSNRLandscapePlan

bool vtkSNRLandscape::PlanRenders(int nx, int ny, int nz, int dataBits)
{
  this->PlannedPoints = this->PlannedReferences = 0;
  this->PlannedFastSamples = this->PlannedMpfrSamples = 0.0;
  pdvr::LandscapeSpec spec;
  pdvr::LandscapePlan plan;
  this->PlanError = vtkSNRLandscapePlan::BuildSpec(this, this->SweepKind, dataBits, spec, plan);
  if (!this->PlanError.empty())
  {
    return false;
  }
  this->PlannedPoints = static_cast<int>(plan.Points.size());
  this->PlannedReferences = static_cast<int>(plan.References.size());
  const double rays = static_cast<double>(this->ImageSize[0]) * this->ImageSize[1];
  const double l = std::max(1, std::max(nx, std::max(ny, nz)));
  auto add = [&](const pdvr::RenderParameters& r) {
    const double samples = rays * r.S * l;
    const bool mpfr = this->Backend == 1 || r.P > 53;
    (mpfr ? this->PlannedMpfrSamples : this->PlannedFastSamples) += samples;
  };
  for (const auto& r : plan.Points)
  {
    add(r);
  }
  for (const auto& r : plan.References)
  {
    add(r);
  }
  return true;
}

namespace
{
std::once_flag calibrated;
double fastSecondsPerSample = 0.0, mpfrSecondsPerSample = 0.0;

// Points at p = 24 and their references at p = 100, at s = 1 and 2, of a
// 32^3 volume in a 64 x 64 image. The fast cost is the s = 2 point's (the
// first render also starts the threads); the references take the rest of
// the run's time.
void Calibrate()
{
  const int n = 32, size = 64;
  vtkNew<vtkMarschnerLobbSource> volume;
  volume->SetResolution(n);
  vtkNew<vtkSNRLandscape> run;
  run->SetInputConnection(volume->GetOutputPort());
  run->SetSweepKind(vtkSNRLandscape::SWEEP_PS);
  run->SetPrecisionRange(24, 24);
  run->SetSamplesPerVoxelRange(1.0, 2.0);
  run->SetSamplesPerVoxelStep(1.0);
  run->SetImageSize(size, size);
  // The panel's default transfer function: a thin translucent shell.
  run->SetNormalizedTransferFunction(true);
  const double nodes[4][2] = { { 0, 0 }, { 0.3, 0 }, { 0.5, 0.05 }, { 1, 0 } };
  for (const auto& node : nodes)
  {
    run->AddOpacityNode(node[0], node[1]);
  }
  run->AddColorNode(0, 1, 1, 1);
  run->AddColorNode(1, 1, 1, 1);
  run->SetCacheDirectory("");
  run->SetUseDefaultCache(false);
  run->Update();
  vtkTable* table = run->GetTable();
  vtkDoubleArray* seconds =
    table ? vtkDoubleArray::SafeDownCast(table->GetColumnByName("render_seconds")) : nullptr;
  const double perS = static_cast<double>(size) * size * n; // planned samples per unit of s
  if (seconds && seconds->GetNumberOfTuples() == 2)
  {
    const double points = seconds->GetValue(0) + seconds->GetValue(1);
    fastSecondsPerSample = seconds->GetValue(1) / (2 * perS);
    mpfrSecondsPerSample = std::max(run->GetLastSeconds() - points, points) / (3 * perS);
  }
}
}

double vtkSNRLandscape::GetFastSecondsPerSample()
{
  std::call_once(calibrated, Calibrate);
  return fastSecondsPerSample;
}

double vtkSNRLandscape::GetMpfrSecondsPerSample()
{
  std::call_once(calibrated, Calibrate);
  return mpfrSecondsPerSample;
}
