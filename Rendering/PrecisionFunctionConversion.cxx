#include "PrecisionFunctionConversion.h"

#include "NumberText.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>

namespace pdvr
{
namespace vtkglue
{
namespace
{
// Opacity: only linear segments (midpoint 0.5, sharpness 0) are ray cast
// exactly; anything else is reported rather than silently approximated.
std::string ToPiecewise(vtkPiecewiseFunction* f, const char* what, PiecewiseLinear& out)
{
  out.X.clear();
  out.Y.clear();
  if (!f || f->GetSize() == 0)
  {
    return std::string("the volume property has no ") + what + " transfer function nodes";
  }
  double node[4];
  for (int i = 0; i < f->GetSize(); ++i)
  {
    f->GetNodeValue(i, node);
    if (node[2] != 0.5 || node[3] != 0.0)
    {
      TextStream msg;
      msg << what << " transfer function node " << i << " has midpoint " << node[2]
          << " and sharpness " << node[3]
          << ": only linear segments (midpoint 0.5, sharpness 0) are supported";
      return msg.str();
    }
    out.X.push_back(node[0]);
    out.Y.push_back(node[1]);
  }
  return Validate(out, what);
}

bool IsLinearRGB(vtkColorTransferFunction* ctf)
{
  if (ctf->GetColorSpace() != VTK_CTF_RGB)
  {
    return false;
  }
  double node[6];
  for (int i = 0; i < ctf->GetSize(); ++i)
  {
    ctf->GetNodeValue(i, node);
    if (node[4] != 0.5 || node[5] != 0.0)
    {
      return false;
    }
  }
  return true;
}

// A linear-RGB colour function's nodes as three piecewise-linear functions.
void LinearRGBNodes(vtkColorTransferFunction* ctf, TransferFunctions& tf)
{
  double node[6];
  for (int i = 0; i < ctf->GetSize(); ++i)
  {
    ctf->GetNodeValue(i, node);
    for (int c = 0; c < 3; ++c)
    {
      tf.Colour[c].X.push_back(node[0]);
      tf.Colour[c].Y.push_back(node[1 + c]);
    }
  }
}

// Any other colour function (Lab, CIEDE2000, diverging, HSV or step
// interpolation, curved segments: ParaView's default colour map among them)
// tabulated in binary64 at ColorTableSegments + 1 points of its range, as
// VTK's own mappers tabulate colour functions before they render. The table
// is an input of the renderer, not an emulated stage (docs/numerics.md 2.5).
constexpr int ColorTableSegments = 1024;

void TabulatedRGBNodes(vtkColorTransferFunction* ctf, TransferFunctions& tf)
{
  double range[2];
  ctf->GetRange(range);
  const int samples = range[1] > range[0] ? ColorTableSegments + 1 : 1;
  for (int i = 0; i < samples; ++i)
  {
    const double x =
      samples == 1 ? range[0] : range[0] + (range[1] - range[0]) * i / static_cast<double>(ColorTableSegments);
    double rgb[3];
    ctf->GetColor(x, rgb);
    for (int c = 0; c < 3; ++c)
    {
      tf.Colour[c].X.push_back(x);
      tf.Colour[c].Y.push_back(std::min(1.0, std::max(0.0, rgb[c])));
    }
  }
}

} // namespace

std::string ConvertTransferFunctions(vtkVolumeProperty* property, TransferFunctions& tf)
{
  std::string err = ToPiecewise(property->GetScalarOpacity(0), "opacity", tf.Opacity);
  if (!err.empty())
  {
    return err;
  }
  if (property->GetColorChannels(0) == 1)
  {
    tf.Colour.resize(1);
    return ToPiecewise(property->GetGrayTransferFunction(0), "grey", tf.Colour[0]);
  }
  vtkColorTransferFunction* ctf = property->GetRGBTransferFunction(0);
  tf.Colour.resize(3);
  if (!ctf || ctf->GetSize() == 0)
  {
    return "the volume property has no colour transfer function nodes";
  }
  if (IsLinearRGB(ctf))
  {
    LinearRGBNodes(ctf, tf);
  }
  else
  {
    TabulatedRGBNodes(ctf, tf);
  }
  for (int c = 0; c < 3 && err.empty(); ++c)
  {
    err = Validate(tf.Colour[c], "colour");
  }
  return err;
}

SampleInterpolation ConvertInterpolation(vtkVolumeProperty* property)
{
  return property->GetInterpolationType() == VTK_NEAREST_INTERPOLATION ? SampleInterpolation::Nearest
                                                                      : SampleInterpolation::Linear;
}

std::vector<double> ConvertIsoValues(vtkVolumeProperty* property)
{
  std::vector<double> values;
  vtkContourValues* iso = property->GetIsoSurfaceValues();
  for (int i = 0; i < iso->GetNumberOfContours(); ++i)
  {
    values.push_back(iso->GetValue(i));
  }
  return values;
}

std::string ConvertCamera(vtkCamera* camera, CameraModel& cam)
{
  camera->GetPosition(cam.Position);
  camera->GetFocalPoint(cam.FocalPoint);
  camera->GetViewUp(cam.ViewUp);
  cam.ViewAngleDegrees = camera->GetViewAngle();
  cam.Parallel = camera->GetParallelProjection() != 0;
  cam.ParallelScale = camera->GetParallelScale();
  camera->GetWindowCenter(cam.WindowCenter);
  if (camera->GetUseHorizontalViewAngle())
  {
    return "cameras with a horizontal view angle are not supported";
  }
  if (camera->GetUseOffAxisProjection() || camera->GetViewShear()[0] != 0.0 || camera->GetViewShear()[1] != 0.0)
  {
    return "off-axis and sheared camera projections are not supported";
  }
  return std::string();
}

} // namespace vtkglue
} // namespace pdvr

