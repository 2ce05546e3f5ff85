#include "Advice.h"

#include "NumberFormat.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pdvr
{

bool CostLine::Known() const
{
  return std::isfinite(this->SecondsAtS1) && std::isfinite(this->SecondsPerUnitS);
}

CostLine CostLineFromRates(double secondsAtS1, double secondsAtS4)
{
  const double slope = std::max(0.0, (secondsAtS4 - secondsAtS1) / 3.0);
  return { secondsAtS1, slope };
}

CostLine CostLineFromSampleCosts(
  double frameSeconds, double frameS, double frameSecondsPerSample, double secondsPerSample)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const bool valid = frameSeconds > 0 && frameS > 0 && frameSecondsPerSample > 0 && secondsPerSample > 0 &&
    std::isfinite(frameSeconds) && std::isfinite(frameS) && std::isfinite(frameSecondsPerSample) &&
    std::isfinite(secondsPerSample);
  if (!valid)
  {
    return { nan, nan };
  }
  const double perUnitS = frameSeconds * (secondsPerSample / frameSecondsPerSample) / frameS;
  return { perUnitS, perUnitS };
}

CandidateAdvice AdviseCandidates(const ModelParameters& model, double l, const std::vector<CandidateFormat>& formats,
  const std::vector<double>& rates, double target, double uncertainty)
{
  CandidateAdvice advice;
  for (const double s : rates)
  {
    RateAdvice rate;
    rate.S = s;
    const PrecisionAdvice perRate = AdvisePrecision(model, s, l, target, uncertainty);
    rate.SmallestP = perRate.SmallestP;
    rate.Ridge = perRate.Ridge;
    int narrowest = 1 << 30;
    for (const CandidateFormat& f : formats)
    {
      NumberFormat nf;
      if (!FormatByName(f.Name, &nf))
      {
        continue;
      }
      Candidate c;
      c.Format = f.Name;
      c.P = nf.Precision;
      c.S = s;
      c.PredictedSNR = PredictPS(model, nf.Precision, s, l);
      c.PredictedSeconds = f.Cost.Known() ? f.Cost.Seconds(s) : std::numeric_limits<double>::quiet_NaN();
      c.Ridge = perRate.Ridge;
      c.Meets = c.PredictedSNR - uncertainty >= target;
      // Ties: the later, narrower format (fp16 over tf32), as AdvisePrecision.
      if (c.Meets && c.P <= narrowest)
      {
        narrowest = c.P;
        rate.Narrowest = c.Format;
      }
      advice.Candidates.push_back(c);
    }
    advice.Rates.push_back(rate);
  }
  std::vector<Candidate>& all = advice.Candidates;
  for (size_t i = 0; i < all.size(); ++i)
  {
    if (all[i].Meets && std::isfinite(all[i].PredictedSeconds) &&
      (advice.Fastest < 0 || all[i].PredictedSeconds < all[advice.Fastest].PredictedSeconds))
    {
      advice.Fastest = static_cast<int>(i);
    }
  }
  if (advice.Fastest >= 0)
  {
    all[advice.Fastest].Fastest = true;
  }
  // Pareto: in order of time (then of falling SNR), each candidate that
  // beats the best SNR seen so far.
  std::vector<size_t> order;
  for (size_t i = 0; i < all.size(); ++i)
  {
    if (std::isfinite(all[i].PredictedSeconds))
    {
      order.push_back(i);
    }
  }
  std::stable_sort(order.begin(), order.end(), [&all](size_t a, size_t b) {
    return all[a].PredictedSeconds != all[b].PredictedSeconds ? all[a].PredictedSeconds < all[b].PredictedSeconds
                                                              : all[a].PredictedSNR > all[b].PredictedSNR;
  });
  double best = -std::numeric_limits<double>::infinity();
  for (const size_t i : order)
  {
    if (all[i].PredictedSNR > best)
    {
      all[i].Pareto = true;
      best = all[i].PredictedSNR;
    }
  }
  return advice;
}

} // namespace pdvr
