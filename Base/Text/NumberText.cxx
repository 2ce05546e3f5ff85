#include "NumberText.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <locale>
#include <system_error>

namespace pdvr
{

std::string FormatDouble(double v)
{
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string FormatDouble(double v, int significant)
{
  char buf[128];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, significant);
  return std::string(buf, r.ptr);
}

namespace
{
bool IsDigit(char c)
{
  return c >= '0' && c <= '9';
}

// The decimal exponent of the first non-zero digit of a syntactically valid
// number (mantissa digits, optional fraction, optional exponent), used only
// to tell overflow from underflow when from_chars reports out of range.
long long LeadingDecimalExponent(std::string_view t)
{
  size_t i = 0;
  long long intDigits = 0, firstNonZero = -1, position = 0;
  for (; i < t.size() && IsDigit(t[i]); ++i, ++position, ++intDigits)
  {
    if (firstNonZero < 0 && t[i] != '0')
    {
      firstNonZero = position;
    }
  }
  if (i < t.size() && t[i] == '.')
  {
    for (++i; i < t.size() && IsDigit(t[i]); ++i, ++position)
    {
      if (firstNonZero < 0 && t[i] != '0')
      {
        firstNonZero = position;
      }
    }
  }
  long long exponent = 0;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E'))
  {
    ++i;
    const bool negative = i < t.size() && t[i] == '-';
    if (i < t.size() && (t[i] == '-' || t[i] == '+'))
    {
      ++i;
    }
    for (; i < t.size() && IsDigit(t[i]); ++i)
    {
      exponent = std::min<long long>(exponent * 10 + (t[i] - '0'), 1000000000LL);
    }
    exponent = negative ? -exponent : exponent;
  }
  return exponent + (intDigits - 1 - firstNonZero);
}

// JSON's number grammar without the sign: int [frac] [exp].
bool JsonNumberSyntax(std::string_view t)
{
  size_t i = 0;
  const size_t n = t.size();
  if (i >= n || !IsDigit(t[i]))
  {
    return false;
  }
  if (t[i] == '0')
  {
    ++i;
  }
  else
  {
    while (i < n && IsDigit(t[i]))
    {
      ++i;
    }
  }
  if (i < n && t[i] == '.')
  {
    const size_t start = ++i;
    while (i < n && IsDigit(t[i]))
    {
      ++i;
    }
    if (i == start)
    {
      return false;
    }
  }
  if (i < n && (t[i] == 'e' || t[i] == 'E'))
  {
    ++i;
    if (i < n && (t[i] == '+' || t[i] == '-'))
    {
      ++i;
    }
    const size_t start = i;
    while (i < n && IsDigit(t[i]))
    {
      ++i;
    }
    if (i == start)
    {
      return false;
    }
  }
  return i == n;
}
}

bool ParseDouble(std::string_view text, double& out)
{
  bool negative = false;
  std::string_view body = text;
  if (!body.empty() && (body[0] == '-' || body[0] == '+'))
  {
    negative = body[0] == '-';
    body.remove_prefix(1);
  }
  if (!JsonNumberSyntax(body))
  {
    return false;
  }
  double v = 0.0;
  const auto r = std::from_chars(body.data(), body.data() + body.size(), v);
  if (r.ec == std::errc::result_out_of_range)
  {
    v = LeadingDecimalExponent(body) > 0 ? std::numeric_limits<double>::infinity() : 0.0;
  }
  else if (r.ec != std::errc() || r.ptr != body.data() + body.size())
  {
    return false;
  }
  out = negative ? -v : v;
  return true;
}

bool ParseInteger(std::string_view text, long long& out)
{
  if (!text.empty() && text[0] == '+')
  {
    text.remove_prefix(1);
    if (!text.empty() && text[0] == '-')
    {
      return false;
    }
  }
  long long v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || text.empty())
  {
    return false;
  }
  out = v;
  return true;
}

TextStream::TextStream()
{
  this->imbue(std::locale::classic());
}

} // namespace pdvr
