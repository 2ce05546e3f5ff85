#include "GpuRayCaster.h"

#include "BoxRasterizer.h"
#include "GpuTexturing.h"
#include "ImageOutput.h"
#include "IntegratorArithmetic.h"
#include "LightingTerms.h"
#include "MpfrArithmetic.h"
#include "WorkerThreads.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <vector>

namespace pdvr
{
namespace pipeline
{
namespace
{
using lighting::Normalization;

// The shader's lighting of one sample (vtkVolumeShaderComposer.h's
// computeGradient and computeLighting, VTK 66143ef), in the ray loop's
// format (Arith), each operation rounded once, nothing fused; GLSL's
// normalize(v) is v * (1 / sqrt(dot(v, v))) on llvmpipe. docs/audit.md
// lists the operations. With the profile's exact shading the lit colour is
// the idealized pipeline's instead (docs/numerics.md 3.11 in binary64).
template <class Arith>
class GpuShader
{
public:
  using V = typename Arith::Value;
  GpuShader(Arith& a, const GpuLighting& l, const VolumeTexture& tex, const VolumeTexture* exactTex, const int dims[3],
    const V& scale, const V& bias)
    : A(a)
    , L(l)
    , Tex(tex)
    , ExactTex(exactTex)
    , Scale(scale)
    , Bias(bias)
    , X(Fp64())
  {
    for (V* v : { &Ka, &Kd, &Ks, &Power, &One, &Length, &T, &U, &NDotL, &RDotV })
    {
      this->A.Init(*v);
    }
    for (int k = 0; k < 3; ++k)
    {
      for (V* v : { &CellStep[k], &Spacing[k], &Probe[k], &Up[k], &Down[k], &Gradient[k], &Normal[k], &View[k],
             &TowardCamera[k], &FromCamera[k], &Reflected[k], &D[k], &S[k], &Lit[k] })
      {
        this->A.Init(*v);
      }
      for (int c = 0; c < 3; ++c)
      {
        this->A.Init(this->Eye[k][c]);
        this->A.SetDouble(this->Eye[k][c], l.TextureToEye[k][c]);
      }
      this->A.SetDouble(this->CellStep[k], l.CellStep[k]);
      this->A.SetDouble(this->Spacing[k], l.CellSpacing[k]);
      this->Dims[k] = dims[k];
    }
    for (V* v : { &Temps.T, &Temps.U, &Temps.Length, &Temps.NDotL, &Temps.RDotV, &Temps.Reflected[0],
           &Temps.Reflected[1], &Temps.Reflected[2] })
    {
      this->A.Init(*v);
    }
    this->A.SetDouble(this->Ka, l.Ambient);
    this->A.SetDouble(this->Kd, l.Diffuse);
    this->A.SetDouble(this->Ks, l.Specular);
    this->A.SetDouble(this->Power, l.SpecularPower);
    Arith::SetOne(this->One);
    const size_t lights = l.Headlight ? std::min<size_t>(l.Lights.size(), 1) : l.Lights.size();
    this->Lights.resize(lights);
    for (size_t j = 0; j < lights; ++j)
    {
      for (int c = 0; c < 3; ++c)
      {
        for (V* v : { &Lights[j].Direction[c], &Lights[j].Ambient[c], &Lights[j].Diffuse[c], &Lights[j].Specular[c] })
        {
          this->A.Init(*v);
        }
        this->A.SetDouble(this->Lights[j].Direction[c], l.Lights[j].Direction[c]);
        this->A.SetDouble(this->Lights[j].Ambient[c], l.Lights[j].Ambient[c]);
        this->A.SetDouble(this->Lights[j].Diffuse[c], l.Lights[j].Diffuse[c]);
        this->A.SetDouble(this->Lights[j].Specular[c], l.Lights[j].Specular[c]);
      }
    }
    // g_texToView = in_modelViewMatrix * in_volumeMatrix[0] *
    // in_textureDatasetMatrix[0], the volume matrix the identity (exact):
    // column j = sum over k of MV's column k times TD[k][j], k = 0..3 in turn.
    for (int r = 0; r < 4; ++r)
    {
      for (int j = 0; j < 4; ++j)
      {
        V& m = this->TexToView[r][j];
        this->A.Init(m);
        V term = this->A.Make(), mv = this->A.Make(), td = this->A.Make();
        for (int k = 0; k < 4; ++k)
        {
          this->A.SetDouble(mv, l.ModelView[r][k]);
          this->A.SetDouble(td, l.TextureToDataset[k][j]);
          this->A.Mul(k == 0 ? m : term, mv, td);
          if (k > 0)
          {
            this->A.Add(m, m, term);
          }
        }
      }
    }
  }

  bool Exact() const { return this->ExactTex != nullptr; }

  // Per ray. The headlight model's g_ldir = g_vdir = normalize(in_cameraPos
  // - ip_vertexPos), the box's entry point in world coordinates as a float.
  void StartRay(const RaySetup& ray)
  {
    for (int k = 0; k < 3; ++k)
    {
      this->RayDirection[k] = ray.Direction[k];
    }
    if (!this->L.Headlight || this->Exact())
    {
      return;
    }
    V vertex = this->A.Make(), camera = this->A.Make();
    for (int r = 0; r < 3; ++r)
    {
      const double* m = this->L.IndexToWorld[r];
      const double w = m[0] * ray.Entry[0] + m[1] * ray.Entry[1] + m[2] * ray.Entry[2] + m[3];
      this->A.SetDouble(vertex, static_cast<float>(w));
      this->A.SetDouble(camera, this->L.CameraPosition[r]);
      this->A.Sub(this->TowardCamera[r], camera, vertex);
    }
    lighting::Normalize(this->A, Normalization::MultiplyReciprocalRoot, this->TowardCamera, this->Length, this->T,
      this->One);
    for (int r = 0; r < 3; ++r)
    {
      Arith::Neg(this->FromCamera[r], this->TowardCamera[r]);
    }
  }

