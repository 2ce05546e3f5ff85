// Private to GpuRayCaster.cxx: which pixels Mesa's llvmpipe rasterizes when
// VTK's GPU ray caster draws the volume's box (its front faces; back faces
// are culled). Each covered pixel runs the shader's ray loop from the
// fragment, so coverage, not the exact intersection of the pixel's ray,
// decides which silhouette pixels are drawn: a ray that grazes past the box
// in binary64 still takes its one sample where the rasterizer covers its
// pixel, and a ray that grazes the box draws nothing where it does not.
#pragma once

#include "RayGeometry.h"

#include <cstdint>
#include <vector>

namespace pdvr
{
namespace pipeline
{

// The box's eight corners projected to the window (RayGenerator's camera),
// rounded to float as the vertex pipeline holds them, snapped to
// llvmpipe's 1/256-pixel grid with the pixel-centre offset
// (lp_setup_tri.c: subpixel_snap(x - 0.5), FIXED_ORDER 8, round half to
// even); a pixel is covered when its centre lies inside the convex outline
// of the snapped corners (the front faces tile it; the inner edges of
// their triangles do not change coverage), or on an outline edge that the
// top-left rule gives to the polygon (y up: edges going down, or
// horizontal edges going left).
class BoxRasterizer
{
public:
  explicit BoxRasterizer(const RayGenerator& rays);
  // False when a corner lies on or behind the camera's plane: VTK then
  // clips the box by the near plane, which is not emulated, and coverage
  // is left to the rays (every pixel counts as covered).
  bool Rasterized() const { return this->Outline; }
  bool Covered(int i, int j) const;

private:
  bool Outline = false;
  std::vector<std::int64_t> X, Y; // the outline's corners, counter-clockwise, 1/256 pixel
};

} // namespace pipeline
} // namespace pdvr
