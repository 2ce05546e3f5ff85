#include "SampleRegion.h"

namespace pdvr
{

SampleRegion::Place SampleRegion::Locate(const double x[3]) const
{
  for (const std::array<double, 4>& p : this->Planes)
  {
    // The order of docs/numerics.md 3.12, each operation rounded once
    // (the numerics are compiled without contraction into fused forms).
    double d = p[0] * x[0];
    d = d + p[1] * x[1];
    d = d + p[2] * x[2];
    d = d + p[3];
    if (!(d >= 0.0))
    {
      return CLIPPED;
    }
  }
  if (this->Cropping)
  {
    int region = 0;
    const int weight[3] = { 1, 3, 9 };
    for (int k = 0; k < 3; ++k)
    {
      int r;
      if (x[k] < this->CropLo[k])
      {
        r = 0;
      }
      else if (x[k] < this->CropHi[k])
      {
        r = 1;
      }
      else if (x[k] >= this->CropHi[k])
      {
        r = 2;
      }
      else
      {
        return CROPPED; // NaN
      }
      region += weight[k] * r;
    }
    return ((this->CropFlags >> region) & 1) ? KEPT : CROPPED;
  }
  return KEPT;
}

void SampleRegion::AppendKey(std::vector<double>* key) const
{
  key->push_back(static_cast<double>(this->Planes.size()));
  for (const std::array<double, 4>& p : this->Planes)
  {
    key->insert(key->end(), p.begin(), p.end());
  }
  key->push_back(this->Cropping ? 1.0 : 0.0);
  if (this->Cropping)
  {
    key->insert(key->end(), this->CropLo, this->CropLo + 3);
    key->insert(key->end(), this->CropHi, this->CropHi + 3);
    key->push_back(static_cast<double>(this->CropFlags));
  }
}

} // namespace pdvr
