// The fixed-point tests' views (TestFixedPointRayCaster, TestFixedPointShading).
#pragma once

#include "FixedPointRayCaster.h"

// A 1x1 parallel view along +z of a volume 2 voxels wide in x and y:
// voxel = ((vx + 1) / 2, (vy + 1) / 2, depth vz), the camera in front at
// z = -10 (a headlight there lights along +z).
inline void AlongZ(double depth, pdvr::pipeline::FixedPointJob* job)
{
  const double toVoxels[16] = { 0.5, 0, 0, 0.5, 0, 0.5, 0, 0.5, 0, 0, depth, 0, 0, 0, 0, 1 };
  const double toView[16] = { 2, 0, 0, -1, 0, 2, 0, -1, 0, 0, 1.0 / depth, 0, 0, 0, 0, 1 };
  for (int k = 0; k < 16; ++k)
  {
    job->ViewToVoxels[k] = toVoxels[k];
    job->VoxelsToView[k] = toView[k];
  }
  job->CameraInVoxels[0] = job->CameraInVoxels[1] = 0.5;
  job->CameraInVoxels[2] = -10.0;
  job->Width = job->Height = 1;
  job->Threads = 1;
}

// A 2 x 2 x 5 uint8 volume of planes along z (50, 20, 30, 40, 0), the
// opacity table i / 50 * 0.5 over [0, 50], colour (1, 0.5, 0.25), sample
// distance 1, unit distance 2, seen AlongZ at depth 4.
inline pdvr::pipeline::FixedPointJob PlanesAlongZ()
{
  pdvr::pipeline::FixedPointJob job;
  job.Kind = pdvr::pipeline::ScalarKind::UInt8;
  job.Dimensions[0] = job.Dimensions[1] = 2;
  job.Dimensions[2] = 5;
  for (double v : { 50.0, 20.0, 30.0, 40.0, 0.0 })
  {
    job.Voxels.insert(job.Voxels.end(), { v, v, v, v });
  }
  job.Range[0] = 0.0;
  job.Range[1] = 50.0;
  for (int i = 0; i <= 50; ++i)
  {
    job.OpacityTable.push_back(static_cast<float>(i / 50.0 * 0.5));
    job.ColorTable.insert(job.ColorTable.end(), { 1.0f, 0.5f, 0.25f });
  }
  job.SampleDistance = 1.0;
  job.ScalarOpacityUnitDistance = 2.0;
  AlongZ(4.0, &job);
  return job;
}
