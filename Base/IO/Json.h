// A small strict JSON reader (RFC 8259; \u escapes decoded to UTF-8),
// shared by the colour-map and error-model readers and fuzzed on its own.
// Never trusts its input: nesting is limited to 64 levels and every error
// names the character where it was found. And its writer, for records the
// C++ side writes itself (the audit's audit.json): numbers in the shortest
// text that reads back exactly, the same in every process locale.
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

  // Builders: a value of each type, and an object's member set (replacing
  // one of that name) or an array's element appended; both return *this.
  static Value MakeNumber(double v);
  static Value MakeString(std::string s);
  static Value MakeBool(bool b);
  static Value MakeArray();
  static Value MakeObject();
  Value& Set(const std::string& key, Value v);
  Value& Append(Value v);
};

// Empty string on success, else "not valid JSON at character N: why".
std::string Parse(const std::string& text, Value& value);

// The value as JSON text: indented by indent spaces a level (0: one line),
// object members sorted by key (as Python's json.dump(sort_keys=True), so
// records written by either side read alike). JSON has no infinities or
// NaN: such a number is written as the string "inf", "-inf" or "nan", as
// the Python side's json_safe does.
std::string Write(const Value& value, int indent = 2);

} // namespace json
} // namespace pdvr
