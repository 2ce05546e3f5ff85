// RenderSettings: every setting that changes a pixel of a render, declared
// once. The table PDVR_RENDER_SETTINGS below is the one declaration of each
// setting (its kind, name, default, command-line flag and meaning); the
// struct's members, their validation, their text, JSON and cache-key forms,
// the VTK holder (Rendering/vtkPrecisionRenderSettings: the mapper, the
// landscape filter, the comparison and the ParaView representation share
// it) and the command line's options (Python/precisiondvr/cli/arguments.py)
// are all made from it. A new setting is one row here plus its uses (and
// its ParaView property, which Testing checks against this table).
//
// Execution choices that never change a bit (back-end, threads, empty-space
// skipping, vector lanes, early ray termination) are not render settings:
// they stay with the objects that execute.
#pragma once

#include "NumberFormat.h"

#include <string>
#include <vector>

namespace pdvr
{

enum class SettingKind : int
{
  Bool,
  Int,
  Long,
  Real,
  Text,
  FormatName, // "" (none; for Format also "custom") or a name of NumberFormat's table
  ProfileName // "" (the idealized pipeline) or a renderer profile (Base/Pipeline)
};

template <SettingKind K>
struct SettingValue;
template <>
struct SettingValue<SettingKind::Bool>
{
  using Type = bool;
};
template <>
struct SettingValue<SettingKind::Int>
{
  using Type = int;
};
template <>
struct SettingValue<SettingKind::Long>
{
  using Type = long;
};
template <>
struct SettingValue<SettingKind::Real>
{
  using Type = double;
};
template <>
struct SettingValue<SettingKind::Text>
{
  using Type = std::string;
};
template <>
struct SettingValue<SettingKind::FormatName>
{
  using Type = std::string;
};
template <>
struct SettingValue<SettingKind::ProfileName>
{
  using Type = std::string;
};

// X(kind, Name, default, "flag", "meaning"). Name is the VTK method stem
// (SetName/GetName) and the ParaView property name; flag the command
// line's --flag. In this order in texts, JSON and keys.
#define PDVR_RENDER_SETTINGS(X)                                                                    \
  X(FormatName, Format, "", "format",                                                              \
    "a named hardware format for every stage, with its real exponent range and subnormals, or a "  \
    "pipeline preset (fp16-fp32-addressing: fp16 arithmetic, fp32 sample positions); "             \
    "empty or custom: Precision, ExponentMin, ExponentMax and Subnormals")                         \
  X(Int, Precision, 24, "p", "pipeline precision p in bits for every stage without an override")  \
  X(Long, ExponentMin, -1000, "emin",                                                              \
    "smallest exponent, MPFR convention (a number is m 2^e with m in [0.5, 1)); custom format")   \
  X(Long, ExponentMax, 1000, "emax", "largest exponent, MPFR convention; custom format")           \
  X(Bool, Subnormals, false, "subnormals", "gradual underflow; custom format")                     \
  X(Int, PositionPrecision, 0, "position-p", "precision of the position stage (0: Precision)")    \
  X(Int, InterpolationPrecision, 0, "interpolation-p",                                             \
    "precision of the interpolation stage (0: Precision)")                                         \
  X(Int, ClassificationPrecision, 0, "classification-p",                                           \
    "precision of the classification stage (0: Precision)")                                        \
  X(Int, CorrectionPrecision, 0, "correction-p",                                                   \
    "precision of the opacity-correction stage (0: Precision)")                                    \
  X(Int, CompositingPrecision, 0, "compositing-p",                                                 \
    "precision of the compositing stage (0: Precision)")                                           \
  X(Int, ShadingPrecision, 0, "shading-p",                                                         \
    "precision of the shading stage, gradients and lighting of shaded scenes (0: Precision)")      \
  X(FormatName, PositionFormat, "", "position-format",                                             \
    "named format of the position stage (replaces its precision)")                                 \
  X(FormatName, InterpolationFormat, "", "interpolation-format",                                   \
    "named format of the interpolation stage (replaces its precision)")                            \
  X(FormatName, ClassificationFormat, "", "classification-format",                                 \
    "named format of the classification stage (replaces its precision)")                           \
  X(FormatName, CorrectionFormat, "", "correction-format",                                         \
    "named format of the opacity-correction stage (replaces its precision)")                       \
  X(FormatName, CompositingFormat, "", "compositing-format",                                       \
    "named format of the compositing stage (replaces its precision)")                              \
  X(FormatName, ShadingFormat, "", "shading-format",                                               \
    "named format of the shading stage (replaces its precision)")                                  \
  X(Int, Quantization, 0, "q",                                                                     \
    "input quantization q in bits (0 keeps the data; at most the data's own resolution)")          \
  X(Real, SamplesPerVoxel, 2.0, "s",                                                                \
    "sampling rate s in samples per voxel (the smallest spacing); 0: a still frame samples at the " \
    "distance VTK's stock volume mappers take (ParaView's Volume: vtkVolumeMapper's "             \
    "SpacingAdjustedSampleDistance, half the mean spacing, less below 100 cells a side)")          \
  X(Bool, VoxelOpacityUnitDistance, true, "voxel-unit-distance",                                   \
    "the opacity function refers to one voxel, so the correction exponent is 1/s (the paper's); " \
    "off: to the volume property's scalar opacity unit distance (ParaView's)")                     \
  X(ProfileName, RendererProfile, "", "profile",                                                   \
    "render as a real renderer's pipeline does (vtk-gpu, vtk-fixed-point; docs/audit.md) "        \
    "instead of the idealized one; it then ignores the formats and q")                              \
  X(Text, RendererProfileSettings, "", "profile-settings",                                         \
    "per-stage overrides of the renderer profile, key=value,... (storage, filter, table, "         \
    "arithmetic, output)")

struct RenderSettings
{
#define PDVR_SETTING_MEMBER(kind, name, value, flag, doc)                                          \
  SettingValue<SettingKind::kind>::Type name = value;
  PDVR_RENDER_SETTINGS(PDVR_SETTING_MEMBER)
#undef PDVR_SETTING_MEMBER

