// Replays the instance (or hybrid-VI) fitting procedure on a landscape that
// was already rendered: the procedure's images are looked up in the
// landscape's CSV instead of rendered, so a change to the procedure can be
// judged on the training landscapes in seconds (scripts/tune_instance.sh).
// Prints the mean |model - landscape| over the points the validation uses
// (p-q: q >= 8; at the reference's q the model is the rise alone), the
// images the procedure used, and the parameters.
//   ReplayInstanceFit ps|pq LANDSCAPE.csv RAY_LENGTH [--bits B] [--base MODEL.json] [--rise-points N]
#include "ErrorModel.h"
#include "InstanceModel.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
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
    std::fprintf(stderr, "usage: %s ps|pq LANDSCAPE.csv RAY_LENGTH [--bits B] [--base MODEL.json] [--rise-points N] [--vi-s LIST] [--rise-s LIST]\n",
      argv[0]);
    return 2;
  }
  const std::string kind = argv[1];
  const double l = std::atof(argv[3]);
  int bits = 16, risePoints = 2, riseQ = 0;
  double riseFirst = 0.0, riseEnd = 0.8;
  bool robust = false;
  std::vector<double> viS, riseS;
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
  bool pqPlanOverride = false; // any of the rise options given: they replace the p-q plan's
  ModelParameters base;
  for (int i = 4; i + 1 < argc; i += 2)
  {
    const std::string opt = argv[i];
    if (opt == "--bits")
    {
      bits = std::atoi(argv[i + 1]);
    }
    else if (opt == "--vi-s")
    {
      viS = parseList(argv[i + 1]);
    }
    else if (opt == "--rise-s")
    {
      riseS = parseList(argv[i + 1]);
    }
    else if (opt == "--robust")
    {
      pqPlanOverride = true;
      robust = std::atoi(argv[i + 1]) != 0;
    }
    else if (opt == "--rise-first")
    {
      pqPlanOverride = true;
      riseFirst = std::atof(argv[i + 1]);
    }
    else if (opt == "--rise-end")
    {
      pqPlanOverride = true;
      riseEnd = std::atof(argv[i + 1]);
    }
    else if (opt == "--rise-q")
    {
      riseQ = std::atoi(argv[i + 1]);
    }
    else if (opt == "--rise-points")
    {
      pqPlanOverride = true;
      risePoints = std::atoi(argv[i + 1]);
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
  st.RisePoints = risePoints;
  st.RiseFirst = riseFirst;
  st.RobustRise = robust;
  if (!viS.empty())
  {
    st.S = viS;
  }
  if (!riseS.empty())
  {
    st.RiseS = riseS;
  }
  st.RiseEnd = riseEnd;
  st.RayLength = l;
  InstanceResult res;
  if (kind == "ps")
  {
    res = FitInstancePS(snr, st, base);
  }
  else
  {
    PlanInstancePQ(st, bits, static_cast<int>(qMax), fixedS);
    if (riseQ > 0)
    {
      st.RiseQ = riseQ;
    }
    if (pqPlanOverride)
    {
      st.RisePoints = risePoints;
      st.RiseFirst = riseFirst;
      st.RiseEnd = riseEnd;
      st.RobustRise = robust;
    }
    res = FitInstancePQ(snr, st, base);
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
  std::printf("  images (p q s SNR):");
  for (const auto& im : res.Images)
  {
    std::printf(" (%g %g %g %.1f)", im[0], im[1], im[2], im[3]);
  }
  std::printf("\n  rise at s=%g, l=%g: %.3f p %+.2f\n", fixedS, l, SlopeK2(m, fixedS, l), InterceptM2(m, fixedS, l));
  return 0;
}
