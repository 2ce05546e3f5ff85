// Private to vtkPrecisionVolumeMapper and its background caster: one image
// cast on the CPU from what the mapper built of the VTK scene (formats and
// execution choices, transfer functions, grid, camera) and its voxels.
#pragma once

#include "RayCastRenderer.h"
#include "RayGeometry.h"
#include "TransferFunction.h"

#include <functional>
#include <string>

namespace pdvr
{
namespace vtkglue
{

// What a cast computes with, besides the voxels.
struct CastInputs
{
  IntegrationSettings Settings;
  TransferFunctions Functions;
  GridGeometry Grid;
  CameraModel Camera;
};

// The voxels a cast reads (a view in their own type, x fastest, after
// quantization), and the preparation cache casts of the same voxels share
// (Version names them).
struct CastVolume
{
  VolumeSamples Samples;
  PreparedSceneCache* Cache = nullptr;
  unsigned long long Version = 0;
};

// Casts width x height rays into rgba (premultiplied RGBA doubles, row 0 at
// the bottom) on threads; abort is polled between tiles (may be empty), and
// progress told the fraction of tiles done (may be empty). Empty on success
// or abort (see stats), else what went wrong (rgba is then zero).
std::string CastImage(const CastInputs& inputs, const CastVolume& volume, int width, int height, int threads,
  std::function<bool()> abort, std::function<void(double)> progress, double* rgba, RenderStatistics* stats);

} // namespace vtkglue
} // namespace pdvr
