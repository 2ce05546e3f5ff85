#include "vtkPrecisionTransferFunction.h"

#include "ColourMapJson.h"
#include "NumberText.h"

#include "vtkColorTransferFunction.h"
#include "vtkDiscretizableColorTransferFunction.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"

#include <cmath>

vtkStandardNewMacro(vtkPrecisionTransferFunction);

struct vtkPrecisionTransferFunction::Internals
{
  pdvr::ColourMapPreset Preset;
};

vtkPrecisionTransferFunction::vtkPrecisionTransferFunction()
  : Internal(new Internals)
{
}

vtkPrecisionTransferFunction::~vtkPrecisionTransferFunction() = default;

bool vtkPrecisionTransferFunction::SetFromJSON(const char* json)
{
  pdvr::ColourMapPreset preset;
  const std::string err = pdvr::ParseColourMapJson(json ? json : "", &preset);
  if (!err.empty())
  {
    this->LastError = err;
    return false;
  }
  this->Internal->Preset = preset;
  this->LastError.clear();
  this->Modified();
  return true;
}

void vtkPrecisionTransferFunction::AddOpacityNode(double x, double a, double midpoint, double sharpness)
{
  this->Internal->Preset.Points.push_back({ x, a, midpoint, sharpness });
  this->Modified();
}

void vtkPrecisionTransferFunction::AddColorNode(double x, double r, double g, double b)
{
  this->Internal->Preset.RGBPoints.push_back({ x, r, g, b });
  this->Modified();
}

bool vtkPrecisionTransferFunction::Validate()
{
  this->LastError = pdvr::ValidateColourMap(this->Internal->Preset);
  return this->LastError.empty();
}

namespace
{
void ApplyColorSpace(vtkColorTransferFunction* color, const pdvr::ColourMapPreset& preset)
{
  const std::string& s = preset.ColorSpace;
  if (s == "HSV")
  {
    color->SetColorSpaceToHSV();
    color->SetHSVWrap(preset.HSVWrap);
  }
  else if (s == "Lab")
  {
    color->SetColorSpaceToLab();
  }
  else if (s == "Lab/CIEDE2000" || s == "CIEDE2000")
  {
    color->SetColorSpaceToLabCIEDE2000();
  }
  else if (s == "Diverging")
  {
    color->SetColorSpaceToDiverging();
  }
  else if (s == "Step")
  {
    color->SetColorSpaceToStep();
  }
  else
  {
    color->SetColorSpaceToRGB();
  }
}
}

bool vtkPrecisionTransferFunction::Build(double lo, double hi, bool normalized, bool gray,
  vtkPiecewiseFunction* opacity, vtkPiecewiseFunction* grayColor, vtkColorTransferFunction* color)
{
  if (!this->Validate())
  {
    return false;
  }
  if (normalized && !(std::isfinite(lo) && std::isfinite(hi) && lo <= hi))
  {
    this->LastError = "the data range [" + pdvr::FormatDouble(lo) + ", " + pdvr::FormatDouble(hi) +
      "] cannot scale a normalized transfer function";
    return false;
  }
  const pdvr::ColourMapPreset& preset = this->Internal->Preset;
  auto xOf = [&](double v) { return normalized ? lo + v * (hi - lo) : v; };
  if (opacity)
  {
    opacity->RemoveAllPoints();
    for (const auto& n : pdvr::OpacityNodesOf(preset))
    {
      opacity->AddPoint(xOf(n[0]), n[1], n[2], n[3]);
    }
  }
  if (gray && grayColor)
  {
    grayColor->RemoveAllPoints();
    for (const auto& n : preset.RGBPoints)
    {
      grayColor->AddPoint(xOf(n[0]), pdvr::GrayOf(n[1], n[2], n[3]));
    }
  }
  if (!gray && color)
  {
    auto* discretizable = vtkDiscretizableColorTransferFunction::SafeDownCast(color);
    if (preset.Discretize && !discretizable)
    {
      this->LastError = "the colour map is discretized ('Discretize'): it needs a "
                        "vtkDiscretizableColorTransferFunction to be built into";
      return false;
    }
    if (discretizable)
    {
      discretizable->SetDiscretize(preset.Discretize);
      discretizable->SetNumberOfValues(preset.NumberOfTableValues);
    }
    color->RemoveAllPoints();
    ApplyColorSpace(color, preset);
    for (const auto& n : preset.RGBPoints)
    {
      color->AddRGBPoint(xOf(n[0]), n[1], n[2], n[3]);
    }
  }
  return true;
}

std::string vtkPrecisionTransferFunction::NodesKeyText(double lo, double hi, bool normalized, bool gray)
{
  const pdvr::ColourMapPreset& preset = this->Internal->Preset;
  auto xOf = [&](double v) { return normalized ? lo + v * (hi - lo) : v; };
  auto exact = [](double v) { return pdvr::FormatDouble(v, 17); };
  std::string key = "|space=" + (gray ? std::string("-") : preset.ColorSpace + (preset.HSVWrap ? "+wrap" : "")) +
    "|opacity=";
  for (const auto& n : pdvr::OpacityNodesOf(preset))
  {
    key += exact(xOf(n[0])) + ":" + exact(n[1]) + ":" + exact(n[2]) + ":" + exact(n[3]) + ",";
  }
  key += "|colour=";
  for (const auto& n : preset.RGBPoints)
  {
    key += exact(xOf(n[0])) + ":" + exact(n[1]) + ":" + exact(n[2]) + ":" + exact(n[3]) + ",";
  }
  if (preset.Discretize && !gray)
  {
    key += "|steps=" + std::to_string(preset.NumberOfTableValues); // ramp keys stay as they were
  }
  return key;
}

const char* vtkPrecisionTransferFunction::GetColorSpace()
{
  return this->Internal->Preset.ColorSpace.c_str();
}

double vtkPrecisionTransferFunction::GrayOf(double r, double g, double b)
{
  return pdvr::GrayOf(r, g, b);
}

void vtkPrecisionTransferFunction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ColorSpace: " << this->Internal->Preset.ColorSpace << "\n";
  os << indent << "OpacityNodes: " << this->Internal->Preset.Points.size() << "\n";
  os << indent << "ColorNodes: " << this->Internal->Preset.RGBPoints.size() << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
