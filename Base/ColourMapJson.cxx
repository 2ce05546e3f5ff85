#include "ColourMapJson.h"

#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <sstream>

namespace pdvr
{

namespace
{
struct Value
{
  enum Type { Null, Bool, Number, String, Array, Object } T = Null;
  double N = 0.0;
  std::string S;
  std::vector<Value> A;
  std::vector<std::pair<std::string, Value>> O;
};

class Parser
{
public:
  explicit Parser(const std::string& t) : Text(t) {}

  std::string Parse(Value& v)
  {
    if (!this->ParseValue(v, 0))
    {
      return this->Error;
    }
    this->SkipSpace();
    if (this->Pos != this->Text.size())
    {
      return this->Fail("unexpected text after the JSON value"), this->Error;
    }
    return std::string();
  }

private:
  const std::string& Text;
  size_t Pos = 0;
  std::string Error;

  bool Fail(const std::string& what)
  {
    std::ostringstream msg;
    msg << "not valid JSON at character " << this->Pos << ": " << what;
    this->Error = msg.str();
    return false;
  }

  void SkipSpace()
  {
    while (this->Pos < this->Text.size() &&
      (this->Text[this->Pos] == ' ' || this->Text[this->Pos] == '\t' || this->Text[this->Pos] == '\n' ||
        this->Text[this->Pos] == '\r'))
    {
      ++this->Pos;
    }
  }

  bool Literal(const char* word)
  {
    const std::string w(word);
    if (this->Text.compare(this->Pos, w.size(), w) != 0)
    {
      return this->Fail("unknown literal");
    }
    this->Pos += w.size();
    return true;
  }

  bool ParseString(std::string& out)
  {
    ++this->Pos; // opening quote
    while (this->Pos < this->Text.size())
    {
      const char c = this->Text[this->Pos++];
      if (c == '"')
      {
        return true;
      }
      if (static_cast<unsigned char>(c) < 0x20)
      {
        return this->Fail("control character in a string");
      }
      if (c == '\\')
      {
        if (this->Pos >= this->Text.size())
        {
          break;
        }
        const char e = this->Text[this->Pos++];
        switch (e)
        {
          case '"': out += '"'; break;
          case '\\': out += '\\'; break;
          case '/': out += '/'; break;
          case 'b': out += '\b'; break;
          case 'f': out += '\f'; break;
          case 'n': out += '\n'; break;
          case 'r': out += '\r'; break;
          case 't': out += '\t'; break;
          case 'u':
            // Names only: keep the escape as text rather than decode UTF-16.
            if (this->Pos + 4 > this->Text.size())
            {
              return this->Fail("truncated \\u escape");
            }
            out += "\\u" + this->Text.substr(this->Pos, 4);
            this->Pos += 4;
            break;
          default:
            return this->Fail("bad escape in a string");
        }
      }
      else
      {
        out += c;
      }
    }
    return this->Fail("unterminated string");
  }

  bool ParseNumber(double& out)
  {
    const size_t start = this->Pos;
    if (this->Pos < this->Text.size() && this->Text[this->Pos] == '-')
    {
      ++this->Pos;
    }
    auto digits = [this]() {
      size_t n = 0;
      while (this->Pos < this->Text.size() && this->Text[this->Pos] >= '0' && this->Text[this->Pos] <= '9')
      {
        ++this->Pos;
        ++n;
      }
      return n;
    };
    if (digits() == 0)
    {
      return this->Fail("bad number");
    }
    if (this->Pos < this->Text.size() && this->Text[this->Pos] == '.')
    {
      ++this->Pos;
      if (digits() == 0)
      {
        return this->Fail("bad number");
      }
    }
    if (this->Pos < this->Text.size() && (this->Text[this->Pos] == 'e' || this->Text[this->Pos] == 'E'))
    {
      ++this->Pos;
      if (this->Pos < this->Text.size() && (this->Text[this->Pos] == '+' || this->Text[this->Pos] == '-'))
      {
        ++this->Pos;
      }
      if (digits() == 0)
      {
        return this->Fail("bad exponent");
      }
    }
    const std::string s = this->Text.substr(start, this->Pos - start);
    out = std::strtod(s.c_str(), nullptr); // overflow gives inf: rejected later
    return true;
  }

