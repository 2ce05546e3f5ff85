// Renders a whole image with the MPFR integrator on several threads. Pixels
// are independent, so the image is the same for any thread count.
#pragma once

#include "MpfrRayIntegrator.h"
#include "RayGeometry.h"

#include <functional>
#include <string>

namespace pdvr
{

struct RenderStatistics
{
  long long Samples = 0; // samples composited over all rays
  long long RaysHit = 0; // rays that met the volume
  double Seconds = 0.0;  // wall time of the ray loop
  int Threads = 1;
  bool Aborted = false;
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
  // Called on the calling thread between its rows; returning true aborts.
  std::function<bool()> AbortCheck;
  // Called on the calling thread with the fraction of rows done.
  std::function<void(double)> Progress;
};

// Fills rgba (Width*Height*4 doubles, premultiplied, row 0 at the bottom).
// Returns an empty string on success (also when aborted: see stats), else a
// message naming the problem; on error rgba is left zeroed.
std::string RenderImage(const RenderJob& job, double* rgba, RenderStatistics* stats);

} // namespace pdvr
