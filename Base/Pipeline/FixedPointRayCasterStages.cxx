// The fixed-point mapper's ray loop with some of its stages made exact
// (FixedPointStages in FixedPointRayCaster.h: tables, scalars, arithmetic;
// the output stage is WriteFixedPointRays). The ray geometry (ray setup,
// clipping, number of samples, row bounds) is the mapper's in every
// combination; only what a switch names changes. All switches off never
// comes here (FixedPointRayCasterLoop.cxx's CastRay is the mapper).
#include "FixedPointRayCaster.h"
#include "FixedPointRayCasterInternals.h"

#include <algorithm>
#include <cmath>

namespace pdvr
{
namespace pipeline
{
namespace
{

// The data value at which GetTable sampled entry `index`.
double EntryScalar(const FixedPointRayScene& s, uint32_t index)
{
  const int size = s.Tables.Layout.Size;
  const double* r = s.Job->Range;
  if (size <= 1)
  {
    return r[0];
  }
  const double i = std::min<double>(index, size - 1);
  return r[0] + i * (r[1] - r[0]) / (size - 1);
}

// The table entry nearest to data value x.
uint32_t NearestEntry(const FixedPointRayScene& s, double x)
{
  const int size = s.Tables.Layout.Size;
  const double* r = s.Job->Range;
  if (size <= 1 || !(r[1] > r[0]))
  {
    return 0;
  }
  const double t = std::floor((x - r[0]) / (r[1] - r[0]) * (size - 1) + 0.5);
  return static_cast<uint32_t>(std::min(std::max(t, 0.0), static_cast<double>(size - 1)));
}

// A value in [0, 1] as the 15-bit loop takes it (round half up).
uint16_t To15(double v)
{
  return static_cast<uint16_t>(std::min(std::max(v, 0.0), 1.0) * 32767.0 + 0.5);
}

double Trilinear(const double c[8], const double f[3])
{
  const double x0 = c[0] + f[0] * (c[1] - c[0]), x1 = c[2] + f[0] * (c[3] - c[2]);
  const double x2 = c[4] + f[0] * (c[5] - c[4]), x3 = c[6] + f[0] * (c[7] - c[6]);
  const double y0 = x0 + f[1] * (x1 - x0), y1 = x2 + f[1] * (x3 - x2);
  return y0 + f[2] * (y1 - y0);
}

// Is the piecewise-linear function non-zero anywhere on [x0, x1]?
bool NonZeroOn(const PiecewiseLinear& f, double x0, double x1)
{
  if (f.Evaluate(x0) > 0.0 || f.Evaluate(x1) > 0.0)
  {
    return true;
  }
  for (size_t k = 0; k < f.X.size(); ++k)
  {
    if (f.X[k] > x0 && f.X[k] < x1 && f.Y[k] > 0.0)
    {
      return true;
    }
  }
  return false;
}

// One sample: its cell, its fractions in [0, 1] and, in fixed point, its
// 15-bit position (for the mapper's weights).
struct SamplePoint
{
  uint32_t Cell[3];
  double Fraction[3];
  uint32_t Pos[3];
};

// One sample's classification: binary64 opacity and colour, or their
// 15-bit values; false when the opacity is 0 (the sample is skipped).
struct Classified
{
  double A, Rgb[3];
  uint16_t A16, Rgb16[3];
};

class StagedRay
{
public:
  explicit StagedRay(const FixedPointRayScene& s)
    : S(s)
    , St(s.Job->Stages)
  {
    const int* dim = s.Job->Dimensions;
    const size_t inc[3] = { 1, static_cast<size_t>(dim[0]), static_cast<size_t>(dim[0]) * dim[1] };
    const size_t offsets[8] = { 0, inc[0], inc[1], inc[1] + inc[0], inc[2], inc[2] + inc[0],
      inc[2] + inc[1], inc[2] + inc[1] + inc[0] };
    std::copy(inc, inc + 3, this->Inc);
    std::copy(offsets, offsets + 8, this->Offsets);
  }

