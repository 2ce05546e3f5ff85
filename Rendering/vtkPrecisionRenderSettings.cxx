#include "vtkPrecisionRenderSettings.h"

#include "PipelineProfile.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkPrecisionRenderSettings);

vtkPrecisionRenderSettings::vtkPrecisionRenderSettings() = default;
vtkPrecisionRenderSettings::~vtkPrecisionRenderSettings() = default;

const char* vtkPrecisionRenderSettings::GetValidationError()
{
  this->Text = pdvr::Validate(this->Settings);
  return this->Text.c_str();
}

const char* vtkPrecisionRenderSettings::GetEffectivePrecisions()
{
  this->Text = pdvr::DescribeStagePrecisions(this->Settings);
  return this->Text.c_str();
}

int vtkPrecisionRenderSettings::GetLowestPrecision()
{
  return pdvr::LowestStagePrecision(this->Settings);
}

const char* vtkPrecisionRenderSettings::GetSettingText(const char* name)
{
  this->Text = pdvr::SettingText(this->Settings, name ? name : "", &this->LastError);
  return this->Text.c_str();
}

bool vtkPrecisionRenderSettings::SetSettingFromText(const char* name, const char* text)
{
  pdvr::RenderSettings changed = this->Settings;
  this->LastError = pdvr::SetSettingText(changed, name ? name : "", text ? text : "");
  if (!this->LastError.empty())
  {
    return false;
  }
  this->SetValue(changed);
  return true;
}

const char* vtkPrecisionRenderSettings::GetSettingsJSON()
{
  this->Text = pdvr::ToJson(this->Settings);
  return this->Text.c_str();
}

bool vtkPrecisionRenderSettings::SetSettingsJSON(const char* json)
{
  pdvr::RenderSettings read = this->Settings;
  this->LastError = pdvr::FromJson(json ? json : "", &read);
  if (!this->LastError.empty())
  {
    return false;
  }
  this->SetValue(read);
  return true;
}

const char* vtkPrecisionRenderSettings::GetKeyText()
{
  this->Text = pdvr::KeyText(this->Settings);
  return this->Text.c_str();
}

void vtkPrecisionRenderSettings::SetValue(const pdvr::RenderSettings& value)
{
  if (this->Settings != value)
  {
    this->Settings = value;
    this->Modified();
  }
}

void vtkPrecisionRenderSettings::DeepCopy(vtkPrecisionRenderSettings* other)
{
  if (other)
  {
    this->SetValue(other->Settings);
  }
}

namespace
{
const pdvr::SettingDescriptor* Descriptor(int i)
{
  const auto& table = pdvr::RenderSettingDescriptors();
  return i >= 0 && i < static_cast<int>(table.size()) ? &table[i] : nullptr;
}

const char* KindName(pdvr::SettingKind kind)
{
  switch (kind)
  {
    case pdvr::SettingKind::Bool:
      return "bool";
    case pdvr::SettingKind::Int:
      return "int";
    case pdvr::SettingKind::Long:
      return "long";
    case pdvr::SettingKind::Real:
      return "real";
    case pdvr::SettingKind::Text:
      return "text";
    case pdvr::SettingKind::FormatName:
      return "format";
    case pdvr::SettingKind::ProfileName:
      return "profile";
  }
  return "";
}
} // namespace

int vtkPrecisionRenderSettings::GetNumberOfSettings()
{
  return static_cast<int>(pdvr::RenderSettingDescriptors().size());
}

const char* vtkPrecisionRenderSettings::GetSettingName(int i)
{
  const pdvr::SettingDescriptor* d = Descriptor(i);
  return d ? d->Name : nullptr;
}

const char* vtkPrecisionRenderSettings::GetSettingKind(int i)
{
  const pdvr::SettingDescriptor* d = Descriptor(i);
  return d ? KindName(d->Kind) : nullptr;
}

const char* vtkPrecisionRenderSettings::GetSettingFlag(int i)
{
  const pdvr::SettingDescriptor* d = Descriptor(i);
  return d ? d->Flag : nullptr;
}

const char* vtkPrecisionRenderSettings::GetSettingMeaning(int i)
{
  const pdvr::SettingDescriptor* d = Descriptor(i);
  return d ? d->Meaning : nullptr;
}

const char* vtkPrecisionRenderSettings::GetSettingDefault(int i)
{
  // The defaults' texts, made once (the answer outlives the call).
  static const std::vector<std::string> defaults = [] {
    std::vector<std::string> texts;
    const pdvr::RenderSettings settings;
    for (const pdvr::SettingDescriptor& d : pdvr::RenderSettingDescriptors())
    {
      texts.push_back(pdvr::SettingText(settings, d.Name));
    }
    return texts;
  }();
  return i >= 0 && i < static_cast<int>(defaults.size()) ? defaults[i].c_str() : nullptr;
}

const char* vtkPrecisionRenderSettings::GetFormatNameOfIndex(int index)
{
  if (index == 0)
  {
    return "";
  }
  const int formats = vtkPrecisionRenderSettings::GetNumberOfFormats();
  const char* name =
    index <= formats ? pdvr::FormatNameAt(index - 1) : pdvr::PipelinePresetNameAt(index - 1 - formats);
  return name ? name : "unknown-format-index";
}

int vtkPrecisionRenderSettings::GetIndexOfFormat(const char* name)
{
  const std::string n = name ? name : "";
  if (n.empty() || n == "custom")
  {
    return 0;
  }
  for (int i = 0; pdvr::FormatNameAt(i); ++i)
  {
    if (n == pdvr::FormatNameAt(i))
    {
      return i + 1;
    }
  }
  for (int i = 0; pdvr::PipelinePresetNameAt(i); ++i)
  {
    if (n == pdvr::PipelinePresetNameAt(i))
    {
      return vtkPrecisionRenderSettings::GetNumberOfFormats() + i + 1;
    }
  }
  return -1;
}

int vtkPrecisionRenderSettings::GetNumberOfPipelinePresets()
{
  int n = 0;
  while (pdvr::PipelinePresetNameAt(n))
  {
    ++n;
  }
  return n;
}

const char* vtkPrecisionRenderSettings::GetPipelinePresetMeaning(int i)
{
  return pdvr::PipelinePresetMeaningAt(i);
}

int vtkPrecisionRenderSettings::GetNumberOfFormats()
{
  int n = 0;
  while (pdvr::FormatNameAt(n))
  {
    ++n;
  }
  return n;
}

int vtkPrecisionRenderSettings::GetFormatPrecision(const char* name)
{
  return pdvr::PrecisionOfFormat(name ? name : "");
}

const char* vtkPrecisionRenderSettings::GetRendererProfileNameOfIndex(int index)
{
  if (index == 0)
  {
    return "";
  }
  const char* name = pdvr::pipeline::SingleRendererProfileAt(index - 1);
  return name ? name : "unknown-profile-index";
}

void vtkPrecisionRenderSettings::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Settings: " << pdvr::ToJson(this->Settings) << "\n";
}
