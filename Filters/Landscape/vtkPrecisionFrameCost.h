/**
 * @class vtkPrecisionFrameCost
 * @brief What a format costs on this machine, measured: the cost lines of
 * the precision advisor's candidates (vtkPrecisionAdvice).
 *
 * MeasureScene renders a given scene with one format at s = 1 and s = 4
 * (the best of two renders each, after a first that prepares the volume)
 * and gives the line in s through them (the command line's advise, on the
 * user's scene). MeasureSecondsPerSample renders a fixed scene (a 32^3
 * Marschner-Lobb volume, a translucent ramp, 64 x 64 pixels, s = 2, no
 * empty-space skipping or early ray termination, so every format takes
 * every sample) and returns the best of three renders' seconds divided by
 * the samples taken: scene-independent costs cancel in ratios, so a frame
 * of any scene that took T seconds at format a takes about
 * T * cost(b) / cost(a) at format b (the dock, which has the view's last
 * frame but not always its data: a remote server). A measurement takes
 * 5-50 ms for the fast kernels, about a second for MPFR; the dock measures
 * on a worker thread.
 */
#ifndef vtkPrecisionFrameCost_h
#define vtkPrecisionFrameCost_h

#include "PrecisionDVRLandscapeModule.h"
#include "vtkObject.h"

#include <string>

class vtkCamera;
class vtkImageData;
class vtkVolumeProperty;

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

  ///@{
  /**
   * The cost line of a named format on this scene (point scalars, the
   * property's functions, this camera, width x height pixels): false with
   * GetLastError when a render fails. The line: seconds at s = 1 and per
   * unit of s (Base/Study/Advice.h, CostLineFromRates); the samples of the
   * s = 4 render, for a cost per sample.
   */
  bool MeasureScene(vtkImageData* volume, vtkVolumeProperty* property, vtkCamera* camera, int width, int height,
    const char* format, int threads);
  vtkGetMacro(LastSecondsAtS1, double);
  vtkGetMacro(LastSecondsPerUnitS, double);
  vtkGetMacro(LastSamplesAtS4, long long);
  const char* GetLastError() { return this->LastError.c_str(); }
  ///@}

protected:
  vtkPrecisionFrameCost() = default;
  ~vtkPrecisionFrameCost() override = default;

private:
  vtkPrecisionFrameCost(const vtkPrecisionFrameCost&) = delete;
  void operator=(const vtkPrecisionFrameCost&) = delete;
  double LastSecondsAtS1 = 0.0;
  double LastSecondsPerUnitS = 0.0;
  long long LastSamplesAtS4 = 0;
  std::string LastError;
};

#endif
