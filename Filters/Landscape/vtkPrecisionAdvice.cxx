#include "vtkPrecisionAdvice.h"

#include "Advice.h"
#include "vtkPrecisionErrorModel.h"

#include "vtkObjectFactory.h"

#include <limits>

vtkStandardNewMacro(vtkPrecisionAdvice);

struct vtkPrecisionAdvice::Internals
{
  std::vector<pdvr::CandidateFormat> Formats;
  std::vector<double> Rates;
  pdvr::CandidateAdvice Advice;

  const pdvr::Candidate* At(int i) const
  {
    return i >= 0 && i < static_cast<int>(this->Advice.Candidates.size()) ? &this->Advice.Candidates[i] : nullptr;
  }
  const pdvr::RateAdvice* RateAt(int j) const
  {
    return j >= 0 && j < static_cast<int>(this->Advice.Rates.size()) ? &this->Advice.Rates[j] : nullptr;
  }
};

vtkPrecisionAdvice::vtkPrecisionAdvice()
  : Internal(new Internals)
{
}

vtkPrecisionAdvice::~vtkPrecisionAdvice() = default;

void vtkPrecisionAdvice::AddFormat(const char* name, double secondsAtS1, double secondsPerUnitS)
{
  this->Internal->Formats.push_back({ name ? name : "", { secondsAtS1, secondsPerUnitS } });
  this->Modified();
}

void vtkPrecisionAdvice::AddFormatFromSampleCosts(
  const char* name, double frameSeconds, double frameS, double frameSecondsPerSample, double secondsPerSample)
{
  this->Internal->Formats.push_back({ name ? name : "",
    pdvr::CostLineFromSampleCosts(frameSeconds, frameS, frameSecondsPerSample, secondsPerSample) });
  this->Modified();
}

void vtkPrecisionAdvice::AddFormatWithoutCost(const char* name)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  this->AddFormat(name, nan, nan);
}

void vtkPrecisionAdvice::RemoveAllFormats()
{
  this->Internal->Formats.clear();
  this->Modified();
}

void vtkPrecisionAdvice::AddRate(double s)
{
  this->Internal->Rates.push_back(s);
  this->Modified();
}

void vtkPrecisionAdvice::RemoveAllRates()
{
  this->Internal->Rates.clear();
  this->Modified();
}

void vtkPrecisionAdvice::Compute(vtkPrecisionErrorModel* model, double targetSNR, double uncertainty)
{
  Internals& in = *this->Internal;
  in.Advice = model ? pdvr::AdviseCandidates(model->GetModelParameters(), model->GetRayLength(), in.Formats,
                        in.Rates, targetSNR, uncertainty)
                    : pdvr::CandidateAdvice();
}

int vtkPrecisionAdvice::GetNumberOfCandidates()
{
  return static_cast<int>(this->Internal->Advice.Candidates.size());
}

namespace
{
const double NaN = std::numeric_limits<double>::quiet_NaN();
}

const char* vtkPrecisionAdvice::GetCandidateFormat(int i)
{
  const pdvr::Candidate* c = this->Internal->At(i);
  return c ? c->Format.c_str() : "";
}
int vtkPrecisionAdvice::GetCandidatePrecision(int i)
{
  const pdvr::Candidate* c = this->Internal->At(i);
  return c ? c->P : 0;
}
double vtkPrecisionAdvice::GetCandidateS(int i)
{
  const pdvr::Candidate* c = this->Internal->At(i);
  return c ? c->S : NaN;
}
double vtkPrecisionAdvice::GetCandidateSNR(int i)
{
  const pdvr::Candidate* c = this->Internal->At(i);
  return c ? c->PredictedSNR : NaN;
}
double vtkPrecisionAdvice::GetCandidateSeconds(int i)
{
  const pdvr::Candidate* c = this->Internal->At(i);
  return c ? c->PredictedSeconds : NaN;
}
double vtkPrecisionAdvice::GetCandidateRidge(int i)
{
  const pdvr::Candidate* c = this->Internal->At(i);
  return c ? c->Ridge : NaN;
}
bool vtkPrecisionAdvice::GetCandidateMeetsTarget(int i)
{
  const pdvr::Candidate* c = this->Internal->At(i);
  return c && c->Meets;
}
bool vtkPrecisionAdvice::GetCandidateIsPareto(int i)
{
  const pdvr::Candidate* c = this->Internal->At(i);
  return c && c->Pareto;
}
bool vtkPrecisionAdvice::GetCandidateIsFastest(int i)
{
  const pdvr::Candidate* c = this->Internal->At(i);
  return c && c->Fastest;
}
int vtkPrecisionAdvice::GetFastestCandidate()
{
  return this->Internal->Advice.Fastest;
}

int vtkPrecisionAdvice::GetNumberOfRates()
{
  return static_cast<int>(this->Internal->Advice.Rates.size());
}
double vtkPrecisionAdvice::GetRateS(int j)
{
  const pdvr::RateAdvice* r = this->Internal->RateAt(j);
  return r ? r->S : NaN;
}
int vtkPrecisionAdvice::GetRateSmallestPrecision(int j)
{
  const pdvr::RateAdvice* r = this->Internal->RateAt(j);
  return r ? r->SmallestP : 0;
}
double vtkPrecisionAdvice::GetRateRidge(int j)
{
  const pdvr::RateAdvice* r = this->Internal->RateAt(j);
  return r ? r->Ridge : NaN;
}
const char* vtkPrecisionAdvice::GetRateNarrowestFormat(int j)
{
  const pdvr::RateAdvice* r = this->Internal->RateAt(j);
  return r ? r->Narrowest.c_str() : "";
}
