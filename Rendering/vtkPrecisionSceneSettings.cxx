#include "vtkPrecisionSceneSettings.h"

#include "NumberText.h"
#include "vtkPrecisionVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkContourValues.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkLightKit.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkRenderer.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkPrecisionSceneSettings);

vtkPrecisionSceneSettings::vtkPrecisionSceneSettings() = default;
vtkPrecisionSceneSettings::~vtkPrecisionSceneSettings() = default;

namespace
{
std::string Exact(double v)
{
  return pdvr::FormatDouble(v, 17);
}

std::string Triple(const double* v)
{
  return Exact(v[0]) + "," + Exact(v[1]) + "," + Exact(v[2]);
}

// VTK's names of the blend modes, for the key and the description.
const char* BlendName(int mode)
{
  static const char* names[] = { "composite", "maximum", "minimum", "average", "additive", "isosurface", "slice" };
  return mode >= 0 && mode <= 6 ? names[mode] : "unknown";
}
} // namespace

void vtkPrecisionSceneSettings::AddLight(double type, double px, double py, double pz, double fx, double fy,
  double fz, double ar, double ag, double ab, double dr, double dg, double db, double sr, double sg, double sb,
  double intensity, double positional)
{
  Light l;
  l.Type = static_cast<int>(type);
  l.Position = { px, py, pz };
  l.FocalPoint = { fx, fy, fz };
  l.Ambient = { ar, ag, ab };
  l.Diffuse = { dr, dg, db };
  l.Specular = { sr, sg, sb };
  l.Intensity = intensity;
  l.Positional = positional != 0.0;
  this->Lights.push_back(l);
  this->Modified();
}

void vtkPrecisionSceneSettings::AddLightCopy(vtkLight* light)
{
  if (!light || !light->GetSwitch())
  {
    return;
  }
  Light l;
  l.Type = light->GetLightType();
  // A scene light is kept where it shines from in the world (its transform
  // applied); a camera light in the camera's frame, placed again for the
  // study's camera; a headlight follows the camera, so where the view's
  // camera last put it is not kept (the key of a fit would change with
  // every move of the camera).
  const bool scene = light->LightTypeIsSceneLight();
  const bool headlight = light->LightTypeIsHeadlight();
  const double* pos = scene ? light->GetTransformedPosition() : light->GetPosition();
  const double* fp = scene ? light->GetTransformedFocalPoint() : light->GetFocalPoint();
  for (int k = 0; k < 3; ++k)
  {
    l.Position[k] = headlight ? (k == 2 ? 1.0 : 0.0) : pos[k];
    l.FocalPoint[k] = headlight ? 0.0 : fp[k];
    l.Ambient[k] = light->GetAmbientColor()[k];
    l.Diffuse[k] = light->GetDiffuseColor()[k];
    l.Specular[k] = light->GetSpecularColor()[k];
  }
  l.Intensity = light->GetIntensity();
  l.Positional = light->GetPositional() != 0;
  this->Lights.push_back(l);
  this->Modified();
}

void vtkPrecisionSceneSettings::RemoveAllLights()
{
  if (!this->Lights.empty())
  {
    this->Lights.clear();
    this->Modified();
  }
}

int vtkPrecisionSceneSettings::GetNumberOfLights()
{
  return static_cast<int>(this->Lights.size());
}

void vtkPrecisionSceneSettings::GetLight(int i, double values[18])
{
  std::fill(values, values + 18, 0.0);
  if (i < 0 || i >= this->GetNumberOfLights())
  {
    return;
  }
  const Light& l = this->Lights[static_cast<size_t>(i)];
  values[0] = l.Type;
  for (int k = 0; k < 3; ++k)
  {
    values[1 + k] = l.Position[k];
    values[4 + k] = l.FocalPoint[k];
    values[7 + k] = l.Ambient[k];
    values[10 + k] = l.Diffuse[k];
    values[13 + k] = l.Specular[k];
  }
  values[16] = l.Intensity;
  values[17] = l.Positional ? 1 : 0;
}

