// libFuzzer target of the JSON readers a user's files reach: ParaView
// colour-map JSON (transfer functions) and error-model JSON. Any input must
// give either an error message or a result that satisfies the documented
// invariants; a model that was read must survive a write/read round trip
// bit for bit. Crashes, hangs, leaks and UB are findings (ASan + UBSan).
#include "ColourMapJson.h"
#include "ErrorModel.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace
{
void Fail(const char* what)
{
  std::fprintf(stderr, "INVARIANT BROKEN: %s\n", what);
  std::abort();
}
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  pdvr::ColourMapPreset preset;
  const std::string err = pdvr::ParseColourMapJson(text, &preset);
  if (err.empty())
  {
    if (preset.RGBPoints.empty())
    {
      Fail("a parsed colour map has no RGB nodes");
    }
    for (size_t i = 0; i < preset.RGBPoints.size(); ++i)
    {
      for (int k = 1; k < 4; ++k)
      {
        if (!(preset.RGBPoints[i][k] >= 0.0 && preset.RGBPoints[i][k] <= 1.0))
        {
          Fail("colour outside [0, 1] accepted");
        }
      }
      if (!std::isfinite(preset.RGBPoints[i][0]) || (i > 0 && !(preset.RGBPoints[i][0] > preset.RGBPoints[i - 1][0])))
      {
        Fail("unsorted or non-finite colour nodes accepted");
      }
    }
    for (size_t i = 0; i < preset.Points.size(); ++i)
    {
      if (!(preset.Points[i][1] >= 0.0 && preset.Points[i][1] <= 1.0) ||
        (i > 0 && !(preset.Points[i][0] > preset.Points[i - 1][0])))
      {
        Fail("bad opacity nodes accepted");
      }
    }
  }
  else if (err.size() > 4096)
  {
    Fail("an error message that long is not a message");
  }

  pdvr::ErrorModel model;
  if (pdvr::ModelFromJson(text, &model).empty())
  {
    pdvr::ErrorModel again;
    if (!pdvr::ModelFromJson(pdvr::ModelToJson(model), &again).empty())
    {
      Fail("a model that was read cannot be read back after writing");
    }
    if (std::memcmp(&again.Parameters, &model.Parameters, sizeof model.Parameters) != 0 ||
      again.Kind != model.Kind || again.Scenario != model.Scenario || again.Notes != model.Notes)
    {
      Fail("model JSON round trip changed a value");
    }
  }
  return 0;
}
