#include "GpuTexturing.h"

#include "FastArithmetic.h"
#include "NumberFormat.h"
#include "TextureFilter.h"

#include <algorithm>
#include <cmath>

namespace pdvr
{
namespace pipeline
{
namespace
{
// VTK's per-type scale of integer textures (vtkVolumeTexture::GetScaleAndBias):
// 1/256, 1/128, ... while GL normalizes by 255, 127, ...: the
// transfer-function coordinate of an 8-bit value v is (256 v / 255 - lo) /
// (hi - lo), a mismatch the emulation keeps.
void VtkScale(ScalarKind kind, bool native, double* scale, double* bias)
{
  *scale = 1.0;
  *bias = 0.0;
  if (!native)
  {
    return;
  }
  switch (kind)
  {
    case ScalarKind::UInt8: *scale = 1.0 / 256.0; break;
    case ScalarKind::Int8: *scale = 2.0 / 256.0; *bias = -1.0 - (-128.0) * *scale; break;
    case ScalarKind::UInt16: *scale = 1.0 / 65536.0; break;
    case ScalarKind::Int16: *scale = 2.0 / 65536.0; *bias = -1.0 - (-32768.0) * *scale; break;
    default: break;
  }
}

bool IsNative(ScalarKind kind, VolumeStorage s)
{
  return (kind == ScalarKind::UInt8 && s == VolumeStorage::Unorm8) ||
    (kind == ScalarKind::Int8 && s == VolumeStorage::Snorm8) ||
    (kind == ScalarKind::UInt16 && s == VolumeStorage::Unorm16) ||
    (kind == ScalarKind::Int16 && s == VolumeStorage::Snorm16) ||
    (kind == ScalarKind::Float32 && s == VolumeStorage::Fp32);
}

// An integer texel k of a normalized format, as the float the shader reads.
float UnormTexel(double k, float inverse) { return static_cast<float>(k) * inverse; }
float SnormTexel(double k, float inverse) { return std::max(static_cast<float>(k) * inverse, -1.0f); }

// One axis of llvmpipe's 8-bit linear filter: the coordinate in 8.8 fixed
// point (rounded to nearest even), half a texel subtracted; the cell and the
// 8-bit weight, clamped to the edge.
void Axis8(float p, int n, int* i0, int* i1, int* w)
{
  float s = p * static_cast<float>(n * 256);
  s = std::min(std::max(s, -1.0e9f), 1.0e9f);
  const int si = static_cast<int>(std::nearbyint(s)) - 128;
  const int c0 = si >> 8; // floor
  *w = si & 255;
  if (c0 < 0)
  {
    *i0 = *i1 = 0;
  }
  else if (c0 >= n - 1)
  {
    *i0 = *i1 = n - 1;
  }
  else
  {
    *i0 = c0;
    *i1 = c0 + 1;
  }
}

int Lerp8(int w, int a, int b)
{
  return (a + ((w * (b - a) + 128) >> 8)) & 255;
}

// A lookup into one row of a W x 1 float texture: linear (the y weight is
// 0: the y lerp returns the row itself) or nearest.
float TableLookup(const float* table, int width, int stride, double u, SampleInterpolation interpolation)
{
  if (interpolation == SampleInterpolation::Nearest)
  {
    return table[stride * NearestTexel(static_cast<float>(u), width)];
  }
  int i0, i1;
  float w;
  LinearTexel(static_cast<float>(u), width, &i0, &i1, &w);
  return LerpTexel(w, table[stride * i0], table[stride * i1]);
}
} // namespace

std::string VolumeTexture::Build(const double* values, const int dims[3], ScalarKind kind,
  const double range[2], VolumeStorage storage, TextureFilter filter, SampleInterpolation interpolation)
{
  this->Filter = filter;
  this->Interpolation = interpolation;
  for (int k = 0; k < 3; ++k)
  {
    this->N[k] = dims[k];
  }
  const size_t n = static_cast<size_t>(dims[0]) * dims[1] * dims[2];
  this->Lo = range[0];
  this->Hi = range[1];
  if (storage == VolumeStorage::Exact)
  {
    this->Doubles.assign(values, values + n);
    this->ScaleInShader = false;
    return std::string();
  }
  const bool native = IsNative(kind, storage);
  double glScale, glBias;
  VtkScale(kind, native, &glScale, &glBias);
  // vtkVolumeTexture: the range cached as float, scale and bias in binary64
  // stored as float.
  const double g0 = static_cast<double>(static_cast<float>(range[0])) * glScale + glBias;
  double g1 = static_cast<double>(static_cast<float>(range[1])) * glScale + glBias;
  if (g1 == g0)
  {
    g1 = g0 + 1e-6;
  }
  this->Scale = static_cast<float>(1.0 / (g1 - g0));
  this->Bias = static_cast<float>(0.0 - g0 * static_cast<double>(this->Scale));
  this->ScaleInShader = native;
  if (filter == TextureFilter::Unorm8Integer)
  {
    if (storage != VolumeStorage::Unorm8)
    {
      return "the unorm8-integer filter needs unorm8 storage";
    }
    this->Bytes.resize(n);
  }
  else
  {
    this->Floats.resize(n);
  }
  NumberFormat half;
  FormatByName("fp16", &half);
  FastFormat toHalf(half);
  for (size_t i = 0; i < n; ++i)
  {
    const double v = values[i];
    // Native storage keeps the value; otherwise the CPU normalizes it as VTK
    // does for large types (binary64 with the float scale and bias).
    const double t = native ? v : v * static_cast<double>(this->Scale) + static_cast<double>(this->Bias);
    double k = 0.0;
    float texel = 0.0f;
    switch (storage)
    {
      case VolumeStorage::Unorm8:
        k = native ? v : std::nearbyint(std::min(1.0, std::max(0.0, t)) * 255.0);
        if (!(k >= 0.0 && k <= 255.0 && k == std::floor(k)))
        {
          return "unorm8 storage needs 8-bit unsigned values (voxel " + std::to_string(i) + ")";
        }
        texel = UnormTexel(k, 1.0f / 255.0f);
        break;
      case VolumeStorage::Snorm8:
        k = native ? v : std::nearbyint(std::min(1.0, std::max(-1.0, t)) * 127.0);
        texel = SnormTexel(k, 1.0f / 127.0f);
        break;
      case VolumeStorage::Unorm16:
        k = native ? v : std::nearbyint(std::min(1.0, std::max(0.0, t)) * 65535.0);
        texel = UnormTexel(k, 1.0f / 65535.0f);
        break;
      case VolumeStorage::Snorm16:
        k = native ? v : std::nearbyint(std::min(1.0, std::max(-1.0, t)) * 32767.0);
        texel = SnormTexel(k, 1.0f / 32767.0f);
        break;
      case VolumeStorage::Fp16: texel = static_cast<float>(toHalf.Set(t)); break;
      default: texel = static_cast<float>(t); break;
    }
    if (filter == TextureFilter::Unorm8Integer)
    {
      this->Bytes[i] = static_cast<std::uint8_t>(k);
    }
    else
    {
      this->Floats[i] = texel;
    }
  }
  return std::string();
}

double VolumeTexture::Fetch(const float p[3]) const
{
  if (this->Interpolation == SampleInterpolation::Nearest)
  {
    return this->FetchNearest(p);
  }
  return this->Filter == TextureFilter::Unorm8Integer ? this->FetchInteger8(p) : this->FetchFloat(p);
}

// One texel per axis, read as the linear path reads its texels: an 8-bit
// texel k as (float)k * (float)(1/255) (lp_build_unsigned_norm_to_float),
// any other as stored.
double VolumeTexture::FetchNearest(const float p[3]) const
{
  const size_t nx = static_cast<size_t>(this->N[0]), nxy = nx * this->N[1];
  const size_t index = NearestTexel(p[0], this->N[0]) + nx * NearestTexel(p[1], this->N[1]) +
    nxy * NearestTexel(p[2], this->N[2]);
  if (this->Filter == TextureFilter::Unorm8Integer)
  {
    return static_cast<float>(this->Bytes[index]) * static_cast<float>(1.0 / 255.0);
  }
  return this->Floats[index];
}

double VolumeTexture::FetchInteger8(const float p[3]) const
{
  int i0[3], i1[3], w[3];
  for (int k = 0; k < 3; ++k)
  {
    Axis8(p[k], this->N[k], &i0[k], &i1[k], &w[k]);
  }
  const size_t nx = static_cast<size_t>(this->N[0]), nxy = nx * this->N[1];
  auto at = [&](int x, int y, int z) { return static_cast<int>(this->Bytes[x + nx * y + nxy * z]); };
  int yz[4];
  for (int c = 0; c < 4; ++c)
  {
    const int y = (c & 1) ? i1[1] : i0[1], z = (c & 2) ? i1[2] : i0[2];
    yz[c] = Lerp8(w[0], at(i0[0], y, z), at(i1[0], y, z));
  }
  const int z0 = Lerp8(w[1], yz[0], yz[1]);
  const int z1 = Lerp8(w[1], yz[2], yz[3]);
  const int v = Lerp8(w[2], z0, z1);
  return static_cast<float>(v) * static_cast<float>(1.0 / 255.0);
}

double VolumeTexture::FetchFloat(const float p[3]) const
{
  int i0[3], i1[3];
  float w[3];
  for (int k = 0; k < 3; ++k)
  {
    LinearTexel(p[k], this->N[k], &i0[k], &i1[k], &w[k]);
  }
  const size_t nx = static_cast<size_t>(this->N[0]), nxy = nx * this->N[1];
  auto at = [&](int x, int y, int z) { return this->Floats[x + nx * y + nxy * z]; };
  float yz[4];
  for (int c = 0; c < 4; ++c)
  {
    const int y = (c & 1) ? i1[1] : i0[1], z = (c & 2) ? i1[2] : i0[2];
    yz[c] = LerpTexel(w[0], at(i0[0], y, z), at(i1[0], y, z));
  }
  return LerpTexel(w[2], LerpTexel(w[1], yz[0], yz[1]), LerpTexel(w[1], yz[2], yz[3]));
}

double VolumeTexture::FetchExact(const double p[3]) const
{
  const double span = this->Hi > this->Lo ? this->Hi - this->Lo : 1.0;
  const size_t nx = static_cast<size_t>(this->N[0]), nxy = nx * this->N[1];
  if (this->Interpolation == SampleInterpolation::Nearest)
  {
    size_t index = 0;
    for (int k = 0; k < 3; ++k)
    {
      const double c = std::floor(p[k] * this->N[k]);
      const size_t i = static_cast<size_t>(std::min(std::max(c, 0.0), static_cast<double>(this->N[k] - 1)));
      index += (k == 0 ? 1 : k == 1 ? nx : nxy) * i;
    }
    return (this->Doubles[index] - this->Lo) / span;
  }
  int i0[3], i1[3];
  double f[3];
  for (int k = 0; k < 3; ++k)
  {
    const int n = this->N[k];
    const double x = std::min(std::max(p[k] * n - 0.5, 0.0), static_cast<double>(n - 1));
    i0[k] = std::min(static_cast<int>(std::floor(x)), std::max(n - 2, 0));
    i1[k] = std::min(i0[k] + 1, n - 1);
    f[k] = x - i0[k];
  }
  auto at = [&](int x, int y, int z) { return this->Doubles[x + nx * y + nxy * z]; };
  auto lerp = [](double w, double a, double b) { return a + w * (b - a); };
  double yz[4];
  for (int c = 0; c < 4; ++c)
  {
    const int y = (c & 1) ? i1[1] : i0[1], z = (c & 2) ? i1[2] : i0[2];
    yz[c] = lerp(f[0], at(i0[0], y, z), at(i1[0], y, z));
  }
  const double v = lerp(f[2], lerp(f[1], yz[0], yz[1]), lerp(f[1], yz[2], yz[3]));
  return (v - this->Lo) / span;
}

std::string FunctionTables::Build(const std::vector<float>& opacity, const std::vector<float>& colour,
  const TransferFunctions* exact, double sampleDistance, double unitDistance, const double range[2],
  BlendMode blend, SampleInterpolation interpolation)
{
  if (!(sampleDistance > 0.0) || !(unitDistance > 0.0) || !std::isfinite(sampleDistance / unitDistance))
  {
    return "sample distance and scalar opacity unit distance must be positive";
  }
  this->Factor = sampleDistance / unitDistance;
  this->Blend = blend;
  this->Interpolation = interpolation;
  this->Lo = range[0];
  this->Hi = range[1];
  this->ExactFunctions = exact != nullptr;
  this->Functions = exact;
  if (exact)
  {
    if (exact->Colour.size() != 3)
    {
      return "the exact table needs an RGB colour function";
    }
    return Validate(*exact);
  }
  if (opacity.size() < 1 || colour.size() < 3 || colour.size() % 3 != 0)
  {
    return "transfer-function tables are empty or the colour table is not RGB";
  }
  this->Opacity = opacity;
  this->Colour = colour;
  // vtkOpenGLVolumeOpacityTable::InternalUpdate: adjusted in binary64 and
  // stored as float, entries at or below 0.0001 left as they are.
  if (blend == BlendMode::Composite || blend == BlendMode::Additive)
  {
    for (float& a : this->Opacity)
    {
      if (a > 0.0001f)
      {
        a = static_cast<float>(this->Adjust(static_cast<double>(a)));
      }
    }
  }
  return std::string();
}

// The opacity of one step for the blend mode (binary64): Composite's
// correction, Additive's scaling, or none.
double FunctionTables::Adjust(double alpha) const
{
  switch (this->Blend)
  {
    case BlendMode::Composite: return 1.0 - std::pow(1.0 - alpha, this->Factor);
    case BlendMode::Additive: return alpha * this->Factor;
    default: return alpha;
  }
}

void FunctionTables::Lookup(double u, double* alpha) const
{
  if (this->ExactFunctions)
  {
    *alpha = this->Adjust(this->Functions->Opacity.Evaluate(this->Lo + u * (this->Hi - this->Lo)));
    return;
  }
  *alpha = TableLookup(this->Opacity.data(), static_cast<int>(this->Opacity.size()), 1, u, this->Interpolation);
}

void FunctionTables::LookupColour(double u, double rgb[3]) const
{
  for (int c = 0; c < 3; ++c)
  {
    const double v = this->ExactFunctions
      ? this->Functions->Colour[c].Evaluate(this->Lo + u * (this->Hi - this->Lo))
      : TableLookup(this->Colour.data() + c, static_cast<int>(this->Colour.size() / 3), 3, u, this->Interpolation);
    rgb[c] = std::min(1.0, std::max(0.0, v));
  }
}

} // namespace pipeline
} // namespace pdvr
