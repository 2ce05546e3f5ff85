#include "RayGeometry.h"
#include "TestHarness.h"

using namespace pdvr;

int main()
{
  // A 5^3 unit-spaced volume at the origin, seen along -z in parallel
  // projection: the centre ray enters at z = 4 and takes 4*s + 1 samples.
  GridGeometry g;
  g.Dimensions[0] = g.Dimensions[1] = g.Dimensions[2] = 5;
  g.StepWorld = 0.5;
  CameraModel cam;
  cam.Parallel = true;
  cam.ParallelScale = 3.0;
  cam.Position[0] = 2;
  cam.Position[1] = 2;
  cam.Position[2] = 10;
  cam.FocalPoint[0] = 2;
  cam.FocalPoint[1] = 2;
  cam.FocalPoint[2] = 0;
  RayGenerator rays(cam, g, 3, 3);
  PDVR_CHECK(rays.Error().empty());
  RaySetup r = rays.Ray(1, 1);
  PDVR_CHECK_EQ(r.Samples, 9);
  PDVR_CHECK_EQ(r.Entry[0], 2.0);
  PDVR_CHECK_EQ(r.Entry[2], 4.0);
  PDVR_CHECK_EQ(r.Step[2], -0.5);
  // Corner pixels of a 3x3 image with scale 3 sit at x, y = 2 -+ 2: still
  // inside [0, 4].
  PDVR_CHECK(rays.Ray(0, 0).Samples == 9);
  // A camera looking away misses.
  CameraModel away = cam;
  away.FocalPoint[2] = 20;
  PDVR_CHECK_EQ(RayGenerator(away, g, 3, 3).Ray(1, 1).Samples, 0);
  // Extent and origin shifts are in the world-to-index map: shifting the
  // volume by +10 in x moves the same ray out of it.
  GridGeometry shifted = g;
  shifted.WorldToIndex[0][3] = -10.0;
  PDVR_CHECK_EQ(RayGenerator(cam, shifted, 3, 3).Ray(1, 1).Samples, 0);
  // Degenerate cameras and sizes are errors, not NaN rays.
  CameraModel bad = cam;
  bad.ViewUp[0] = 0;
  bad.ViewUp[1] = 0;
  bad.ViewUp[2] = 1;
  PDVR_CHECK(!RayGenerator(bad, g, 3, 3).Error().empty());
  PDVR_CHECK(!RayGenerator(cam, g, 0, 3).Error().empty());
  // A camera inside the volume (perspective) starts sampling at the eye.
  CameraModel inside;
  inside.Position[0] = inside.Position[1] = inside.Position[2] = 2.0;
  inside.FocalPoint[0] = 2;
  inside.FocalPoint[1] = 2;
  inside.FocalPoint[2] = 0;
  RaySetup ri = RayGenerator(inside, g, 1, 1).Ray(0, 0);
  PDVR_CHECK_EQ(ri.Entry[2], 2.0);
  PDVR_CHECK_EQ(ri.Samples, 5);
  return PDVR_TEST_RESULT();
}