  bool Classify(const SamplePoint& p, Classified* c)
  {
    this->LoadCorners(p.Cell);
    double x = 0.0;
    uint32_t index = 0;
    if (this->St.ExactScalars)
    {
      x = Trilinear(this->Values, p.Fraction);
      index = NearestEntry(this->S, x);
    }
    else
    {
      index = this->InterpolatedIndex(p);
      x = EntryScalar(this->S, index);
    }
    if (this->St.ExactTables)
    {
      const TransferFunctions& f = *this->S.Job->Functions;
      const double raw = std::min(std::max(f.Opacity.Evaluate(x), 0.0), 1.0);
      c->A = raw > 0.0 ? -std::expm1(this->S.Factor * std::log1p(-raw)) : 0.0;
      for (int k = 0; k < 3; ++k)
      {
        c->Rgb[k] = f.Colour[f.Colour.size() == 1 ? 0 : k].Evaluate(x);
        c->Rgb16[k] = To15(c->Rgb[k]);
      }
      c->A16 = To15(c->A);
    }
    else
    {
      c->A16 = this->S.Tables.Opacity[index];
      c->A = c->A16 / 32767.0;
      for (int k = 0; k < 3; ++k)
      {
        c->Rgb16[k] = this->S.Tables.Color[3 * static_cast<size_t>(index) + k];
        c->Rgb[k] = c->Rgb16[k] / 32767.0;
      }
    }
    return this->St.ExactArithmetic ? c->A > 0.0 : c->A16 != 0;
  }

private:
  void LoadCorners(const uint32_t cell[3])
  {
    if (this->Loaded && std::equal(cell, cell + 3, this->OldCell))
    {
      return;
    }
    this->Loaded = true;
    std::copy(cell, cell + 3, this->OldCell);
    const size_t base = cell[0] * this->Inc[0] + cell[1] * this->Inc[1] + cell[2] * this->Inc[2];
    for (int c = 0; c < 8; ++c)
    {
      this->Corners[c] = this->S.Index[base + this->Offsets[c]];
      this->Values[c] = this->S.Job->Voxels[base + this->Offsets[c]];
    }
  }

  // The interpolated table index: the mapper's, or with exact weights
  // rounded up as (0x7fff + sum) >> 15 rounds (within the corners' range).
  uint32_t InterpolatedIndex(const SamplePoint& p) const
  {
    if (!this->St.ExactArithmetic)
    {
      return fixedpoint::Interpolate(this->Corners, p.Pos);
    }
    double c[8];
    std::copy(this->Corners, this->Corners + 8, c);
    const double v = std::ceil(Trilinear(c, p.Fraction));
    const double lo = *std::min_element(c, c + 8), hi = *std::max_element(c, c + 8);
    return static_cast<uint32_t>(std::min(std::max(v, lo), hi));
  }

