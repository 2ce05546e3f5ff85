#include "RayCastRenderer.h"
#include "NumberText.h"

#include "MpfrArithmetic.h"
#include "WorkerThreads.h"

#include <algorithm>
#include <cmath>
#include <atomic>
#include <chrono>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

namespace pdvr
{

namespace
{
// Everything PrepareScene's result depends on, exactly (doubles in hex).
std::string PreparationKey(const RenderJob& job)
{
  TextStream k;
  k << std::hexfloat << job.Volume.Values << ' ' << static_cast<int>(job.Volume.Type) << ' ' << job.VolumeVersion;
  for (int d : job.Volume.Dimensions)
  {
    k << ' ' << d;
  }
  for (const NumberFormat& f : job.Settings.Formats.Formats)
  {
    k << " f" << f.Precision << ',' << f.EMin << ',' << f.EMax << ',' << f.Subnormals;
  }
  k << " b" << static_cast<int>(job.Settings.Arithmetic) << " s" << job.Settings.EmptySpaceSkipping << " v"
    << job.Settings.Vectorized << " i" << static_cast<int>(job.Settings.Interpolation) << " m"
    << static_cast<int>(job.Settings.Blend) << " l" << job.Settings.Lighting.Shade;
  auto nodes = [&k](const PiecewiseLinear& f) {
    k << " |";
    for (size_t j = 0; j < f.X.size(); ++j)
    {
      k << ' ' << f.X[j] << ':' << f.Y[j];
    }
  };
  nodes(job.Functions->Opacity);
  for (const auto& c : job.Functions->Colour)
  {
    nodes(c);
  }
  return k.str();
}
} // namespace

std::string RenderImage(const RenderJob& job, double* rgba, RenderStatistics* stats)
{
  RenderStatistics local;
  RenderStatistics& st = stats ? *stats : local;
  st = RenderStatistics();
  if (!job.Rays || !job.Functions || !rgba)
  {
    return "render job is incomplete (rays, transfer functions or output missing)";
  }
  if (!job.Rays->Error().empty())
  {
    return job.Rays->Error();
  }
  std::string err = Validate(job.Settings.Formats);
  if (err.empty())
  {
    err = Validate(*job.Functions);
  }
  if (!err.empty())
  {
    return err;
  }
  if (!job.Volume.Values)
  {
    return "volume has no values";
  }
  if (!(job.Settings.CorrectionNumerator > 0.0) || !(job.Settings.CorrectionDenominator > 0.0))
  {
    return "opacity-correction distances must be positive";
  }
  const size_t pixels = static_cast<size_t>(job.Width) * static_cast<size_t>(job.Height);
  std::fill(rgba, rgba + 4 * pixels, 0.0);

  const int threads = std::max(1, std::min(ResolveThreadCount(job.Threads), job.Height));

  const auto t0 = std::chrono::steady_clock::now();
  std::shared_ptr<PreparedScene> prepared;
  const std::string key = job.Cache ? PreparationKey(job) : std::string();
  if (job.Cache && job.Cache->Scene && job.Cache->Key == key)
  {
    prepared = job.Cache->Scene;
    st.PreparedFromCache = true;
  }
  else
  {
    prepared = std::make_shared<PreparedScene>();
    err = PrepareScene(job.Volume, *job.Functions, job.Settings, prepared.get(), threads);
    if (!err.empty())
    {
      return err;
    }
    if (job.Cache)
    {
      job.Cache->Key = key;
      job.Cache->Scene = prepared;
    }
  }
  const PreparedScene& scene = *prepared;
  st.Chosen = scene.Chosen;
  st.Kernels = scene.Kernels;
  st.TransparentBlocks = scene.TransparentBlocks;
  st.PrepareSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  st.Threads = threads;

  // The image is integrated in tiles of TileEdge^2 pixels: a tile's rays
  // pass through a narrow beam of the volume, whose voxels stay in the
  // thread's caches for all of them (a row's rays would cross the whole
  // volume). Pixels are independent, so the tiling does not change a bit.
  constexpr int TileEdge = 16;
  const int tilesX = (job.Width + TileEdge - 1) / TileEdge;
  const int tilesY = (job.Height + TileEdge - 1) / TileEdge;
  const int tiles = tilesX * tilesY;
  std::atomic<int> nextTile(0);
  std::atomic<int> tilesDone(0);
  std::atomic<bool> stop(false);
  std::atomic<long long> samples(0), skipped(0), fallbacks(0), hits(0);
  std::atomic<long long> batchesRedone(0);
  std::atomic<long long> powLanes(0), powLanesDeclined(0);
  std::atomic<const char*> lanes(nullptr);
  std::mutex errorMutex;
  std::string rayError;

  // Each thread sets MPFR's exponent range (per thread in MPFR) before it
  // creates any number, and owns its integrator.
  auto work = [&](bool caller) {
    MpfrExponentScope scope(job.Settings.Formats);
    std::unique_ptr<RayIntegrator> integrator =
      MakeRayIntegrator(scene, *job.Functions, job.Settings);
    long long myHits = 0;
    std::vector<RaySetup> tileRays(TileEdge * TileEdge);
    std::vector<double> tileRgba(4 * TileEdge * TileEdge);
    while (!stop.load(std::memory_order_relaxed))
    {
      const int t = nextTile.fetch_add(1);
      if (t >= tiles)
      {
        break;
      }
      const int i0 = (t % tilesX) * TileEdge, j0 = (t / tilesX) * TileEdge;
      const int w = std::min(TileEdge, job.Width - i0), h = std::min(TileEdge, job.Height - j0);
      bool tileOk = true;
      for (int jj = 0; jj < h && tileOk; ++jj)
      {
        for (int ii = 0; ii < w; ++ii)
        {
          RaySetup& ray = tileRays[jj * w + ii];
          ray = job.Rays->Ray(i0 + ii, j0 + jj);
          if (ray.Samples < 0)
          {
            std::lock_guard<std::mutex> lock(errorMutex);
            TextStream msg;
            msg << "ray through pixel (" << i0 + ii << ", " << j0 + jj << ") needs more than "
                << MaxSamplesPerRay << " samples: move the camera closer or lower s";
            rayError = msg.str();
            stop = true;
            tileOk = false;
            break;
          }
          myHits += ray.Samples > 0;
        }
      }
      if (!tileOk)
      {
        break;
      }
      integrator->IntegrateRays(tileRays.data(), w * h, tileRgba.data());
      for (int jj = 0; jj < h; ++jj)
      {
        std::copy(tileRgba.begin() + 4 * jj * w, tileRgba.begin() + 4 * (jj + 1) * w,
          rgba + 4 * (static_cast<size_t>(j0 + jj) * job.Width + i0));
      }
      const int done = tilesDone.fetch_add(1) + 1;
      if (caller)
      {
        if (job.AbortCheck && job.AbortCheck())
        {
          stop = true;
        }
        if (job.Progress)
        {
          job.Progress(static_cast<double>(done) / tiles);
        }
      }
    }
    samples += integrator->SamplesTaken();
    skipped += integrator->SamplesSkipped();
    fallbacks += integrator->Fallbacks();
    batchesRedone += integrator->BatchesRedone();
    powLanes += integrator->PowLanes();
    powLanesDeclined += integrator->PowLanesDeclined();
    if (integrator->Lanes())
    {
      lanes = integrator->Lanes(); // every thread's integrator is the same kind
    }
    hits += myHits;
  };

  RunOnThreads(threads, [&work](int index) { work(index == 0); });
  const auto t1 = std::chrono::steady_clock::now();
  st.Seconds = std::chrono::duration<double>(t1 - t0).count();
  st.Samples = samples;
  st.SamplesSkipped = skipped;
  st.Fallbacks = fallbacks;
  st.Lanes = lanes;
  st.Vectorized = st.Lanes != nullptr;
  st.BatchesRedone = batchesRedone;
  st.PowLanes = powLanes;
  st.PowLanesDeclined = powLanesDeclined;
  st.RaysHit = hits;
  if (!rayError.empty())
  {
    std::fill(rgba, rgba + 4 * pixels, 0.0);
    return rayError;
  }
  st.Aborted = stop.load() && tilesDone.load() < tiles;
  for (size_t i = 0; i < pixels; ++i)
  {
    const double* px = rgba + 4 * i;
    st.NonFinitePixels += !(std::isfinite(px[0]) && std::isfinite(px[1]) && std::isfinite(px[2]) &&
      std::isfinite(px[3]));
  }
  return std::string();
}

} // namespace pdvr
