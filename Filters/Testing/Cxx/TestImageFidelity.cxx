// vtkImageFidelity against values computed by hand: X = (3, 4, 0), Y = X +
// (0, 0.05, 0): ||X|| = 5, ||X - Y|| = 0.05, so SNR = 20 log10(100) = 40 dB,
// RMSE = 0.05 / sqrt(3), max error 0.05; identical images give +inf and
// Identical; RGBA images compare colour only unless IncludeAlpha; images of
// different size are refused.
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkImageFidelity.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <cmath>
#include <iostream>
#include <limits>
#include <string>

#include "TestHarness.h"
#include <vector>

namespace
{
vtkSmartPointer<vtkImageData> Image(int width, int components, const std::vector<double>& values)
{
  vtkNew<vtkDoubleArray> a;
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(width);
  for (size_t i = 0; i < values.size(); ++i)
  {
    a->SetValue(static_cast<vtkIdType>(i), values[i]);
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(width, 1, 1);
  image->GetPointData()->SetScalars(a);
  return image;
}

bool Near(double a, double b, double tol)
{
  return std::fabs(a - b) <= tol;
}
} // namespace

int TestImageFidelity(int, char*[])
{
  auto x = Image(3, 1, { 3.0, 4.0, 0.0 });
  auto y = Image(3, 1, { 3.0, 4.05, 0.0 });
  vtkNew<vtkImageFidelity> fidelity;
  fidelity->SetReferenceData(x);
  fidelity->SetTestData(y);
  fidelity->Update();
  std::cout << "SNR " << fidelity->GetSNR() << " dB, RMSE " << fidelity->GetRMSE() << ", max "
            << fidelity->GetMaxAbsError() << "\n";
  PDVR_CHECK_MSG(*fidelity->GetLastError() == '\0', "no error on valid images");
  PDVR_CHECK_MSG(Near(fidelity->GetSNR(), 40.0, 1e-9), "SNR is 40 dB");
  PDVR_CHECK_MSG(Near(fidelity->GetRMSE(), 0.05 / std::sqrt(3.0), 1e-12), "RMSE is 0.05 / sqrt(3)");
  PDVR_CHECK_MSG(Near(fidelity->GetMaxAbsError(), 0.05, 1e-12), "max abs error is 0.05");
  PDVR_CHECK_MSG(!fidelity->GetIdentical(), "different images are not identical");

  fidelity->SetTestData(x);
  fidelity->Update();
  PDVR_CHECK_MSG(fidelity->GetSNR() == std::numeric_limits<double>::infinity(), "identical images: SNR +inf");
  PDVR_CHECK_MSG(fidelity->GetIdentical() && fidelity->GetMaxAbsError() == 0.0, "identical images: Identical, no error");

  // RGBA: the alpha difference (0.5) counts only with IncludeAlpha.
  auto rgba = Image(1, 4, { 3.0, 4.0, 0.0, 1.0 });
  auto rgbaAlpha = Image(1, 4, { 3.0, 4.0, 0.0, 0.5 });
  fidelity->SetReferenceData(rgba);
  fidelity->SetTestData(rgbaAlpha);
  fidelity->Update();
  PDVR_CHECK_MSG(fidelity->GetSNR() == std::numeric_limits<double>::infinity(), "RGBA: alpha ignored by default");
  fidelity->IncludeAlphaOn();
  fidelity->Update();
  PDVR_CHECK_MSG(Near(fidelity->GetMaxAbsError(), 0.5, 1e-15), "RGBA with IncludeAlpha: alpha difference counts");
  PDVR_CHECK_MSG(Near(fidelity->GetSNR(), 20.0 * std::log10(std::sqrt(26.0) / 0.5), 1e-9),
    "RGBA with IncludeAlpha: SNR over four components");

  // Different sizes are refused with a reason (the vtkErrorMacro output muted).
  vtkObject::GlobalWarningDisplayOff();
  fidelity->IncludeAlphaOff();
  fidelity->SetReferenceData(x);
  fidelity->SetTestData(Image(2, 1, { 3.0, 4.0 }));
  fidelity->Update();
  vtkObject::GlobalWarningDisplayOn();
  std::cout << "3 vs 2 pixels: " << fidelity->GetLastError() << "\n";
  PDVR_CHECK_MSG(*fidelity->GetLastError() != '\0', "images of different size are refused");
  return PDVR_TEST_RESULT();
}
