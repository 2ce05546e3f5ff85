// The check of the Filters module's C++ tests: each failed check prints
// what failed on stderr; the test returns Failures() != 0.
#pragma once

#include <iostream>
#include <string>

namespace moduletest
{
inline int& Failures()
{
  static int failures = 0;
  return failures;
}

inline void Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "ERROR: " << what << "\n";
    ++Failures();
  }
}
} // namespace moduletest
