#include "NumberFormat.h"

#include <mpfr.h>

#include <sstream>

namespace pdvr
{

const char* StageName(Stage s)
{
  switch (s)
  {
    case Stage::Position:
      return "position";
    case Stage::Interpolation:
      return "interpolation";
    case Stage::Classification:
      return "classification";
    case Stage::Correction:
      return "correction";
    case Stage::Compositing:
      return "compositing";
  }
  return "unknown";
}

StageFormats StageFormats::Uniform(const NumberFormat& f)
{
  StageFormats s;
  s.Formats.fill(f);
  return s;
}

std::string Validate(const NumberFormat& f)
{
  std::ostringstream msg;
  if (f.Precision < MinPrecision || f.Precision > MaxPrecision)
  {
    msg << "precision p=" << f.Precision << " is outside the supported range " << MinPrecision
        << ".." << MaxPrecision << " bits";
    return msg.str();
  }
  if (f.EMin >= f.EMax)
  {
    msg << "exponent range emin=" << f.EMin << " must be below emax=" << f.EMax;
    return msg.str();
  }
  // Values the ray caster creates (0, 1, sample counts) must be representable.
  if (f.EMin > 0 || f.EMax < 2)
  {
    msg << "exponent range [" << f.EMin << ", " << f.EMax
        << "] cannot represent 1 (MPFR convention needs emin <= 0 and emax >= 2)";
    return msg.str();
  }
  if (f.EMin < mpfr_get_emin_min() || f.EMax > mpfr_get_emax_max())
  {
    msg << "exponent range [" << f.EMin << ", " << f.EMax << "] exceeds MPFR's limits ["
        << mpfr_get_emin_min() << ", " << mpfr_get_emax_max() << "]";
    return msg.str();
  }
  return std::string();
}

std::string Validate(const StageFormats& s)
{
  for (int i = 0; i < NumberOfStages; ++i)
  {
    std::string e = Validate(s.Formats[i]);
    if (!e.empty())
    {
      return std::string(StageName(static_cast<Stage>(i))) + " stage: " + e;
    }
    if (s.Formats[i].EMin != s.Formats[0].EMin || s.Formats[i].EMax != s.Formats[0].EMax ||
      s.Formats[i].Subnormals != s.Formats[0].Subnormals)
    {
      return std::string(StageName(static_cast<Stage>(i))) +
        " stage: all stages must share one exponent range and subnormal setting "
        "(MPFR keeps emin/emax per thread)";
    }
  }
  return std::string();
}

} // namespace pdvr
