/**
 * @class vtkPrecisionRenderSettings
 * @brief Every setting that changes a pixel of a precision render (stage
 * formats, q, s, the opacity unit-distance convention, the renderer
 * profile), held once and shared: vtkPrecisionVolumeMapper, vtkSNRLandscape,
 * vtkPrecisionReferenceComparison and the ParaView representation each
 * render with one (SetRenderSettings shares an instance).
 *
 * The settings are declared once, in Base/Settings/RenderSettings.h
 * (PDVR_RENDER_SETTINGS: kind, name, default, command-line flag, meaning);
 * this class's Set<Name>/Get<Name> methods are made from that table, so the
 * VTK layer only forwards (as TTK's filters forward to their base). A named
 * format setting also has Set<Name>Index(int) for the server-manager XML's
 * enumerations (0 none, then NumberFormat's table in order), and so has the
 * renderer profile (0 the idealized pipeline, 1 vtk-gpu, 2 vtk-fixed-point).
 * Values are checked when a render uses them (GetValidationError says the
 * first problem); SetSettingFromText checks at once, for command lines.
 */
#ifndef vtkPrecisionRenderSettings_h
#define vtkPrecisionRenderSettings_h

#include "PrecisionDVRRenderingModule.h"
#include "RenderSettings.h" // the table the methods are made from
#include "vtkObject.h"

#include <string>

