/**
 * @class vtkFixedPointQuantizer
 * @brief Quantizes the active point scalars to q-bit fixed point over their
 * range (the paper's input quantization): 2^q levels, values kept in data
 * units as doubles so the same transfer function applies.
 *
 * q larger than the data's own resolution (8 bits for 8-bit integers, 24 for
 * float, 53 for double) is an error, as are non-finite voxels.
 */
#ifndef vtkFixedPointQuantizer_h
#define vtkFixedPointQuantizer_h

#include "vtkImageAlgorithm.h"
#include "PrecisionDVRFiltersModule.h"

#include <string>

class PRECISIONDVRFILTERS_EXPORT vtkFixedPointQuantizer : public vtkImageAlgorithm
{
public:
  static vtkFixedPointQuantizer* New();
  vtkTypeMacro(vtkFixedPointQuantizer, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Bits q (2..53; default 8). */
  vtkSetMacro(Bits, int);
  vtkGetMacro(Bits, int);

  /** Bits a VTK scalar type resolves (0 for unsupported types). */
  static int ResolutionBits(int vtkType);

  /** Empty after a successful update, else the error. */
  const char* GetLastError() const { return this->LastError.c_str(); }

protected:
  vtkFixedPointQuantizer() = default;
  ~vtkFixedPointQuantizer() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Bits = 8;
  std::string LastError;

private:
  vtkFixedPointQuantizer(const vtkFixedPointQuantizer&) = delete;
  void operator=(const vtkFixedPointQuantizer&) = delete;
};

#endif
