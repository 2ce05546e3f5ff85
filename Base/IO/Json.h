// A small strict JSON reader (RFC 8259; \u escapes decoded to UTF-8),
// shared by the colour-map and error-model readers and fuzzed on its own.
// Never trusts its input: nesting is limited to 64 levels and every error
// names the character where it was found.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace pdvr
{
namespace json
{

struct Value
{
  enum Type
  {
    Null,
    Bool,
    Number,
    String,
    Array,
    Object
  } T = Null;
  double N = 0.0;
  std::string S;
  std::vector<Value> A;
  std::vector<std::pair<std::string, Value>> O;

  // The member named key of an object, or nullptr.
  const Value* Find(const char* key) const;
};

// Empty string on success, else "not valid JSON at character N: why".
std::string Parse(const std::string& text, Value& value);

} // namespace json
} // namespace pdvr