  // colour (the table's, in the loop's format) becomes the lit colour of
  // the sample at pos (texture coordinates): clamp(computeLighting, 0, 1).
  void Light(const V* pos, V* colour)
  {
    if (this->Exact())
    {
      this->LightExactly(pos, colour);
      return;
    }
    this->ShaderGradient(pos);
    if (this->L.Headlight)
    {
      this->Headlight(colour);
    }
    else
    {
      this->LightList(pos, colour);
    }
    for (int c = 0; c < 3; ++c)
    {
      // clamp(x, 0.0, 1.0)
      if (Arith::Sign(colour[c]) < 0)
      {
        Arith::SetZero(colour[c]);
      }
      else if (Arith::CmpOne(colour[c]) > 0)
      {
        Arith::SetOne(colour[c]);
      }
    }
  }

private:
  static NumberFormat Fp64()
  {
    NumberFormat f;
    FormatByName("fp64", &f);
    return f;
  }

  // The fetched scalar at position p (texture coordinates, the loop's
  // format): the texture unit's value at the float position, scaled and
  // biased (computeGradient's g1 * in_volume_scale + in_volume_bias).
  void FetchAt(const V* p, V& out)
  {
    if (this->Tex.Exact())
    {
      const double q[3] = { Arith::ToDouble(p[0]), Arith::ToDouble(p[1]), Arith::ToDouble(p[2]) };
      this->A.SetDouble(out, this->Tex.FetchExact(q));
      return;
    }
    const float q[3] = { static_cast<float>(Arith::ToDouble(p[0])), static_cast<float>(Arith::ToDouble(p[1])),
      static_cast<float>(Arith::ToDouble(p[2])) };
    this->A.SetDouble(out, this->Tex.Fetch(q));
    if (this->Tex.ScaleInShader)
    {
      this->A.Mul(this->T, out, this->Scale);
      this->A.Add(out, this->T, this->Bias);
    }
  }

  // computeGradient: fetches at texPos +- in_cellStep along each axis,
  // (g1 - g2) / in_cellSpacing.
  void ShaderGradient(const V* pos)
  {
    for (int k = 0; k < 3; ++k)
    {
      for (int j = 0; j < 3; ++j)
      {
        Arith::Copy(this->Probe[j], pos[j]);
      }
      this->A.Add(this->Probe[k], pos[k], this->CellStep[k]);
      this->FetchAt(this->Probe, this->Up[k]);
      this->A.Sub(this->Probe[k], pos[k], this->CellStep[k]);
      this->FetchAt(this->Probe, this->Down[k]);
      this->A.Sub(this->T, this->Up[k], this->Down[k]);
      this->A.Div(this->Gradient[k], this->T, this->Spacing[k]);
    }
  }

  // VTK's default lighting: one headlight, the normal in dataset
  // coordinates, the reflection formed before nl is made positive, the
  // light's colours (not its ambient one) in each product.
  void Headlight(V* colour)
  {
    for (int r = 0; r < 3; ++r)
    {
      Arith::Copy(this->Normal[r], this->Gradient[r]);
    }
    // normalLength > 0 ? normalize(normal) : vec3(0)
    if (!lighting::Normalize(this->A, Normalization::MultiplyReciprocalRoot, this->Normal, this->Length, this->T,
          this->One))
    {
      for (V& n : this->Normal)
      {
        Arith::SetZero(n);
      }
    }
    const GpuLightValues& light = this->Lights[0];
    // nDotL = dot(normal, -g_ldir); r = normalize(2.0 * nDotL * normal + g_ldir);
    // vDotR = dot(r, -g_vdir)
    lighting::Dot(this->A, this->NDotL, this->Normal, this->FromCamera, this->T);
    this->A.Add(this->U, this->NDotL, this->NDotL);
    for (int r = 0; r < 3; ++r)
    {
      this->A.Mul(this->T, this->U, this->Normal[r]);
      this->A.Add(this->Reflected[r], this->T, this->TowardCamera[r]);
    }
    lighting::Normalize(this->A, Normalization::MultiplyReciprocalRoot, this->Reflected, this->Length, this->T,
      this->One);
    lighting::Dot(this->A, this->RDotV, this->Reflected, this->FromCamera, this->T);
    if (this->L.TwoSided && Arith::Sign(this->NDotL) < 0)
    {
      Arith::Neg(this->NDotL, this->NDotL);
    }
    const bool lit = Arith::Sign(this->NDotL) > 0;
    if (lit && !(Arith::Sign(this->RDotV) > 0))
    {
      Arith::SetZero(this->RDotV); // max(vDotR, 0.0)
    }
    if (lit)
    {
      this->A.Pow(this->U, this->RDotV, this->Power);
    }
    for (int c = 0; c < 3; ++c)
    {
      // diffuse = nDotL * in_diffuse * in_lightDiffuseColor * color.rgb;
      // specular = pow(vDotR, in_shininess) * in_specular * in_lightSpecularColor;
      // finalColor = in_ambient * color.rgb + diffuse + specular.
      this->A.Mul(this->Lit[c], this->Ka, colour[c]);
      if (lit)
      {
        this->A.Mul(this->T, this->NDotL, this->Kd);
        this->A.Mul(this->T, this->T, light.Diffuse[c]);
        this->A.Mul(this->T, this->T, colour[c]);
        this->A.Add(this->Lit[c], this->Lit[c], this->T);
        this->A.Mul(this->T, this->U, this->Ks);
        this->A.Mul(this->T, this->T, light.Specular[c]);
        this->A.Add(this->Lit[c], this->Lit[c], this->T);
      }
      Arith::Copy(colour[c], this->Lit[c]); // unlit: + vec3(0.0) twice, exact

    }
  }

