// What the C++ tests render: one Scene type for scenes built field by field,
// the job over an n x n x n lattice, and the "transparent" preset's opacity.
// One place for the fields every such job sets.
#pragma once

#include "RayCastRenderer.h"

#include <cstdio>
#include <string>
#include <vector>

// Voxels on Grid.Dimensions, camera, transfer functions, formats, a
// Width x Height image. The job points at Values only when it is made, so
// a copied Scene never renders its original's voxels.
struct Scene
{
  std::vector<double> Values;
  pdvr::GridGeometry Grid;
  pdvr::CameraModel Camera;
  pdvr::TransferFunctions Functions;
  pdvr::IntegrationSettings Settings;
  int Width = 1, Height = 1;
  std::string Description;
};

// The job rendering `scene` along `rays` (made from its camera and grid);
// back-end, threads and the like are the caller's.
inline pdvr::RenderJob SceneJob(const Scene& scene, const pdvr::RayGenerator& rays)
{
  pdvr::RenderJob job;
  job.Rays = &rays;
  job.Volume.View(scene.Values.data());
  for (int k = 0; k < 3; ++k)
  {
    job.Volume.Dimensions[k] = scene.Grid.Dimensions[k];
  }
  job.Functions = &scene.Functions;
  job.Settings = scene.Settings;
  job.Width = scene.Width;
  job.Height = scene.Height;
  return job;
}

// The opacity of the "transparent" preset (Data/TransferFunctions/transparent.json)
// on a [0, 1] data range: a low envelope with zero runs at both ends, so
// empty-space skipping has blocks to skip.
inline pdvr::PiecewiseLinear TransparentOpacity()
{
  pdvr::PiecewiseLinear f;
  f.X = { 0.0, 0.15, 0.5, 0.85, 1.0 };
  f.Y = { 0.0, 0.0, 0.05, 0.0, 0.0 };
  return f;
}

// Rays, voxels and transfer function, the formats of every stage, s samples
// per voxel (d_r one voxel), a size x size image.
inline pdvr::RenderJob LatticeJob(const pdvr::RayGenerator& rays, const std::vector<double>& values, int n,
  const pdvr::TransferFunctions& tf, const pdvr::StageFormats& formats, double s, int size)
{
  pdvr::RenderJob job;
  job.Rays = &rays;
  job.Volume.View(values.data());
  job.Volume.Dimensions[0] = job.Volume.Dimensions[1] = job.Volume.Dimensions[2] = n;
  job.Functions = &tf;
  job.Settings.Formats = formats;
  job.Settings.CorrectionNumerator = 1.0;
  job.Settings.CorrectionDenominator = s;
  job.Width = job.Height = size;
  return job;
}

// A job's image (premultiplied RGBA, Width x Height), its statistics, and
// whether it rendered (the reason is printed when not).
struct RenderedImage
{
  std::vector<double> Image;
  pdvr::RenderStatistics Stats;
  bool Ok = false;
};

inline RenderedImage RenderJobImage(const pdvr::RenderJob& job)
{
  RenderedImage r;
  r.Image.assign(4 * static_cast<size_t>(job.Width) * job.Height, 0.0);
  const std::string err = pdvr::RenderImage(job, r.Image.data(), &r.Stats);
  if (!err.empty())
  {
    std::printf("render failed: %s\n", err.c_str());
  }
  r.Ok = err.empty();
  return r;
}
