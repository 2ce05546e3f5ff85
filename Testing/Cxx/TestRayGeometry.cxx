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

  // WindowPosition inverts the pixel mapping: the centre ray's entry lies
  // at the centre pixel's centre (1.5, 1.5) of the 3x3 parallel view, and,
  // for a perspective camera on a scaled and shifted grid, the entry of
  // any pixel's ray projects back to that pixel's centre.
  double w[2];
  const double entry[3] = { 2.0, 2.0, 4.0 };
  PDVR_CHECK(rays.WindowPosition(entry, w));
  PDVR_CHECK_NEAR(w[0], 1.5, 1e-12);
  PDVR_CHECK_NEAR(w[1], 1.5, 1e-12);
  GridGeometry scaled = g;
  scaled.WorldToIndex[0][0] = 2.0;
  scaled.WorldToIndex[1][1] = 0.5;
  scaled.WorldToIndex[0][1] = 0.25;
  scaled.WorldToIndex[2][3] = 1.0;
  CameraModel persp;
  persp.Position[0] = 1.0;
  persp.Position[1] = 6.0;
  persp.Position[2] = 9.0;
  persp.FocalPoint[0] = 1.0;
  persp.FocalPoint[1] = 4.0;
  persp.FocalPoint[2] = 1.0;
  persp.WindowCenter[0] = 0.1;
  const RayGenerator perspective(persp, scaled, 16, 12);
  int hits = 0;
  for (int j = 0; j < 12; ++j)
  {
    for (int i = 0; i < 16; ++i)
    {
      const RaySetup hit = perspective.Ray(i, j);
      if (hit.Samples > 0 && perspective.WindowPosition(hit.Entry, w))
      {
        ++hits;
        PDVR_CHECK_NEAR(w[0], i + 0.5, 1e-9);
        PDVR_CHECK_NEAR(w[1], j + 0.5, 1e-9);
      }
    }
  }
  PDVR_CHECK(hits > 20);
  // Behind the camera: no window position.
  const double behind[3] = { 2.0, 2.0, 40.0 };
  PDVR_CHECK(!RayGenerator(inside, g, 1, 1).WindowPosition(behind, w));
  // A ray that misses the box still gets its slab entry for a rasterizing
  // renderer: the volume shifted by +10 in x, the ray at x index -8 (taken
  // as inside that slab), entering the z slab at z = 4; one sample.
  const RayGenerator missing(cam, shifted, 3, 3);
  const RaySetup grazing = missing.RayGrazingTheBox(1, 1);
  PDVR_CHECK_EQ(grazing.Samples, 1);
  PDVR_CHECK_EQ(grazing.Entry[0], -8.0);
  PDVR_CHECK_EQ(grazing.Entry[2], 4.0);
  PDVR_CHECK_EQ(grazing.Step[2], -0.5);
  // The box: the points, or a one-voxel slab for a single-point axis.
  GridGeometry flat = g;
  flat.Dimensions[2] = 1;
  double lo[3], hi[3];
  RayGenerator(cam, flat, 3, 3).IndexBox(lo, hi);
  PDVR_CHECK(lo[0] == 0.0 && hi[0] == 4.0 && lo[2] == -0.5 && hi[2] == 0.5);
  return PDVR_TEST_RESULT();
}
