// Renders a whole image with the MPFR integrator on several threads. Pixels
// are independent, so the image is the same for any thread count.
#pragma once

#include "RayIntegrator.h"
#include "RayGeometry.h"

#include <functional>
#include <memory>
#include <string>

namespace pdvr
{

struct RenderStatistics
{
  long long Samples = 0;        // samples composited over all rays
  long long SamplesSkipped = 0; // samples in provably transparent blocks
  long long RaysHit = 0;        // rays that met the volume
  long long Fallbacks = 0;      // fast-kernel operations redone in MPFR
  long long TransparentBlocks = 0;
  double Seconds = 0.0;         // wall time: preparation plus the ray loop
  double PrepareSeconds = 0.0;  // rounding voxels, building blocks
  bool PreparedFromCache = false;
  // Pixels with a NaN or infinite component: the emulated format overflowed
  // (data or transfer-function nodes beyond its range). Never silent: the
  // mapper reports them.
  long long NonFinitePixels = 0;
  int Threads = 1;
  bool Aborted = false;
  Backend Chosen = Backend::Mpfr;
  std::array<Kernel, NumberOfStages> Kernels{};
  bool Vectorized = false;      // the vector integrator ran (RayIntegratorSimd.h)...
  const char* Lanes = nullptr;  // ... on these lanes (a static string)
  long long BatchesRedone = 0;  // ray batches (tiles) it handed to the scalar integrator
  long long PowLanes = 0;       // ... the lanes of its pows (RayIntegrator::PowLanes)...
  long long PowLanesDeclined = 0; // ... and those its vector pow left to the scalar kernel
};

// The prepared scene of the last render, kept by a caller that renders the
// same volume again (new camera, size or s): preparation (rounding every
// voxel, building the blocks) is then skipped. The key holds everything the
// preparation depends on.
struct PreparedSceneCache
{
  std::string Key;
  std::shared_ptr<PreparedScene> Scene;
};

struct RenderJob
{
  const RayGenerator* Rays = nullptr;
  VolumeSamples Volume;
  const TransferFunctions* Functions = nullptr;
  IntegrationSettings Settings;
  int Width = 0;
  int Height = 0;
  int Threads = 0; // 0: hardware concurrency
  // Called on the calling thread between its tiles; returning true aborts.
  std::function<bool()> AbortCheck;
  // Called on the calling thread with the fraction of tiles done.
  std::function<void(double)> Progress;
  // Optional: reuse the preparation when nothing it depends on changed.
  // VolumeVersion must change whenever the voxel values change.
  PreparedSceneCache* Cache = nullptr;
  unsigned long long VolumeVersion = 0;
};

// Fills rgba (Width*Height*4 doubles, premultiplied, row 0 at the bottom).
// Returns an empty string on success (also when aborted: see stats), else a
// message naming the problem; on error rgba is left zeroed.
std::string RenderImage(const RenderJob& job, double* rgba, RenderStatistics* stats);

} // namespace pdvr
