/**
 * @class vtkRawVolumeReader
 * @brief Reads a raw volume whose layout a descriptor (Voreen or Inviwo
 * .dat) or its file name (name_WxHxD_type[le|be].raw[.gz]) gives.
 *
 * The file is checked against its layout before a voxel is read (Base/IO
 * RawVolume.h): a missing payload, one of the wrong size or one too big for
 * the memory limit is an error naming the file and the numbers, and the
 * output stays empty. A volume of several components per voxel (Inviwo's
 * Vec2..Vec4, Voreen's RGBA) gives one point array per component, as the
 * renderers take one scalar per voxel.
 */
#ifndef vtkRawVolumeReader_h
#define vtkRawVolumeReader_h

#include "PrecisionDVRIOModule.h"
#include "vtkImageAlgorithm.h"

#include <memory>
#include <string>

class PRECISIONDVRIO_EXPORT vtkRawVolumeReader : public vtkImageAlgorithm
{
public:
  static vtkRawVolumeReader* New();
  vtkTypeMacro(vtkRawVolumeReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  /**
   * The voxel spacing. A component <= 0 (the default) takes the file's own
   * (the descriptor's SliceThickness or basis; 1 when the file says none, as
   * for a named .raw).
   */
  vtkSetVector3Macro(DataSpacing, double);
  vtkGetVector3Macro(DataSpacing, double);

  /** The most the volume may take as doubles, in MiB (0: half the physical memory). */
  vtkSetMacro(MemoryLimitMiB, double);
  vtkGetMacro(MemoryLimitMiB, double);

  /** 1 when the file is a volume descriptor or a raw file named with its layout. */
  int CanReadFile(const char* fileName);

  /** Why the last RequestInformation or RequestData failed (empty: it did not). */
  const char* GetLastError() const { return this->LastError.c_str(); }

protected:
  vtkRawVolumeReader();
  ~vtkRawVolumeReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  double DataSpacing[3] = { 0, 0, 0 };
  double MemoryLimitMiB = 0.0;
  std::string LastError;

private:
  struct Internals;
  std::unique_ptr<Internals> Layout;
  int Fail(const std::string& why);

  vtkRawVolumeReader(const vtkRawVolumeReader&) = delete;
  void operator=(const vtkRawVolumeReader&) = delete;
};

#endif
