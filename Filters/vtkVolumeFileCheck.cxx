#include "vtkVolumeFileCheck.h"

#include "VolumeHeaders.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkVolumeFileCheck);

bool vtkVolumeFileCheck::Check()
{
  const double limit = this->MemoryLimitMiB > 0 ? this->MemoryLimitMiB * 1024.0 * 1024.0 : 0.0;
  this->LastError = pdvr::CheckVolumeFile(this->FileName, static_cast<std::uint64_t>(limit));
  return this->LastError.empty();
}

void vtkVolumeFileCheck::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "MemoryLimitMiB: " << this->MemoryLimitMiB << "\n";
}
