#include "NumberFormat.h"
#include "NumberText.h"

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
    case Stage::Shading:
      return "shading";
  }
  return "unknown";
}

namespace
{
struct NamedFormat
{
  const char* Name;
  NumberFormat Format;
};
// MPFR convention (significand in [0.5, 1)): emax is the IEEE emax + 1, and
// emin is chosen so that 2^(emin-1) is the smallest subnormal.
const NamedFormat NamedFormats[] = {
  { "fp64", { 53, -1073, 1024, true } },
  { "fp32", { 24, -148, 128, true } },
  { "tf32", { 11, -135, 128, true } },
  { "fp16", { 11, -23, 16, true } },
  { "bf16", { 8, -132, 128, true } },
  // OCP FP8 E4M3 keeps the top binade's last code for NaN (largest finite
  // 448) and has no infinity; emulated here as an IEEE-style format whose
  // largest finite value is 480 and which overflows to infinity.
  { "fp8-e4m3", { 4, -8, 9, true } },
  { "fp8-e5m2", { 3, -15, 16, true } },
};
} // namespace

bool FormatByName(const std::string& name, NumberFormat* f)
{
  for (const auto& n : NamedFormats)
  {
    if (name == n.Name)
    {
      if (f)
      {
        *f = n.Format;
      }
      return true;
    }
  }
  return false;
}

namespace
{
struct PipelinePreset
{
  const char* Name;
  const char* Arithmetic; // every stage but the position stage
  const char* Positions;
  const char* Meaning;
};
const PipelinePreset PipelinePresets[] = {
  { "fp16-fp32-addressing", "fp16", "fp32", "fp16 arithmetic, fp32 sample positions (texture addressing)" },
  { "bf16-fp32-addressing", "bf16", "fp32", "bf16 arithmetic, fp32 sample positions (texture addressing)" },
};
constexpr int NumberOfPipelinePresets = static_cast<int>(sizeof(PipelinePresets) / sizeof(PipelinePresets[0]));
} // namespace

bool PipelinePresetByName(const std::string& name, StageFormats* f)
{
  for (const auto& preset : PipelinePresets)
  {
    if (name == preset.Name)
    {
      if (f)
      {
        NumberFormat arithmetic, positions;
        FormatByName(preset.Arithmetic, &arithmetic);
        FormatByName(preset.Positions, &positions);
        *f = StageFormats::Uniform(arithmetic);
        (*f)[Stage::Position] = positions;
      }
      return true;
    }
  }
  return false;
}

const char* PipelinePresetNameAt(int i)
{
  return i >= 0 && i < NumberOfPipelinePresets ? PipelinePresets[i].Name : nullptr;
}

std::string PipelinePresetNames()
{
  std::string names;
  for (const auto& preset : PipelinePresets)
  {
    names += std::string(names.empty() ? "" : ", ") + preset.Name;
  }
  return names;
}

const char* PipelinePresetMeaningAt(int i)
{
  return i >= 0 && i < NumberOfPipelinePresets ? PipelinePresets[i].Meaning : nullptr;
}

const char* FormatNameAt(int i)
{
  const int n = static_cast<int>(sizeof(NamedFormats) / sizeof(NamedFormats[0]));
  return i >= 0 && i < n ? NamedFormats[i].Name : nullptr;
}

std::string FormatNames()
{
  std::string s;
  for (const auto& n : NamedFormats)
  {
    s += (s.empty() ? "" : ", ") + std::string(n.Name);
  }
  return s;
}

std::string FormatName(const NumberFormat& f)
{
  for (const auto& n : NamedFormats)
  {
    if (f == n.Format)
    {
      return n.Name;
    }
  }
  return "custom";
}

StageFormats StageFormats::Uniform(const NumberFormat& f)
{
  StageFormats s;
  s.Formats.fill(f);
  return s;
}

std::string Validate(const NumberFormat& f)
{
  TextStream msg;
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
  // Gradual underflow needs a normal binade: below exponent emin + p - 1 a
  // number has fewer than p bits, and a rounding there could carry past
  // emax (mpfr_subnormalize's behaviour is then undefined).
  if (f.Subnormals && f.EMax < f.EMin + f.Precision - 1)
  {
    msg << "format p=" << f.Precision << " [" << f.EMin << ", " << f.EMax
        << "] with subnormals has no normal numbers: emax must be at least emin + p - 1 = "
        << f.EMin + f.Precision - 1;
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
  }
  return std::string();
}

} // namespace pdvr
