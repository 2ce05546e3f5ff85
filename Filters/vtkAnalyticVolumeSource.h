/**
 * @class vtkAnalyticVolumeSource
 * @brief Base of the built-in test volumes: a function sampled on a
 * Resolution^3 lattice over [-1, 1]^3 into one double point array.
 * Subclasses give the function (Evaluate) and the array's name.
 */
#ifndef vtkAnalyticVolumeSource_h
#define vtkAnalyticVolumeSource_h

#include "PrecisionDVRFiltersModule.h"
#include "vtkImageAlgorithm.h"

class PRECISIONDVRFILTERS_EXPORT vtkAnalyticVolumeSource : public vtkImageAlgorithm
{
public:
  vtkTypeMacro(vtkAnalyticVolumeSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Lattice points per axis. */
  vtkSetClampMacro(Resolution, int, 2, 2048);
  vtkGetMacro(Resolution, int);

protected:
  explicit vtkAnalyticVolumeSource(int resolution);
  ~vtkAnalyticVolumeSource() override = default;

  /** The sampled function at a lattice point in [-1, 1]^3. */
  virtual double Value(double x, double y, double z) const = 0;
  /** Name of the output point array. */
  virtual const char* ArrayName() const = 0;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  void ExecuteDataWithInformation(vtkDataObject* output, vtkInformation* outInfo) override;

  int Resolution;

private:
  vtkAnalyticVolumeSource(const vtkAnalyticVolumeSource&) = delete;
  void operator=(const vtkAnalyticVolumeSource&) = delete;
};

#endif
