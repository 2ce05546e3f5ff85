#include "vtkPrecisionCameraSettings.h"

#include "NumberText.h"

#include "vtkCamera.h"
#include "vtkDataSet.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkPrecisionCameraSettings);

vtkPrecisionCameraSettings::vtkPrecisionCameraSettings() = default;
vtkPrecisionCameraSettings::~vtkPrecisionCameraSettings() = default;

void vtkPrecisionCameraSettings::SetValue(const pdvr::CameraSettings& value)
{
  if (!(this->Settings == value))
  {
    this->Settings = value;
    this->Modified();
  }
}

namespace
{
std::array<double, 3> Three(double x, double y, double z)
{
  return { x, y, z };
}
} // namespace

#define PDVR_CAMERA_TRIPLE(name)                                                                   \
  void vtkPrecisionCameraSettings::Set##name(double x, double y, double z)                         \
  {                                                                                                \
    pdvr::CameraSettings changed = this->Settings;                                                 \
    changed.name = Three(x, y, z);                                                                 \
    this->SetValue(changed);                                                                       \
  }                                                                                                \
  double* vtkPrecisionCameraSettings::Get##name()                                                  \
  {                                                                                                \
    std::copy(this->Settings.name.begin(), this->Settings.name.end(), this->Answer);               \
    return this->Answer;                                                                           \
  }
#define PDVR_CAMERA_SCALAR(name, type)                                                             \
  void vtkPrecisionCameraSettings::Set##name(type v)                                               \
  {                                                                                                \
    pdvr::CameraSettings changed = this->Settings;                                                 \
    changed.name = v;                                                                              \
    this->SetValue(changed);                                                                       \
  }                                                                                                \
  type vtkPrecisionCameraSettings::Get##name() { return this->Settings.name; }

PDVR_CAMERA_TRIPLE(CameraDirection)
PDVR_CAMERA_TRIPLE(CameraPosition)
PDVR_CAMERA_TRIPLE(CameraFocalPoint)
PDVR_CAMERA_TRIPLE(CameraViewUp)
PDVR_CAMERA_SCALAR(ViewAngle, double)
PDVR_CAMERA_SCALAR(ParallelProjection, bool)
PDVR_CAMERA_SCALAR(ParallelScale, double)
PDVR_CAMERA_SCALAR(UseExplicitCamera, bool)
#undef PDVR_CAMERA_TRIPLE
#undef PDVR_CAMERA_SCALAR

bool vtkPrecisionCameraSettings::PlaceCamera(const double bounds[6], vtkCamera* camera)
{
  pdvr::PlacedCamera placed;
  this->LastError = camera ? pdvr::PlaceCamera(this->Settings, bounds, &placed) : "no camera to place";
  if (!this->LastError.empty())
  {
    return false;
  }
  camera->SetFocalPoint(placed.FocalPoint);
  camera->SetPosition(placed.Position);
  camera->SetViewUp(placed.ViewUp);
  if (placed.OrthogonalizeViewUp)
  {
    camera->OrthogonalizeViewUp();
  }
  camera->SetViewAngle(placed.ViewAngle);
  camera->SetParallelProjection(placed.Parallel);
  camera->SetParallelScale(placed.ParallelScale);
  return true;
}

bool vtkPrecisionCameraSettings::PlaceCamera(vtkDataSet* data, vtkCamera* camera)
{
  if (!data)
  {
    this->LastError = "no data set to place the camera for";
    return false;
  }
  double bounds[6];
  data->GetBounds(bounds);
  return this->PlaceCamera(bounds, camera);
}

const char* vtkPrecisionCameraSettings::GetKeyText()
{
  this->Text = pdvr::KeyText(this->Settings);
  return this->Text.c_str();
}

void vtkPrecisionCameraSettings::DeepCopy(vtkPrecisionCameraSettings* other)
{
  if (other)
  {
    this->SetValue(other->Settings);
  }
}

void vtkPrecisionCameraSettings::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Camera:" << pdvr::KeyText(this->Settings) << "\n";
}
