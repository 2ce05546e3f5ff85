#include "ColourMapJson.h"
#include "NumberText.h"

#include "Json.h"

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
    if (!out.empty() && !(node[0] > out.back()[0]))
    {
      msg << "'" << key << "' nodes must be sorted by increasing x: node " << i / 4 << " at " << node[0]
          << " follows " << out.back()[0];
      return msg.str();
    }
    out.push_back(node);
  }
  return std::string();
}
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
  for (size_t j = 0; j < preset->RGBPoints.size(); ++j)
  {
    for (int k = 1; k < 4; ++k)
    {
      if (!(preset->RGBPoints[j][k] >= 0.0 && preset->RGBPoints[j][k] <= 1.0))
      {
        return "RGBPoints node " + std::to_string(j) + " has a colour outside [0, 1]";
      }
    }
  }
  if (const Value* op = p->Find("Points"))
  {
    err = Quadruples(op, "Points", preset->Points);
    if (!err.empty())
    {
      return err;
    }
    for (size_t j = 0; j < preset->Points.size(); ++j)
    {
      if (!(preset->Points[j][1] >= 0.0 && preset->Points[j][1] <= 1.0))
      {
        TextStream msg;
        msg << "opacity node " << j << " is " << preset->Points[j][1] << ", outside [0, 1]";
        return msg.str();
      }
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
  if (const Value* name = p->Find("Name"))
  {
    if (name->T == Value::String)
    {
      preset->Name = name->S;
    }
  }
  return std::string();
}

} // namespace pdvr
