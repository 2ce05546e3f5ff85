#include "vtkSLCVolumeReader.h"

#include "VolumeHeaders.h"

#include "vtkImageData.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkSLCVolumeReader);

int vtkSLCVolumeReader::RequestInformation(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->LastError = pdvr::CheckVolumeFile(this->GetFileName() ? this->GetFileName() : "");
  if (!this->LastError.empty())
  {
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  return this->Superclass::RequestInformation(request, inputVector, outputVector);
}

void vtkSLCVolumeReader::ExecuteDataWithInformation(vtkDataObject* output, vtkInformation* outInfo)
{
  // A refused file is never handed to vtkSLCReader, whatever the executive does.
  if (!this->LastError.empty())
  {
    vtkImageData::SafeDownCast(output)->Initialize();
    return;
  }
  this->Superclass::ExecuteDataWithInformation(output, outInfo);
}
