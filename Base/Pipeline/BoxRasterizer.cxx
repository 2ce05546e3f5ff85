#include "BoxRasterizer.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace pdvr
{
namespace pipeline
{
namespace
{
using Point = std::pair<std::int64_t, std::int64_t>;

// (b - a) x (c - a): positive when c lies left of a -> b.
std::int64_t Cross(const Point& a, const Point& b, const Point& c)
{
  return (b.first - a.first) * (c.second - a.second) - (b.second - a.second) * (c.first - a.first);
}

// llvmpipe's fixed-point vertex coordinate: the float window coordinate
// minus the pixel-centre offset, times 256, rounded half to even.
std::int64_t Snap(double window)
{
  const float w = static_cast<float>(window);
  return static_cast<std::int64_t>(std::nearbyint((w - 0.5f) * 256.0f));
}
} // namespace

BoxRasterizer::BoxRasterizer(const RayGenerator& rays)
{
  double lo[3], hi[3];
  rays.IndexBox(lo, hi);
  std::vector<Point> corners;
  for (int c = 0; c < 8; ++c)
  {
    const double p[3] = { c & 1 ? hi[0] : lo[0], c & 2 ? hi[1] : lo[1], c & 4 ? hi[2] : lo[2] };
    double w[2];
    if (!rays.WindowPosition(p, w) || !(std::fabs(w[0]) < 1e9 && std::fabs(w[1]) < 1e9))
    {
      return;
    }
    corners.emplace_back(Snap(w[0]), Snap(w[1]));
  }
  // The convex hull, counter-clockwise (Andrew's monotone chain).
  std::sort(corners.begin(), corners.end());
  corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
  std::vector<Point> hull(2 * corners.size());
  size_t k = 0;
  for (size_t i = 0; i < corners.size(); ++i)
  {
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], corners[i]) <= 0)
    {
      --k;
    }
    hull[k++] = corners[i];
  }
  for (size_t i = corners.size() - 1, lower = k + 1; i-- > 0;)
  {
    while (k >= lower && Cross(hull[k - 2], hull[k - 1], corners[i]) <= 0)
    {
      --k;
    }
    hull[k++] = corners[i];
  }
  this->Outline = true;
  // A hull of fewer than three corners has no area: nothing is drawn.
  for (size_t i = 0; k > 3 && i + 1 < k; ++i)
  {
    this->X.push_back(hull[i].first);
    this->Y.push_back(hull[i].second);
  }
}

bool BoxRasterizer::Covered(int i, int j) const
{
  if (!this->Outline)
  {
    return true;
  }
  const size_t n = this->X.size();
  if (n < 3)
  {
    return false;
  }
  const Point centre(256 * static_cast<std::int64_t>(i), 256 * static_cast<std::int64_t>(j));
  for (size_t e = 0; e < n; ++e)
  {
    const Point a(this->X[e], this->Y[e]), b(this->X[(e + 1) % n], this->Y[(e + 1) % n]);
    const std::int64_t side = Cross(a, b, centre);
    const std::int64_t dx = b.first - a.first, dy = b.second - a.second;
    const bool topLeft = dy < 0 || (dy == 0 && dx < 0);
    if (side < 0 || (side == 0 && !topLeft))
    {
      return false;
    }
  }
  return true;
}

} // namespace pipeline
} // namespace pdvr
