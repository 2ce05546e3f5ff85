// A downstream project's class built on PrecisionDVR: the Marschner-Lobb
// volume (PrecisionDVR's vtkMarschnerLobbSource, 40^3) as a vtkVolume drawn
// by vtkPrecisionVolumeMapper at precision p, s = 2, under the
// "transparent" preset (a low white envelope): the scene of PrecisionDVR's
// own TestPrecisionVolumeMapper, so that its baseline holds here too.
#ifndef vtkMarschnerLobbVolume_h
#define vtkMarschnerLobbVolume_h

#include "DownstreamVolumesModule.h" // export macro
#include "vtkNew.h"
#include "vtkVolume.h"

class vtkMarschnerLobbSource;
class vtkPrecisionVolumeMapper;

class DOWNSTREAMVOLUMES_EXPORT vtkMarschnerLobbVolume : public vtkVolume
{
public:
  static vtkMarschnerLobbVolume* New();
  vtkTypeMacro(vtkMarschnerLobbVolume, vtkVolume);

  // The mapper's precision p (bits of the significand).
  void SetPrecision(int p);
  int GetPrecision();
  // The mapper's last error ("" when it rendered).
  const char* GetLastError();

protected:
  vtkMarschnerLobbVolume();
  ~vtkMarschnerLobbVolume() override;

private:
  vtkMarschnerLobbVolume(const vtkMarschnerLobbVolume&) = delete;
  void operator=(const vtkMarschnerLobbVolume&) = delete;

  vtkNew<vtkMarschnerLobbSource> Source;
  vtkNew<vtkPrecisionVolumeMapper> PrecisionMapper;
};

#endif
