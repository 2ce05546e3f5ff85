#include "vtkImageFidelity.h"

#include "NumberText.h"
#include "ImageFidelity.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkTable.h"

#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkImageFidelity);

vtkImageFidelity::vtkImageFidelity()
{
  this->SetNumberOfInputPorts(2);
}

int vtkImageFidelity::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkImageFidelity::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->LastError.clear();
  vtkImageData* ref = vtkImageData::GetData(inputVector[0]);
  vtkImageData* test = vtkImageData::GetData(inputVector[1]);
  vtkTable* out = vtkTable::GetData(outputVector);
  auto fail = [this](const std::string& m) {
    this->LastError = m;
    vtkErrorMacro(<< m);
    return 0;
  };
  vtkDataArray* x = ref ? ref->GetPointData()->GetScalars() : nullptr;
  vtkDataArray* y = test ? test->GetPointData()->GetScalars() : nullptr;
  if (!x || !y)
  {
    return fail("both the reference and the test image need point scalars");
  }
  int dx[3], dy[3];
  ref->GetDimensions(dx);
  test->GetDimensions(dy);
  if (dx[0] != dy[0] || dx[1] != dy[1] || dx[2] != dy[2])
  {
    pdvr::TextStream msg;
    msg << "image sizes differ: reference " << dx[0] << "x" << dx[1] << "x" << dx[2] << ", test "
        << dy[0] << "x" << dy[1] << "x" << dy[2];
    return fail(msg.str());
  }
  if (x->GetNumberOfComponents() != y->GetNumberOfComponents())
  {
    pdvr::TextStream msg;
    msg << "component counts differ: reference " << x->GetNumberOfComponents() << ", test "
        << y->GetNumberOfComponents();
    return fail(msg.str());
  }
  const int nc = x->GetNumberOfComponents();
  const int used = (nc == 4 && !this->IncludeAlpha) ? 3 : nc;
  const vtkIdType nt = x->GetNumberOfTuples();
  std::vector<double> a(static_cast<size_t>(nt) * used), b(a.size());
  for (vtkIdType t = 0; t < nt; ++t)
  {
    for (int c = 0; c < used; ++c)
    {
      a[static_cast<size_t>(t) * used + c] = x->GetComponent(t, c);
      b[static_cast<size_t>(t) * used + c] = y->GetComponent(t, c);
    }
  }
  const pdvr::Fidelity f = pdvr::CompareImages(a.data(), b.data(), a.size());
  if (!f.Defined)
  {
    return fail(f.Message);
  }
  this->SNR = f.SNRdB;
  this->RMSE = f.RMSE;
  this->MaxAbsError = f.MaxAbs;
  this->Identical = f.Identical;
  auto column = [out](const char* name, double v) {
    vtkNew<vtkDoubleArray> c;
    c->SetName(name);
    c->InsertNextValue(v);
    out->AddColumn(c);
  };
  column("SNR_dB", f.SNRdB);
  column("RMSE", f.RMSE);
  column("MaxAbsError", f.MaxAbs);
  vtkNew<vtkIntArray> identical;
  identical->SetName("Identical");
  identical->InsertNextValue(f.Identical ? 1 : 0);
  out->AddColumn(identical);
  return 1;
}

void vtkImageFidelity::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "IncludeAlpha: " << this->IncludeAlpha << "\n"
     << indent << "SNR: " << this->SNR << "\n";
}