void vtkPrecisionSceneSettings::AddIsoValue(double v)
{
  this->IsoValues.push_back(v);
  this->Modified();
}

void vtkPrecisionSceneSettings::RemoveAllIsoValues()
{
  if (!this->IsoValues.empty())
  {
    this->IsoValues.clear();
    this->Modified();
  }
}

int vtkPrecisionSceneSettings::GetNumberOfIsoValues()
{
  return static_cast<int>(this->IsoValues.size());
}

double vtkPrecisionSceneSettings::GetIsoValue(int i)
{
  return i >= 0 && i < this->GetNumberOfIsoValues() ? this->IsoValues[static_cast<size_t>(i)] : 0.0;
}

void vtkPrecisionSceneSettings::AddClippingPlane(double ox, double oy, double oz, double nx, double ny, double nz)
{
  this->ClippingPlanes.push_back({ { ox, oy, oz, nx, ny, nz } });
  this->Modified();
}

void vtkPrecisionSceneSettings::RemoveAllClippingPlanes()
{
  if (!this->ClippingPlanes.empty())
  {
    this->ClippingPlanes.clear();
    this->Modified();
  }
}

int vtkPrecisionSceneSettings::GetNumberOfClippingPlanes()
{
  return static_cast<int>(this->ClippingPlanes.size());
}

bool vtkPrecisionSceneSettings::IsPlain()
{
  return !this->Shade && this->BlendMode == 0 && this->InterpolationType == 1 && !this->Cropping &&
    this->ClippingPlanes.empty();
}

const char* vtkPrecisionSceneSettings::GetValidationError()
{
  pdvr::TextStream why;
  auto finite = [](double v) { return std::isfinite(v); };
  if (this->Lighting < HEADLIGHT || this->Lighting > EXPLICIT)
  {
    why << "lighting kind " << this->Lighting << " is none of 0 (headlight), 1 (light kit), 2 (explicit lights)";
  }
  else if (this->BlendMode < 0 || this->BlendMode > 6)
  {
    why << "blend mode " << this->BlendMode << " is not one of vtkVolumeMapper's 0..6";
  }
  else if (this->InterpolationType != 0 && this->InterpolationType != 1)
  {
    why << "interpolation type " << this->InterpolationType << " is neither 0 (nearest) nor 1 (linear)";
  }
  else if (!finite(this->Ambient) || !finite(this->Diffuse) || !finite(this->Specular) ||
    !finite(this->SpecularPower))
  {
    why << "the material (ambient, diffuse, specular, specular power) must be finite";
  }
  else if ((this->BlendMode == 5) != !this->IsoValues.empty())
  {
    why << (this->BlendMode == 5 ? "an isosurface blend needs iso-values"
                                 : "iso-values are read by the isosurface blend only (blend mode 5)");
  }
  else if (this->Lighting == EXPLICIT && this->Shade && this->Lights.empty())
  {
    why << "explicit lighting without a light (a view with no light on, which a render without a view cannot "
           "draw: it would light the headlight): add the view's lights, or use the headlight";
  }
  else if (this->Cropping && (this->CroppingRegionFlags < 0 || this->CroppingRegionFlags >= (1 << 27)))
  {
    why << "cropping region flags " << this->CroppingRegionFlags << " are not 27 bits";
  }
  if (why.str().empty())
  {
    for (double v : this->IsoValues)
    {
      if (!finite(v))
      {
        why << "an iso-value is not finite";
        break;
      }
    }
  }
  if (why.str().empty() && this->Cropping)
  {
    for (double v : this->CroppingRegionPlanes)
    {
      if (!finite(v))
      {
        why << "a cropping plane is not finite";
        break;
      }
    }
  }
  if (why.str().empty())
  {
    for (const auto& p : this->ClippingPlanes)
    {
      bool allFinite = true;
      for (double v : p)
      {
        allFinite = allFinite && finite(v);
      }
      if (!allFinite || (p[3] == 0.0 && p[4] == 0.0 && p[5] == 0.0))
      {
        why << "clipping plane " << Triple(p.data()) << " / " << Triple(p.data() + 3)
            << ": the origin and the normal must be finite and the normal not zero";
        break;
      }
    }
  }
  this->Validation = why.str();
  return this->Validation.c_str();
}

