#include "InstanceModel.h"
#include "InstanceImages.h"
#include "NumberText.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>

namespace pdvr
{

int TraceStart(Images& img, int q, double s, const InstanceSettings& st, double guess)
{
  int p = static_cast<int>(std::lround(std::isfinite(guess) ? guess : 8.0));
  p = std::max(st.MinP, std::min(st.MaxP, p));
  if (img.At(p, q, s) > st.StartThreshold)
  {
    while (p > st.MinP && img.At(p - 1, q, s) > st.StartThreshold)
    {
      --p;
    }
    return p;
  }
  while (p + 2 <= st.MaxP && img.At(p + 2, q, s) <= st.StartThreshold)
  {
    p += 2;
  }
  if (p + 2 > st.MaxP)
  {
    return -1;
  }
  return img.At(p + 1, q, s) > st.StartThreshold ? p + 1 : p + 2;
}

bool FitIII(Images& img, const InstanceSettings& st, ModelParameters& m)
{
  std::vector<double> qx, qy;
  for (int q : st.Q)
  {
    qx.push_back(q);
    qy.push_back(img.At(st.HighP, q, st.FixedS));
  }
  const LineFit iii = FitPolynomial(qx, qy, 1);
  if (iii.Valid)
  {
    m.K1 = iii.Coefficients[0];
    m.M1 = iii.Coefficients[1];
  }
  return iii.Valid;
}

bool FitVI(Images& img, int p, const InstanceSettings& st, ModelParameters& m)
{
  std::vector<double> x, y;
  for (double s : st.S)
  {
    // The octave form's VI is a quadratic in log2 s, the paper's in s.
    x.push_back(m.Form == ModelForm::Octave ? std::log2(s) : s);
    y.push_back(img.At(p, st.FixedQ, s));
  }
  const LineFit vi = FitPolynomial(x, y, 2);
  if (!vi.Valid)
  {
    return false;
  }
  m.K3 = vi.Coefficients[0];
  m.K4 = vi.Coefficients[1];
  m.M3 = vi.Coefficients[2];
  return true;
}

namespace
{
double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Traces one rise (feature II or V) at a fixed q, s. The start (the first
// p whose SNR leaves 0 dB) is searched from a guess (the base model's),
// stepping down while the SNR is still above the threshold or up while it
// is not; the paper: "render images with increasing p until a change is
// detected". Then RisePoints images spread from the start to just below
// the ridge, which the plateau (the converged level) and the ideal 6 dB/bit
// locate; SNR = k p + m fitted through them. Returns {k, m}, or empty when
// the SNR never leaves 0 dB.
std::vector<double> TraceRise(Images& img, int q, double s, const InstanceSettings& st, double plateau, double guess)
{
  const int start = TraceStart(img, q, s, st, guess);
  if (start < 0)
  {
    return {};
  }
  // The rise ends about (plateau - 3 dB) / 6 dB/bit after the start; the
  // images run from the start (on the first step of the paper's staircase,
  // as the least-squares lines of whole landscapes include it) to 80% of
  // the way to the ridge. Chosen on the training landscapes
  // (scripts/reproduce.sh), not on the validation ones.
  const double level = std::isfinite(plateau) ? plateau : 120.0;
  const int span = std::max(3, std::min(st.MaxP - start, static_cast<int>((level - 3.0) / 6.0)));
  std::vector<double> px, py;
  const int n = std::max(2, st.RisePoints);
  for (int i = 0; i < n; ++i)
  {
    const double at = st.RiseEnd * span * i / (n - 1);
    const int pi = std::min(st.MaxP, start + static_cast<int>(std::lround(at)));
    if (!px.empty() && pi <= px.back())
    {
      continue;
    }
    px.push_back(pi);
    py.push_back(img.At(pi, q, s));
  }
  if (st.RobustRise && px.size() >= 3)
  {
    // Theil-Sen: the median of the pairwise slopes, then the median
    // intercept. The rise starts on a staircase; a least-squares line through
    // its first step tilts towards it, the median line follows the rise.
    std::vector<double> slopes, intercepts;
    for (size_t i = 0; i < px.size(); ++i)
    {
      for (size_t j = i + 1; j < px.size(); ++j)
      {
        slopes.push_back((py[j] - py[i]) / (px[j] - px[i]));
      }
    }
    const double k = Median(slopes);
    for (size_t i = 0; i < px.size(); ++i)
    {
      intercepts.push_back(py[i] - k * px[i]);
    }
    if (!(k > 0))
    {
      return {};
    }
    return { k, Median(intercepts) };
  }
  const LineFit f = FitPolynomial(px, py, 1);
  if (!f.Valid || !(f.Coefficients[0] > 0))
  {
    return {};
  }
  return { f.Coefficients[0], f.Coefficients[1] };
}

double GuessStart(const ModelParameters& m, double s, double l)
{
  const double k = SlopeK2(m, s, l);
  return k > 0 ? -InterceptM2(m, s, l) / k : 8.0;
}

void Finish(InstanceResult& r, const char* kind, const ModelParameters& m, const InstanceSettings& st)
{
  r.Model.Kind = kind;
  r.Model.Parameters = m;
  r.Model.RayLength = st.RayLength;
  r.Model.ImagesUsed = static_cast<int>(r.Images.size());
}
}

InstanceResult FitInstancePS(const SnrFunction& snr, const InstanceSettings& st, const ModelParameters& base)
{
  InstanceResult r;
  Images img(snr, r);
  ModelParameters m = base;
  // VI at high p.
  if (!FitVI(img, st.HighP, st, m))
  {
    r.Error = "feature VI needs images at three s";
  }
  // V for each traced s, then its co-dependency on s*l.
  std::vector<double> sl, k2, m2;
  double shift = 0.0; // how far the previous traced start was from the base model's guess
  for (double s : st.RiseS)
  {
    const double guess = GuessStart(base, s, st.RayLength) + shift;
    const std::vector<double> km = TraceRise(img, st.FixedQ, s, st, SnrVI(m, s), guess);
    if (km.size() == 2)
    {
      sl.push_back(s * st.RayLength);
      k2.push_back(km[0]);
      m2.push_back(km[1]);
      shift = -km[1] / km[0] - GuessStart(base, s, st.RayLength);
    }
  }
  if (sl.size() >= 2)
  {
    const LineFit fk = FitPolynomial(sl, k2, 1), fm = FitPolynomial(sl, m2, 1);
    m.KK2 = fk.Coefficients[0];
    m.KM2 = fk.Coefficients[1];
    m.MK2 = fm.Coefficients[0];
    m.MM2 = fm.Coefficients[1];
  }
  else if (sl.size() == 1)
  {
    // One rise: keep the base co-dependency, shift it through this point.
    m.KM2 = k2[0] - m.KK2 * sl[0];
    m.MM2 = m2[0] - m.MK2 * sl[0];
    r.Model.Notes.push_back("feature V traced at one s only: its co-dependency on s*l is the base model's");
  }
  else if (r.Error.empty())
  {
    r.Error = "feature V: the SNR never left 0 dB up to p = " + std::to_string(st.MaxP);
  }
  Finish(r, "instance", m, st);
  return r;
}

void PlanInstancePQ(InstanceSettings& st, int dataBits, int maxQ, double fixedS)
{
  st.FixedS = fixedS;
  st.Q = { 8, std::min(12, dataBits - 2) };
  st.RiseQ = std::min(dataBits, maxQ);
  st.DataBits = dataBits;
  st.RisePoints = 5;
  st.RobustRise = true;
}

InstanceResult FitInstancePQ(const SnrFunction& snr, const InstanceSettings& st, const ModelParameters& base)
{
  InstanceResult r;
  Images img(snr, r);
  ModelParameters m = base;
  if (!FitIII(img, st, m))
  {
    r.Error = "feature III needs images at two q";
  }
  const std::vector<double> km =
    TraceRise(img, st.RiseQ, st.FixedS, st,
      st.RiseQ >= st.DataBits ? std::numeric_limits<double>::infinity() : SnrIII(m, st.RiseQ), GuessStart(base, st.FixedS, st.RayLength));
  if (km.size() == 2)
  {
    const double sl = st.FixedS * st.RayLength;
    m.KM2 = km[0] - m.KK2 * sl;
    m.MM2 = km[1] - m.MK2 * sl;
  }
  else if (r.Error.empty())
  {
    r.Error = "feature II: the SNR never left 0 dB up to p = " + std::to_string(st.MaxP);
  }
  Finish(r, "instance", m, st);
  return r;
}

InstanceResult FitHybridPS(const SnrFunction& snr, int p, const InstanceSettings& st, const ModelParameters& base)
{
  InstanceResult r;
  Images img(snr, r);
  ModelParameters m = base;
  if (!FitVI(img, p, st, m))
  {
    r.Error = "the hybrid model needs images at three s";
  }
  Finish(r, "hybrid", m, st);
  return r;
}

} // namespace pdvr
