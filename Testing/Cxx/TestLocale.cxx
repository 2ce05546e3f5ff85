// Numbers read and written by the numerics must not depend on the process
// locale. A Qt GUI started with LANG=de_DE.UTF-8 sets a comma-decimal locale
// for the whole process; under it strtod reads "0.5" as 0 and %g prints
// "0,5". This test builds such a locale with localedef (into a scratch
// folder, through LOCPATH), makes it the C and the global C++ locale, checks
// that it really is comma-decimal, and then checks every reader and writer.
#include "ColourMapJson.h"
#include "ErrorModel.h"
#include "Json.h"
#include "Landscape.h"
#include "LandscapeFeatures.h"
#include "NumberText.h"
#include "TestHarness.h"

#include <clocale>
#include <cstring>
#include <sstream>
#include <cstdlib>
#include <limits>
#include <locale>
#include <random>
#include <stdexcept>
#include <string>

namespace
{
// A comma-decimal locale, made here so that the test needs no locale
// installed on the machine (only localedef and its sources, from Debian's
// "locales" package, which scripts/setup.sh installs).
bool EnterCommaLocale()
{
  char dir[] = "/tmp/pdvr-locale-XXXXXX";
  if (!::mkdtemp(dir))
  {
    return false;
  }
  const std::string cmd = std::string("localedef -i de_DE -f UTF-8 ") + dir + "/de_DE.UTF-8 > /dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0)
  {
    std::printf("localedef -i de_DE -f UTF-8 failed (is Debian's 'locales' package installed?)\n");
    return false;
  }
  ::setenv("LOCPATH", dir, 1);
  if (!std::setlocale(LC_ALL, "de_DE.UTF-8"))
  {
    std::printf("setlocale(LC_ALL, de_DE.UTF-8) failed with LOCPATH=%s\n", dir);
    return false;
  }
  try
  {
    std::locale::global(std::locale("de_DE.UTF-8"));
  }
  catch (const std::runtime_error& e)
  {
    std::printf("std::locale(de_DE.UTF-8): %s\n", e.what());
    return false;
  }
  // The locale must really change what the C library does, or this test
  // would pass without testing anything.
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", 0.5);
  std::ostringstream global;
  global << 1234.5;
  std::printf("comma locale active: printf gives %s, std::ostringstream %s\n", buf, global.str().c_str());
  return std::string(buf) == "0,5" && std::strtod("0.5", nullptr) == 0.0 && global.str() != "1234.5";
}

void CheckNumberText()
{
  PDVR_CHECK(pdvr::FormatDouble(0.5) == "0.5");
  PDVR_CHECK(pdvr::FormatDouble(0.1, 17) == "0.10000000000000001");
  PDVR_CHECK(pdvr::FormatDouble(1234.5, 10) == "1234.5");
  PDVR_CHECK(pdvr::FormatDouble(1e300, 17) == "1.0000000000000001e+300");
  double v = -1;
  PDVR_CHECK(pdvr::ParseDouble("0.5", v) && v == 0.5);
  PDVR_CHECK(pdvr::ParseDouble("-1.5e-3", v) && v == -1.5e-3);
  PDVR_CHECK(pdvr::ParseDouble("+2", v) && v == 2.0);
  PDVR_CHECK(pdvr::ParseDouble("1e400", v) && v == std::numeric_limits<double>::infinity());
  PDVR_CHECK(pdvr::ParseDouble("-1e400", v) && v == -std::numeric_limits<double>::infinity());
  PDVR_CHECK(pdvr::ParseDouble("1e-400", v) && v == 0.0);
  PDVR_CHECK(pdvr::ParseDouble("0.0000000000000000000000000000000000000000000000001e-300", v) && v == 0.0);
  PDVR_CHECK(pdvr::ParseDouble("4.9406564584124654e-324", v) && v == std::numeric_limits<double>::denorm_min());
  PDVR_CHECK(!pdvr::ParseDouble("0,5", v));
  PDVR_CHECK(!pdvr::ParseDouble("", v));
  PDVR_CHECK(!pdvr::ParseDouble("1.", v));
  PDVR_CHECK(!pdvr::ParseDouble("nan", v));
  PDVR_CHECK(!pdvr::ParseDouble("0x10", v));
  PDVR_CHECK(!pdvr::ParseDouble("1e5 ", v));
  long long n = 0;
  PDVR_CHECK(pdvr::ParseInteger("-42", n) && n == -42);
  PDVR_CHECK(!pdvr::ParseInteger("4,2", n));
  PDVR_CHECK(!pdvr::ParseInteger("99999999999999999999", n));
  pdvr::TextStream s;
  s << 1234.5 << " " << 0.25 << " " << 1000000;
  PDVR_CHECK(s.str() == "1234.5 0.25 1000000");

  // Every double reads back as itself, through the shortest and the
  // 17-digit texts.
  std::mt19937_64 rng(20261217);
  int wrong = 0;
  for (int i = 0; i < 200000; ++i)
  {
    std::uint64_t bits = rng();
    double x;
    std::memcpy(&x, &bits, sizeof x);
    if (!std::isfinite(x))
    {
      continue;
    }
    double a = 0, b = 0;
    wrong += !(pdvr::ParseDouble(pdvr::FormatDouble(x), a) && a == x);
    wrong += !(pdvr::ParseDouble(pdvr::FormatDouble(x, 17), b) && b == x);
  }
  PDVR_CHECK(wrong == 0);
}

void CheckJsonReaders()
{
  pdvr::json::Value doc;
  PDVR_CHECK(pdvr::json::Parse("[0.5, 0.05, -1.5e-3, 12]", doc).empty());
  PDVR_CHECK(doc.A.size() == 4);
  if (doc.A.size() == 4)
  {
    PDVR_CHECK_EQ(doc.A[0].N, 0.5);
    PDVR_CHECK_EQ(doc.A[1].N, 0.05);
    PDVR_CHECK_EQ(doc.A[2].N, -1.5e-3);
    PDVR_CHECK_EQ(doc.A[3].N, 12.0);
  }
  // A transfer function saved by ParaView: the midpoint 0.5 and the
  // opacity 0.05 must stay what they are (strtod made them 0).
  pdvr::ColourMapPreset preset;
  const std::string err = pdvr::ParseColourMapJson(
    "[{\"ColorSpace\": \"Lab\", \"RGBPoints\": [0, 0.25, 0.5, 0.75, 100.5, 1, 1, 1],"
    " \"Points\": [0, 0, 0.5, 0, 100.5, 0.05, 0.5, 0.25]}]",
    &preset);
  PDVR_CHECK(err.empty());
  PDVR_CHECK(preset.Points.size() == 2 && preset.RGBPoints.size() == 2);
  if (preset.Points.size() == 2 && preset.RGBPoints.size() == 2)
  {
    PDVR_CHECK_EQ(preset.Points[0][2], 0.5);
    PDVR_CHECK_EQ(preset.Points[1][1], 0.05);
    PDVR_CHECK_EQ(preset.Points[1][3], 0.25);
    PDVR_CHECK_EQ(preset.RGBPoints[1][0], 100.5);
    PDVR_CHECK_EQ(preset.RGBPoints[0][2], 0.5);
  }
}

void CheckWriters()
{
  // A saved model is valid JSON with '.' decimals and reads back exactly.
  pdvr::ErrorModel m;
  m.Kind = "instance";
  m.Parameters.K1 = 0.5;
  m.Parameters.KK2 = 6.96e-4;
  m.RayLength = 128.25;
  m.FitResidual = 1.5;
  const std::string text = pdvr::ModelToJson(m);
  PDVR_CHECK(text.find("0,5") == std::string::npos);
  PDVR_CHECK(text.find("\"ray_length\": 128.25") != std::string::npos);
  pdvr::ErrorModel back;
  PDVR_CHECK(pdvr::ModelFromJson(text, &back).empty());
  PDVR_CHECK_EQ(back.Parameters.K1, 0.5);
  PDVR_CHECK_EQ(back.Parameters.KK2, 6.96e-4);
  PDVR_CHECK_EQ(back.RayLength, 128.25);
  PDVR_CHECK_EQ(back.FitResidual, 1.5);
  PDVR_CHECK_EQ(back.Parameters.MM2, m.Parameters.MM2);

  // The features file and a landscape message.
  pdvr::LandscapeFeatures f;
  f.MeanRiseSlope = 33.25;
  const std::string features = pdvr::FeaturesToJson(f);
  PDVR_CHECK(features.find("33.25") != std::string::npos);
  PDVR_CHECK(features.find("33,25") == std::string::npos);
  pdvr::LandscapeSpec spec;
  spec.Kind = pdvr::SweepKind::PS;
  spec.P = { 8, 9 };
  spec.S = { 1, -0.5 };
  pdvr::LandscapePlan plan;
  const std::string planError = pdvr::PlanLandscape(spec, &plan);
  std::printf("landscape message: %s\n", planError.c_str());
  PDVR_CHECK(planError.find("-0.5") != std::string::npos);
}
}

int main()
{
  if (!EnterCommaLocale())
  {
    std::printf("could not enter a comma-decimal locale: this test would test nothing\nFAILED\n");
    return 1;
  }
  CheckNumberText();
  CheckJsonReaders();
  CheckWriters();
  // Back to the classic locale, so that the de_DE facets are freed (LeakSanitizer).
  std::locale::global(std::locale::classic());
  std::setlocale(LC_ALL, "C");
  return PDVR_TEST_RESULT();
}