  // The light-list model (ParaView's light kit): the normal
  // normalize(in_textureToEye * vec4(gradient, 0)), the view direction
  // toward the sample from g_texToView * vec4(g_dataPos, 1), each light in
  // turn (LightingTerms.h), the lights' ambient colours summed per sample.
  void LightList(const V* pos, V* colour)
  {
    V w = this->A.Make();
    for (int r = 0; r < 4; ++r)
    {
      V& out = r < 3 ? this->View[r] : w;
      this->A.Mul(out, this->TexToView[r][0], pos[0]);
      for (int k = 1; k < 3; ++k)
      {
        this->A.Mul(this->T, this->TexToView[r][k], pos[k]);
        this->A.Add(out, out, this->T);
      }
      this->A.Add(out, out, this->TexToView[r][3]);
    }
    if (!Arith::IsZero(w))
    {
      for (V& v : this->View)
      {
        this->A.Div(v, v, w);
      }
    }
    // -viewDirection = -normalize(-p) = normalize(p), exactly.
    lighting::Normalize(this->A, Normalization::MultiplyReciprocalRoot, this->View, this->Length, this->T, this->One);
    for (int r = 0; r < 3; ++r)
    {
      lighting::Dot(this->A, this->Normal[r], this->Eye[r], this->Gradient, this->T);
    }
    const bool oriented =
      lighting::Normalize(this->A, Normalization::MultiplyReciprocalRoot, this->Normal, this->Length, this->T, this->One);
    for (int c = 0; c < 3; ++c)
    {
      Arith::SetZero(this->D[c]);
      Arith::SetZero(this->S[c]);
    }
    V ambient[3] = { this->A.Make(), this->A.Make(), this->A.Make() };
    for (V& a : ambient)
    {
      Arith::SetZero(a);
    }
    for (const GpuLightValues& light : this->Lights)
    {
      // A zero gradient normalizes to NaN in the shader: nl > 0 fails.
      if (oriented)
      {
        lighting::AddDirectionalLight(this->A, Normalization::MultiplyReciprocalRoot, this->L.TwoSided, this->Normal,
          light.Direction, this->View, light.Diffuse, light.Specular, this->Power, this->One, this->D, this->S,
          this->Temps);
      }
      for (int c = 0; c < 3; ++c)
      {
        this->A.Add(ambient[c], ambient[c], light.Ambient[c]);
      }
    }
    lighting::LitColour(this->A, this->Ka, ambient, this->Kd, this->D, colour, this->Ks, this->S, this->Lit, this->T,
      this->U);
    for (int c = 0; c < 3; ++c)
    {
      Arith::Copy(colour[c], this->Lit[c]);
    }
  }

  // The idealized pipeline's lighting (RayIntegrator.cxx's Light, the same
  // terms) in binary64: the gradient of the exact interpolation one voxel
  // either side, world-space normals, the ray's direction; not clamped.
  void LightExactly(const V* pos, V* colour)
  {
    using F = integrator::FastArith<Kernel::NativeDouble>;
    const LightingSettings& e = this->L.Exact;
    double p[3], difference[3], normal[3], c[3], d[3] = { 0, 0, 0 }, s[3] = { 0, 0, 0 }, lit[3], t = 0, u = 0,
      length = 0;
    const double one = 1.0;
    for (int k = 0; k < 3; ++k)
    {
      p[k] = Arith::ToDouble(pos[k]);
      c[k] = Arith::ToDouble(colour[k]);
    }
    for (int k = 0; k < 3; ++k)
    {
      double q[3] = { p[0], p[1], p[2] };
      q[k] = p[k] + 1.0 / this->Dims[k];
      const double up = this->ExactTex->FetchExact(q);
      q[k] = p[k] - 1.0 / this->Dims[k];
      difference[k] = up - this->ExactTex->FetchExact(q);
    }
    for (int r = 0; r < 3; ++r)
    {
      const double g[3] = { e.GradientToWorld[r][0], e.GradientToWorld[r][1], e.GradientToWorld[r][2] };
      lighting::Dot(this->X, normal[r], g, difference, t);
    }
    double ambient[3] = { 0, 0, 0 };
    const size_t lights = e.Headlight ? std::min<size_t>(e.Lights.size(), 1) : e.Lights.size();
    for (size_t j = 0; j < lights; ++j)
    {
      for (int k = 0; k < 3; ++k)
      {
        ambient[k] += e.Lights[j].Ambient[k];
      }
    }
    if (lighting::Normalize(this->X, Normalization::Divide, normal, length, t, one))
    {
      for (size_t j = 0; j < lights; ++j)
      {
        const SceneLight& light = e.Lights[j];
        lighting::AddDirectionalLight(this->X, Normalization::Divide, e.TwoSided, static_cast<const double*>(normal),
          e.Headlight ? static_cast<const double*>(this->RayDirection) : static_cast<const double*>(light.Direction),
          static_cast<const double*>(this->RayDirection),
          light.Diffuse, light.Specular, e.SpecularPower, one, d, s, this->ExactTemps);
      }
    }
    lighting::LitColour(this->X, e.Ambient, e.Headlight ? static_cast<const double*>(c) : ambient, e.Diffuse,
      static_cast<const double*>(d), static_cast<const double*>(c), e.Specular, static_cast<const double*>(s), lit, t, u);
    for (int k = 0; k < 3; ++k)
    {
      this->A.SetDouble(colour[k], lit[k]);
    }
  }

