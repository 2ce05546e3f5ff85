/**
 * @class vtkPrecisionFrameCost
 * @brief What a format costs per sample on this machine, measured: the
 * advisor's predicted frame time of each candidate format.
 *
 * MeasureSecondsPerSample renders a fixed scene (a 32^3 Marschner-Lobb
 * volume, a translucent ramp, 64 x 64 pixels, s = 2, no empty-space
 * skipping or early ray termination, so every format takes every sample)
 * with one format and returns the best of three renders' seconds (after a
 * first that prepares) divided by
 * the samples taken. Scene-independent costs cancel in ratios: a frame of
 * the user's scene that took T seconds at format a takes about
 * T * cost(b) / cost(a) at format b (PredictFrameSeconds). A measurement
 * takes 5-50 ms for the fast kernels, about a second for MPFR; the advisor
 * dock measures on a worker thread.
 */
#ifndef vtkPrecisionFrameCost_h
#define vtkPrecisionFrameCost_h

#include "PrecisionDVRLandscapeModule.h"
#include "vtkObject.h"

class PRECISIONDVRLANDSCAPE_EXPORT vtkPrecisionFrameCost : public vtkObject
{
public:
  static vtkPrecisionFrameCost* New();
  vtkTypeMacro(vtkPrecisionFrameCost, vtkObject);

  /**
   * Seconds per sample of a named format ("fp16"; "" or "custom": precision
   * p with the paper's exponent range) with the given threads (0: all).
   * NaN when the format is unknown or the render fails.
   */
  static double MeasureSecondsPerSample(const char* format, int precision, int threads);

  /** T * cost(to) / cost(from); NaN unless all are positive and finite. */
  static double PredictFrameSeconds(double seconds, double costFrom, double costTo);

protected:
  vtkPrecisionFrameCost() = default;
  ~vtkPrecisionFrameCost() override = default;

private:
  vtkPrecisionFrameCost(const vtkPrecisionFrameCost&) = delete;
  void operator=(const vtkPrecisionFrameCost&) = delete;
};

#endif
