// Replays the instance (or hybrid-VI) fitting procedure on a landscape that
// was already rendered: the procedure's images are looked up in the
// landscape's CSV instead of rendered, so a change to the procedure can be
// judged on the training landscapes in seconds (docs/models.md).
// Prints the mean |model - landscape| over the points the validation uses
// (p-q: q >= 8; at the reference's q the model is the rise alone), the
// images the procedure used, and the parameters.
//   ReplayInstanceFit ps|pq LANDSCAPE.csv RAY_LENGTH [--bits B] [--base MODEL.json] [plan options]
// Plan options replace one field of the procedure's plan each: --vi-s,
// --rise-s (lists), --rise-q, --rise-points, --rise-end, --robust,
// --threshold. --form octave replays the octave form's procedure (its own
// plan, base MeanParameters(octave) unless --base); --whole fits the form
// to the whole landscape instead (the lowest error the form reaches there).
#include "ErrorModel.h"
#include "InstanceModel.h"
#include "OctaveModel.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

using namespace pdvr;

int main(int argc, char** argv)
{
  if (argc < 4)
  {
    std::fprintf(stderr, "usage: %s ps|pq LANDSCAPE.csv RAY_LENGTH [--bits B] [--base MODEL.json] [--vi-s LIST] [--rise-s LIST] [--rise-q Q] [--rise-points N] [--rise-end F] [--robust 0|1]\n",
      argv[0]);
    return 2;
  }
  const std::string kind = argv[1];
  const double l = std::atof(argv[3]);
  int bits = 16;
  auto parseList = [](const char* text) {
    std::vector<double> v;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ','))
    {
      v.push_back(std::atof(item.c_str()));
    }
    return v;
  };
  // Plan options, applied over the procedure's own plan in the order given.
  std::vector<std::function<void(InstanceSettings&)>> overrides;
  ModelParameters base;
  bool octave = false, whole = false, baseGiven = false;
  for (int i = 4; i < argc; ++i)
  {
    if (std::string(argv[i]) == "--whole")
    {
      whole = true;
      for (int j = i; j + 1 < argc; ++j)
      {
        argv[j] = argv[j + 1];
      }
      --argc;
      break;
    }
  }
  for (int i = 4; i + 1 < argc; i += 2)
  {
    const std::string opt = argv[i];
    const char* value = argv[i + 1];
    if (opt == "--form")
    {
      octave = std::string(value) == "octave";
    }
    else if (opt == "--rise-step")
    {
      overrides.push_back([v = std::atoi(value)](InstanceSettings& st) { st.RiseStep = v; });
    }
    else if (opt == "--threshold")
    {
      overrides.push_back([v = std::atof(value)](InstanceSettings& st) { st.StartThreshold = v; });
    }
    else if (opt == "--bits")
    {
      bits = std::atoi(value);
    }
    else if (opt == "--vi-s")
    {
      overrides.push_back([v = parseList(value)](InstanceSettings& st) { st.S = v; });
    }
    else if (opt == "--rise-s")
    {
      overrides.push_back([v = parseList(value)](InstanceSettings& st) { st.RiseS = v; });
    }
    else if (opt == "--robust")
    {
      overrides.push_back([v = std::atoi(value) != 0](InstanceSettings& st) { st.RobustRise = v; });
    }
    else if (opt == "--rise-end")
    {
      overrides.push_back([v = std::atof(value)](InstanceSettings& st) { st.RiseEnd = v; });
    }
    else if (opt == "--rise-q")
    {
      overrides.push_back([v = std::atoi(value)](InstanceSettings& st) { st.RiseQ = v; });
    }
    else if (opt == "--rise-points")
    {
      overrides.push_back([v = std::atoi(value)](InstanceSettings& st) { st.RisePoints = v; });
    }
    else if (opt == "--base")
    {
      std::ifstream f(argv[i + 1]);
      std::stringstream text;
      text << f.rdbuf();
      ErrorModel m;
      const std::string err = ModelFromJson(text.str(), &m);
      if (!err.empty())
      {
        std::fprintf(stderr, "%s: %s\n", argv[i + 1], err.c_str());
        return 1;
      }
      base = m.Parameters;
      baseGiven = true;
    }
    else
    {
      std::fprintf(stderr, "unknown option %s\n", opt.c_str());
      return 2;
    }
  }
  // The landscape: p, q, s -> SNR_dB (columns by name).
  std::ifstream csv(argv[2]);
  if (!csv)
  {
    std::fprintf(stderr, "cannot read %s\n", argv[2]);
    return 1;
  }
  std::string line;
  std::getline(csv, line);
  std::vector<std::string> names;
  {
    std::stringstream h(line);
    std::string c;
    while (std::getline(h, c, ','))
    {
      names.push_back(c);
    }
  }
  auto column = [&](const char* n) {
    for (size_t i = 0; i < names.size(); ++i)
    {
      if (names[i] == n)
      {
        return static_cast<int>(i);
      }
    }
    std::fprintf(stderr, "%s has no column %s\n", argv[2], n);
    std::exit(1);
  };
  const int cp = column("p"), cq = column("q"), cs = column("s"), cv = column("SNR_dB");
  std::map<std::tuple<int, int, double>, double> points;
  double qMax = 0;
  while (std::getline(csv, line))
  {
    std::vector<std::string> f;
    std::stringstream r(line);
    std::string c;
    while (std::getline(r, c, ','))
    {
      f.push_back(c);
    }
    const int p = static_cast<int>(std::lround(std::atof(f[cp].c_str())));
    const int q = static_cast<int>(std::lround(std::atof(f[cq].c_str())));
    const double s = std::atof(f[cs].c_str());
    points[std::make_tuple(p, q, s)] = std::atof(f[cv].c_str());
    qMax = std::max(qMax, static_cast<double>(q));
  }
  // The SNR function: the landscape's point; an image the landscape lacks
  // is an error (the procedure would have rendered it).
  int missing = 0;
  const double fixedS = points.empty() ? 2.0 : std::get<2>(points.begin()->first);
  SnrFunction snr = [&](int p, int q, double s) {
    const int qq = kind == "pq" ? q : 0;
    auto it = points.find(std::make_tuple(p, qq, kind == "pq" ? fixedS : s));
    if (it == points.end())
    {
      ++missing;
      return std::nan("");
    }
    return it->second;
  };
  InstanceSettings st;
  st.RayLength = l;
  if (octave && !baseGiven)
  {
    base = MeanParameters(ModelForm::Octave);
  }
  if (kind == "pq")
  {
    octave ? PlanInstanceOctavePQ(st, bits, static_cast<int>(qMax), fixedS)
           : PlanInstancePQ(st, bits, static_cast<int>(qMax), fixedS);
  }
  else if (octave)
  {
    PlanInstanceOctavePS(st);
  }
  for (const auto& apply : overrides)
  {
    apply(st);
  }
  InstanceResult res;
  if (whole)
  {
    std::vector<LandscapePoint> pts;
    for (const auto& [key, v] : points)
    {
      pts.push_back({ double(std::get<0>(key)), double(std::get<1>(key)), std::get<2>(key), v });
    }
    double e = 0;
    res.Model.Parameters = FitOctaveToLandscape(pts, kind == "pq", l, qMax, fixedS, base, &e);
  }
  else if (octave)
  {
    res = kind == "ps" ? FitOctaveInstancePS(snr, st, base) : FitOctaveInstancePQ(snr, st, base);
  }
  else
  {
    res = kind == "ps" ? FitInstancePS(snr, st, base) : FitInstancePQ(snr, st, base);
  }
  if (!res.Error.empty() || missing)
  {
    std::printf("fit failed: %s (%d images not in the landscape)\n", res.Error.c_str(), missing);
    return 1;
  }
  double sum = 0;
  long n = 0;
  for (const auto& [key, v] : points)
  {
    const auto [p, q, s] = key;
    if (!std::isfinite(v) || (kind == "pq" && q < 8))
    {
      continue;
    }
    const ModelParameters& m = res.Model.Parameters;
    const double pred = kind == "ps" ? PredictPS(m, p, s, l)
                                     : (q >= qMax ? std::max(0.0, PredictPQ(m, p, 1e9, s, l)) : PredictPQ(m, p, q, s, l));
    sum += std::fabs(pred - v);
    ++n;
  }
  const ModelParameters& m = res.Model.Parameters;
  std::printf("%s: mean |model - landscape| %.2f dB over %ld points, %zu images; k1 %.3f m1 %.2f k_k2 %.3g k_m2 %.3f "
              "m_k2 %.3g m_m2 %.2f k3 %.4f k4 %.3f m3 %.2f\n",
    argv[2], sum / n, n, res.Images.size(), m.K1, m.M1, m.KK2, m.KM2, m.MK2, m.MM2, m.K3, m.K4, m.M3);
  if (m.Form == ModelForm::Octave)
  {
    std::printf("  octave: c0 %.3f m2 %.2f k2 %.3f k5 %.4f\n", m.C0, m.M2, m.K2, m.K5);
  }
  std::printf("  images (p q s SNR):");
  for (const auto& im : res.Images)
  {
    std::printf(" (%g %g %g %.1f)", im[0], im[1], im[2], im[3]);
  }
  if (m.Form == ModelForm::Octave)
  {
    std::printf("\n");
    return 0;
  }
  std::printf("\n  rise at s=%g, l=%g: %.3f p %+.2f\n", fixedS, l, SlopeK2(m, fixedS, l), InterceptM2(m, fixedS, l));
  return 0;
}
