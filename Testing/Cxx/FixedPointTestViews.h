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
