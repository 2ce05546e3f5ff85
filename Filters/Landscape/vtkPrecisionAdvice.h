/**
 * @class vtkPrecisionAdvice
 * @brief The precision advisor, one engine for the Precision Advisor dock
 * and `precision-dvr advise` (Base/Study/Advice.h): for every candidate
 * format and sampling rate, the error model's predicted SNR (its p-s
 * prediction at the model's ray length), the predicted seconds per frame
 * from the format's cost line, whether it meets the target less the
 * uncertainty margin, the Pareto front of SNR against time and the fastest
 * candidate that meets the target; per rate, the smallest p and the
 * narrowest named format that meet it, and ridge IV.
 *
 * A format's cost is a line in s: measured on the scene at s = 1 and s = 4
 * (vtkPrecisionFrameCost::MeasureScene, the command line), or scaled from
 * a real frame by the formats' costs per sample (AddFormatFromSampleCosts,
 * the dock, which has the view's last still frame). A format without a
 * known cost has no predicted time and is never the fastest.
 */
#ifndef vtkPrecisionAdvice_h
#define vtkPrecisionAdvice_h

#include "PrecisionDVRLandscapeModule.h"
#include "vtkObject.h"

#include <memory>

class vtkPrecisionErrorModel;

class PRECISIONDVRLANDSCAPE_EXPORT vtkPrecisionAdvice : public vtkObject
{
public:
  static vtkPrecisionAdvice* New();
  vtkTypeMacro(vtkPrecisionAdvice, vtkObject);

  ///@{
  /** The candidates: named formats with their cost lines, and rates s. */
  void AddFormat(const char* name, double secondsAtS1, double secondsPerUnitS);
  void AddFormatFromSampleCosts(const char* name, double frameSeconds, double frameS,
    double frameSecondsPerSample, double secondsPerSample);
  void AddFormatWithoutCost(const char* name);
  void RemoveAllFormats();
  void AddRate(double s);
  void RemoveAllRates();
  ///@}

  /**
   * Computes the advice of the model (its form, parameters and ray length)
   * for the target SNR (dB) less the uncertainty margin (dB).
   */
  void Compute(vtkPrecisionErrorModel* model, double targetSNR, double uncertainty);

  ///@{
  /** The candidates, by rate then by format, in the orders added. */
  int GetNumberOfCandidates();
  const char* GetCandidateFormat(int i);
  int GetCandidatePrecision(int i);
  double GetCandidateS(int i);
  double GetCandidateSNR(int i);
  /** Seconds per frame; NaN when the format's cost is not known. */
  double GetCandidateSeconds(int i);
  double GetCandidateRidge(int i);
  bool GetCandidateMeetsTarget(int i);
  bool GetCandidateIsPareto(int i);
  bool GetCandidateIsFastest(int i);
  /** The fastest candidate that meets the target, -1 for none. */
  int GetFastestCandidate();
  ///@}

  ///@{
  /** Per rate (in the order added): smallest p (0: none up to 53), ridge IV, narrowest format ("": none). */
  int GetNumberOfRates();
  double GetRateS(int j);
  int GetRateSmallestPrecision(int j);
  double GetRateRidge(int j);
  const char* GetRateNarrowestFormat(int j);
  ///@}

protected:
  vtkPrecisionAdvice();
  ~vtkPrecisionAdvice() override;

private:
  vtkPrecisionAdvice(const vtkPrecisionAdvice&) = delete;
  void operator=(const vtkPrecisionAdvice&) = delete;
  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
