#include "GpuRayCaster.h"

#include "GpuTexturing.h"
#include "ImageOutput.h"
#include "IntegratorArithmetic.h"
#include "MpfrArithmetic.h"
#include "WorkerThreads.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>

namespace pdvr
{
namespace pipeline
{
namespace
{
// The GLSL ray loop of one pixel in the ray loop's format (Arith: the fast
// kernels or MPFR, the same bits): positions in texture coordinates
// stepped incrementally, the scale and bias, the premultiplication and the
// front-to-back blend, each operation rounded once.
template <class Arith>
class GpuRayLoop
{
public:
  using V = typename Arith::Value;
  GpuRayLoop(const NumberFormat& f, const VolumeTexture& tex, const FunctionTables& tables, const int dims[3])
    : A(f)
    , Tex(tex)
    , Tables(tables)
  {
    for (V* v : { &Scale, &Bias, &Threshold, &One, &T, &Alpha, &AccAlpha, &U, &Tmp })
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
      const float n = static_cast<float>(dims[k]);
      const float lo = 0.5f / n;
      const float range = (n - 0.5f) / n - lo;
      this->TexMin[k] = lo;
      this->TexMax[k] = static_cast<double>(static_cast<float>(static_cast<double>(range) + lo));
      this->Dims[k] = dims[k];
    }
    this->A.SetDouble(this->Scale, tex.Scale);
    this->A.SetDouble(this->Bias, tex.Bias);
    // GLSL's constant 1.0 - 1.0 / 255.0, folded in float.
    this->A.SetDouble(this->Threshold, static_cast<double>(1.0f - 1.0f / 255.0f));
    Arith::SetOne(this->One);
  }

  // One ray: rgba receives the blended colour and opacity (premultiplied).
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
    long long samples = 0;
    for (;;)
    {
      ++samples;
      this->Sample();
      bool outside = false;
      for (int k = 0; k < 3; ++k)
      {
        this->A.Add(this->Pos[k], this->Pos[k], this->Step[k]);
        const double p = Arith::ToDouble(this->Pos[k]), d = ray.Step[k];
        outside = outside || (d > 0.0 && p > this->TexMax[k]) || (d < 0.0 && p < this->TexMin[k]);
      }
      if (outside || Arith::Cmp(this->AccAlpha, this->Threshold) > 0 || samples >= MaxSamplesPerRay)
      {
        break;
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      rgba[k] = Arith::ToDouble(this->Acc[k]);
    }
    rgba[3] = Arith::ToDouble(this->AccAlpha);
    return samples;
  }

private:
  void Sample()
  {
    if (this->Tex.Exact())
    {
      const double p[3] = { Arith::ToDouble(this->Pos[0]), Arith::ToDouble(this->Pos[1]),
        Arith::ToDouble(this->Pos[2]) };
      this->A.SetDouble(this->U, this->Tex.FetchExact(p));
    }
    else
    {
      const float p[3] = { static_cast<float>(Arith::ToDouble(this->Pos[0])),
        static_cast<float>(Arith::ToDouble(this->Pos[1])), static_cast<float>(Arith::ToDouble(this->Pos[2])) };
      this->A.SetDouble(this->U, this->Tex.Fetch(p));
      if (this->Tex.ScaleInShader)
      {
        this->A.Mul(this->Tmp, this->U, this->Scale);
        this->A.Add(this->U, this->Tmp, this->Bias);
      }
    }
    const double u = Arith::ToDouble(this->U);
    double alpha;
    this->Tables.Lookup(u, &alpha);
    this->A.SetDouble(this->Alpha, alpha);
    if (!(Arith::Sign(this->Alpha) > 0))
    {
      return; // the shader blends only samples with opacity above 0
    }
    double rgb[3];
    this->Tables.LookupColour(u, rgb);
    this->A.Sub(this->T, this->One, this->AccAlpha);
    for (int c = 0; c < 3; ++c)
    {
      this->A.SetDouble(this->Colour[c], rgb[c]);
      this->A.Mul(this->Src[c], this->Colour[c], this->Alpha);
      this->A.Mul(this->Tmp, this->T, this->Src[c]);
      this->A.Add(this->Acc[c], this->Tmp, this->Acc[c]);
    }
    this->A.Mul(this->Tmp, this->T, this->Alpha);
    this->A.Add(this->AccAlpha, this->Tmp, this->AccAlpha);
  }

  Arith A;
  const VolumeTexture& Tex;
  const FunctionTables& Tables;
  V Scale, Bias, Threshold, One, T, Alpha, AccAlpha, U, Tmp;
  V Pos[3], Step[3], Colour[3], Acc[3], Src[3];
  double TexMin[3], TexMax[3];
  int Dims[3];
};

template <class Arith>
long long RenderRows(const GpuJob& job, const VolumeTexture& tex, const FunctionTables& tables,
  std::atomic<int>& nextRow, double* rgba, long long* hits)
{
  GpuRayLoop<Arith> loop(job.Profile.RayLoop, tex, tables, job.Volume.Dimensions);
  long long samples = 0;
  for (int j = nextRow++; j < job.Height; j = nextRow++)
  {
    for (int i = 0; i < job.Width; ++i)
    {
      const RaySetup ray = job.Rays->Ray(i, j);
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
  VolumeTexture tex;
  err = tex.Build(job.Volume.Values, job.Volume.Dimensions, job.Volume.Kind, job.Volume.Range, st.Storage, st.Filter);
  FunctionTables tables;
  if (err.empty())
  {
    err = tables.Build(job.Tables.Opacity, job.Tables.Colour, job.Profile.TableWidth < 0 ? job.Functions : nullptr,
      job.SampleDistance, job.UnitDistance, job.Volume.Range);
  }
  if (!err.empty())
  {
    return err;
  }
  const size_t pixels = static_cast<size_t>(job.Width) * job.Height;
  std::fill(rgba, rgba + 4 * pixels, 0.0);
  const NumberFormat& f = job.Profile.RayLoop;
  const bool mpfr = job.UseMpfr || FastFormat(f).Kind() == Kernel::Mpfr;
  const int threads = std::max(1, std::min(ResolveThreadCount(job.Threads), job.Height));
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
      s = RenderRows<integrator::MpfrArith>(job, tex, tables, nextRow, rgba, &h);
    }
    else if (kind == Kernel::NativeFloat)
    {
      s = RenderRows<integrator::FastArith<Kernel::NativeFloat>>(job, tex, tables, nextRow, rgba, &h);
    }
    else if (kind == Kernel::NativeDouble)
    {
      s = RenderRows<integrator::FastArith<Kernel::NativeDouble>>(job, tex, tables, nextRow, rgba, &h);
    }
    else
    {
      s = RenderRows<integrator::FastArith<AnyKernel>>(job, tex, tables, nextRow, rgba, &h);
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
