#include "RenderSettings.h"

#include "Json.h"
#include "NumberText.h"
#include "PipelineProfile.h"

#include <cmath>
#include <limits>

namespace pdvr
{

bool RenderSettings::operator==(const RenderSettings& other) const
{
#define PDVR_SETTING_EQUAL(kind, name, value, flag, doc)                                           \
  if (!(this->name == other.name))                                                                 \
  {                                                                                                \
    return false;                                                                                  \
  }
  PDVR_RENDER_SETTINGS(PDVR_SETTING_EQUAL)
#undef PDVR_SETTING_EQUAL
  return true;
}

int RenderSettings::StagePrecision(int stage) const
{
  const int precisions[NumberOfStages] = { this->PositionPrecision, this->InterpolationPrecision,
    this->ClassificationPrecision, this->CorrectionPrecision, this->CompositingPrecision,
    this->ShadingPrecision };
  return stage >= 0 && stage < NumberOfStages ? precisions[stage] : 0;
}

const std::string& RenderSettings::StageFormat(int stage) const
{
  const std::string* formats[NumberOfStages] = { &this->PositionFormat, &this->InterpolationFormat,
    &this->ClassificationFormat, &this->CorrectionFormat, &this->CompositingFormat, &this->ShadingFormat };
  static const std::string none;
  return stage >= 0 && stage < NumberOfStages ? *formats[stage] : none;
}

const std::vector<SettingDescriptor>& RenderSettingDescriptors()
{
  static const std::vector<SettingDescriptor> table = {
#define PDVR_SETTING_DESCRIPTOR(kind, name, value, flag, doc) { #name, SettingKind::kind, flag, doc },
    PDVR_RENDER_SETTINGS(PDVR_SETTING_DESCRIPTOR)
#undef PDVR_SETTING_DESCRIPTOR
  };
  return table;
}

namespace
{
// Text of each kind's value, and reading it back.
std::string ToText(bool v)
{
  return v ? "1" : "0";
}
std::string ToText(int v)
{
  return std::to_string(v);
}
std::string ToText(long v)
{
  return std::to_string(v);
}
std::string ToText(double v)
{
  return FormatDouble(v);
}
std::string ToText(const std::string& v)
{
  return v;
}

std::string FromText(const std::string& name, const std::string& text, bool& out)
{
  if (text == "1" || text == "true" || text == "on")
  {
    out = true;
  }
  else if (text == "0" || text == "false" || text == "off")
  {
    out = false;
  }
  else
  {
    return name + " '" + text + "' is not a boolean (0 or 1)";
  }
  return std::string();
}

template <class Integer>
std::string FromTextInteger(const std::string& name, const std::string& text, Integer& out)
{
  long long v = 0;
  if (!ParseInteger(text, v) || v < std::numeric_limits<Integer>::min() || v > std::numeric_limits<Integer>::max())
  {
    return name + " '" + text + "' is not an integer";
  }
  out = static_cast<Integer>(v);
  return std::string();
}
std::string FromText(const std::string& name, const std::string& text, int& out)
{
  return FromTextInteger(name, text, out);
}
std::string FromText(const std::string& name, const std::string& text, long& out)
{
  return FromTextInteger(name, text, out);
}

std::string FromText(const std::string& name, const std::string& text, double& out)
{
  double v = 0.0;
  if (!ParseDouble(text, v) || !std::isfinite(v))
  {
    return name + " '" + text + "' is not a finite number";
  }
  out = v;
  return std::string();
}

std::string FromText(const std::string&, const std::string& text, std::string& out)
{
  out = text;
  return std::string();
}

// A kind's own rule beyond its type: names must be known.
std::string CheckKind(SettingKind kind, const std::string& name, std::string& value)
{
  if (kind == SettingKind::FormatName)
  {
    if (value == "custom" && name == "Format")
    {
      value.clear(); // "custom" and "" are the same choice; one text in keys
    }
    // Format, which sets every stage, also takes a pipeline preset; a
    // stage's format is one format.
    const bool isPreset = name == "Format" && PipelinePresetByName(value, nullptr);
    if (!value.empty() && !isPreset && !FormatByName(value, nullptr))
    {
      return "unknown " + name + " '" + value + "' (known: " + FormatNames() +
        (name == "Format" ? ", custom, " + PipelinePresetNames() + ")" : ")");
    }
  }
  if (kind == SettingKind::ProfileName && !value.empty())
  {
    pipeline::PipelineProfile profile;
    std::string err;
    if (!pipeline::ProfileByName(value, &profile, &err))
    {
      return name + ": " + err;
    }
  }
  return std::string();
}
template <class T>
std::string CheckKind(SettingKind, const std::string&, T&)
{
  return std::string();
}
} // namespace

std::string SettingText(const RenderSettings& settings, const std::string& name, std::string* error)
{
#define PDVR_SETTING_TEXT(kind, member, value, flag, doc)                                          \
  if (name == #member)                                                                             \
  {                                                                                                \
    return ToText(settings.member);                                                                \
  }
  PDVR_RENDER_SETTINGS(PDVR_SETTING_TEXT)
#undef PDVR_SETTING_TEXT
  if (error)
  {
    *error = "unknown render setting '" + name + "'";
  }
  return std::string();
}

std::string SetSettingText(RenderSettings& settings, const std::string& name, const std::string& text)
{
#define PDVR_SETTING_FROM_TEXT(kind, member, value, flag, doc)                                     \
  if (name == #member)                                                                             \
  {                                                                                                \
    SettingValue<SettingKind::kind>::Type v = settings.member;                                     \
    std::string err = FromText(name, text, v);                                                     \
    if (err.empty())                                                                               \
    {                                                                                              \
      err = CheckKind(SettingKind::kind, name, v);                                                 \
    }                                                                                              \
    if (err.empty())                                                                               \
    {                                                                                              \
      settings.member = v;                                                                         \
    }                                                                                              \
    return err;                                                                                    \
  }
  PDVR_RENDER_SETTINGS(PDVR_SETTING_FROM_TEXT)
#undef PDVR_SETTING_FROM_TEXT
  std::string known;
  for (const SettingDescriptor& d : RenderSettingDescriptors())
  {
    known += (known.empty() ? "" : ", ") + std::string(d.Name);
  }
  return "unknown render setting '" + name + "' (known: " + known + ")";
}

std::string ResolveStageFormats(const RenderSettings& settings, StageFormats* out)
{
  NumberFormat base;
  base.Precision = settings.Precision;
  base.EMin = settings.ExponentMin;
  base.EMax = settings.ExponentMax;
  base.Subnormals = settings.Subnormals;
  StageFormats formats;
  if (PipelinePresetByName(settings.Format, &formats))
  {
    // The preset's stages; the per-stage settings below apply on top.
  }
  else if (!settings.Format.empty() && settings.Format != "custom" && !FormatByName(settings.Format, &base))
  {
    return "unknown format '" + settings.Format + "' (known: " + FormatNames() + ", custom, " + PipelinePresetNames() + ")";
  }
  else
  {
    formats = StageFormats::Uniform(base);
  }
  for (int k = 0; k < NumberOfStages; ++k)
  {
    const char* stage = StageName(static_cast<Stage>(k));
    const int p = settings.StagePrecision(k);
    if (p < 0)
    {
      return std::string(stage) + " precision override " + std::to_string(p) + " is negative (0 means none)";
    }
    if (p > 0)
    {
      formats.Formats[k].Precision = p;
    }
    const std::string& name = settings.StageFormat(k);
    if (!name.empty() && !FormatByName(name, &formats.Formats[k]))
    {
      return std::string("unknown ") + stage + " format '" + name + "' (known: " + FormatNames() + ")";
    }
  }
  const std::string err = Validate(formats);
  if (err.empty() && out)
  {
    *out = formats;
  }
  return err;
}

std::string Validate(const RenderSettings& settings)
{
  std::string err = ResolveStageFormats(settings, nullptr);
  if (!err.empty())
  {
    return err;
  }
  if (settings.Quantization < 0 || settings.Quantization == 1)
  {
    return "quantization q=" + std::to_string(settings.Quantization) +
      " is below the minimum of 2 bits (0 keeps the data as it is)";
  }
  if (!(settings.SamplesPerVoxel >= 0.0) || !std::isfinite(settings.SamplesPerVoxel))
  {
    return "sampling rate s=" + FormatDouble(settings.SamplesPerVoxel) +
      " must be a positive number of samples per voxel, or 0 for the stock Volume's sample distance";
  }
  if (!settings.RendererProfile.empty())
  {
    pipeline::PipelineProfile profile;
    if (!pipeline::ProfileByName(settings.RendererProfile, &profile, &err) ||
      !pipeline::ApplyOverrides(settings.RendererProfileSettings, &profile, &err))
    {
      return "renderer profile " + settings.RendererProfile + ": " + err;
    }
  }
  return std::string();
}

std::string DescribeStagePrecisions(const RenderSettings& settings)
{
  StageFormats stages;
  const std::string bad = ResolveStageFormats(settings, &stages);
  if (!bad.empty())
  {
    return "not valid: " + bad;
  }
  std::string names[NumberOfStages];
  bool uniform = true;
  for (int k = 0; k < NumberOfStages; ++k)
  {
    names[k] = FormatName(stages.Formats[k]);
    uniform = uniform && names[k] == names[0];
  }
  std::string text;
  for (int k = 0; k < NumberOfStages; ++k)
  {
    text += std::string(k ? ", " : "") + StageName(static_cast<Stage>(k)) + " " +
      std::to_string(stages.Formats[k].Precision);
    if (!uniform && names[k] != "custom")
    {
      text += " (" + names[k] + ")";
    }
  }
  if (uniform && names[0] != "custom")
  {
    text += " (" + names[0] + ")";
  }
  return text;
}

int LowestStagePrecision(const RenderSettings& settings)
{
  StageFormats stages;
  if (!ResolveStageFormats(settings, &stages).empty())
  {
    return 0;
  }
  int lowest = stages.Formats[0].Precision;
  for (int k = 1; k < NumberOfStages; ++k)
  {
    lowest = std::min(lowest, stages.Formats[k].Precision);
  }
  return lowest;
}

std::string KeyText(const RenderSettings& settings)
{
  std::string key = RenderSettingsKeyVersion;
#define PDVR_SETTING_KEY(kind, member, value, flag, doc) key += "|" #member "=" + ToText(settings.member);
  PDVR_RENDER_SETTINGS(PDVR_SETTING_KEY)
#undef PDVR_SETTING_KEY
  return key;
}

namespace
{
std::string JsonString(const std::string& s)
{
  std::string out = "\"";
  for (const char c : s)
  {
    const unsigned char u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\')
    {
      out += '\\';
      out += c;
    }
    else if (u < 0x20)
    {
      static const char hex[] = "0123456789abcdef";
      out += "\\u00";
      out += hex[u >> 4];
      out += hex[u & 15];
    }
    else
    {
      out += c;
    }
  }
  return out + "\"";
}
std::string JsonValue(bool v)
{
  return v ? "true" : "false";
}
std::string JsonValue(int v)
{
  return std::to_string(v);
}
std::string JsonValue(long v)
{
  return std::to_string(v);
}
std::string JsonValue(double v)
{
  return FormatDouble(v);
}
std::string JsonValue(const std::string& v)
{
  return JsonString(v);
}

// A JSON value as the text SetSettingText reads, if its type fits the kind.
bool JsonAsText(const json::Value& v, SettingKind kind, std::string& text)
{
  switch (kind)
  {
    case SettingKind::Bool:
      if (v.T != json::Value::Bool)
      {
        return false;
      }
      text = v.N != 0.0 ? "1" : "0";
      return true;
    case SettingKind::Int:
    case SettingKind::Long:
      if (v.T != json::Value::Number || v.N != std::floor(v.N) || std::fabs(v.N) > 9.0e15)
      {
        return false;
      }
      text = std::to_string(static_cast<long long>(v.N));
      return true;
    case SettingKind::Real:
      if (v.T != json::Value::Number)
      {
        return false;
      }
      text = FormatDouble(v.N);
      return true;
    default:
      if (v.T != json::Value::String)
      {
        return false;
      }
      text = v.S;
      return true;
  }
}
} // namespace

std::string ToJson(const RenderSettings& settings)
{
  std::string out = "{";
  const char* separator = "";
#define PDVR_SETTING_JSON(kind, member, value, flag, doc)                                          \
  out += separator;                                                                                \
  out += "\"" #member "\": " + JsonValue(settings.member);                                         \
  separator = ", ";
  PDVR_RENDER_SETTINGS(PDVR_SETTING_JSON)
#undef PDVR_SETTING_JSON
  return out + "}";
}

std::string FromJson(const std::string& text, RenderSettings* settings)
{
  json::Value root;
  std::string err = json::Parse(text, root);
  if (!err.empty())
  {
    return "render settings: " + err;
  }
  if (root.T != json::Value::Object)
  {
    return "render settings: the JSON is not an object";
  }
  RenderSettings read = *settings;
  for (const auto& member : root.O)
  {
    const SettingDescriptor* descriptor = nullptr;
    for (const SettingDescriptor& d : RenderSettingDescriptors())
    {
      if (member.first == d.Name)
      {
        descriptor = &d;
      }
    }
    if (!descriptor)
    {
      return "render settings: unknown setting '" + member.first + "'";
    }
    std::string value;
    if (!JsonAsText(member.second, descriptor->Kind, value))
    {
      return "render settings: " + member.first + " has the wrong JSON type";
    }
    err = SetSettingText(read, member.first, value);
    if (!err.empty())
    {
      return "render settings: " + err;
    }
  }
  *settings = read;
  return std::string();
}

int PrecisionOfFormat(const std::string& name)
{
  NumberFormat f;
  return FormatByName(name, &f) ? f.Precision : 0;
}

} // namespace pdvr
