// Fitting the octave form (ErrorModel.h, docs/models.md) to one scenario
// from a few images, and to a whole rendered landscape (the mean model's
// training). The form shares its start, rise and plateau over s through
// octaves, so one traced start and a few images on the rise at two s give
// feature V for every s.
//
// Instance model, p-s (against a converged reference):
//   VI  images at a high p for the plan's s: a quadratic in log2 s;
//   V   the start traced at the first rise s (the first p whose SNR leaves
//       the low region), then RisePoints images on the rise at each rise s,
//       from its start to RiseEnd of the way to the plateau; m2, k2, k5 by
//       least squares over every image on the rise (Nelder-Mead: the
//       power sum with VI and the slope's cap are not linear).
// Instance model, p-q (against the data's own q at the same s):
//   III images at a high p at two q >= 8: a line in q;
//   V   traced and fitted as above at the top of the q axis and s_f.
// Hybrid model, p-s: VI from images at one standard precision against a
// reference at high s at that precision; V from the base (mean) model.
#pragma once

#include "InstanceModel.h"

#include <vector>

namespace pdvr
{

// The octave procedures' plans (chosen on the training landscapes with
// ReplayInstanceFit, never on the validation ones).
void PlanInstanceOctavePS(InstanceSettings& st);
void PlanInstanceOctavePQ(InstanceSettings& st, int dataBits, int maxQ, double fixedS);

InstanceResult FitOctaveInstancePS(const SnrFunction& snr, const InstanceSettings& st, const ModelParameters& base);
InstanceResult FitOctaveInstancePQ(const SnrFunction& snr, const InstanceSettings& st, const ModelParameters& base);
InstanceResult FitOctaveHybridPS(const SnrFunction& snr, int p, const InstanceSettings& st, const ModelParameters& base);

struct LandscapePoint
{
  double P, Q, S, SNR;
  double L = 0.0;    // its scene's l (0: the fit's)
  double QRef = 0.0; // a p-q point's reference q (0: the fit's)
};

// The octave parameters that fit a rendered landscape best (lowest mean
// |model - landscape|): a p-s landscape against a converged reference gives
// V and VI; a p-q landscape against the same s (at fixedS, reference at
// qRef: there the model is V alone) gives III and V at fixedS. Parameters
// the landscape does not hold keep their value in base. meanError receives
// the fit's mean |error| (dB). Points of several scenes (each with its l
// and reference q) give the one parameter set that fits them all best: the
// octave form's mean model.
// With fitRiseShape false, the rise's shape (k2, k5) stays the base's and
// only its start, level and the plateau are fitted (the descriptor model's
// per-scene fits: k2 and k5 trade against each other, which would make
// them noisy to predict).
ModelParameters FitOctaveToLandscape(const std::vector<LandscapePoint>& points, bool pq, double l, double qRef,
  double fixedS, const ModelParameters& base, double* meanError, bool fitRiseShape = true);

} // namespace pdvr
