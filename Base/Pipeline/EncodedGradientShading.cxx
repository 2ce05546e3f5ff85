// vtkEncodedGradientShader::UpdateShadingTable / BuildShadingTable and the
// fixed-point mapper's conversion of the tables (EncodedGradientShading.h),
// in VTK's order of operations: double arithmetic per light, each term
// rounded to float and added to the float table.
#include "EncodedGradientShading.h"
#include "FixedPointNormals.h"
#include "FixedPointRayCasterInternals.h"

#include <cmath>

namespace pdvr
{
namespace pipeline
{
namespace
{

// Every double -> float rounding the mapper does, kept (ToFloat's volatile
// store: no optimizer may keep it wider).
using fixedpoint::ToFloat;

bool Finite3(const double v[3])
{
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// BuildShadingTable for one light (direction towards the light, view
// direction from the eye), overwriting (first light) or adding to the
// tables.
void AddLight(const FixedPointLighting& m, const FixedPointLight& light, const double l[3], const double v[3],
  bool update, EncodedShadingTables* t)
{
  double half[3] = { l[0] - v[0], l[1] - v[1], l[2] - v[2] };
  const double mag = std::sqrt(half[0] * half[0] + half[1] * half[1] + half[2] * half[2]);
  if (mag != 0.0)
  {
    for (double& h : half)
    {
      h /= mag;
    }
  }
  const double ka = m.Ambient * light.Intensity;
  const double es = m.SpecularPower;
  const double kd = m.Diffuse * light.Intensity;
  const double ks = m.Specular * light.Intensity;
  const std::vector<float>& normals = sphericaldirection::DecodedTable();
  const double* ambient = light.AmbientColor;
  const double* diffuse = light.DiffuseColor;
  const double* specular = light.SpecularColor;
  for (int i = 0; i < sphericaldirection::Count; ++i)
  {
    const float* n = &normals[3 * static_cast<size_t>(i)];
    float* sd[3] = { &t->Diffuse[0][i], &t->Diffuse[1][i], &t->Diffuse[2][i] };
    float* ss[3] = { &t->Specular[0][i], &t->Specular[1][i], &t->Specular[2][i] };
    if (n[0] == 0.0 && n[1] == 0.0 && n[2] == 0.0)
    {
      // The zero normal: ambient only (the shader's zero-normal diffuse and
      // specular intensities are 0).
      for (int c = 0; c < 3; ++c)
      {
        if (!update)
        {
          *sd[c] = 0.0f;
          *ss[c] = 0.0f;
        }
        *sd[c] += ToFloat(ka * ambient[c]);
        *sd[c] += ToFloat(kd * 0.0 * diffuse[c]);
        *ss[c] += ToFloat(0.0 * specular[c]);
      }
      continue;
    }
    double nDotL = n[0] * l[0] + n[1] * l[1] + n[2] * l[2];
    double nDotH = n[0] * half[0] + n[1] * half[1] + n[2] * half[2];
    if (m.TwoSided)
    {
      const double nDotV = n[0] * v[0] + n[1] * v[1] + n[2] * v[2];
      if (nDotV > 0.0)
      {
        nDotL = -nDotL;
        nDotH = -nDotH;
      }
    }
    for (int c = 0; c < 3; ++c)
    {
      if (update)
      {
        *sd[c] += ToFloat(ka * ambient[c]);
      }
      else
      {
        *sd[c] = ToFloat(ka * ambient[c]);
        *ss[c] = 0.0f;
      }
    }
    if (nDotL > 0)
    {
      for (int c = 0; c < 3; ++c)
      {
        *sd[c] += ToFloat(kd * nDotL * diffuse[c]);
      }
      if (nDotH > 0.001)
      {
        const double value = ks * std::pow(nDotH, es);
        for (int c = 0; c < 3; ++c)
        {
          *ss[c] += ToFloat(value * specular[c]);
        }
      }
    }
  }
}

} // namespace

std::string CheckFixedPointLighting(const FixedPointLighting& lighting)
{
  const double material[4] = { lighting.Ambient, lighting.Diffuse, lighting.Specular, lighting.SpecularPower };
  for (double v : material)
  {
    if (!std::isfinite(v))
    {
      return "the material (ambient, diffuse, specular, specular power) must be finite";
    }
  }
  if (!Finite3(lighting.CameraPosition) || !Finite3(lighting.CameraFocalPoint))
  {
    return "the camera's position and focal point must be finite";
  }
  for (const FixedPointLight& l : lighting.Lights)
  {
    if (!Finite3(l.Position) || !Finite3(l.FocalPoint) || !Finite3(l.AmbientColor) || !Finite3(l.DiffuseColor) ||
      !Finite3(l.SpecularColor) || !std::isfinite(l.Intensity))
    {
      return "a light has a non-finite position, focal point, colour or intensity";
    }
    if (l.Position[0] == l.FocalPoint[0] && l.Position[1] == l.FocalPoint[1] && l.Position[2] == l.FocalPoint[2])
    {
      return "a light's position equals its focal point: it has no direction";
    }
  }
  return "";
}

void BuildEncodedShadingTables(const FixedPointLighting& m, EncodedShadingTables* t)
{
  for (int c = 0; c < 3; ++c)
  {
    t->Diffuse[c].assign(sphericaldirection::Count, 0.0f);
    t->Specular[c].assign(sphericaldirection::Count, 0.0f);
  }
  // The view direction, normalized; with the identity volume matrix its
  // transform (x / 1 - 0) leaves it as it is.
  double v[3];
  for (int k = 0; k < 3; ++k)
  {
    v[k] = m.CameraFocalPoint[k] - m.CameraPosition[k];
  }
  const double mag = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (mag)
  {
    for (double& x : v)
    {
      x /= mag;
    }
  }
  // No light: UpdateShadingTable's artificial light of intensity 0.
  std::vector<FixedPointLight> lights = m.Lights;
  if (lights.empty())
  {
    lights.emplace_back();
    lights.back().Intensity = 0.0;
  }
  bool update = false;
  for (const FixedPointLight& light : lights)
  {
    double l[3];
    for (int k = 0; k < 3; ++k)
    {
      l[k] = light.FocalPoint[k] - light.Position[k];
    }
    const double norm = std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
    for (double& x : l)
    {
      x /= -norm;
    }
    AddLight(m, light, l, v, update, t);
    update = true;
  }
}

namespace fixedpoint
{
uint16_t ShadingEntry(float v)
{
  const double x = v * 32767.0 + 0.5;
  // cvttsd2si into a 32-bit register: out of range (or NaN) gives INT_MIN.
  const int32_t i = x < 2147483648.0 && x >= -2147483648.0 ? static_cast<int32_t>(x) : INT32_MIN;
  return static_cast<uint16_t>(static_cast<uint32_t>(i) & 0xffffu);
}
} // namespace fixedpoint

void ToFixedPointShadingTables(const EncodedShadingTables& t, FixedPointShadingTables* out)
{
  out->Diffuse.assign(3 * static_cast<size_t>(sphericaldirection::Count), 0);
  out->Specular.assign(out->Diffuse.size(), 0);
  for (int i = 0; i < sphericaldirection::Count; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      out->Diffuse[3 * static_cast<size_t>(i) + c] = fixedpoint::ShadingEntry(t.Diffuse[c][i]);
      out->Specular[3 * static_cast<size_t>(i) + c] = fixedpoint::ShadingEntry(t.Specular[c][i]);
    }
  }
}

} // namespace pipeline
} // namespace pdvr
