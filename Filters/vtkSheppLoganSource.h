/**
 * @class vtkSheppLoganSource
 * @brief The 3-D Shepp-Logan head phantom (Shepp & Logan 1974; ten ellipsoids,
 * Kak & Slaney's 3-D extension with Toft's higher-contrast densities) sampled
 * on [-1, 1]^3 (Resolution, default 128). Values are sums of the densities of the
 * ellipsoids containing the point, in [0, 1].
 */
#ifndef vtkSheppLoganSource_h
#define vtkSheppLoganSource_h

#include "PrecisionDVRFiltersModule.h"
#include "vtkAnalyticVolumeSource.h"

class PRECISIONDVRFILTERS_EXPORT vtkSheppLoganSource : public vtkAnalyticVolumeSource
{
public:
  static vtkSheppLoganSource* New();
  vtkTypeMacro(vtkSheppLoganSource, vtkAnalyticVolumeSource);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  static double Evaluate(double x, double y, double z);

protected:
  vtkSheppLoganSource();
  ~vtkSheppLoganSource() override = default;

  double Value(double x, double y, double z) const override { return Evaluate(x, y, z); }
  const char* ArrayName() const override { return "SheppLogan"; }

private:
  vtkSheppLoganSource(const vtkSheppLoganSource&) = delete;
  void operator=(const vtkSheppLoganSource&) = delete;
};

#endif
