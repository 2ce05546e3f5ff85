// Which samples of a ray count: VTK's clipping planes and cropping region
// as a test per sample (docs/numerics.md 3.12). The sample grid along each
// ray stays the one without them (VTK's GPU ray caster moves a clipped
// ray's start to the plane instead): a sample outside the region is taken
// and then does nothing, for every blend mode, as VTK's shader skips a
// cropped one. The exact distributed rendering of one global sample grid
// relies on that.
#pragma once

#include <array>
#include <vector>

namespace pdvr
{

struct SampleRegion
{
  // Half-spaces in index space (relative to the extent start): a sample at
  // x is kept by a plane (a, b, c, d) when, in binary64,
  //   RN(RN(RN(RN(a * x0) + RN(b * x1)) + RN(c * x2)) + d) >= 0.
  std::vector<std::array<double, 4>> Planes;
  // Cropping: per axis the index-space planes lo <= hi split the volume in
  // three (x < lo: 0, lo <= x < hi: 1, x >= hi: 2, VTK's comparisons); a
  // sample is kept when bit r0 + 3 r1 + 9 r2 of Flags is set (VTK's
  // cropping region flags).
  bool Cropping = false;
  double CropLo[3] = { 0.0, 0.0, 0.0 };
  double CropHi[3] = { 0.0, 0.0, 0.0 };
  int CropFlags = 0;

  bool Active() const { return this->Cropping || !this->Planes.empty(); }
  // Where the sample at index-space position x (binary64) lies: kept,
  // outside a plane, or inside the planes but cropped. A NaN coordinate is
  // outside every plane and every cropping region.
  enum Place
  {
    KEPT,
    CLIPPED,
    CROPPED
  };
  Place Locate(const double x[3]) const;
  bool Keeps(const double x[3]) const { return this->Locate(x) == KEPT; }
  // Text of every field, exact (for the preparation and frame keys).
  void AppendKey(std::vector<double>* key) const;
};

} // namespace pdvr
