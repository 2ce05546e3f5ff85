// The render settings' one table (Base/Settings): every setting has a
// distinct name and flag; text and JSON round trips are exact; bad values
// are refused by name and leave the settings as they were; the stage
// formats resolve as the mapper used to resolve them; the key text tells
// any two different settings apart; and the one camera placement.
#include "CameraSettings.h"
#include "RenderSettings.h"
#include "TestHarness.h"

#include <cmath>
#include <set>

using namespace pdvr;

int main()
{
  // The table: names and flags unique, every setting reachable by text.
  std::set<std::string> names, flags;
  const RenderSettings defaults;
  for (const SettingDescriptor& d : RenderSettingDescriptors())
  {
    PDVR_CHECK(names.insert(d.Name).second);
    PDVR_CHECK(flags.insert(d.Flag).second);
    std::string err;
    const std::string text = SettingText(defaults, d.Name, &err);
    PDVR_CHECK(err.empty());
    RenderSettings copy;
    PDVR_CHECK(SetSettingText(copy, d.Name, text).empty());
    PDVR_CHECK(copy == defaults);
  }
  PDVR_CHECK(RenderSettingDescriptors().size() == 22);

  // Text: exact reals, locale-free integers, booleans in either spelling.
  RenderSettings s;
  PDVR_CHECK(SetSettingText(s, "SamplesPerVoxel", "0.1").empty());
  PDVR_CHECK_EQ(s.SamplesPerVoxel, 0.1);
  PDVR_CHECK(SettingText(s, "SamplesPerVoxel") == "0.1");
  PDVR_CHECK(SetSettingText(s, "SamplesPerVoxel", "1.0000000000000002").empty());
  PDVR_CHECK(SettingText(s, "SamplesPerVoxel") == "1.0000000000000002");
  PDVR_CHECK(SetSettingText(s, "Subnormals", "true").empty() && s.Subnormals);
  PDVR_CHECK(SetSettingText(s, "ExponentMin", "-1073").empty() && s.ExponentMin == -1073);

  // Refusals name the setting and change nothing.
  const RenderSettings before = s;
  PDVR_CHECK(PdvrHas(SetSettingText(s, "Precision", "24.5"), "Precision '24.5' is not an integer"));
  PDVR_CHECK(PdvrHas(SetSettingText(s, "SamplesPerVoxel", "1,5"), "SamplesPerVoxel '1,5'"));
  PDVR_CHECK(PdvrHas(SetSettingText(s, "SamplesPerVoxel", "inf"), "not a finite number"));
  PDVR_CHECK(PdvrHas(SetSettingText(s, "Format", "fp17"), "unknown Format 'fp17' (known: fp64"));
  PDVR_CHECK(PdvrHas(SetSettingText(s, "CompositingFormat", "custom"), "unknown CompositingFormat 'custom'"));
  PDVR_CHECK(PdvrHas(SetSettingText(s, "RendererProfile", "vtk-cpu"), "RendererProfile:"));
  PDVR_CHECK(PdvrHas(SetSettingText(s, "Subnormals", "maybe"), "is not a boolean"));
  PDVR_CHECK(PdvrHas(SetSettingText(s, "Gamma", "2"), "unknown render setting 'Gamma' (known: Format, Precision"));
  PDVR_CHECK(s == before);
  // "custom" is the empty Format: one spelling in keys.
  PDVR_CHECK(SetSettingText(s, "Format", "custom").empty() && s.Format.empty());

  // JSON: the whole table round-trips exactly; unknown names and wrong types refused.
  RenderSettings j;
  j.Format = "fp16";
  j.CompositingFormat = "fp32";
  j.InterpolationPrecision = 13;
  j.SamplesPerVoxel = 1.0 / 3.0;
  j.VoxelOpacityUnitDistance = false;
  j.RendererProfile = "vtk-gpu";
  j.RendererProfileSettings = "table=4096,arithmetic=fp16";
  RenderSettings back;
  PDVR_CHECK(FromJson(ToJson(j), &back).empty());
  PDVR_CHECK(back == j);
  PDVR_CHECK(KeyText(back) == KeyText(j));
  RenderSettings untouched = j;
  PDVR_CHECK(PdvrHas(FromJson("{\"Precision\": 12, \"Sharpness\": 1}", &untouched), "unknown setting 'Sharpness'"));
  PDVR_CHECK(PdvrHas(FromJson("{\"Precision\": \"12\"}", &untouched), "Precision has the wrong JSON type"));
  PDVR_CHECK(PdvrHas(FromJson("{\"Precision\": 12.5}", &untouched), "wrong JSON type"));
  PDVR_CHECK(PdvrHas(FromJson("[1]", &untouched), "not an object"));
  PDVR_CHECK(untouched == j);

  // The key text differs for every single changed setting.
  for (const SettingDescriptor& d : RenderSettingDescriptors())
  {
    RenderSettings changed;
    const std::string name = d.Name;
    std::string value = d.Kind == SettingKind::Bool ? (SettingText(changed, name) == "1" ? "0" : "1")
      : d.Kind == SettingKind::Real                 ? "3.5"
      : d.Kind == SettingKind::FormatName           ? "bf16"
      : d.Kind == SettingKind::ProfileName          ? "vtk-fixed-point"
      : d.Kind == SettingKind::Text                 ? "table=256"
                                                    : "7";
    PDVR_CHECK(SetSettingText(changed, name, value).empty());
    PDVR_CHECK(KeyText(changed) != KeyText(RenderSettings()));
  }

  // Resolution: the base format, stage precisions, stage formats.
  RenderSettings r;
  r.Format = "fp16";
  r.CorrectionPrecision = 30;
  r.CompositingFormat = "fp32";
  StageFormats f;
  PDVR_CHECK(ResolveStageFormats(r, &f).empty());
  PDVR_CHECK(f.Formats[0].Precision == 11 && f.Formats[0].EMax == 16);
  PDVR_CHECK(f.Formats[3].Precision == 30 && f.Formats[3].EMax == 16);
  PDVR_CHECK(f.Formats[4].Precision == 24 && f.Formats[4].EMax == 128);
  PDVR_CHECK(DescribeStagePrecisions(r) ==
    "position 11 (fp16), interpolation 11 (fp16), classification 11 (fp16), correction 30, compositing 24 (fp32), "
    "shading 11 (fp16)");
  PDVR_CHECK(LowestStagePrecision(r) == 11);
  RenderSettings uniform;
  uniform.Format = "fp16";
  PDVR_CHECK(DescribeStagePrecisions(uniform) ==
    "position 11, interpolation 11, classification 11, correction 11, compositing 11, shading 11 (fp16)");
  // A pipeline preset: every stage in fp16 but the positions in fp32; the
  // per-stage settings still apply on top; a stage is not a preset.
  RenderSettings addressing;
  PDVR_CHECK(SetSettingText(addressing, "Format", "fp16-fp32-addressing").empty());
  PDVR_CHECK(ResolveStageFormats(addressing, &f).empty());
  PDVR_CHECK(f.Formats[0].Precision == 24 && f.Formats[0].EMax == 128);
  for (int k = 1; k < NumberOfStages; ++k)
  {
    PDVR_CHECK(f.Formats[k].Precision == 11 && f.Formats[k].EMax == 16 && f.Formats[k].Subnormals);
  }
  PDVR_CHECK(LowestStagePrecision(addressing) == 11);
  addressing.PositionFormat = "fp16";
  PDVR_CHECK(ResolveStageFormats(addressing, &f).empty() && f.Formats[0].Precision == 11);
  addressing.PositionFormat.clear();
  addressing.CompositingPrecision = 20;
  PDVR_CHECK(ResolveStageFormats(addressing, &f).empty() && f.Formats[4].Precision == 20 && f.Formats[4].EMax == 16);
  PDVR_CHECK(KeyText(addressing) != KeyText(uniform));
  RenderSettings stagePreset;
  PDVR_CHECK(PdvrHas(SetSettingText(stagePreset, "PositionFormat", "fp16-fp32-addressing"), "unknown PositionFormat"));
  stagePreset.PositionFormat = "fp16-fp32-addressing"; // as a VTK setter stores it, unchecked
  PDVR_CHECK(PdvrHas(Validate(stagePreset), "unknown position format 'fp16-fp32-addressing'"));
  PDVR_CHECK(PdvrHas(SetSettingText(stagePreset, "Format", "fp17"), "fp16-fp32-addressing"));
  RenderSettings bad;
  bad.CorrectionPrecision = -3;
  PDVR_CHECK(PdvrHas(Validate(bad), "correction precision override -3 is negative"));
  PDVR_CHECK(PdvrHas(DescribeStagePrecisions(bad), "not valid: "));
  PDVR_CHECK(LowestStagePrecision(bad) == 0);
  bad = RenderSettings();
  bad.Precision = 1;
  PDVR_CHECK(PdvrHas(Validate(bad), "p=1"));
  bad = RenderSettings();
  bad.Quantization = 1;
  PDVR_CHECK(PdvrHas(Validate(bad), "q=1"));
  bad = RenderSettings();
  bad.SamplesPerVoxel = -0.5;
  PDVR_CHECK(PdvrHas(Validate(bad), "s=-0.5"));
  // s = 0: the stock Volume's sample distance.
  bad.SamplesPerVoxel = 0.0;
  PDVR_CHECK(Validate(bad).empty());
  bad = RenderSettings();
  bad.RendererProfile = "vtk-gpu";
  bad.RendererProfileSettings = "tabel=3";
  PDVR_CHECK(PdvrHas(Validate(bad), "renderer profile vtk-gpu:"));
  PDVR_CHECK(PrecisionOfFormat("bf16") == 8 && PrecisionOfFormat("fp64") == 53 && PrecisionOfFormat("x") == 0);

  // The camera: the placement of docs/numerics.md section 8.
  CameraSettings cam;
  const double bounds[6] = { -1, 1, -1, 1, -1, 1 };
  PlacedCamera placed;
  PDVR_CHECK(PlaceCamera(cam, bounds, &placed).empty());
  const double radius = 0.5 * std::sqrt(12.0);
  const double dist = radius / std::sin((30.0 * (3.14159265358979323846 / 180.0)) / 2.0);
  PDVR_CHECK_EQ(placed.Position[2], (dist * 2.0) / std::sqrt(6.0));
  PDVR_CHECK_EQ(placed.FocalPoint[0], 0.0);
  PDVR_CHECK(placed.ViewUp[1] == 1.0 && placed.OrthogonalizeViewUp && placed.ParallelScale == radius);
  // An angle at which (a * pi) / 180 and a * (pi / 180) differ: the
  // canonical one is the second.
  cam.ViewAngle = 10.2;
  PDVR_CHECK(PlaceCamera(cam, bounds, &placed).empty());
  const double canonical = radius / std::sin((10.2 * (3.14159265358979323846 / 180.0)) / 2.0);
  const double landscapeForm = radius / std::sin(((10.2 * 3.14159265358979323846) / 180.0) / 2.0);
  PDVR_CHECK(canonical != landscapeForm); // else this check would not tell the forms apart
  PDVR_CHECK_EQ(placed.Position[0], (canonical * 1.0) / std::sqrt(6.0));
  cam.CameraDirection = { 0.0, 2.0, 0.0 };
  PDVR_CHECK(PlaceCamera(cam, bounds, &placed).empty() && placed.ViewUp[2] == 1.0);
  cam.CameraDirection = { 0.0, 0.0, 0.0 };
  PDVR_CHECK(PdvrHas(PlaceCamera(cam, bounds, &placed), "camera direction"));
  cam = CameraSettings();
  cam.ViewAngle = 180.0;
  PDVR_CHECK(PdvrHas(PlaceCamera(cam, bounds, &placed), "view angle 180"));
  cam = CameraSettings();
  cam.UseExplicitCamera = true;
  cam.CameraPosition = { 3, 4, 5 };
  cam.CameraViewUp = { 0.1, 1, 0 };
  PDVR_CHECK(PlaceCamera(cam, bounds, &placed).empty() && placed.ViewUp[0] == 0.1 && !placed.OrthogonalizeViewUp);
  cam.CameraFocalPoint = { 3, 4, 5 };
  PDVR_CHECK(PdvrHas(PlaceCamera(cam, bounds, &placed), "position is its focal point"));
  PDVR_CHECK(KeyText(CameraSettings()) != KeyText(cam));
  return PDVR_TEST_RESULT();
}