vtkSmartPointer<vtkLightCollection> vtkPrecisionSceneSettings::LightsFor(vtkCamera* camera)
{
  if (!this->Shade || this->Lighting == HEADLIGHT || !camera)
  {
    return nullptr;
  }
  // A renderer of its own places the lights as a view that follows the
  // camera does (vtkRenderer::UpdateLightsGeometryToFollowCamera).
  vtkNew<vtkRenderer> renderer;
  renderer->SetActiveCamera(camera);
  if (this->Lighting == LIGHT_KIT)
  {
    vtkNew<vtkLightKit> kit;
    kit->AddLightsToRenderer(renderer);
  }
  else
  {
    for (const Light& l : this->Lights)
    {
      vtkNew<vtkLight> light;
      light->SetLightType(l.Type);
      light->SetPosition(l.Position.data());
      light->SetFocalPoint(l.FocalPoint.data());
      light->SetAmbientColor(l.Ambient.data());
      light->SetDiffuseColor(l.Diffuse.data());
      light->SetSpecularColor(l.Specular.data());
      light->SetIntensity(l.Intensity);
      light->SetPositional(l.Positional);
      renderer->AddLight(light);
    }
  }
  renderer->UpdateLightsGeometryToFollowCamera();
  vtkSmartPointer<vtkLightCollection> lights = renderer->GetLights();
  return lights;
}

bool vtkPrecisionSceneSettings::Apply(
  vtkPrecisionVolumeMapper* mapper, vtkVolumeProperty* property, vtkCamera* camera)
{
  this->LastError = this->GetValidationError();
  if (!this->LastError.empty())
  {
    return false;
  }
  if (!mapper || !property)
  {
    this->LastError = "a mapper and a volume property are required";
    return false;
  }
  property->SetShade(this->Shade ? 1 : 0);
  property->SetAmbient(this->Ambient);
  property->SetDiffuse(this->Diffuse);
  property->SetSpecular(this->Specular);
  property->SetSpecularPower(this->SpecularPower);
  property->SetInterpolationType(this->InterpolationType);
  property->GetIsoSurfaceValues()->SetNumberOfContours(0);
  for (size_t i = 0; i < this->IsoValues.size(); ++i)
  {
    property->GetIsoSurfaceValues()->SetValue(static_cast<int>(i), this->IsoValues[i]);
  }
  mapper->SetBlendMode(this->BlendMode);
  mapper->SetCropping(this->Cropping ? 1 : 0);
  mapper->SetCroppingRegionPlanes(this->CroppingRegionPlanes);
  mapper->SetCroppingRegionFlags(this->CroppingRegionFlags);
  mapper->RemoveAllClippingPlanes();
  for (const auto& p : this->ClippingPlanes)
  {
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(p[0], p[1], p[2]);
    plane->SetNormal(p[3], p[4], p[5]);
    mapper->AddClippingPlane(plane);
  }
  mapper->SetComputeImageLights(this->LightsFor(camera));
  return true;
}

