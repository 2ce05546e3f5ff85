#include "vtkFixedPointQuantizer.h"

#include "FixedPointQuantizer.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include <vector>

vtkStandardNewMacro(vtkFixedPointQuantizer);

int vtkFixedPointQuantizer::ResolutionBits(int vtkType)
{
  // Base/Volume's rule over VTK's type size (0 for bit and string arrays).
  return pdvr::ResolutionBits(vtkType == VTK_FLOAT || vtkType == VTK_DOUBLE, vtkDataArray::GetDataTypeSize(vtkType));
}

int vtkFixedPointQuantizer::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkDataObject::SetPointDataActiveScalarInfo(outputVector->GetInformationObject(0), VTK_DOUBLE, 1);
  return 1;
}

int vtkFixedPointQuantizer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->LastError.clear();
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  vtkDataArray* scalars = input ? input->GetPointData()->GetScalars() : nullptr;
  if (!scalars || scalars->GetNumberOfComponents() != 1)
  {
    this->LastError = "the input needs single-component point scalars to quantize";
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  const int dataBits = ResolutionBits(scalars->GetDataType());
  const vtkIdType n = scalars->GetNumberOfTuples();
  std::vector<double> values(static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    values[static_cast<size_t>(i)] = scalars->GetComponent(i, 0);
  }
  double range[2];
  scalars->GetRange(range, 0);
  vtkNew<vtkDoubleArray> out;
  out->SetName(scalars->GetName() ? scalars->GetName() : "Quantized");
  out->SetNumberOfTuples(n);
  const std::string err = pdvr::QuantizeFixedPoint(
    values.data(), values.size(), range[0], range[1], this->Bits, dataBits, out->GetPointer(0));
  if (!err.empty())
  {
    this->LastError = err;
    vtkErrorMacro(<< err);
    return 0;
  }
  output->CopyStructure(input);
  output->GetPointData()->PassData(input->GetPointData());
  output->GetPointData()->SetScalars(out);
  return 1;
}

void vtkFixedPointQuantizer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Bits: " << this->Bits << "\n";
}
