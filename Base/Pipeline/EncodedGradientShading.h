// The fixed-point mapper's shading tables (VTK 9.2): for each of the 65536
// encoded normals, the diffuse (ambient included) and the specular
// intensity of the scene's lights, per colour channel, as
// vtkEncodedGradientShader::UpdateShadingTable / BuildShadingTable compute
// them in double and store them as floats, then as
// vtkFixedPointVolumeRayCastMapper::UpdateShadingTable scales them to
// unsigned shorts (x 32767 + 0.5). The per-sample use of the tables is the
// ray loop's (FixedPointRayCasterLoop.cxx). VTK-free.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pdvr
{
namespace pipeline
{

// A light as vtkEncodedGradientShader reads it (every light is taken as
// directional, positional or not): its transformed position and focal
// point (world coordinates, vtkLight::GetTransformedPosition), its
// colours and its intensity.
struct FixedPointLight
{
  double Position[3] = { 0.0, 0.0, 1.0 };
  double FocalPoint[3] = { 0.0, 0.0, 0.0 };
  double AmbientColor[3] = { 0.0, 0.0, 0.0 };
  double DiffuseColor[3] = { 1.0, 1.0, 1.0 };
  double SpecularColor[3] = { 1.0, 1.0, 1.0 };
  double Intensity = 1.0;
};

// Shade and everything the tables depend on, for a volume whose matrix is
// the identity (the emulation's case: the lights and the view direction
// need no transform into the volume's frame).
struct FixedPointLighting
{
  bool Shade = false;
  // vtkVolumeProperty's material of component 0.
  double Ambient = 0.1;
  double Diffuse = 0.7;
  double Specular = 0.2;
  double SpecularPower = 10.0;
  bool TwoSided = true; // vtkRenderer::GetTwoSidedLighting
  double CameraPosition[3] = { 0.0, 0.0, 1.0 };
  double CameraFocalPoint[3] = { 0.0, 0.0, 0.0 };
  // The renderer's switched-on lights, in its order; none: what
  // UpdateShadingTable does for a renderer without lights (a light of
  // intensity 0: every table entry 0).
  std::vector<FixedPointLight> Lights;
};

// vtkEncodedGradientShader's six float tables over the encoded normals.
struct EncodedShadingTables
{
  std::vector<float> Diffuse[3];
  std::vector<float> Specular[3];
};

// The mapper's tables: DiffuseShadingTable and SpecularShadingTable,
// 3 * 65536 unsigned shorts each, r g b per normal.
struct FixedPointShadingTables
{
  std::vector<uint16_t> Diffuse;
  std::vector<uint16_t> Specular;
};

// "" or the problem (a light whose position is its focal point, a
// non-finite value).
std::string CheckFixedPointLighting(const FixedPointLighting& lighting);
// UpdateShadingTable over the decoded normals of sphericaldirection.
void BuildEncodedShadingTables(const FixedPointLighting& lighting, EncodedShadingTables* tables);
// vtkFixedPointVolumeRayCastMapper::UpdateShadingTable's conversion.
void ToFixedPointShadingTables(const EncodedShadingTables& tables, FixedPointShadingTables* out);

namespace fixedpoint
{
// One float table value as the mapper stores it: (unsigned short)(v *
// 32767.0 + 0.5) as x86-64 converts (through a 32-bit integer, keeping its
// low 16 bits).
uint16_t ShadingEntry(float v);
} // namespace fixedpoint

} // namespace pipeline
} // namespace pdvr