  const FixedPointRayScene& S;
  const FixedPointStages& St;
  size_t Inc[3], Offsets[8];
  bool Loaded = false;
  uint32_t OldCell[3] = { 0, 0, 0 };
  uint32_t Corners[8] = { 0 };
  double Values[8] = { 0 };
};

// Sample k's point: the mapper's 15-bit position (cell = pos >> 15,
// fraction = low 15 bits / 32767), or start + k * step in binary64.
SamplePoint PointAt(const FixedPointRayScene& s, const uint32_t pos[3], const double start[3],
  const float step[3], uint32_t k)
{
  SamplePoint p;
  for (int a = 0; a < 3; ++a)
  {
    p.Pos[a] = pos[a];
    if (s.Job->Stages.ExactArithmetic)
    {
      const double v = start[a] + static_cast<double>(k) * step[a];
      const double top = std::max(0, s.Job->Dimensions[a] - 2);
      const double cell = std::min(std::max(std::floor(v), 0.0), top);
      p.Cell[a] = static_cast<uint32_t>(cell);
      p.Fraction[a] = std::min(std::max(v - cell, 0.0), 1.0);
    }
    else
    {
      p.Cell[a] = pos[a] >> fixedpoint::Shift;
      p.Fraction[a] = (pos[a] & fixedpoint::Mask) / 32767.0;
    }
  }
  return p;
}

// ExactArithmetic's number of samples: those at start + k * step (k >= 0)
// before the clipped end, counted in binary64 along the axis the ray moves
// most on (the mapper counts with its 15-bit positions and directions, on
// every axis, whose rounding cuts rays short by up to 1/dir).
uint32_t ExactSteps(const fixedpoint::ExactRay& r)
{
  if (!r.Valid)
  {
    return 0;
  }
  int a = 0;
  for (int b = 1; b < 3; ++b)
  {
    a = std::fabs(r.Step[b]) > std::fabs(r.Step[a]) ? b : a;
  }
  if (r.Step[a] == 0.0f)
  {
    return 0;
  }
  const double n = (r.End[a] - r.Start[a]) / r.Step[a];
  return n > 0.0 ? 1 + static_cast<uint32_t>(std::min(std::floor(n), 4.0e9)) : 0;
}

bool BlockFlag(const FixedPointRayScene& s, const SamplePoint& p)
{
  const int* nb = s.Leap.Blocks;
  const size_t b = (p.Cell[0] >> 2) +
    static_cast<size_t>(nb[0]) * ((p.Cell[1] >> 2) + static_cast<size_t>(nb[1]) * (p.Cell[2] >> 2));
  return s.Leap.Flag[b] != 0;
}

} // namespace

std::string CheckFixedPointStages(const FixedPointJob& job)
{
  if (job.Stages.AnyInLoop() && job.Shaded())
  {
    return "the fixed-point emulation makes its loop's stages exact (table=exact, storage=exact, arithmetic=fp64) "
           "for unshaded scenes only, as yet (Shade is on)";
  }
  if (job.Stages.AnyInLoop() &&
    (job.Modes.Blend != BlendMode::Composite || job.Modes.Interpolation != SampleInterpolation::Linear))
  {
    return std::string("the fixed-point emulation makes its loop's stages exact (table=exact, storage=exact, "
                       "arithmetic=fp64) for Composite blending with Linear interpolation only, as yet (asked: ") +
      BlendModeName(job.Modes.Blend) + " blending, " + SampleInterpolationName(job.Modes.Interpolation) +
      " interpolation)";
  }
  if (!job.Stages.ExactTables)
  {
    return "";
  }
  if (!job.Functions)
  {
    return "exact tables (table=exact) need the transfer functions";
  }
  if (job.Functions->Colour.size() != 1 && job.Functions->Colour.size() != 3)
  {
    return "exact tables need a grey or an RGB colour function";
  }
  return Validate(*job.Functions);
}

void BuildStagedSpaceLeap(FixedPointRayScene* s)
{
  const FixedPointJob& job = *s->Job;
  const int* dim = job.Dimensions;
  int* nb = s->Leap.Blocks;
  for (int a = 0; a < 3; ++a)
  {
    nb[a] = dim[a] < 2 ? 1 : (dim[a] - 2) / 4 + 1;
  }
  s->Leap.Flag.assign(static_cast<size_t>(nb[0]) * nb[1] * nb[2], 0);
  // The 15-bit interpolation may leave the corners' index range by one.
  const uint32_t slack = job.Stages.ExactArithmetic ? 0 : 1;
  for (size_t b = 0; b < s->Leap.Flag.size(); ++b)
  {
    const int bp[3] = { static_cast<int>(b % nb[0]), static_cast<int>(b / nb[0] % nb[1]),
      static_cast<int>(b / nb[0] / nb[1]) };
    uint32_t lo = 0xffffffffu, hi = 0;
    double vlo = HUGE_VAL, vhi = -HUGE_VAL;
    for (int z = 4 * bp[2]; z <= std::min(4 * bp[2] + 4, dim[2] - 1); ++z)
      for (int y = 4 * bp[1]; y <= std::min(4 * bp[1] + 4, dim[1] - 1); ++y)
        for (int x = 4 * bp[0]; x <= std::min(4 * bp[0] + 4, dim[0] - 1); ++x)
        {
          const size_t i = x + static_cast<size_t>(dim[0]) * (y + static_cast<size_t>(dim[1]) * z);
          lo = std::min(lo, s->Index[i]);
          hi = std::max(hi, s->Index[i]);
          vlo = std::min(vlo, job.Voxels[i]);
          vhi = std::max(vhi, job.Voxels[i]);
        }
    uint32_t i0 = lo > slack ? lo - slack : 0, i1 = std::min<uint32_t>(hi + slack, 32767);
    if (job.Stages.ExactScalars)
    {
      i0 = NearestEntry(*s, vlo);
      i1 = NearestEntry(*s, vhi);
    }
    bool flag = false;
    if (job.Stages.ExactTables)
    {
      flag = job.Stages.ExactScalars ? NonZeroOn(job.Functions->Opacity, vlo, vhi)
                                     : NonZeroOn(job.Functions->Opacity, EntryScalar(*s, i0), EntryScalar(*s, i1));
    }
    for (uint32_t i = i0; !flag && i <= i1; ++i)
    {
      flag = s->Tables.Opacity[i] != 0;
    }
    s->Leap.Flag[b] = flag ? 1 : 0;
  }
}

void CastStagedRay(const FixedPointRayScene& s, int x, int y, uint16_t out[4], double value[4])
{
  uint32_t pos[3], dir[3], numSteps;
  fixedpoint::ExactRay er;
  fixedpoint::ComputeRayInfo(s.Geometry, x, y, pos, dir, &numSteps, &er);
  const double* start = er.Start;
  const float* step = er.Step;
  std::fill(out, out + 4, 0);
  std::fill(value, value + 4, 0.0);
  const bool exact = s.Job->Stages.ExactArithmetic;
  if (exact)
  {
    numSteps = ExactSteps(er);
  }
  StagedRay ray(s);
  uint32_t colour[3] = { 0, 0, 0 };
  uint16_t remaining = 0x7fff;
  double sum[3] = { 0, 0, 0 }, transmittance = 1.0;
  for (uint32_t k = 0; k < numSteps; ++k)
  {
    for (int a = 0; k && a < 3; ++a)
    {
      pos[a] = (dir[a] & 0x80000000u) ? pos[a] + (dir[a] & 0x7fffffffu) : pos[a] - dir[a];
    }
    const SamplePoint p = PointAt(s, pos, start, step, k);
    Classified c;
    if (!BlockFlag(s, p) || !ray.Classify(p, &c))
    {
      continue;
    }
    if (exact)
    {
      for (int a = 0; a < 3; ++a)
      {
        sum[a] += c.Rgb[a] * c.A * transmittance;
      }
      transmittance *= 1.0 - c.A;
      if (transmittance == 0.0)
      {
        break;
      }
      continue;
    }
    uint16_t sample[3];
    fixedpoint::Premultiply(c.Rgb16, c.A16, sample);
    if (!fixedpoint::Composite(colour, &remaining, sample, c.A16))
    {
      break;
    }
  }
  if (!numSteps)
  {
    return;
  }
  if (exact)
  {
    for (int a = 0; a < 3; ++a)
    {
      value[a] = std::min(std::max(sum[a], 0.0), 1.0);
    }
    value[3] = 1.0 - transmittance;
    for (int a = 0; a < 4; ++a)
    {
      out[a] = To15(value[a]);
    }
    return;
  }
  fixedpoint::PixelValue(colour, remaining, out);
  for (int a = 0; a < 4; ++a)
  {
    value[a] = out[a] / 32767.0;
  }
}

} // namespace pipeline
} // namespace pdvr