namespace pdvr
{
namespace vtkglue
{
std::string ConvertLighting(vtkVolumeProperty* property, vtkLightCollection* lights, bool headlightWhenNone,
  bool twoSided, const double (&worldToIndex)[3][4], LightingSettings& lighting)
{
  lighting = LightingSettings();
  lighting.Shade = property->GetShade(0) != 0;
  if (!lighting.Shade)
  {
    return std::string();
  }
  lighting.Ambient = property->GetAmbient(0);
  lighting.Diffuse = property->GetDiffuse(0);
  lighting.Specular = property->GetSpecular(0);
  lighting.SpecularPower = property->GetSpecularPower(0);
  lighting.TwoSided = twoSided;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      lighting.GradientToWorld[r][c] = worldToIndex[c][r];
    }
  }
  std::vector<vtkLight*> on;
  if (lights)
  {
    vtkCollectionSimpleIterator it;
    lights->InitTraversal(it);
    while (vtkLight* light = lights->GetNextLight(it))
    {
      if (light->GetSwitch())
      {
        on.push_back(light);
      }
    }
  }
  if (on.empty() && headlightWhenNone)
  {
    // What vtkRenderer::CreateLight makes: a white headlight of intensity 1.
    SceneLight headlight;
    lighting.Headlight = true;
    lighting.Lights.push_back(headlight);
    return std::string();
  }
  lighting.Headlight =
    on.size() == 1 && on[0]->GetIntensity() == 1.0 && on[0]->GetLightType() == VTK_LIGHT_TYPE_HEADLIGHT;
  for (vtkLight* light : on)
  {
    if (light->GetPositional())
    {
      return "not drawn: the Precision Volume does not honour these settings, and drawn without "
             "them its image would be another scene's: a positional light (spot or point "
             "light): only directional lights are computed yet";
    }
    SceneLight l;
    const double* from = light->GetTransformedPosition();
    const double* to = light->GetTransformedFocalPoint();
    double length = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      l.Direction[k] = to[k] - from[k];
      length += l.Direction[k] * l.Direction[k];
    }
    length = std::sqrt(length);
    if (!(length > 0.0) && !lighting.Headlight)
    {
      return "a light's position equals its focal point: it has no direction";
    }
    const double intensity = light->GetIntensity();
    for (int k = 0; k < 3; ++k)
    {
      l.Direction[k] = length > 0.0 ? l.Direction[k] / length : 0.0;
      l.Ambient[k] = light->GetAmbientColor()[k] * intensity;
      l.Diffuse[k] = light->GetDiffuseColor()[k] * intensity;
      l.Specular[k] = light->GetSpecularColor()[k] * intensity;
    }
    lighting.Lights.push_back(l);
  }
  return std::string();
}
}
}
