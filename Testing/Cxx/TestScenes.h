// The render job the C++ tests build over an n x n x n lattice: one place
// for the fields every such job sets.
#pragma once

#include "RayCastRenderer.h"

#include <vector>

// Rays, voxels and transfer function, the formats of every stage, s samples
// per voxel (d_r one voxel), a size x size image.
inline pdvr::RenderJob LatticeJob(const pdvr::RayGenerator& rays, const std::vector<double>& values, int n,
  const pdvr::TransferFunctions& tf, const pdvr::StageFormats& formats, double s, int size)
{
  pdvr::RenderJob job;
  job.Rays = &rays;
  job.Volume.Values = values.data();
  job.Volume.Dimensions[0] = job.Volume.Dimensions[1] = job.Volume.Dimensions[2] = n;
  job.Functions = &tf;
  job.Settings.Formats = formats;
  job.Settings.CorrectionNumerator = 1.0;
  job.Settings.CorrectionDenominator = s;
  job.Width = job.Height = size;
  return job;
}