  struct GpuLightValues
  {
    V Direction[3], Ambient[3], Diffuse[3], Specular[3];
  };

  Arith& A;
  const GpuLighting& L;
  const VolumeTexture& Tex;
  const VolumeTexture* ExactTex;
  const V& Scale;
  const V& Bias;
  integrator::FastArith<Kernel::NativeDouble> X; // binary64, the exact shading
  lighting::LightTemporaries<double> ExactTemps;
  std::vector<GpuLightValues> Lights;
  V Ka, Kd, Ks, Power, One, Length, T, U, NDotL, RDotV;
  V CellStep[3], Spacing[3], Probe[3], Up[3], Down[3], Gradient[3], Normal[3], View[3], TowardCamera[3],
    FromCamera[3], Reflected[3], D[3], S[3], Lit[3];
  V Eye[3][3], TexToView[4][4];
  lighting::LightTemporaries<V> Temps;
  double RayDirection[3] = { 0, 0, -1 };
  int Dims[3];
};

// The GLSL ray loop of one pixel in the ray loop's format (Arith: the fast
// kernels or MPFR, the same bits): positions in texture coordinates
// stepped incrementally, the scale and bias, and what the blend mode does
// with each sample (vtkVolumeShaderComposer.h's ShadingSingleInput) and at
// the end of the ray (ShadingExit), each operation rounded once, nothing
// fused. The shader's float uniforms (the scalar range, the
// average-intensity range, the iso-values) are rounded into the format.
template <class Arith>
class GpuRayLoop
{
public:
  using V = typename Arith::Value;
  GpuRayLoop(const NumberFormat& f, const VolumeTexture& tex, const FunctionTables& tables, const GpuVolume& volume,
    const RayModes& modes, const GpuLighting& lighting, const VolumeTexture* exactTex, const GpuCropping& cropping)
    : A(f)
    , Tex(tex)
    , Tables(tables)
    , Blend(modes.Blend)
  {
    for (V* v : { &Scale, &Bias, &Threshold, &One, &T, &Alpha, &AccAlpha, &U, &Tmp, &Extreme, &Sum, &Intensity,
           &RangeLo, &RangeWidth, &AverageLo, &AverageHi })
    {
      this->A.Init(*v);
    }
    for (int k = 0; k < 3; ++k)
    {
      for (V* v : { &Pos[k], &Step[k], &Colour[k], &Acc[k], &Src[k] })
      {
        this->A.Init(*v);
      }
      // vtkVolumeTexture's texel-centre bounds, in float.
      const float n = static_cast<float>(volume.Dimensions[k]);
      const float lo = 0.5f / n;
      const float range = (n - 0.5f) / n - lo;
      this->TexMin[k] = lo;
      this->TexMax[k] = static_cast<double>(static_cast<float>(static_cast<double>(range) + lo));
      this->Dims[k] = volume.Dimensions[k];
    }
    this->A.SetDouble(this->Scale, tex.Scale);
    this->A.SetDouble(this->Bias, tex.Bias);
    this->SetUpCropping(cropping);
    // The shader lights Composite and Isosurface samples only.
    if (lighting.Shade && (modes.Blend == BlendMode::Composite || modes.Blend == BlendMode::Isosurface))
    {
      this->Shader.reset(
        new GpuShader<Arith>(this->A, lighting, tex, exactTex, volume.Dimensions, this->Scale, this->Bias));
    }
    // GLSL's constant 1.0 - 1.0 / 255.0, folded in float.
    this->A.SetDouble(this->Threshold, static_cast<double>(1.0f - 1.0f / 255.0f));
    Arith::SetOne(this->One);
    // in_scalarsRange: vtkVolumeTexture's ScalarRange, the finite range as
    // float; the shader forms hi - lo where it uses it.
    V hi = this->A.Make();
    this->A.SetDouble(this->RangeLo, static_cast<float>(volume.Range[0]));
    this->A.SetDouble(hi, static_cast<float>(volume.Range[1]));
    this->A.Sub(this->RangeWidth, hi, this->RangeLo);
    // in_averageIPRange: the mapper's range, ordered, as float.
    const double* avg = modes.AverageRange;
    this->A.SetDouble(this->AverageLo, static_cast<float>(std::min(avg[0], avg[1])));
    this->A.SetDouble(this->AverageHi, static_cast<float>(std::max(avg[0], avg[1])));
    // l_normValues: -1e20, the sorted float iso-values normalized over the
    // scalar range, +1e20.
    std::vector<float> iso;
    for (double v : modes.IsoValues)
    {
      iso.push_back(static_cast<float>(v));
    }
    std::sort(iso.begin(), iso.end());
    this->Iso.push_back(this->A.Make());
    this->A.SetDouble(this->Iso.back(), static_cast<double>(-1e20f));
    for (float v : iso)
    {
      this->Iso.push_back(this->A.Make());
      this->A.SetDouble(this->Tmp, v);
      this->A.Sub(this->Tmp, this->Tmp, this->RangeLo);
      this->A.Div(this->Iso.back(), this->Tmp, this->RangeWidth);
    }
    this->Iso.push_back(this->A.Make());
    this->A.SetDouble(this->Iso.back(), static_cast<double>(1e20f));
  }

