#include "RayCastRenderer.h"

#include "MpfrArithmetic.h"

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
  std::ostringstream k;
  k << std::hexfloat << static_cast<const void*>(job.Volume.Values) << ' ' << job.VolumeVersion;
  for (int d : job.Volume.Dimensions)
  {
    k << ' ' << d;
  }
  for (const NumberFormat& f : job.Settings.Formats.Formats)
  {
    k << " f" << f.Precision << ',' << f.EMin << ',' << f.EMax << ',' << f.Subnormals;
  }
  k << " b" << static_cast<int>(job.Settings.Arithmetic) << " s" << job.Settings.EmptySpaceSkipping;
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

  int threads = job.Threads > 0 ? job.Threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::max(1, std::min(threads, job.Height));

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

  constexpr int RowsPerBand = 8;
  std::atomic<int> nextRow(0);
  std::atomic<int> rowsDone(0);
  std::atomic<bool> stop(false);
  std::atomic<long long> samples(0), skipped(0), fallbacks(0), hits(0);
  std::atomic<long long> rowsRedone(0);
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
    std::vector<RaySetup> row(static_cast<size_t>(job.Width));
    // Rows are taken in bands of consecutive rows, so that each thread's
    // caches hold the voxels its next row reads (the rays of adjacent rows
    // pass through nearly the same cells).
    int j = 0, bandEnd = 0;
    while (!stop.load(std::memory_order_relaxed))
    {
      if (++j >= bandEnd)
      {
        j = nextRow.fetch_add(RowsPerBand);
        bandEnd = std::min(j + RowsPerBand, job.Height);
      }
      if (j >= job.Height)
      {
        break;
      }
      bool rowOk = true;
      for (int i = 0; i < job.Width; ++i)
      {
        row[i] = job.Rays->Ray(i, j);
        if (row[i].Samples < 0)
        {
          std::lock_guard<std::mutex> lock(errorMutex);
          std::ostringstream msg;
          msg << "ray through pixel (" << i << ", " << j << ") needs more than "
              << MaxSamplesPerRay << " samples: move the camera closer or lower s";
          rayError = msg.str();
          stop = true;
          rowOk = false;
          break;
        }
        myHits += row[i].Samples > 0;
      }
      if (!rowOk)
      {
        break;
      }
      integrator->IntegrateRays(row.data(), job.Width, rgba + 4 * static_cast<size_t>(j) * job.Width);
      const int done = rowsDone.fetch_add(1) + 1;
      if (caller)
      {
        if (job.AbortCheck && job.AbortCheck())
        {
          stop = true;
        }
        if (job.Progress)
        {
          job.Progress(static_cast<double>(done) / job.Height);
        }
      }
    }
    samples += integrator->SamplesTaken();
    skipped += integrator->SamplesSkipped();
    fallbacks += integrator->Fallbacks();
    rowsRedone += integrator->RowsRedone();
    if (integrator->Lanes())
    {
      lanes = integrator->Lanes(); // every thread's integrator is the same kind
    }
    hits += myHits;
  };

  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
  {
    pool.emplace_back([&work]() {
      work(false);
      ReleaseThreadCaches();
    });
  }
  work(true);
  for (auto& t : pool)
  {
    t.join();
  }
  const auto t1 = std::chrono::steady_clock::now();
  st.Seconds = std::chrono::duration<double>(t1 - t0).count();
  st.Samples = samples;
  st.SamplesSkipped = skipped;
  st.Fallbacks = fallbacks;
  st.Lanes = lanes;
  st.Vectorized = st.Lanes != nullptr;
  st.RowsRedone = rowsRedone;
  st.RaysHit = hits;
  if (!rayError.empty())
  {
    std::fill(rgba, rgba + 4 * pixels, 0.0);
    return rayError;
  }
  st.Aborted = stop.load() && rowsDone.load() < job.Height;
  for (size_t i = 0; i < pixels; ++i)
  {
    const double* px = rgba + 4 * i;
    st.NonFinitePixels += !(std::isfinite(px[0]) && std::isfinite(px[1]) && std::isfinite(px[2]) &&
      std::isfinite(px[3]));
  }
  return std::string();
}

} // namespace pdvr