  bool ParseValue(Value& v, int depth)
  {
    if (depth > 64)
    {
      return this->Fail("nested deeper than 64 levels");
    }
    this->SkipSpace();
    if (this->Pos >= this->Text.size())
    {
      return this->Fail("unexpected end of text");
    }
    const char c = this->Text[this->Pos];
    if (c == '{')
    {
      v.T = Value::Object;
      ++this->Pos;
      this->SkipSpace();
      if (this->Pos < this->Text.size() && this->Text[this->Pos] == '}')
      {
        ++this->Pos;
        return true;
      }
      for (;;)
      {
        this->SkipSpace();
        if (this->Pos >= this->Text.size() || this->Text[this->Pos] != '"')
        {
          return this->Fail("expected a key");
        }
        std::string key;
        if (!this->ParseString(key))
        {
          return false;
        }
        this->SkipSpace();
        if (this->Pos >= this->Text.size() || this->Text[this->Pos] != ':')
        {
          return this->Fail("expected ':'");
        }
        ++this->Pos;
        v.O.emplace_back(key, Value());
        if (!this->ParseValue(v.O.back().second, depth + 1))
        {
          return false;
        }
        this->SkipSpace();
        if (this->Pos < this->Text.size() && this->Text[this->Pos] == ',')
        {
          ++this->Pos;
          continue;
        }
        if (this->Pos < this->Text.size() && this->Text[this->Pos] == '}')
        {
          ++this->Pos;
          return true;
        }
        return this->Fail("expected ',' or '}'");
      }
    }
    if (c == '[')
    {
      v.T = Value::Array;
      ++this->Pos;
      this->SkipSpace();
      if (this->Pos < this->Text.size() && this->Text[this->Pos] == ']')
      {
        ++this->Pos;
        return true;
      }
      for (;;)
      {
        v.A.emplace_back();
        if (!this->ParseValue(v.A.back(), depth + 1))
        {
          return false;
        }
        this->SkipSpace();
        if (this->Pos < this->Text.size() && this->Text[this->Pos] == ',')
        {
          ++this->Pos;
          continue;
        }
        if (this->Pos < this->Text.size() && this->Text[this->Pos] == ']')
        {
          ++this->Pos;
          return true;
        }
        return this->Fail("expected ',' or ']'");
      }
    }
    if (c == '"')
    {
      v.T = Value::String;
      return this->ParseString(v.S);
    }
    if (c == 't' || c == 'f')
    {
      v.T = Value::Bool;
      v.N = c == 't';
      return this->Literal(c == 't' ? "true" : "false");
    }
    if (c == 'n')
    {
      v.T = Value::Null;
      return this->Literal("null");
    }
    v.T = Value::Number;
    return this->ParseNumber(v.N);
  }
};

const Value* Find(const Value& object, const char* key)
{
  for (const auto& kv : object.O)
  {
    if (kv.first == key)
    {
      return &kv.second;
    }
  }
  return nullptr;
}

std::string Quadruples(const Value* v, const char* key, std::vector<std::array<double, 4>>& out)
{
  std::ostringstream msg;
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
  std::string err = Parser(text).Parse(doc);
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
  const Value* rgb = Find(*p, "RGBPoints");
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
  if (const Value* op = Find(*p, "Points"))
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
        std::ostringstream msg;
        msg << "opacity node " << j << " is " << preset->Points[j][1] << ", outside [0, 1]";
        return msg.str();
      }
    }
  }
  if (const Value* cs = Find(*p, "ColorSpace"))
  {
    if (cs->T != Value::String)
    {
      return "'ColorSpace' must be a string";
    }
    preset->ColorSpace = cs->S;
  }
  if (const Value* name = Find(*p, "Name"))
  {
    if (name->T == Value::String)
    {
      preset->Name = name->S;
    }
  }
  return std::string();
}

} // namespace pdvr
