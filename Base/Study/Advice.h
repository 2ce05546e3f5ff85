// The precision advisor's candidates, one engine for the dock and the
// command line: for every named format and sampling rate, the error model's
// predicted SNR, the predicted seconds per frame from that format's cost
// line, whether it meets a target less an uncertainty margin, the Pareto
// front of SNR against time, the fastest candidate that meets the target,
// and per rate the smallest p and narrowest named format that do.
#pragma once

#include "ErrorModel.h"

#include <string>
#include <vector>

namespace pdvr
{

// What a frame of one format costs on this machine: a line in s (the
// samples, hence the time, grow linearly with s; ray setup and the image do
// not). Not known: SecondsAtS1 NaN.
struct CostLine
{
  double SecondsAtS1;
  double SecondsPerUnitS;

  double Seconds(double s) const { return this->SecondsAtS1 + this->SecondsPerUnitS * (s - 1.0); }
  bool Known() const;
};

// The line through two measured frames at s = 1 and s = 4 (a slope below 0,
// from timing noise, counts as 0).
CostLine CostLineFromRates(double secondsAtS1, double secondsAtS4);
// The line of a format whose frames cost secondsPerSample each sample, for
// a scene whose frame took frameSeconds at s = frameS with a format of
// frameSecondsPerSample per sample: through the origin (time proportional
// to samples, samples to s), scaled by the formats' costs.
CostLine CostLineFromSampleCosts(
  double frameSeconds, double frameS, double frameSecondsPerSample, double secondsPerSample);

struct CandidateFormat
{
  std::string Name; // a named format (NumberFormat's table)
  CostLine Cost;
};

struct Candidate
{
  std::string Format;
  int P = 0;
  double S = 0.0;
  double PredictedSNR = 0.0;
  double PredictedSeconds = 0.0; // NaN when the format's cost is not known
  double Ridge = 0.0;            // ridge IV at this s
  bool Meets = false;            // predicted SNR less the margin reaches the target
  bool Pareto = false;           // no other candidate is faster with at least its SNR
  bool Fastest = false;          // the fastest of those that meet the target
};

struct RateAdvice
{
  double S = 0.0;
  int SmallestP = 0;     // 0: none up to 53 bits
  double Ridge = 0.0;
  std::string Narrowest; // the named format of smallest p that meets it ("": none)
};

struct CandidateAdvice
{
  std::vector<Candidate> Candidates; // by rate, then by format, in the orders given
  int Fastest = -1;                  // its index, -1: none meets the target
  std::vector<RateAdvice> Rates;
};

// Empty formats or rates give no candidates; an unknown format name is
// skipped (its p is not known).
CandidateAdvice AdviseCandidates(const ModelParameters& model, double l, const std::vector<CandidateFormat>& formats,
  const std::vector<double>& rates, double targetSNR, double uncertainty);

} // namespace pdvr
