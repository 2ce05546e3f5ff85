#include "GpuRayCaster.h"

#include "BoxRasterizer.h"
#include "GpuTexturing.h"
#include "ImageOutput.h"
#include "IntegratorArithmetic.h"
#include "MpfrArithmetic.h"
#include "WorkerThreads.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <vector>

namespace pdvr
{
namespace pipeline
{
namespace
{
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
    const RayModes& modes)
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
    long long samples = 0;
    for (;;)
    {
      this->Fetch();
      this->Accumulate(samples == 0);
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

  // The table's opacity at coordinate x, into Alpha.
  void LookupOpacity(const V& x)
  {
    double alpha;
    this->Tables.Lookup(Arith::ToDouble(x), &alpha);
    this->A.SetDouble(this->Alpha, alpha);
  }

  // g_srcColor = computeColor(x, Alpha); g_srcColor.rgb *= g_srcColor.a:
  // Src receives the premultiplied colour.
  void PremultipliedColour(const V& x)
  {
    double rgb[3];
    this->Tables.LookupColour(Arith::ToDouble(x), rgb);
    for (int c = 0; c < 3; ++c)
    {
      this->A.SetDouble(this->Colour[c], rgb[c]);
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
          this->PremultipliedColour(this->U);
          this->BlendFrontToBack();
        }
        break;
      case BlendMode::MaximumIntensity: // if (l_maxValue.w < scalar.x || l_firstValue)
        if (first || Arith::Cmp(this->Extreme, this->U) < 0)
        {
          Arith::Copy(this->Extreme, this->U);
        }
        break;
      case BlendMode::MinimumIntensity: // if (l_minValue.w > scalar.x || l_firstValue)
        if (first || Arith::Cmp(this->Extreme, this->U) > 0)
        {
          Arith::Copy(this->Extreme, this->U);
        }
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
      this->PremultipliedColour(*crossed);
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
        this->PremultipliedColour(this->Extreme);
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
  int IsoIndex = 0;
  long long Counted = 0;
  double TexMin[3], TexMax[3];
  int Dims[3];
};

template <class Arith>
long long RenderRows(const GpuJob& job, const VolumeTexture& tex, const FunctionTables& tables,
  const BoxRasterizer& box, std::atomic<int>& nextRow, double* rgba, long long* hits)
{
  GpuRayLoop<Arith> loop(job.Profile.RayLoop, tex, tables, job.Volume, job.Modes);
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
      s = RenderRows<integrator::MpfrArith>(job, tex, tables, box, nextRow, rgba, &h);
    }
    else if (kind == Kernel::NativeFloat)
    {
      s = RenderRows<integrator::FastArith<Kernel::NativeFloat>>(job, tex, tables, box, nextRow, rgba, &h);
    }
    else if (kind == Kernel::NativeDouble)
    {
      s = RenderRows<integrator::FastArith<Kernel::NativeDouble>>(job, tex, tables, box, nextRow, rgba, &h);
    }
    else
    {
      s = RenderRows<integrator::FastArith<AnyKernel>>(job, tex, tables, box, nextRow, rgba, &h);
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