  // One ray: rgba receives the pixel the shader writes (premultiplied).
  // jitter < 0: none.
  long long Integrate(const RaySetup& ray, double jitter, double rgba[4])
  {
    V offset = this->A.Make();
    V amount = this->A.Make();
    if (jitter >= 0.0)
    {
      this->A.SetDouble(amount, jitter);
    }
    for (int k = 0; k < 3; ++k)
    {
      // The front face's texture coordinate and the step, in texture units.
      V entry = this->A.Make();
      this->A.SetDouble(entry, (ray.Entry[k] + 0.5) / this->Dims[k]);
      this->A.SetDouble(this->Step[k], ray.Step[k] / this->Dims[k]);
      // Without jitter the first sample is one whole step in; with it,
      // g_rayJitter = g_dirStep * jitter.
      if (jitter >= 0.0)
      {
        this->A.Mul(offset, this->Step[k], amount);
        this->A.Add(this->Pos[k], entry, offset);
      }
      else
      {
        this->A.Add(this->Pos[k], entry, this->Step[k]);
      }
      Arith::SetZero(this->Acc[k]);
    }
    Arith::SetZero(this->AccAlpha);
    Arith::SetZero(this->Sum);
    this->Counted = 0;
    // l_firstValue = true; l_maxValue = vec4(0.0) (Maximum) or
    // l_minValue = vec4(1.0) (Minimum); l_initialIndex = 0.
    this->HasExtreme = false;
    if (this->Blend == BlendMode::MinimumIntensity)
    {
      Arith::SetOne(this->Extreme);
    }
    else
    {
      Arith::SetZero(this->Extreme);
    }
    this->IsoIndex = 0;
    if (this->Shader)
    {
      this->Shader->StartRay(ray);
    }
    long long samples = 0;
    for (;;)
    {
      // A cropped sample (g_skip) is neither fetched nor blended.
      if (!this->Cropping || this->InCroppedRegion())
      {
        this->Fetch();
        this->Accumulate(samples == 0);
      }
      ++samples;
      bool outside = false;
      for (int k = 0; k < 3; ++k)
      {
        this->A.Add(this->Pos[k], this->Pos[k], this->Step[k]);
        const double p = Arith::ToDouble(this->Pos[k]), d = ray.Step[k];
        outside = outside || (d > 0.0 && p > this->TexMax[k]) || (d < 0.0 && p < this->TexMin[k]);
      }
      // The termination test reads g_fragColor.a, which only Composite and
      // Isosurface raise inside the loop.
      if (outside || Arith::Cmp(this->AccAlpha, this->Threshold) > 0 || samples >= MaxSamplesPerRay)
      {
        break;
      }
    }
    this->Finish(rgba);
    return samples;
  }

private:
  static bool IsNan(const V& v) { return std::isnan(Arith::ToDouble(v)); }
  // GLSL's a <= b (false when either is NaN).
  static bool LessEqual(const V& a, const V& b) { return !IsNan(a) && !IsNan(b) && Arith::Cmp(a, b) <= 0; }

  // U: the sample's scalar, texture(in_volume, g_dataPos) * scale + bias.
  void Fetch()
  {
    if (this->Tex.Exact())
    {
      const double p[3] = { Arith::ToDouble(this->Pos[0]), Arith::ToDouble(this->Pos[1]),
        Arith::ToDouble(this->Pos[2]) };
      this->A.SetDouble(this->U, this->Tex.FetchExact(p));
      return;
    }
    const float p[3] = { static_cast<float>(Arith::ToDouble(this->Pos[0])),
      static_cast<float>(Arith::ToDouble(this->Pos[1])), static_cast<float>(Arith::ToDouble(this->Pos[2])) };
    this->A.SetDouble(this->U, this->Tex.Fetch(p));
    if (this->Tex.ScaleInShader)
    {
      this->A.Mul(this->Tmp, this->U, this->Scale);
      this->A.Add(this->U, this->Tmp, this->Bias);
    }
  }

  // in_croppingPlanes in texture space (CroppingInit): per plane
  // RN(RN(M_kk * plane) + M_k3), the other terms exact zeros and w = 1.
  void SetUpCropping(const GpuCropping& c)
  {
    this->Cropping = c.On;
    this->CropFlags = c.Flags;
    V scale = this->A.Make(), offset = this->A.Make();
    for (int j = 0; j < 6; ++j)
    {
      this->A.Init(this->CropPlanes[j]);
      this->A.SetDouble(scale, c.DatasetToTexture[j / 2][0]);
      this->A.SetDouble(offset, c.DatasetToTexture[j / 2][1]);
      this->A.SetDouble(this->Tmp, c.Planes[j]);
      this->A.Mul(this->Tmp, scale, this->Tmp);
      this->A.Add(this->CropPlanes[j], this->Tmp, offset);
    }
  }

