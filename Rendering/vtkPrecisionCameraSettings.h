/**
 * @class vtkPrecisionCameraSettings
 * @brief How a command that makes its own view of a volume places the
 * camera (the command line, vtkSNRLandscape, vtkPrecisionReferenceComparison):
 * a direction onto the bounding box's centre from the distance at which
 * the bounding sphere fills the view angle, or an explicit camera (a
 * view's, to the last bit). One declaration and one placement for all of
 * them (Base/Settings/CameraSettings.h; docs/numerics.md section 8).
 */
#ifndef vtkPrecisionCameraSettings_h
#define vtkPrecisionCameraSettings_h

#include "PrecisionDVRRenderingModule.h"
#include "vtkObject.h"

#include <string>

#ifndef __VTK_WRAP__
#include "CameraSettings.h"
#endif

class vtkCamera;
class vtkDataSet;

class PRECISIONDVRRENDERING_EXPORT vtkPrecisionCameraSettings : public vtkObject
{
public:
  static vtkPrecisionCameraSettings* New();
  vtkTypeMacro(vtkPrecisionCameraSettings, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The view direction onto the bounding box's centre (not zero; default
   * 1, 1, 2), the vertical view angle in degrees (default 30), parallel
   * projection with its scale (0, the default: the bounding radius).
   */
  void SetCameraDirection(double x, double y, double z);
  void SetCameraDirection(const double v[3]) { this->SetCameraDirection(v[0], v[1], v[2]); }
  double* GetCameraDirection();
  void SetViewAngle(double degrees);
  double GetViewAngle();
  void SetParallelProjection(bool on);
  bool GetParallelProjection();
  void SetParallelScale(double scale);
  double GetParallelScale();
  ///@}

  ///@{
  /**
   * An explicit camera instead of the direction: position, focal point and
   * view-up taken as given (default off).
   */
  void SetUseExplicitCamera(bool on);
  bool GetUseExplicitCamera();
  void SetCameraPosition(double x, double y, double z);
  void SetCameraPosition(const double v[3]) { this->SetCameraPosition(v[0], v[1], v[2]); }
  double* GetCameraPosition();
  void SetCameraFocalPoint(double x, double y, double z);
  void SetCameraFocalPoint(const double v[3]) { this->SetCameraFocalPoint(v[0], v[1], v[2]); }
  double* GetCameraFocalPoint();
  void SetCameraViewUp(double x, double y, double z);
  void SetCameraViewUp(const double v[3]) { this->SetCameraViewUp(v[0], v[1], v[2]); }
  double* GetCameraViewUp();
  ///@}

  /**
   * Places camera for a data set of these bounds; false with GetLastError
   * when the settings cannot (an angle out of (0, 180), a zero direction,
   * a position at the focal point). A direction camera's view-up is then
   * orthogonalized by VTK (vtkCamera::OrthogonalizeViewUp).
   */
  bool PlaceCamera(const double bounds[6], vtkCamera* camera);
  bool PlaceCamera(vtkDataSet* data, vtkCamera* camera);
  const char* GetLastError() { return this->LastError.c_str(); }

  /** The settings' part of a render-cache key (exact). */
  const char* GetKeyText();

  void DeepCopy(vtkPrecisionCameraSettings* other);

#ifndef __VTK_WRAP__
  const pdvr::CameraSettings& GetValue() const { return this->Settings; }
  void SetValue(const pdvr::CameraSettings& value);
#endif

protected:
  vtkPrecisionCameraSettings();
  ~vtkPrecisionCameraSettings() override;

private:
  vtkPrecisionCameraSettings(const vtkPrecisionCameraSettings&) = delete;
  void operator=(const vtkPrecisionCameraSettings&) = delete;
#ifndef __VTK_WRAP__
  pdvr::CameraSettings Settings;
#endif
  double Answer[3] = { 0, 0, 0 }; // the storage of the double* answers
  std::string Text;
  std::string LastError;
};

#endif
