// The checks of every C++ test, the VTK-free unit tests (Testing/Cxx) and the
// VTK modules' tests (<module>/Testing/Cxx) alike: each failed check prints
// where and why, and PDVR_TEST_RESULT() is the test's exit status.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

// One count per process (inline: the VTK test drivers link several test
// files into one executable, and run one test per process).
inline int pdvrFailures = 0;

#define PDVR_CHECK(cond)                                                                          \
  do                                                                                               \
  {                                                                                                \
    if (!(cond))                                                                                   \
    {                                                                                              \
      std::printf("%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond);                        \
      ++pdvrFailures;                                                                              \
    }                                                                                              \
  } while (0)

#define PDVR_CHECK_EQ(a, b)                                                                       \
  do                                                                                               \
  {                                                                                                \
    const double pdvrA = (a), pdvrB = (b);                                                         \
    if (!(pdvrA == pdvrB))                                                                         \
    {                                                                                              \
      std::printf("%s:%d: %s = %.17g, expected %s = %.17g\n", __FILE__, __LINE__, #a, pdvrA, #b,  \
        pdvrB);                                                                                    \
      ++pdvrFailures;                                                                              \
    }                                                                                              \
  } while (0)

#define PDVR_CHECK_NEAR(a, b, tol)                                                                \
  do                                                                                               \
  {                                                                                                \
    const double pdvrA = (a), pdvrB = (b);                                                         \
    if (!(std::fabs(pdvrA - pdvrB) <= (tol)))                                                      \
    {                                                                                              \
      std::printf("%s:%d: %s = %.17g, expected %.17g +- %g\n", __FILE__, __LINE__, #a, pdvrA,     \
        pdvrB, (double)(tol));                                                                     \
      ++pdvrFailures;                                                                              \
    }                                                                                              \
  } while (0)

// A check described in words rather than by its expression (the printed
// reason), as the VTK modules' tests state theirs.
#define PDVR_CHECK_MSG(cond, what)                                                                \
  do                                                                                               \
  {                                                                                                \
    if (!(cond))                                                                                   \
    {                                                                                              \
      std::printf("%s:%d: check failed: %s\n", __FILE__, __LINE__, std::string(what).c_str());   \
      ++pdvrFailures;                                                                              \
    }                                                                                              \
  } while (0)

// True when the message s contains what; else prints both (for checks of
// error texts).
inline bool PdvrHas(const std::string& s, const char* what)
{
  if (s.find(what) == std::string::npos)
  {
    std::printf("expected '%s' in: '%s'\n", what, s.c_str());
    return false;
  }
  return true;
}

#define PDVR_TEST_RESULT()                                                                        \
  (std::printf("%s\n", pdvrFailures ? "FAILED" : "passed"), pdvrFailures ? 1 : 0)

// Images equal bit for bit (the sign of zero and NaN payloads included).
inline bool PdvrSameBits(const std::vector<double>& a, const std::vector<double>& b)
{
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}