  // computeRegion(croppingPlanesTexture, g_dataPos) and its flag: per axis
  // 1 below the lower plane, 2 from it to below the upper one, 3 from the
  // upper one on (0 for a NaN position); region c0 + 3 (c1 - 1) + 9 (c2 - 1).
  bool InCroppedRegion() const
  {
    int region = 0;
    for (int k = 0; k < 3; ++k)
    {
      const V& x = this->Pos[k];
      const V& lo = this->CropPlanes[2 * k];
      const V& hi = this->CropPlanes[2 * k + 1];
      int c = 0;
      if (!IsNan(x) && !IsNan(lo) && Arith::Cmp(x, lo) < 0)
      {
        c = 1;
      }
      else if (LessEqual(lo, x) && !IsNan(hi) && Arith::Cmp(x, hi) < 0)
      {
        c = 2;
      }
      else if (LessEqual(hi, x))
      {
        c = 3;
      }
      region += k == 0 ? c : (c - 1) * (k == 1 ? 3 : 9);
    }
    // in_croppingFlags[r] = bit r - 1 of the flags (r = 1..31), 0 otherwise.
    return region >= 1 && region <= 31 && ((this->CropFlags >> (region - 1)) & 1) != 0;
  }

  // The table's opacity at coordinate x, into Alpha.
  void LookupOpacity(const V& x)
  {
    double alpha;
    this->Tables.Lookup(Arith::ToDouble(x), &alpha);
    this->A.SetDouble(this->Alpha, alpha);
  }

  // g_srcColor = computeColor(x, Alpha), lit at the sample's position
  // when the shader lights (lit); g_srcColor.rgb *= g_srcColor.a: Src
  // receives the premultiplied colour.
  void PremultipliedColour(const V& x, bool lit)
  {
    double rgb[3];
    this->Tables.LookupColour(Arith::ToDouble(x), rgb);
    for (int c = 0; c < 3; ++c)
    {
      this->A.SetDouble(this->Colour[c], rgb[c]);
    }
    if (lit && this->Shader)
    {
      this->Shader->Light(this->Pos, this->Colour);
    }
    for (int c = 0; c < 3; ++c)
    {
      this->A.Mul(this->Src[c], this->Colour[c], this->Alpha);
    }
  }

  // g_fragColor = (1 - g_fragColor.a) * g_srcColor + g_fragColor.
  void BlendFrontToBack()
  {
    this->A.Sub(this->T, this->One, this->AccAlpha);
    for (int c = 0; c < 3; ++c)
    {
      this->A.Mul(this->Tmp, this->T, this->Src[c]);
      this->A.Add(this->Acc[c], this->Tmp, this->Acc[c]);
    }
    this->A.Mul(this->Tmp, this->T, this->Alpha);
    this->A.Add(this->AccAlpha, this->Tmp, this->AccAlpha);
  }

  // What the blend mode does with the sample U (first: g_currentT == 0).
  void Accumulate(bool first)
  {
    switch (this->Blend)
    {
      case BlendMode::Composite:
        this->LookupOpacity(this->U);
        if (Arith::Sign(this->Alpha) > 0) // the shader blends only samples with opacity above 0
        {
          this->PremultipliedColour(this->U, true);
          this->BlendFrontToBack();
        }
        break;
      case BlendMode::MaximumIntensity: // if (l_maxValue.w < scalar.x || l_firstValue)
        if (!this->HasExtreme || Arith::Cmp(this->Extreme, this->U) < 0)
        {
          Arith::Copy(this->Extreme, this->U);
        }
        this->HasExtreme = true;
        break;
      case BlendMode::MinimumIntensity: // if (l_minValue.w > scalar.x || l_firstValue)
        if (!this->HasExtreme || Arith::Cmp(this->Extreme, this->U) > 0)
        {
          Arith::Copy(this->Extreme, this->U);
        }
        this->HasExtreme = true;
        break;
      case BlendMode::AverageIntensity:
      {
        // intensity = lo + (hi - lo) * scalar.x, counted inside the range.
        this->A.Mul(this->Tmp, this->RangeWidth, this->U);
        this->A.Add(this->Intensity, this->RangeLo, this->Tmp);
        if (LessEqual(this->AverageLo, this->Intensity) && LessEqual(this->Intensity, this->AverageHi))
        {
          this->LookupOpacity(this->U);
          this->A.Mul(this->Tmp, this->Alpha, this->U);
          this->A.Add(this->Sum, this->Sum, this->Tmp);
          ++this->Counted;
        }
        break;
      }
      case BlendMode::Additive: // l_sumValue.x + opacity * scalar.x
        this->LookupOpacity(this->U);
        this->A.Mul(this->Tmp, this->Alpha, this->U);
        this->A.Add(this->Sum, this->Sum, this->Tmp);
        break;
      case BlendMode::Isosurface:
        this->CrossIsoValues(first);
        break;
    }
  }

  // The shader's iso-surface search: the first sample finds its interval
  // (findIsoSurfaceIndex), every later one crosses at most one iso-value,
  // which is classified and blended.
  void CrossIsoValues(bool first)
  {
    const int contours = static_cast<int>(this->Iso.size()) - 2;
    if (first)
    {
      int index = contours >> 1;
      while (index < contours + 1 && Arith::Cmp(this->U, this->Iso[index]) > 0)
      {
        ++index;
      }
      while (index > 0 && Arith::Cmp(this->U, this->Iso[index]) < 0)
      {
        --index;
      }
      this->IsoIndex = index;
      return;
    }
    this->IsoIndex = std::min(std::max(this->IsoIndex, 0), contours);
    const V* crossed = nullptr;
    if (Arith::Cmp(this->U, this->Iso[this->IsoIndex]) < 0)
    {
      crossed = &this->Iso[this->IsoIndex];
      --this->IsoIndex;
    }
    if (Arith::Cmp(this->U, this->Iso[this->IsoIndex + 1]) > 0)
    {
      crossed = &this->Iso[this->IsoIndex + 1];
      ++this->IsoIndex;
    }
    if (crossed)
    {
      this->LookupOpacity(*crossed);
      this->PremultipliedColour(*crossed, true);
      this->BlendFrontToBack();
    }
  }

