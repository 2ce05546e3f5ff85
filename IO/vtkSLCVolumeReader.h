/**
 * @class vtkSLCVolumeReader
 * @brief VTK's SLC reader behind the header check of Base/IO: ParaView 5.11
 * registers no reader for .slc, and vtkSLCReader trusts its header (a size
 * that overflows or a truncated file makes it allocate absurdly or read past
 * the end). A file the check refuses is an error naming the problem, and the
 * output stays empty.
 */
#ifndef vtkSLCVolumeReader_h
#define vtkSLCVolumeReader_h

#include "PrecisionDVRIOModule.h"
#include "vtkSLCReader.h"

#include <string>

class PRECISIONDVRIO_EXPORT vtkSLCVolumeReader : public vtkSLCReader
{
public:
  static vtkSLCVolumeReader* New();
  vtkTypeMacro(vtkSLCVolumeReader, vtkSLCReader);

  /** Why the last RequestInformation failed (empty: it did not). */
  const char* GetLastError() const { return this->LastError.c_str(); }

protected:
  vtkSLCVolumeReader() = default;
  ~vtkSLCVolumeReader() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  void ExecuteDataWithInformation(vtkDataObject* output, vtkInformation* outInfo) override;

  std::string LastError;

private:
  vtkSLCVolumeReader(const vtkSLCVolumeReader&) = delete;
  void operator=(const vtkSLCVolumeReader&) = delete;
};

#endif
