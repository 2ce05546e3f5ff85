#include "ColourMapJson.h"
#include "NumberText.h"

#include "Json.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pdvr
{

namespace
{
using json::Value;

std::string Quadruples(const Value* v, const char* key, std::vector<std::array<double, 4>>& out)
{
  TextStream msg;
  if (v->T != Value::Array || v->A.empty() || v->A.size() % 4 != 0)
  {
    msg << "'" << key << "' must be a non-empty list of 4-tuples (got "
        << (v->T == Value::Array ? std::to_string(v->A.size()) + " values" : std::string("no list")) << ")";
    return msg.str();
  }
  for (size_t i = 0; i < v->A.size(); i += 4)
  {
    std::array<double, 4> node;
    for (size_t k = 0; k < 4; ++k)
    {
      const Value& e = v->A[i + k];
      if (e.T != Value::Number || !std::isfinite(e.N))
      {
        msg << "'" << key << "' node " << i / 4 << " has a non-numeric or non-finite value";
        return msg.str();
      }
      node[k] = e.N;
    }
    out.push_back(node); // order and ranges: ValidateColourMap
  }
  return std::string();
}
}

namespace
{
bool InUnit(double v)
{
  return v >= 0.0 && v <= 1.0;
}

// ColorSpace values of ParaView's presets that vtkColorTransferFunction
// interpolates in.
bool KnownColorSpace(const std::string& space)
{
  static const char* const names[] = { "RGB", "HSV", "Lab", "Lab/CIEDE2000", "CIEDE2000", "Diverging", "Step" };
  for (const char* n : names)
  {
    if (space == n)
    {
      return true;
    }
  }
  return false;
}

std::string ValidateNodes(const std::vector<std::array<double, 4>>& nodes, const char* key)
{
  for (size_t j = 0; j < nodes.size(); ++j)
  {
    for (double v : nodes[j])
    {
      if (!std::isfinite(v))
      {
        return std::string("'") + key + "' node " + std::to_string(j) + " has a non-finite value";
      }
    }
    if (j > 0 && !(nodes[j][0] > nodes[j - 1][0]))
    {
      TextStream msg;
      msg << "'" << key << "' nodes must be sorted by increasing x: node " << j << " at " << nodes[j][0]
          << " follows " << nodes[j - 1][0];
      return msg.str();
    }
  }
  return std::string();
}
}

std::string ValidateColourMap(const ColourMapPreset& preset)
{
  if (preset.RGBPoints.empty())
  {
    return "the transfer function has no colour nodes ('RGBPoints')";
  }
  std::string err = ValidateNodes(preset.RGBPoints, "RGBPoints");
  if (err.empty())
  {
    err = ValidateNodes(preset.Points, "Points");
  }
  if (!err.empty())
  {
    return err;
  }
  for (size_t j = 0; j < preset.RGBPoints.size(); ++j)
  {
    const auto& n = preset.RGBPoints[j];
    if (!InUnit(n[1]) || !InUnit(n[2]) || !InUnit(n[3]))
    {
      return "RGBPoints node " + std::to_string(j) + " has a colour outside [0, 1]";
    }
  }
  for (size_t j = 0; j < preset.Points.size(); ++j)
  {
    const auto& n = preset.Points[j];
    if (!InUnit(n[1]))
    {
      TextStream msg;
      msg << "opacity node " << j << " is " << n[1] << ", outside [0, 1]";
      return msg.str();
    }
    if (!InUnit(n[2]) || !InUnit(n[3]))
    {
      return "opacity node " + std::to_string(j) + " has a midpoint or sharpness outside [0, 1]";
    }
  }
  if (!KnownColorSpace(preset.ColorSpace))
  {
    return "colour space '" + preset.ColorSpace +
      "' is not one of RGB, HSV, Lab, Lab/CIEDE2000, Diverging, Step";
  }
  return std::string();
}

std::string ParseColourMapJson(const std::string& text, ColourMapPreset* preset)
{
  *preset = ColourMapPreset();
  Value doc;
  std::string err = json::Parse(text, doc);
  if (!err.empty())
  {
    return err;
  }
  const Value* p = &doc;
  if (doc.T == Value::Array)
  {
    if (doc.A.empty())
    {
      return "the preset list is empty";
    }
    p = &doc.A[0];
  }
  if (p->T != Value::Object)
  {
    return "a preset must be a JSON object";
  }
  const Value* rgb = p->Find("RGBPoints");
  if (!rgb)
  {
    return "missing key 'RGBPoints' (ParaView colour-map JSON)";
  }
  err = Quadruples(rgb, "RGBPoints", preset->RGBPoints);
  if (!err.empty())
  {
    return err;
  }
  if (const Value* op = p->Find("Points"))
  {
    err = Quadruples(op, "Points", preset->Points);
    if (!err.empty())
    {
      return err;
    }
  }
  if (const Value* cs = p->Find("ColorSpace"))
  {
    if (cs->T != Value::String)
    {
      return "'ColorSpace' must be a string";
    }
    preset->ColorSpace = cs->S;
  }
  // ParaView writes flags as 0/1 or true/false.
  auto flag = [p](const char* key, bool& out) -> bool {
    const Value* v = p->Find(key);
    if (!v)
    {
      return true;
    }
    if (v->T == Value::Bool)
    {
      out = v->N != 0;
      return true;
    }
    if (v->T == Value::Number && (v->N == 0 || v->N == 1))
    {
      out = v->N != 0;
      return true;
    }
    return false;
  };
  bool logScale = false;
  if (!flag("HSVWrap", preset->HSVWrap) || !flag("UseLogScale", logScale) ||
    !flag("Discretize", preset->Discretize))
  {
    return "'HSVWrap', 'UseLogScale' and 'Discretize' must be true/false or 0/1";
  }
  if (const Value* n = p->Find("NumberOfTableValues"))
  {
    if (n->T != Value::Number || !(n->N >= 1 && n->N <= 65536) || n->N != std::floor(n->N))
    {
      return "'NumberOfTableValues' must be an integer from 1 to 65536";
    }
    preset->NumberOfTableValues = static_cast<int>(n->N);
  }
  if (logScale)
  {
    return "the colour map uses a log scale ('UseLogScale'), which the precision renderer does not emulate; "
           "turn it off in the colour-map editor";
  }
  if (const Value* name = p->Find("Name"))
  {
    if (name->T == Value::String)
    {
      preset->Name = name->S;
    }
  }
  return ValidateColourMap(*preset);
}

std::vector<std::array<double, 4>> OpacityNodesOf(const ColourMapPreset& preset)
{
  if (!preset.Points.empty() || preset.RGBPoints.empty())
  {
    return preset.Points;
  }
  return { { preset.RGBPoints.front()[0], 0.0, 0.5, 0.0 }, { preset.RGBPoints.back()[0], 1.0, 0.5, 0.0 } };
}

double GrayOf(double r, double g, double b)
{
  return std::min(1.0, std::max(0.0, 0.2126 * r + 0.7152 * g + 0.0722 * b));
}

} // namespace pdvr
