#include "OctaveModel.h"
#include "InstanceImages.h"
#include "Minimize.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pdvr
{

namespace
{
// Residuals beyond this (dB) count linearly (Huber): the rise climbs a
// staircase a few dB high, whose steps should not pull the curve.
const double HuberDb = 3.0;

double Huber(double r)
{
  const double a = std::fabs(r);
  return a <= HuberDb ? 0.5 * r * r : HuberDb * (a - 0.5 * HuberDb);
}

// Images on the rise at (q, s): from its start (m's), every RiseStep bits
// (an odd step alternates the phase of the staircase the rise climbs),
// until one comes within 3 dB of the plateau; at most RisePoints.
void RiseImages(Images& img, int q, double s, const InstanceSettings& st, const ModelParameters& m, double plateau)
{
  int p = std::max(st.MinP, static_cast<int>(std::ceil(PrecisionStart(m, s, st.RayLength))));
  for (int i = 0; i < st.RisePoints && p <= st.MaxP; ++i, p += std::max(1, st.RiseStep))
  {
    if (img.At(p, q, s) >= plateau - 3.0)
    {
      break;
    }
  }
}

// The image's SNR as the model predicts it: p-s images against a converged
// reference; p-q images against the same s (at the data's own q, V alone).
double PredictImage(const ModelParameters& m, const std::array<double, 4>& im, bool pq, const InstanceSettings& st)
{
  if (pq)
  {
    return PredictSameS(m, im[0], im[1] >= st.DataBits ? 0.0 : im[1], im[2], st.RayLength);
  }
  return PredictPS(m, im[0], im[2], st.RayLength);
}

// V (c0, m2, k2, k5) by Huber least squares over every image of the fit,
// from m's values; III and VI stay as they are.
void FitV(const std::vector<std::array<double, 4>>& images, bool pq, const InstanceSettings& st, ModelParameters& m)
{
  std::vector<double> x = { m.C0, m.M2, m.K2, m.K5 };
  auto at = [&](const std::vector<double>& v) {
    ModelParameters c = m;
    c.C0 = v[0];
    c.M2 = v[1];
    c.K2 = v[2];
    c.K5 = v[3];
    return c;
  };
  auto cost = [&](const std::vector<double>& v) {
    const ModelParameters c = at(v);
    double sum = 0.0;
    for (const auto& im : images)
    {
      sum += Huber(PredictImage(c, im, pq, st) - im[3]);
    }
    return sum;
  };
  MinimizeNelderMead(cost, x, { 0.5, 3.0, 1.0, 0.1 });
  m = at(x);
}

// The start, traced at (q, s) from the base model's guess: the first p
// above the threshold lies at most one bit past the true start, so c0 is
// put half a bit before it (the fit of V refines it).
bool TraceOctaveStart(Images& img, int q, double s, const InstanceSettings& st, ModelParameters& m)
{
  const int start = TraceStart(img, q, s, st, std::ceil(PrecisionStart(m, s, st.RayLength)));
  if (start < 0)
  {
    return false;
  }
  m.C0 = start - 0.5 - std::log2(s * st.RayLength);
  return true;
}

void Finish(InstanceResult& r, const char* kind, const ModelParameters& m, const InstanceSettings& st)
{
  r.Model.Kind = kind;
  r.Model.Parameters = m;
  r.Model.Parameters.Form = ModelForm::Octave;
  r.Model.RayLength = st.RayLength;
  r.Model.ImagesUsed = static_cast<int>(r.Images.size());
}

ModelParameters AsOctave(const ModelParameters& base)
{
  return base.Form == ModelForm::Octave ? base : MeanParameters(ModelForm::Octave);
}
}

void PlanInstanceOctavePS(InstanceSettings& st)
{
  st.S = { 1, 2, 4, 8, 16 };
  st.RiseS = { 2 };
  st.RisePoints = 6;
  st.RiseStep = 3;
  st.StartThreshold = 3.0;
}

void PlanInstanceOctavePQ(InstanceSettings& st, int dataBits, int maxQ, double fixedS)
{
  // The paper form's choice of q for III and of the traced column; the rise
  // is then stepped (RobustRise only concerns the paper form's line).
  PlanInstancePQ(st, dataBits, maxQ, fixedS);
  st.RiseStep = 3;
  st.StartThreshold = 3.0;
}

InstanceResult FitOctaveInstancePS(const SnrFunction& snr, const InstanceSettings& st, const ModelParameters& base)
{
  InstanceResult r;
  Images img(snr, r);
  ModelParameters m = AsOctave(base);
  if (!FitVI(img, st.HighP, st, m))
  {
    r.Error = "feature VI needs images at three s";
  }
  if (st.RiseS.empty() || !TraceOctaveStart(img, st.FixedQ, st.RiseS[0], st, m))
  {
    if (r.Error.empty())
    {
      r.Error = "feature V: the SNR never left the low region up to p = " + std::to_string(st.MaxP);
    }
    Finish(r, "instance", m, st);
    return r;
  }
  for (double s : st.RiseS)
  {
    RiseImages(img, st.FixedQ, s, st, m, SnrVI(m, s));
  }
  if (r.Error.empty())
  {
    FitV(r.Images, false, st, m);
  }
  Finish(r, "instance", m, st);
  return r;
}

InstanceResult FitOctaveInstancePQ(const SnrFunction& snr, const InstanceSettings& st, const ModelParameters& base)
{
  InstanceResult r;
  Images img(snr, r);
  ModelParameters m = AsOctave(base);
  if (!FitIII(img, st, m))
  {
    r.Error = "feature III needs images at two q";
  }
  if (!TraceOctaveStart(img, st.RiseQ, st.FixedS, st, m))
  {
    if (r.Error.empty())
    {
      r.Error = "feature II: the SNR never left the low region up to p = " + std::to_string(st.MaxP);
    }
    Finish(r, "instance", m, st);
    return r;
  }
  const double plateau = st.RiseQ >= st.DataBits ? std::numeric_limits<double>::infinity() : SnrIII(m, st.RiseQ);
  RiseImages(img, st.RiseQ, st.FixedS, st, m, plateau);
  if (r.Error.empty())
  {
    FitV(r.Images, true, st, m);
  }
  Finish(r, "instance", m, st);
  return r;
}

InstanceResult FitOctaveHybridPS(const SnrFunction& snr, int p, const InstanceSettings& st, const ModelParameters& base)
{
  InstanceResult r;
  Images img(snr, r);
  ModelParameters m = AsOctave(base);
  if (!FitVI(img, p, st, m))
  {
    r.Error = "the hybrid model needs images at three s";
  }
  Finish(r, "hybrid", m, st);
  return r;
}

ModelParameters FitOctaveToLandscape(const std::vector<LandscapePoint>& points, bool pq, double l, double qRef,
  double fixedS, const ModelParameters& base, double* meanError, bool fitRiseShape)
{
  // The points the validation compares: p-q points with q < 8 are left out
  // (the paper), and at the reference's own q the model is V alone.
  std::vector<LandscapePoint> use;
  for (const LandscapePoint& pt : points)
  {
    if (std::isfinite(pt.SNR) && (!pq || pt.Q >= 8))
    {
      use.push_back(pt);
    }
  }
  ModelParameters m = AsOctave(base);
  auto predict = [&](const ModelParameters& c, const LandscapePoint& pt) {
    const double pl = pt.L > 0 ? pt.L : l, pq_ref = pt.QRef > 0 ? pt.QRef : qRef;
    return pq ? PredictSameS(c, pt.P, pt.Q >= pq_ref ? 0.0 : pt.Q, fixedS, pl) : PredictPS(c, pt.P, pt.S, pl);
  };
  // III or VI first from the plateau (the highest p), as a start.
  double pTop = 0;
  for (const LandscapePoint& pt : use)
  {
    pTop = std::max(pTop, pt.P);
  }
  std::vector<double> x, y;
  for (const LandscapePoint& pt : use)
  {
    if (pt.P == pTop && (!pq || pt.Q < (pt.QRef > 0 ? pt.QRef : qRef)))
    {
      x.push_back(pq ? pt.Q : std::log2(pt.S));
      y.push_back(pt.SNR);
    }
  }
  const LineFit plateau = FitPolynomial(x, y, pq ? 1 : 2);
  double ModelParameters::*const* fields = nullptr;
  // The rise's shape (k2, k5) last, so that leaving it out shortens the list.
  static double ModelParameters::*const psFields[] = { &ModelParameters::K3, &ModelParameters::K4,
    &ModelParameters::M3, &ModelParameters::C0, &ModelParameters::M2, &ModelParameters::K2, &ModelParameters::K5 };
  static double ModelParameters::*const pqFields[] = { &ModelParameters::K1, &ModelParameters::M1,
    &ModelParameters::C0, &ModelParameters::M2, &ModelParameters::K2, &ModelParameters::K5 };
  // A p-q landscape with fewer than two q columns below its reference
  // cannot place III: only V is fitted then, III stays the base's.
  const bool fitIII = !pq || x.size() >= 2;
  fields = pq ? (fitIII ? pqFields : pqFields + 2) : psFields;
  const size_t n = (pq ? (fitIII ? 6 : 4) : 7) - (fitRiseShape ? 0 : 2);
  if (plateau.Valid && fitIII)
  {
    for (size_t i = 0; i < plateau.Coefficients.size(); ++i)
    {
      m.*fields[i] = plateau.Coefficients[i];
    }
  }
  auto at = [&](const std::vector<double>& v) {
    ModelParameters c = m;
    for (size_t i = 0; i < n; ++i)
    {
      c.*fields[i] = v[i];
    }
    return c;
  };
  auto cost = [&](const std::vector<double>& v) {
    const ModelParameters c = at(v);
    double sum = 0.0;
    for (const LandscapePoint& pt : use)
    {
      sum += std::fabs(predict(c, pt) - pt.SNR);
    }
    return use.empty() ? 0.0 : sum / use.size();
  };
  // From several starts of the start c0 (the cost is flat in c0 between
  // integer p, so a single simplex can miss the right step).
  double best = HUGE_VAL;
  std::vector<double> bestX;
  for (double c0 : { m.C0 - 2.0, m.C0, m.C0 + 2.0 })
  {
    std::vector<double> v(n);
    for (size_t i = 0; i < n; ++i)
    {
      v[i] = m.*fields[i];
    }
    const size_t c0At = pq ? (fitIII ? 2 : 0) : 3;
    v[c0At] = c0;
    std::vector<double> steps(n, 0.5);
    steps[c0At + 1] = 3.0;
    const double e = MinimizeNelderMead(cost, v, steps, 40000);
    if (e < best)
    {
      best = e;
      bestX = v;
    }
  }
  if (meanError)
  {
    *meanError = best;
  }
  return bestX.empty() ? m : at(bestX);
}

} // namespace pdvr