// The methods of one setting, by kind (the table's first column).
#define PDVR_VTK_SETTING_Bool(name)                                                                \
  void Set##name(bool v)                                                                           \
  {                                                                                                \
    if (this->Settings.name != v)                                                                  \
    {                                                                                              \
      this->Settings.name = v;                                                                     \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  bool Get##name() { return this->Settings.name; }                                                 \
  void name##On() { this->Set##name(true); }                                                       \
  void name##Off() { this->Set##name(false); }
#define PDVR_VTK_SETTING_NUMBER(name, type)                                                        \
  void Set##name(type v)                                                                           \
  {                                                                                                \
    if (!(this->Settings.name == v))                                                               \
    {                                                                                              \
      this->Settings.name = v;                                                                     \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  type Get##name() { return this->Settings.name; }
#define PDVR_VTK_SETTING_Int(name) PDVR_VTK_SETTING_NUMBER(name, int)
#define PDVR_VTK_SETTING_Long(name) PDVR_VTK_SETTING_NUMBER(name, long)
#define PDVR_VTK_SETTING_Real(name) PDVR_VTK_SETTING_NUMBER(name, double)
#define PDVR_VTK_SETTING_Text(name)                                                                \
  void Set##name(const char* v)                                                                    \
  {                                                                                                \
    const std::string value = v ? v : "";                                                          \
    if (this->Settings.name != value)                                                              \
    {                                                                                              \
      this->Settings.name = value;                                                                 \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  const char* Get##name() { return this->Settings.name.c_str(); }
#define PDVR_VTK_SETTING_FormatName(name)                                                          \
  PDVR_VTK_SETTING_Text(name) void Set##name##Index(int index)                                     \
  {                                                                                                \
    this->Set##name(vtkPrecisionRenderSettings::GetFormatNameOfIndex(index));                      \
  }                                                                                                \
  int Get##name##Index() { return vtkPrecisionRenderSettings::GetIndexOfFormat(this->Get##name()); }
#define PDVR_VTK_SETTING_ProfileName(name)                                                         \
  PDVR_VTK_SETTING_Text(name) void Set##name##Index(int index)                                     \
  {                                                                                                \
    this->Set##name(vtkPrecisionRenderSettings::GetRendererProfileNameOfIndex(index));             \
  }
#define PDVR_VTK_SETTING(kind, name, value, flag, doc) PDVR_VTK_SETTING_##kind(name)

class PRECISIONDVRRENDERING_EXPORT vtkPrecisionRenderSettings : public vtkObject
{
public:
  static vtkPrecisionRenderSettings* New();
  vtkTypeMacro(vtkPrecisionRenderSettings, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // Set<Name>, Get<Name> (and <Name>On/Off, Set<Name>Index) of every
  // setting of Base/Settings/RenderSettings.h.
  PDVR_RENDER_SETTINGS(PDVR_VTK_SETTING)

  /**
   * The first problem a render would report with these settings (the stage
   * formats, q, s, the renderer profile and its overrides); empty when valid.
   */
  const char* GetValidationError();

  /**
   * The precision p each stage computes in, e.g. "position 11, ...,
   * compositing 11 (fp16)"; "not valid: " and the reason otherwise. For
   * the ParaView panel's Effective Precisions.
   */
  const char* GetEffectivePrecisions();

  /** The lowest stage precision (what error models predict with); 0 when not valid. */
  int GetLowestPrecision();

  ///@{
  /**
   * One setting by name, as text (exact, locale-free: "0.1", "1", "fp16").
   * SetSettingFromText checks the value at once and returns false with
   * GetLastError naming the problem (the setting then keeps its value).
   */
  const char* GetSettingText(const char* name);
  bool SetSettingFromText(const char* name, const char* text);
  const char* GetLastError() { return this->LastError.c_str(); }
  ///@}

  ///@{
  /**
   * Every setting as one JSON object ({"Format": "fp16", ...}; reals exact),
   * and reading one: names not in it keep their values; an unknown name or
   * a bad value fails (GetLastError) and changes nothing.
   */
  const char* GetSettingsJSON();
  bool SetSettingsJSON(const char* json);
  ///@}

  /** The settings' part of a render-cache key (every setting, exact). */
  const char* GetKeyText();

  /** Copies every setting (one Modified when anything changed). */
  void DeepCopy(vtkPrecisionRenderSettings* other);

  ///@{
  /**
   * The table the settings are declared in, for command lines and docs:
   * name (the Set/Get stem), kind ("bool", "int", "long", "real", "text",
   * "format", "profile"), command-line flag, meaning, and default as text.
   */
  static int GetNumberOfSettings();
  static const char* GetSettingName(int i);
  static const char* GetSettingKind(int i);
  static const char* GetSettingFlag(int i);
  static const char* GetSettingMeaning(int i);
  static const char* GetSettingDefault(int i);
  ///@}

  ///@{
  /**
   * The named formats of the XML enumerations: index 0 is none (""), index
   * i >= 1 NumberFormat's i-th name (fp64, fp32, ...), then the pipeline
   * presets (fp16-fp32-addressing, ...: Format's enumeration lists them, a
   * stage's does not, and a stage refuses one by name); an index past the
   * end gives a name the settings refuse. GetIndexOfFormat is the inverse
   * (-1 for an unknown name). GetFormatPrecision is the p of a name (0:
   * unknown, or a preset).
   */
  static const char* GetFormatNameOfIndex(int index);
  static int GetIndexOfFormat(const char* name);
  static int GetNumberOfFormats();
  static int GetNumberOfPipelinePresets();
  static const char* GetPipelinePresetMeaning(int i);
  static int GetFormatPrecision(const char* name);
  ///@}

  /**
   * The renderer profiles of the XML enumeration: 0 the idealized pipeline
   * (""), 1 vtk-gpu, 2 vtk-fixed-point; past the end a name the settings refuse.
   */
  static const char* GetRendererProfileNameOfIndex(int index);

#ifndef __VTK_WRAP__
  const pdvr::RenderSettings& GetValue() const { return this->Settings; }
  void SetValue(const pdvr::RenderSettings& value);
#endif

protected:
  vtkPrecisionRenderSettings();
  ~vtkPrecisionRenderSettings() override;

  pdvr::RenderSettings Settings;

private:
  vtkPrecisionRenderSettings(const vtkPrecisionRenderSettings&) = delete;
  void operator=(const vtkPrecisionRenderSettings&) = delete;
  std::string Text; // the storage of the const char* answers
  std::string LastError;
};

#endif
