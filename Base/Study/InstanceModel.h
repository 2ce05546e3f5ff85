// Fitting the error model to one scenario from a few rendered images
// (Sec. 5): the instance model and the hybrid model. Images are requested
// through a callback, so the same procedure runs on real renders (the VTK
// layer, with the render cache) and on synthetic landscapes (the tests).
//
// Instance model, p-s (against a converged reference):
//   VI   at a high p, for at least three s: a quadratic in s;
//   V    for at least two s: trace the start of V by raising p until the
//        SNR leaves 0 dB, then render the rise until it flattens: a line per
//        s, whose slope and intercept are then fitted linearly in s*l.
// Instance model, p-q (against the data's own q at the same s):
//   III  at a high p, for at least two q >= 8: a line in q;
//   II   for one q >= 8: trace the start and the rise as for V; the slope
//        and intercept at s_f give k_m2 and m_m2 with the base model's
//        co-dependency on s*l.
// Hybrid model, p-s: VI from images at one standard precision (p = 24, or
// a named format) against a reference at high s and the same precision; V
// from the base (mean) model. No arbitrary-precision pipeline is needed.
#pragma once

#include "ErrorModel.h"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace pdvr
{

// The SNR (dB, clamped at 0) of one image at (p, q, s) against the
// procedure's reference; q = 0 is the data as is. Returns NaN on failure.
using SnrFunction = std::function<double(int p, int q, double s)>;

struct InstanceSettings
{
  int HighP = 40;             // "large enough to be unaffected by masking"
  int MinP = 2;
  int MaxP = 40;
  std::vector<double> S = { 1, 2, 4, 8, 14, 20 }; // s for VI (p-s)
  std::vector<double> RiseS = { 2, 14 };   // s whose V is traced (p-s)
  std::vector<int> Q = { 8, 16 };          // q for III (p-q)
  int RiseQ = 16;                          // q whose II is traced (p-q)
  // The data's own resolution: at q >= DataBits the image has no
  // quantization error, so the traced rise has no III plateau.
  int DataBits = 1000;
  double FixedS = 2.0;                     // s of a p-q model
  int FixedQ = 0;                          // q of a p-s model (0: the data as it is)
  double RayLength = 40.0;                 // l of the scenario
  double StartThreshold = 0.5;             // dB: "a change is detected"
  int RisePoints = 2;                      // images on each rise
  // Where the rise images go: from the start to RiseEnd of the way to the
  // ridge (the plateau's level at 6 dB/bit).
  double RiseEnd = 0.8;
  bool RobustRise = false; // Theil-Sen line through the rise images (three or more)
  // The octave procedures: rise images every RiseStep bits from the start
  // until one comes within 3 dB of the plateau (at most RisePoints).
  int RiseStep = 3;
};

struct InstanceResult
{
  ErrorModel Model;
  std::vector<std::array<double, 4>> Images; // p, q, s, SNR of every image used
  std::string Error;
};

// The p-q procedure's plan for data of dataBits bits of resolution, swept
// up to q = maxQ, at rate fixedS: III from images at q = 8 and
// min(12, dataBits - 2) (the paper: below 8, q is masked); the rise traced at
// the top of the q axis (where it is longest, uncapped by III) with five
// images and a Theil-Sen line. Chosen on the training landscapes with
// ReplayInstanceFit (docs/models.md), never on the validation ones.
void PlanInstancePQ(InstanceSettings& st, int dataBits, int maxQ, double fixedS);

// p-s instance model (V and VI fitted; III kept from base).
InstanceResult FitInstancePS(const SnrFunction& snr, const InstanceSettings& settings, const ModelParameters& base);
// p-q instance model (III and II fitted).
InstanceResult FitInstancePQ(const SnrFunction& snr, const InstanceSettings& settings, const ModelParameters& base);
// Hybrid p-s model: VI from images at precision p (snr must use references
// at that precision and high s); V from base.
InstanceResult FitHybridPS(const SnrFunction& snr, int p, const InstanceSettings& settings, const ModelParameters& base);

} // namespace pdvr
