#include "vtkRealMapperImage.h"

#include "PrecisionAuditImage.h"
#include "PrecisionIceT.h"
#include "PrecisionRealRenderers.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkVolumeProperty.h"

#include <algorithm>

vtkStandardNewMacro(vtkRealMapperImage);

vtkRealMapperImage::vtkRealMapperImage()
  : Output(vtkSmartPointer<vtkImageData>::New())
  , RayImage(vtkSmartPointer<vtkImageData>::New())
{
}

vtkRealMapperImage::~vtkRealMapperImage() = default;

bool vtkRealMapperImage::Render(
  vtkImageData* volume, vtkVolumeProperty* property, vtkCamera* camera, int width, int height)
{
  this->Output = vtkSmartPointer<vtkImageData>::New();
  this->RayImage = vtkSmartPointer<vtkImageData>::New();
  this->LastError.clear();
  this->Frames = this->NumberOfLights = 0;
  if (!volume || !property || !camera)
  {
    this->LastError = "Render needs a volume, a volume property and a camera";
    return false;
  }
  if (width < 1 || height < 1)
  {
    this->LastError = "Render needs an image of at least 1 x 1 pixels";
    return false;
  }
  if (!(this->SampleDistance > 0.0))
  {
    this->LastError = "the sample distance must be positive";
    return false;
  }
  pdvr::audit::RealSettings settings;
  settings.SampleDistance = this->SampleDistance;
  settings.Jitter = this->Jitter;
  settings.BlendMode = this->BlendMode;
  settings.LightKit = this->LightKit;
  settings.ClippingPlanes = this->ClippingPlanes;
  settings.Cropping = this->Cropping;
  std::copy(this->CroppingRegionPlanes, this->CroppingRegionPlanes + 6, settings.CroppingRegionPlanes);
  settings.CroppingRegionFlags = this->CroppingRegionFlags;
  pdvr::audit::RgbaImage image;
  pdvr::audit::RealRecord record;
  if (!pdvr::audit::RenderReal(
        this->Renderer, volume, property, camera, width, height, settings, &image, &record, &this->LastError))
  {
    return false;
  }
  pdvr::audit::ToVtk(image, this->Output);
  if (!record.RayImage.empty())
  {
    pdvr::audit::RgbaImage rays;
    rays.Width = width;
    rays.Height = height;
    rays.Rgba = record.RayImage;
    pdvr::audit::ToVtk(rays, this->RayImage);
  }
  this->OpenGLRenderer = record.OpenGLRenderer;
  this->OpenGLVersion = record.OpenGLVersion;
  this->Frames = record.Frames;
  this->NumberOfLights = record.Lights;
  return true;
}

void vtkRealMapperImage::AddClippingPlane(double ox, double oy, double oz, double nx, double ny, double nz)
{
  this->ClippingPlanes.push_back({ ox, oy, oz, nx, ny, nz });
  this->Modified();
}

void vtkRealMapperImage::RemoveAllClippingPlanes()
{
  this->ClippingPlanes.clear();
  this->Modified();
}

double vtkRealMapperImage::ParaViewStillSampleDistance(const double spacing[3], const int extent[6])
{
  pdvr::audit::Extent e;
  std::copy(extent, extent + 6, e.begin());
  return pdvr::audit::StillSampleDistance(spacing, e);
}

vtkImageData* vtkRealMapperImage::GetOutputImage()
{
  return this->Output;
}

vtkImageData* vtkRealMapperImage::GetRayImage()
{
  return this->RayImage;
}

void vtkRealMapperImage::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Renderer: " << this->Renderer << "\n"
     << indent << "SampleDistance: " << this->SampleDistance << "\n"
     << indent << "Jitter: " << this->Jitter << "\n"
     << indent << "BlendMode: " << this->BlendMode << "\n"
     << indent << "LightKit: " << this->LightKit << "\n";
}
