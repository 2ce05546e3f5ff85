#include "Json.h"
#include "NumberText.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace pdvr
{
namespace json
{

namespace
{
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
    TextStream msg;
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

  bool Hex4(unsigned& cp)
  {
    if (this->Pos + 4 > this->Text.size())
    {
      return this->Fail("truncated \\u escape");
    }
    cp = 0;
    for (int i = 0; i < 4; ++i)
    {
      const char c = this->Text[this->Pos++];
      cp <<= 4;
      if (c >= '0' && c <= '9')
      {
        cp |= static_cast<unsigned>(c - '0');
      }
      else if (c >= 'a' && c <= 'f')
      {
        cp |= static_cast<unsigned>(c - 'a' + 10);
      }
      else if (c >= 'A' && c <= 'F')
      {
        cp |= static_cast<unsigned>(c - 'A' + 10);
      }
      else
      {
        return this->Fail("bad hex digit in a \\u escape");
      }
    }
    return true;
  }

  static void AppendUtf8(std::string& out, unsigned cp)
  {
    if (cp < 0x80)
    {
      out += static_cast<char>(cp);
    }
    else if (cp < 0x800)
    {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
    else if (cp < 0x10000)
    {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
    else
    {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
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
          {
            unsigned cp = 0;
            if (!this->Hex4(cp))
            {
              return false;
            }
            if (cp >= 0xD800 && cp <= 0xDBFF)
            {
              // A surrogate pair: the low half must follow.
              unsigned lo = 0;
              if (this->Text.compare(this->Pos, 2, "\\u") != 0)
              {
                return this->Fail("lone high surrogate in a \\u escape");
              }
              this->Pos += 2;
              if (!this->Hex4(lo) || lo < 0xDC00 || lo > 0xDFFF)
              {
                return this->Fail("bad low surrogate in a \\u escape");
              }
              cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
            }
            else if (cp >= 0xDC00 && cp <= 0xDFFF)
            {
              return this->Fail("lone low surrogate in a \\u escape");
            }
            AppendUtf8(out, cp);
            break;
          }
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
    // Overflow gives inf (rejected later by the readers), underflow 0.
    if (!ParseDouble(std::string_view(this->Text).substr(start, this->Pos - start), out))
    {
      return this->Fail("bad number");
    }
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

}

const Value* Value::Find(const char* key) const
{
  for (const auto& kv : this->O)
  {
    if (kv.first == key)
    {
      return &kv.second;
    }
  }
  return nullptr;
}

std::string Parse(const std::string& text, Value& value)
{
  value = Value();
  return Parser(text).Parse(value);
}

Value Value::MakeNumber(double v)
{
  Value out;
  out.T = Number;
  out.N = v;
  return out;
}

Value Value::MakeString(std::string s)
{
  Value out;
  out.T = String;
  out.S = std::move(s);
  return out;
}

Value Value::MakeBool(bool b)
{
  Value out;
  out.T = Bool;
  out.N = b ? 1.0 : 0.0;
  return out;
}

Value Value::MakeArray()
{
  Value out;
  out.T = Array;
  return out;
}

Value Value::MakeObject()
{
  Value out;
  out.T = Object;
  return out;
}

Value& Value::Set(const std::string& key, Value v)
{
  this->T = Object;
  for (auto& kv : this->O)
  {
    if (kv.first == key)
    {
      kv.second = std::move(v);
      return *this;
    }
  }
  this->O.emplace_back(key, std::move(v));
  return *this;
}

Value& Value::Append(Value v)
{
  this->T = Array;
  this->A.push_back(std::move(v));
  return *this;
}

namespace
{
void WriteString(const std::string& s, std::string& out)
{
  out += '"';
  for (const char c : s)
  {
    const unsigned char u = static_cast<unsigned char>(c);
    switch (c)
    {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (u < 0x20)
        {
          static const char hex[] = "0123456789abcdef";
          out += "\\u00";
          out += hex[u >> 4];
          out += hex[u & 15];
        }
        else
        {
          out += c; // UTF-8 passes through
        }
    }
  }
  out += '"';
}

void WriteValue(const Value& v, int indent, int depth, std::string& out)
{
  const std::string pad = indent > 0 ? "\n" + std::string(static_cast<size_t>(indent * (depth + 1)), ' ') : "";
  const std::string end = indent > 0 ? "\n" + std::string(static_cast<size_t>(indent * depth), ' ') : "";
  switch (v.T)
  {
    case Value::Null:
      out += "null";
      break;
    case Value::Bool:
      out += v.N != 0.0 ? "true" : "false";
      break;
    case Value::Number:
      if (std::isfinite(v.N))
      {
        out += FormatDouble(v.N);
      }
      else
      {
        WriteString(std::isnan(v.N) ? "nan" : v.N > 0 ? "inf" : "-inf", out);
      }
      break;
    case Value::String:
      WriteString(v.S, out);
      break;
    case Value::Array:
      if (v.A.empty())
      {
        out += "[]";
        break;
      }
      out += '[';
      for (size_t i = 0; i < v.A.size(); ++i)
      {
        out += (i ? "," : "") + pad;
        WriteValue(v.A[i], indent, depth + 1, out);
      }
      out += end + "]";
      break;
    case Value::Object:
    {
      if (v.O.empty())
      {
        out += "{}";
        break;
      }
      std::vector<const std::pair<std::string, Value>*> members;
      for (const auto& kv : v.O)
      {
        members.push_back(&kv);
      }
      std::stable_sort(members.begin(), members.end(),
        [](const std::pair<std::string, Value>* a, const std::pair<std::string, Value>* b) { return a->first < b->first; });
      out += '{';
      for (size_t i = 0; i < members.size(); ++i)
      {
        out += (i ? "," : "") + pad;
        WriteString(members[i]->first, out);
        out += indent > 0 ? ": " : ":";
        WriteValue(members[i]->second, indent, depth + 1, out);
      }
      out += end + "}";
      break;
    }
  }
}
} // namespace

std::string Write(const Value& value, int indent)
{
  std::string out;
  WriteValue(value, indent, 0, out);
  return out;
}

} // namespace json
} // namespace pdvr
