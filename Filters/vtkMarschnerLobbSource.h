/**
 * @class vtkMarschnerLobbSource
 * @brief The Marschner-Lobb test signal (Marschner & Lobb 1994) sampled on a
 * lattice over [-1, 1]^3; the paper's 40^3, f_M = 6, alpha = 0.25 by default.
 *
 * rho(x,y,z) = (1 - sin(pi z / 2) + alpha (1 + cos(2 pi f_M cos(pi r / 2))))
 *              / (2 (1 + alpha)),  r = sqrt(x^2 + y^2); values in [0, 1].
 */
#ifndef vtkMarschnerLobbSource_h
#define vtkMarschnerLobbSource_h

#include "PrecisionDVRFiltersModule.h"
#include "vtkAnalyticVolumeSource.h"

class PRECISIONDVRFILTERS_EXPORT vtkMarschnerLobbSource : public vtkAnalyticVolumeSource
{
public:
  static vtkMarschnerLobbSource* New();
  vtkTypeMacro(vtkMarschnerLobbSource, vtkAnalyticVolumeSource);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Modulation frequency f_M (default 6). */
  vtkSetMacro(Frequency, double);
  vtkGetMacro(Frequency, double);
  /** Modulation amplitude alpha (default 0.25). */
  vtkSetMacro(Alpha, double);
  vtkGetMacro(Alpha, double);

  /** The signal itself, for reference solutions. */
  static double Evaluate(double x, double y, double z, double fm, double alpha);

protected:
  vtkMarschnerLobbSource();
  ~vtkMarschnerLobbSource() override = default;

  double Value(double x, double y, double z) const override
  {
    return Evaluate(x, y, z, this->Frequency, this->Alpha);
  }
  const char* ArrayName() const override { return "MarschnerLobb"; }

  double Frequency = 6.0;
  double Alpha = 0.25;

private:
  vtkMarschnerLobbSource(const vtkMarschnerLobbSource&) = delete;
  void operator=(const vtkMarschnerLobbSource&) = delete;
};

#endif
