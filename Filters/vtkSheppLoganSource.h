/**
 * @class vtkSheppLoganSource
 * @brief The 3-D Shepp-Logan head phantom (Shepp & Logan 1974; ten ellipsoids,
 * Kak & Slaney's 3-D extension with Toft's higher-contrast densities) sampled
 * on [-1, 1]^3, 128^3 by default. Values are sums of the densities of the
 * ellipsoids containing the point, in [0, 1].
 */
#ifndef vtkSheppLoganSource_h
#define vtkSheppLoganSource_h

#include "vtkImageAlgorithm.h"
#include "PrecisionDVRFiltersModule.h"

class PRECISIONDVRFILTERS_EXPORT vtkSheppLoganSource : public vtkImageAlgorithm
{
public:
  static vtkSheppLoganSource* New();
  vtkTypeMacro(vtkSheppLoganSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Lattice points per axis (default 128). */
  vtkSetClampMacro(Resolution, int, 2, 2048);
  vtkGetMacro(Resolution, int);

  static double Evaluate(double x, double y, double z);

protected:
  vtkSheppLoganSource();
  ~vtkSheppLoganSource() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  void ExecuteDataWithInformation(vtkDataObject* output, vtkInformation* outInfo) override;

  int Resolution = 128;

private:
  vtkSheppLoganSource(const vtkSheppLoganSource&) = delete;
  void operator=(const vtkSheppLoganSource&) = delete;
};

#endif
