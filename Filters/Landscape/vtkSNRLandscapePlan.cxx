#include "vtkSNRLandscapePlan.h"

#include "NumberText.h"
#include "vtkFixedPointQuantizer.h"
#include "vtkSNRLandscape.h"

#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkInformation.h"

#include <algorithm>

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
