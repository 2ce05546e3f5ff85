#include "PrecisionCast.h"

namespace pdvr
{
namespace vtkglue
{

std::string CastImage(const CastInputs& inputs, const CastVolume& volume, int width, int height, int threads,
  std::function<bool()> abort, std::function<void(double)> progress, double* rgba, RenderStatistics* stats)
{
  const RayGenerator rays(inputs.Camera, inputs.Grid, width, height);
  RenderJob job;
  job.Rays = &rays;
  job.Volume = volume.Samples;
  job.Functions = &inputs.Functions;
  job.Settings = inputs.Settings;
  job.Width = width;
  job.Height = height;
  job.Threads = threads;
  job.AbortCheck = std::move(abort);
  job.Progress = std::move(progress);
  job.Cache = volume.Cache;
  job.VolumeVersion = volume.Version;
  return RenderImage(job, rgba, stats);
}

} // namespace vtkglue
} // namespace pdvr
