// vtkFixedPointQuantizer against hand-computed levels: k = nearbyint((v - lo)
// / (hi - lo) * (2^q - 1)) in binary64, ties to even, out = lo + k * step;
// structure and array name kept; q beyond the data type's resolution is
// refused with a reason.
#include "vtkDoubleArray.h"
#include "vtkFixedPointQuantizer.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <cstring>
#include <iostream>
#include <string>

#include "TestHarness.h"
#include <vector>

namespace
{
template <class Array>
vtkSmartPointer<vtkImageData> Line(const std::vector<double>& values)
{
  vtkNew<Array> a;
  a->SetName("values");
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (size_t i = 0; i < values.size(); ++i)
  {
    a->SetTypedComponent(static_cast<vtkIdType>(i), 0, static_cast<typename Array::ValueType>(values[i]));
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(static_cast<int>(values.size()), 1, 1);
  image->GetPointData()->SetScalars(a);
  return image;
}

// Quantizes and returns the output values (empty on failure, with the error).
std::vector<double> Quantize(vtkImageData* image, int q, std::string* error = nullptr)
{
  vtkNew<vtkFixedPointQuantizer> quantizer;
  quantizer->SetInputData(image);
  quantizer->SetBits(q);
  quantizer->Update();
  if (error)
  {
    *error = quantizer->GetLastError();
  }
  std::vector<double> out;
  if (*quantizer->GetLastError())
  {
    return out;
  }
  vtkImageData* result = quantizer->GetOutput();
  vtkDataArray* scalars = result->GetPointData()->GetScalars();
  PDVR_CHECK_MSG(result->GetDimensions()[0] == image->GetDimensions()[0], "the output keeps the input's dimensions");
  PDVR_CHECK_MSG(scalars && scalars->GetName() && std::strcmp(scalars->GetName(), "values") == 0,
    "the output keeps the array's name");
  for (vtkIdType i = 0; scalars && i < scalars->GetNumberOfTuples(); ++i)
  {
    out.push_back(scalars->GetComponent(i, 0));
  }
  return out;
}

void CheckValues(const std::vector<double>& got, const std::vector<double>& expected, const std::string& what)
{
  bool same = got.size() == expected.size();
  for (size_t i = 0; same && i < got.size(); ++i)
  {
    same = got[i] == expected[i];
  }
  if (!same)
  {
    std::cerr << what << ": got";
    for (double v : got)
    {
      std::cerr << " " << v;
    }
    std::cerr << "\n";
  }
  PDVR_CHECK_MSG(same, what);
}
} // namespace

int TestFixedPointQuantizer(int, char*[])
{
  // 8-bit data, q = 2: levels 0, 85, 170, 255 (v * 3 / 255 rounded).
  auto bytes = Line<vtkUnsignedCharArray>({ 0, 51, 102, 153, 204, 255 });
  CheckValues(Quantize(bytes, 2), { 0, 85, 85, 170, 170, 255 }, "uint8, q = 2");
  // q equal to the type's 8 bits keeps every value.
  CheckValues(Quantize(bytes, 8), { 0, 51, 102, 153, 204, 255 }, "uint8, q = 8 (identity)");

  // Doubles on [0, 1], q = 2: 0.5 * 3 = 1.5 is a tie and goes to the even
  // level 2; 0.125 * 3 = 0.375 goes to 0.
  auto reals = Line<vtkDoubleArray>({ 0.0, 0.125, 0.5, 0.75, 1.0 });
  const double step = 1.0 / 3.0;
  CheckValues(Quantize(reals, 2), { 0.0, 0.0, 2 * step, 2 * step, 1.0 }, "double, q = 2 (ties to even)");
  // q = 3 (7 steps): 0.125 * 7 = 0.875 -> 1, 0.5 * 7 = 3.5 -> 4, 0.75 * 7 = 5.25 -> 5.
  const double step3 = 1.0 / 7.0;
  CheckValues(Quantize(reals, 3), { 0.0, step3, 4 * step3, 5 * step3, 1.0 }, "double, q = 3");

  // Refused: more bits than 8-bit data resolve, and fewer than 2. The filter
  // reports through vtkErrorMacro as well; that output is muted here.
  vtkObject::GlobalWarningDisplayOff();
  std::string error;
  PDVR_CHECK_MSG(Quantize(bytes, 9, &error).empty() && !error.empty(), "q = 9 on 8-bit data is refused");
  std::cout << "q = 9 on uint8: " << error << "\n";
  PDVR_CHECK_MSG(Quantize(reals, 1, &error).empty() && !error.empty(), "q = 1 is refused");
  vtkObject::GlobalWarningDisplayOn();

  PDVR_CHECK_MSG(vtkFixedPointQuantizer::ResolutionBits(VTK_UNSIGNED_CHAR) == 8, "uint8 resolves 8 bits");
  PDVR_CHECK_MSG(vtkFixedPointQuantizer::ResolutionBits(VTK_FLOAT) == 24, "float resolves 24 bits");
  PDVR_CHECK_MSG(vtkFixedPointQuantizer::ResolutionBits(VTK_DOUBLE) == 53, "double resolves 53 bits");
  return PDVR_TEST_RESULT();
}
