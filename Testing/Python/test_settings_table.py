"""The render settings are declared once (Base/Settings/RenderSettings.h):
everything else that lists them is checked against that table here, so a
setting or a named format added there and not elsewhere fails this test.

- Plugin/PrecisionDVRSettings.xml's RenderSettings proxy has one property
  per setting (and no other but its two information properties), with the
  table's command, kind and default (VoxelOpacityUnitDistance defaults off
  and SamplesPerVoxel 0, the stock Volume's sample distance, there: ParaView's
  conventions; the landscape's settings proxy puts the table's unit distance
  back, and its renders take their s from its axes), and each named-format enumeration lists exactly
  NumberFormat's formats in its order, the profile enumeration exactly the
  single-renderer profiles;
- no other server-manager XML file declares a format or profile
  enumeration of its own, or a render setting outside a settings subproxy;
- the wrapped vtkPrecisionRenderSettings has Set/Get for every setting;
- the command line's formats and options come from the table."""
import glob
import os
import xml.etree.ElementTree as ET

from precisiondvr_vtk.PrecisionDVRRendering import vtkPrecisionRenderSettings as S
from precisiondvr.cli import arguments
from precisiondvr.cli import parser as cli_parser

from harness import check, finish

here = os.path.dirname(os.path.abspath(__file__))
# Settings whose GUI default is ParaView's convention, not the table's (the
# paper's): the representation's XML default.
PARAVIEW_CONVENTIONS = {"VoxelOpacityUnitDistance": "0", "SamplesPerVoxel": "0"}
plugin = os.path.join(here, "..", "..", "Plugin")
table = [(S.GetSettingName(i), S.GetSettingKind(i), S.GetSettingFlag(i), S.GetSettingDefault(i))
         for i in range(S.GetNumberOfSettings())]
names = [t[0] for t in table]
formats = [S.GetFormatNameOfIndex(i) for i in range(1, S.GetNumberOfFormats() + 1)]
presets = [S.GetFormatNameOfIndex(i) for i in range(S.GetNumberOfFormats() + 1,
                                                     S.GetNumberOfFormats() + S.GetNumberOfPipelinePresets() + 1)]
check(presets == ["fp16-fp32-addressing", "bf16-fp32-addressing"], "the pipeline presets: %s" % presets)
profiles = []
while S.GetRendererProfileNameOfIndex(len(profiles) + 1) not in ("unknown-profile-index",):
    profiles.append(S.GetRendererProfileNameOfIndex(len(profiles) + 1))
check(formats[:2] == ["fp64", "fp32"] and len(formats) >= 7, "NumberFormat's formats: %s" % formats)
check(profiles == ["vtk-gpu", "vtk-fixed-point"], "single-renderer profiles: %s" % profiles)

settings_xml = ET.parse(os.path.join(plugin, "PrecisionDVRSettings.xml")).getroot()
proxies = {p.get("name"): p for p in settings_xml.iter("Proxy")}
render = proxies["RenderSettings"]
properties = {p.get("name"): p for p in render if p.tag.endswith("VectorProperty")}
information = {n for n, p in properties.items() if p.get("information_only") == "1"}
check(information == {"EffectivePrecisions", "LowestPrecision"}, "information properties: %s" % sorted(information))
check(sorted(set(properties) - information) == sorted(names),
      "one XML property per setting (missing %s, extra %s)"
      % (sorted(set(names) - set(properties)), sorted(set(properties) - information - set(names))))


def entries(prop):
    domain = prop.find("EnumerationDomain")
    return [(int(e.get("value")), e.get("text")) for e in domain.iter("Entry")] if domain is not None else None


xml_tag = {"bool": "IntVectorProperty", "int": "IntVectorProperty", "long": "IntVectorProperty",
           "real": "DoubleVectorProperty", "text": "StringVectorProperty", "format": "IntVectorProperty",
           "profile": "IntVectorProperty"}
for name, kind, flag, default in table:
    prop = properties.get(name)
    if prop is None:
        continue
    command = "Set%sIndex" % name if kind in ("format", "profile") else "Set%s" % name
    check(prop.get("command") == command and hasattr(S(), command), "%s: command %s (%s)" % (name, command, prop.get("command")))
    check(prop.tag == xml_tag[kind], "%s: %s for a %s setting" % (name, prop.tag, kind))
    xml_default = prop.get("default_values", "")
    expected = {"format": "0", "profile": "0"}.get(kind, default)
    if name in PARAVIEW_CONVENTIONS:
        expected = PARAVIEW_CONVENTIONS[name]  # LandscapeRenderSettings puts the table's back
    if kind == "real":
        same = float(xml_default) == float(expected)
    else:
        same = xml_default == expected
    check(same, "%s: XML default %r, table %r" % (name, xml_default, expected))
    if kind == "format":
        first = "custom" if name == "Format" else "none"
        # Format, which sets every stage, also lists the pipeline presets.
        listed = formats + (presets if name == "Format" else [])
        check(entries(prop) == [(0, first)] + [(i + 1, f) for i, f in enumerate(listed)],
              "%s: the enumeration is NumberFormat's formats in order%s (%s)"
              % (name, " and the presets" if name == "Format" else "", entries(prop)))
    if kind == "profile":
        e = entries(prop)
        check(e is not None and [t for _, t in e[1:]] == profiles and [v for v, _ in e] == list(range(len(profiles) + 1)),
              "%s: the enumeration is the profiles in order (%s)" % (name, e))
    s = S()
    check(hasattr(s, "Set" + name) and hasattr(s, "Get" + name), "%s: Set/Get of the VTK holder" % name)
landscape = proxies["LandscapeRenderSettings"]
for name in ["VoxelOpacityUnitDistance"]:  # (its s is the landscape's own axis)
    override = [p for p in landscape if p.get("name") == name]
    check(len(override) == 1 and override[0].get("default_values") == dict((t[0], t[3]) for t in table)[name],
          "the landscape's settings take the table's %s" % name)

# Nowhere else: no format list, no settings property outside the settings proxies.
for path in sorted(glob.glob(os.path.join(plugin, "*.xml"))):
    if path.endswith("PrecisionDVRSettings.xml"):
        continue
    root = ET.parse(path).getroot()
    texts = {e.get("text") for e in root.iter("Entry")}
    check(not (texts & set(formats + profiles)), "%s lists no formats or profiles of its own (%s)"
          % (os.path.basename(path), sorted(texts & set(formats + profiles))))
    declared = {p.get("name") for p in root.iter() if p.tag.endswith("VectorProperty") and p.get("command")}
    check(not (declared & set(names)), "%s declares no render setting (%s)" % (os.path.basename(path), sorted(declared & set(names))))

# The command line: its formats are the table's, and every setting is an option.
check(list(arguments.FORMATS) == formats, "the CLI's formats are NumberFormat's (%s)" % (arguments.FORMATS,))
render_parser = next(a for a in cli_parser()._subparsers._group_actions[0].choices.values() if a.prog.endswith(" render"))
options = {o for a in render_parser._actions for o in a.option_strings}
check(all("--" + flag in options for _, _, flag, _ in table),
      "every setting is an option of precision-dvr render (missing %s)"
      % [flag for _, _, flag, _ in table if "--" + flag not in options])
finish("test_settings_table")