  // The pixel (ShadingExit).
  void Finish(double rgba[4])
  {
    switch (this->Blend)
    {
      case BlendMode::Composite:
      case BlendMode::Isosurface:
        for (int c = 0; c < 3; ++c)
        {
          rgba[c] = Arith::ToDouble(this->Acc[c]);
        }
        rgba[3] = Arith::ToDouble(this->AccAlpha);
        return;
      case BlendMode::MaximumIntensity:
      case BlendMode::MinimumIntensity:
        // g_srcColor = computeColor(e, computeOpacity(e)); rgb * a, a.
        this->LookupOpacity(this->Extreme);
        this->PremultipliedColour(this->Extreme, false);
        for (int c = 0; c < 3; ++c)
        {
          rgba[c] = Arith::ToDouble(this->Src[c]);
        }
        rgba[3] = Arith::ToDouble(this->Alpha);
        return;
      case BlendMode::AverageIntensity:
        if (this->Counted == 0)
        {
          std::fill(rgba, rgba + 4, 0.0); // discard: the framebuffer keeps its background
          return;
        }
        this->A.SetDouble(this->Tmp, static_cast<double>(this->Counted));
        this->A.Div(this->Sum, this->Sum, this->Tmp);
        break;
      case BlendMode::Additive:
        break;
    }
    // clamp(x, 0.0, 1.0), then vec4(vec3(x), 1.0).
    const double g = Arith::ToDouble(this->Sum);
    const double clamped = IsNan(this->Sum) ? g : std::min(std::max(g, 0.0), 1.0);
    rgba[0] = rgba[1] = rgba[2] = clamped;
    rgba[3] = 1.0;
  }

