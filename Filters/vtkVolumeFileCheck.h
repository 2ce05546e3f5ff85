/**
 * @class vtkVolumeFileCheck
 * @brief Checks a volume file's header against its payload before a VTK
 * reader trusts it (MetaImage .mhd/.mha, legacy VTK structured points,
 * SLC): sizes that overflow, exceed the memory limit, or promise more bytes
 * than the file holds are reported with the file's name and the numbers.
 */
#ifndef vtkVolumeFileCheck_h
#define vtkVolumeFileCheck_h

#include "PrecisionDVRFiltersModule.h"
#include "vtkObject.h"

#include <string>

class PRECISIONDVRFILTERS_EXPORT vtkVolumeFileCheck : public vtkObject
{
public:
  static vtkVolumeFileCheck* New();
  vtkTypeMacro(vtkVolumeFileCheck, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  /** The most the volume may take as doubles, in MiB (0: half the physical memory). */
  vtkSetMacro(MemoryLimitMiB, double);
  vtkGetMacro(MemoryLimitMiB, double);

  /** True when the file may be read; else GetLastError() says why. */
  bool Check();
  const char* GetLastError() const { return this->LastError.c_str(); }

protected:
  vtkVolumeFileCheck() = default;
  ~vtkVolumeFileCheck() override = default;

  std::string FileName;
  double MemoryLimitMiB = 0.0;
  std::string LastError;

private:
  vtkVolumeFileCheck(const vtkVolumeFileCheck&) = delete;
  void operator=(const vtkVolumeFileCheck&) = delete;
};

#endif
