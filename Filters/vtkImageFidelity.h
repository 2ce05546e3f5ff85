/**
 * @class vtkImageFidelity
 * @brief Compares a test image (port 1) with a reference (port 0):
 * SNR_dB = 20 log10(||X|| / ||X - Y||), RMSE and max abs error, as a one-row
 * vtkTable and through getters.
 *
 * Compares the active point scalars; for 4-component (RGBA) images only the
 * colour components by default (the image as composited over black).
 * Identical images give SNR = +inf. Images of different size or component
 * count are an error, as is an all-zero reference against a different image
 * (the SNR is then undefined, reported in GetLastError, never a NaN row).
 */
#ifndef vtkImageFidelity_h
#define vtkImageFidelity_h

#include "PrecisionDVRFiltersModule.h"
#include "vtkTableAlgorithm.h"

#include <string>

class vtkImageData;

class PRECISIONDVRFILTERS_EXPORT vtkImageFidelity : public vtkTableAlgorithm
{
public:
  static vtkImageFidelity* New();
  vtkTypeMacro(vtkImageFidelity, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetReferenceData(vtkImageData* image) { this->SetInputData(0, (vtkDataObject*)image); }
  void SetTestData(vtkImageData* image) { this->SetInputData(1, (vtkDataObject*)image); }

  /** For RGBA images compare alpha too (default off: colour only). */
  vtkSetMacro(IncludeAlpha, bool);
  vtkGetMacro(IncludeAlpha, bool);
  vtkBooleanMacro(IncludeAlpha, bool);

  vtkGetMacro(SNR, double);
  vtkGetMacro(RMSE, double);
  vtkGetMacro(MaxAbsError, double);
  vtkGetMacro(Identical, bool);
  const char* GetLastError() const { return this->LastError.c_str(); }

protected:
  vtkImageFidelity();
  ~vtkImageFidelity() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool IncludeAlpha = false;
  double SNR = 0.0;
  double RMSE = 0.0;
  double MaxAbsError = 0.0;
  bool Identical = false;
  std::string LastError;

private:
  vtkImageFidelity(const vtkImageFidelity&) = delete;
  void operator=(const vtkImageFidelity&) = delete;
};

#endif