  bool operator==(const RenderSettings& other) const;
  bool operator!=(const RenderSettings& other) const { return !(*this == other); }

  // The per-stage settings by stage (0 position .. 4 compositing, 5 shading).
  int StagePrecision(int stage) const;
  const std::string& StageFormat(int stage) const;
};

// What the table says of one setting.
struct SettingDescriptor
{
  const char* Name;
  SettingKind Kind;
  const char* Flag;
  const char* Meaning;
};
const std::vector<SettingDescriptor>& RenderSettingDescriptors();

// One setting's value as text: "0"/"1", decimal integers, the shortest
// decimal that reads back as the same double, the string itself. Locale-free.
// An unknown name gives an empty string and sets *error.
std::string SettingText(const RenderSettings& settings, const std::string& name, std::string* error = nullptr);

// Sets one setting from text in the form SettingText writes (booleans also
// as true/false/on/off); empty on success, else why (unknown name, not a
// number, out of range, unknown format or profile). The setting is left
// as it was on error.
std::string SetSettingText(RenderSettings& settings, const std::string& name, const std::string& text);

// The stage formats the settings give: the base format (named, or
// Precision and the exponent range), then each stage's precision override,
// then each stage's named format. Empty on success, else why.
std::string ResolveStageFormats(const RenderSettings& settings, StageFormats* formats);

// Empty when a render may use these settings, else the first problem: the
// stage formats, q < 0 or q = 1, s not positive and finite, an unknown
// renderer profile or bad profile overrides. (q against the data's own
// resolution is checked where the data is.)
std::string Validate(const RenderSettings& settings);

// "position 11, interpolation 11, classification 11, correction 11,
// compositing 11 (fp16)": the p of each stage, a named format in
// parentheses (once when every stage has the same); "not valid: why".
std::string DescribeStagePrecisions(const RenderSettings& settings);

// The lowest stage precision (what the error models predict with), 0 when
// the settings are not valid.
int LowestStagePrecision(const RenderSettings& settings);

// Every setting as "|Name=text", prefixed by the key's version: the part of
// a render-cache key the settings decide. Two settings give the same text
// exactly when they are equal.
std::string KeyText(const RenderSettings& settings);
constexpr const char* RenderSettingsKeyVersion = "render-settings-1";

// JSON object {"Format": "fp16", "Precision": 24, ...}, every setting; reals
// as the shortest text that reads back exactly, so FromJson(ToJson(s)) == s.
std::string ToJson(const RenderSettings& settings);
// Reads such an object: settings it does not name keep their value; an
// unknown name, a wrong JSON type or a bad value is an error naming it
// (then *settings is unchanged). Empty on success.
std::string FromJson(const std::string& text, RenderSettings* settings);

// The precision p of a named format (fp16 -> 11), 0 for an unknown name.
int PrecisionOfFormat(const std::string& name);

} // namespace pdvr
