// Numbers as text, the same in every process locale. A Qt GUI started under
// LANG=de_DE.UTF-8 sets a comma-decimal C locale for the whole process, and
// strtod, printf's %g and std::ostringstream (under a global C++ locale)
// follow it: "0.5" would read as 0 and model files would hold "0,5". Every
// number the numerics parse or print goes through here instead
// (std::from_chars / std::to_chars, which never consult a locale).
#pragma once

#include <sstream>
#include <string>
#include <string_view>

namespace pdvr
{

// The shortest text that reads back as exactly v ("0.1", "1e+300", "inf",
// "-nan" as to_chars spells them).
std::string FormatDouble(double v);

// printf("%.<significant>g", v) as in the "C" locale; 17 digits round-trip.
std::string FormatDouble(double v, int significant);

// The whole of text as a decimal number in JSON's grammar, optionally with a
// leading '+' (nothing else before or after). A magnitude too large for a
// double reads as +-inf, too small as +-0, as strtod would; false when text
// is not such a number.
bool ParseDouble(std::string_view text, double& out);

// The whole of text as a decimal integer (optional sign); false when text is
// not one or it does not fit.
bool ParseInteger(std::string_view text, long long& out);

// An output string stream in the "C" locale whatever the global C++ locale
// is: for messages and key texts that print numbers with <<.
class TextStream : public std::ostringstream
{
public:
  TextStream();
};

} // namespace pdvr