  Arith A;
  const VolumeTexture& Tex;
  const FunctionTables& Tables;
  const BlendMode Blend;
  V Scale, Bias, Threshold, One, T, Alpha, AccAlpha, U, Tmp;
  V Pos[3], Step[3], Colour[3], Acc[3], Src[3];
  V Extreme, Sum, Intensity, RangeLo, RangeWidth, AverageLo, AverageHi;
  std::vector<V> Iso; // l_normValues
  std::unique_ptr<GpuShader<Arith>> Shader; // Shade on: the shader's lighting
  bool Cropping = false;
  int CropFlags = 0;
  V CropPlanes[6]; // croppingPlanesTexture
  bool HasExtreme = false; // !l_firstValue
  int IsoIndex = 0;
  long long Counted = 0;
  double TexMin[3], TexMax[3];
  int Dims[3];
};

template <class Arith>
long long RenderRows(const GpuJob& job, const VolumeTexture& tex, const VolumeTexture* exactTex,
  const FunctionTables& tables, const BoxRasterizer& box, std::atomic<int>& nextRow, double* rgba, long long* hits)
{
  GpuRayLoop<Arith> loop(
    job.Profile.RayLoop, tex, tables, job.Volume, job.Modes, job.Lighting, exactTex, job.Cropping);
  long long samples = 0;
  for (int j = nextRow++; j < job.Height; j = nextRow++)
  {
    for (int i = 0; i < job.Width; ++i)
    {
      // A pixel runs the loop where the rasterizer covers it with the box;
      // the ray (entry and step) is ours, also for a fragment our exact
      // intersection misses by a hair.
      RaySetup ray = job.Rays->Ray(i, j);
      if (box.Rasterized())
      {
        if (!box.Covered(i, j))
        {
          continue;
        }
        if (ray.Samples == 0)
        {
          ray = job.Rays->RayGrazingTheBox(i, j);
        }
      }
      double* px = rgba + 4 * (static_cast<size_t>(j) * job.Width + i);
      if (ray.Samples > 0)
      {
        double jitter = -1.0;
        if (!job.Jitter.empty())
        {
          const int n = job.JitterSize;
          const int x = ((i + job.WindowOffset[0]) % n + n) % n, y = ((j + job.WindowOffset[1]) % n + n) % n;
          jitter = job.Jitter[static_cast<size_t>(y) * n + x];
        }
        samples += loop.Integrate(ray, jitter, px);
        ++*hits;
      }
    }
  }
  return samples;
}

std::string CheckJob(const GpuJob& job)
{
  if (!job.Rays || !job.Volume.Values)
  {
    return "GPU emulation job is incomplete (rays or voxels missing)";
  }
  if (!job.Rays->Error().empty())
  {
    return job.Rays->Error();
  }
  if (job.Width < 1 || job.Height < 1)
  {
    return "image size must be at least 1 x 1";
  }
  for (int k = 0; k < 3; ++k)
  {
    if (job.Volume.Dimensions[k] < 1)
    {
      return "volume dimensions must be positive";
    }
  }
  if (job.Profile.Renderer != PipelineProfile::Family::VtkGpu)
  {
    return "profile '" + job.Profile.Name + "' is not a vtk-gpu profile";
  }
  if (job.Lighting.Shade && job.Lighting.Headlight && job.Lighting.Lights.empty())
  {
    return "the headlight model needs its light (its colours)";
  }
  if (job.Lighting.Shade && job.Profile.ExactShading && job.Lighting.Exact.Headlight && job.Lighting.Exact.Lights.empty())
  {
    return "the exact shading's headlight model needs its light (its colours)";
  }
  if (job.Profile.TableWidth < 0 && !job.Functions)
  {
    return "an exact table needs the transfer functions";
  }
  const std::string blend = BlendModeRefusal(job.Profile.Renderer, job.Modes.Blend);
  if (!blend.empty())
  {
    return "profile '" + job.Profile.Name + "': " + blend;
  }
  if (!job.Jitter.empty() &&
    (job.JitterSize < 1 || job.Jitter.size() != static_cast<size_t>(job.JitterSize) * job.JitterSize))
  {
    return "the jitter table must hold JitterSize^2 values";
  }
  return Validate(job.Profile.RayLoop);
}
} // namespace

int VtkGpuTableWidth(int estimate, int maxTexture)
{
  int ideal = 1;
  while (ideal < estimate && ideal < (1 << 30))
  {
    ideal <<= 1;
  }
  return maxTexture >= ideal ? std::max(1024, ideal) : maxTexture;
}

VolumeStorage ResolveStorage(VolumeStorage s, ScalarKind kind)
{
  if (s != VolumeStorage::Native)
  {
    return s;
  }
  switch (kind)
  {
    case ScalarKind::UInt8: return VolumeStorage::Unorm8;
    case ScalarKind::Int8: return VolumeStorage::Snorm8;
    case ScalarKind::UInt16: return VolumeStorage::Unorm16;
    case ScalarKind::Int16: return VolumeStorage::Snorm16;
    default: return VolumeStorage::Fp32;
  }
}

TextureFilter ResolveFilter(TextureFilter f, VolumeStorage resolved)
{
  if (resolved == VolumeStorage::Exact)
  {
    return TextureFilter::Exact;
  }
  if (f == TextureFilter::Native || f == TextureFilter::Exact)
  {
    return resolved == VolumeStorage::Unorm8 ? TextureFilter::Unorm8Integer : TextureFilter::FloatFused;
  }
  return f;
}

std::string RenderGpuImage(const GpuJob& job, double* rgba, GpuStatistics* stats)
{
  GpuStatistics local;
  GpuStatistics& st = stats ? *stats : local;
  st = GpuStatistics();
  std::string err = CheckJob(job);
  if (!err.empty())
  {
    return err;
  }
  const auto t0 = std::chrono::steady_clock::now();
  st.Storage = ResolveStorage(job.Profile.Storage, job.Volume.Kind);
  st.Filter = ResolveFilter(job.Profile.Filter, st.Storage);
  const RayModes& modes = job.Modes;
  VolumeTexture tex;
  err = tex.Build(job.Volume.Values, job.Volume.Dimensions, job.Volume.Kind, job.Volume.Range, st.Storage, st.Filter,
    modes.Interpolation);
  // The profile's exact shading reads the voxels' exact interpolation.
  VolumeTexture exact;
  const bool exactShading = job.Lighting.Shade && job.Profile.ExactShading;
  if (err.empty() && exactShading)
  {
    err = exact.Build(job.Volume.Values, job.Volume.Dimensions, job.Volume.Kind, job.Volume.Range,
      VolumeStorage::Exact, TextureFilter::Exact, modes.Interpolation);
  }
  const VolumeTexture* exactTex = exactShading ? &exact : nullptr;
  FunctionTables tables;
  if (err.empty())
  {
    err = tables.Build(job.Tables.Opacity, job.Tables.Colour, job.Profile.TableWidth < 0 ? job.Functions : nullptr,
      job.SampleDistance, job.UnitDistance, job.Volume.Range, modes.Blend, modes.Interpolation);
  }
  if (!err.empty())
  {
    return err;
  }
  const size_t pixels = static_cast<size_t>(job.Width) * job.Height;
  std::fill(rgba, rgba + 4 * pixels, 0.0);
  if (modes.Blend == BlendMode::Isosurface && modes.IsoValues.empty())
  {
    // vtkOpenGLGPUVolumeRayCastMapper::GPURender returns before drawing.
    st.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return std::string();
  }
  const NumberFormat& f = job.Profile.RayLoop;
  const bool mpfr = job.UseMpfr || FastFormat(f).Kind() == Kernel::Mpfr;
  const int threads = std::max(1, std::min(ResolveThreadCount(job.Threads), job.Height));
  const BoxRasterizer box(*job.Rays);
  std::atomic<int> nextRow(0);
  std::atomic<long long> samples(0), hits(0);
  RunOnThreads(threads, [&](int) {
    MpfrExponentScope scope(f);
    long long h = 0;
    // The kernel fixed at compile time where it can be (fp32, the GPU's
    // case, and fp64): the same bits as the run-time dispatch, faster.
    const Kernel kind = FastFormat(f).Kind();
    long long s = 0;
    if (mpfr)
    {
      s = RenderRows<integrator::MpfrArith>(job, tex, exactTex, tables, box, nextRow, rgba, &h);
    }
    else if (kind == Kernel::NativeFloat)
    {
      s = RenderRows<integrator::FastArith<Kernel::NativeFloat>>(job, tex, exactTex, tables, box, nextRow, rgba, &h);
    }
    else if (kind == Kernel::NativeDouble)
    {
      s = RenderRows<integrator::FastArith<Kernel::NativeDouble>>(job, tex, exactTex, tables, box, nextRow, rgba, &h);
    }
    else
    {
      s = RenderRows<integrator::FastArith<AnyKernel>>(job, tex, exactTex, tables, box, nextRow, rgba, &h);
    }
    samples += s;
    hits += h;
  });
  if (job.Profile.OutputBits == 8)
  {
    QuantizeFramebuffer8(rgba, pixels);
  }
  st.Samples = samples;
  st.RaysHit = hits;
  st.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return std::string();
}

} // namespace pipeline
} // namespace pdvr