const char* vtkPrecisionSceneSettings::GetKeyText(vtkCamera* camera)
{
  pdvr::TextStream key;
  if (this->Shade)
  {
    key << "|shade=" << Exact(this->Ambient) << "," << Exact(this->Diffuse) << "," << Exact(this->Specular) << ","
        << Exact(this->SpecularPower);
    vtkSmartPointer<vtkLightCollection> lights = this->LightsFor(camera);
    if (this->Lighting != HEADLIGHT && !camera)
    {
      // Not placed: the kind, and the lights as given.
      key << ";lighting=" << this->Lighting;
      for (const Light& l : this->Lights)
      {
        key << ";light=" << l.Type << ":" << Triple(l.Position.data()) << ":" << Triple(l.FocalPoint.data()) << ":"
            << Triple(l.Ambient.data()) << ":" << Triple(l.Diffuse.data()) << ":" << Triple(l.Specular.data()) << ":"
            << Exact(l.Intensity) << ":" << l.Positional;
      }
    }
    else if (!lights)
    {
      key << ";headlight";
    }
    else
    {
      vtkCollectionSimpleIterator it;
      lights->InitTraversal(it);
      while (vtkLight* l = lights->GetNextLight(it))
      {
        if (!l->GetSwitch())
        {
          continue;
        }
        key << ";light=" << l->GetLightType() << ":" << Triple(l->GetTransformedPosition()) << ":"
            << Triple(l->GetTransformedFocalPoint()) << ":" << Triple(l->GetAmbientColor()) << ":"
            << Triple(l->GetDiffuseColor()) << ":" << Triple(l->GetSpecularColor()) << ":"
            << Exact(l->GetIntensity()) << ":" << l->GetPositional();
      }
    }
  }
  if (this->BlendMode != 0)
  {
    key << "|blend=" << BlendName(this->BlendMode);
  }
  if (this->BlendMode == 5)
  {
    key << "|iso=";
    for (size_t i = 0; i < this->IsoValues.size(); ++i)
    {
      key << (i ? "," : "") << Exact(this->IsoValues[i]);
    }
  }
  if (this->InterpolationType != 1)
  {
    key << "|nearest";
  }
  if (this->Cropping)
  {
    key << "|crop=" << Triple(this->CroppingRegionPlanes) << "," << Triple(this->CroppingRegionPlanes + 3) << ";"
        << this->CroppingRegionFlags;
  }
  for (const auto& p : this->ClippingPlanes)
  {
    key << "|clip=" << Triple(p.data()) << ";" << Triple(p.data() + 3);
  }
  this->Key = key.str();
  return this->Key.c_str();
}

const char* vtkPrecisionSceneSettings::GetDescription()
{
  pdvr::TextStream d;
  if (this->Shade)
  {
    static const char* lights[] = { "headlight", "light kit", "explicit lights" };
    d << "shade (" << (this->Lighting >= 0 && this->Lighting <= 2 ? lights[this->Lighting] : "?")
      << ", ambient " << pdvr::FormatDouble(this->Ambient) << ", diffuse " << pdvr::FormatDouble(this->Diffuse)
      << ", specular " << pdvr::FormatDouble(this->Specular) << ", power "
      << pdvr::FormatDouble(this->SpecularPower) << ") ";
  }
  if (this->BlendMode != 0)
  {
    d << "blend " << BlendName(this->BlendMode) << " ";
  }
  if (this->InterpolationType == 0)
  {
    d << "nearest ";
  }
  if (this->Cropping)
  {
    d << "cropped ";
  }
  if (!this->ClippingPlanes.empty())
  {
    d << this->ClippingPlanes.size() << " clipping plane(s) ";
  }
  std::string text = d.str();
  this->Description = text.empty() ? "plain" : text.substr(0, text.size() - 1);
  return this->Description.c_str();
}

void vtkPrecisionSceneSettings::DeepCopy(vtkPrecisionSceneSettings* o)
{
  if (!o || o == this)
  {
    return;
  }
  this->Shade = o->Shade;
  this->Ambient = o->Ambient;
  this->Diffuse = o->Diffuse;
  this->Specular = o->Specular;
  this->SpecularPower = o->SpecularPower;
  this->Lighting = o->Lighting;
  this->Lights = o->Lights;
  this->BlendMode = o->BlendMode;
  this->IsoValues = o->IsoValues;
  this->InterpolationType = o->InterpolationType;
  this->Cropping = o->Cropping;
  std::copy(o->CroppingRegionPlanes, o->CroppingRegionPlanes + 6, this->CroppingRegionPlanes);
  this->CroppingRegionFlags = o->CroppingRegionFlags;
  this->ClippingPlanes = o->ClippingPlanes;
  this->Modified();
}

void vtkPrecisionSceneSettings::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scene: " << this->GetDescription() << "\n";
}
