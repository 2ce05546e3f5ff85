// The instance and hybrid model procedures (issue 5) on synthetic scenarios
// whose true landscape is the model itself plus noise: they recover the
// parameters with few images, and predict the whole landscape to within
// 1 dB on average (the target for the instance model).
#include "ErrorModel.h"
#include "InstanceModel.h"
#include "SyntheticNoise.h"
#include "TestHarness.h"

#include <cmath>
#include <cstdint>
#include <cstdio>

using namespace pdvr;

namespace
{
double Noise(int p, int q, double s)
{
  return SyntheticNoise(p, q, s, 0.4); // +-0.4 dB
}

double MeanError(const ModelParameters& m, const ModelParameters& truth, bool ps, double l, double sf)
{
  if (ps)
  {
    return MeanGridError([&](int p, int s) { return PredictPS(m, p, s, l); },
      [&](int p, int s) { return PredictPS(truth, p, s, l); }, 1, 20);
  }
  // The paper leaves q < 8 out.
  return MeanGridError([&](int p, int q) { return PredictPQ(m, p, q, sf, l); },
    [&](int p, int q) { return PredictPQ(truth, p, q, sf, l); }, 8, 24);
}
}

int main()
{
  const ModelParameters mean; // Table 3
  for (int scenario = 0; scenario < 3; ++scenario)
  {
    ModelParameters truth = mean;
    const double l = scenario == 0 ? 40 : scenario == 1 ? 128 : 256;
    truth.KK2 = 2e-4 * (scenario + 1);
    truth.KM2 = 5.2 + 0.3 * scenario;
    truth.MK2 = -4e-3 * (scenario + 1);
    truth.MM2 = -18.0 - 3 * scenario;
    truth.K3 = -0.05 * (scenario + 1);
    truth.K4 = 2.0 + scenario;
    truth.M3 = 30.0 + 5 * scenario;
    truth.K1 = 6.0 + 0.2 * scenario;
    truth.M1 = -2.0 + scenario;
    InstanceSettings st;
    st.RayLength = l;
    auto ps = [&](int p, int, double s) { return std::max(0.0, PredictPS(truth, p, s, l) + Noise(p, 0, s)); };
    InstanceResult r = FitInstancePS(ps, st, mean);
    PDVR_CHECK(r.Error.empty());
    const double eps = MeanError(r.Model.Parameters, truth, true, l, 0);
    std::printf("scenario %d (l = %g) p-s instance: %d images, mean |model - truth| %.2f dB "
                "(mean model %.2f dB)\n", scenario, l, r.Model.ImagesUsed, eps, MeanError(mean, truth, true, l, 0));
    PDVR_CHECK(r.Model.ImagesUsed <= 15);
    PDVR_CHECK(eps <= 1.0);

    const double sf = 2.0;
    auto pq = [&](int p, int q, double s) {
      return std::max(0.0, std::min(SnrIII(truth, q), SnrIIV(truth, p, s, l)) + Noise(p, q, s));
    };
    r = FitInstancePQ(pq, st, mean);
    PDVR_CHECK(r.Error.empty());
    const double epq = MeanError(r.Model.Parameters, truth, false, l, sf);
    std::printf("scenario %d p-q instance: %d images, mean |model - truth| %.2f dB (mean model %.2f dB)\n", scenario,
      r.Model.ImagesUsed, epq, MeanError(mean, truth, false, l, sf));
    PDVR_CHECK(r.Model.ImagesUsed <= 10);
    PDVR_CHECK(epq <= 1.0);

    // The p-q plan (PlanInstancePQ) on a scene like real data: the rise
    // starts on a staircase (its first three bits lag the line by half) and
    // at the data's own resolution (q = 16) III is infinite. The rise traced
    // there with a Theil-Sen line follows the line, not the staircase.
    {
      InstanceSettings pst = st;
      PlanInstancePQ(pst, 16, 16, sf);
      const double start = -InterceptM2(truth, sf, l) / SlopeK2(truth, sf, l);
      auto pqToe = [&](int p, int q, double s) {
        const double line = SnrIIV(truth, p, s, l);
        const double rise = p > start && p < start + 3 ? 0.5 * line : line;
        const double iii = q >= 16 ? INFINITY : SnrIII(truth, q);
        return std::max(0.0, std::min(iii, rise) + Noise(p, q, s));
      };
      const InstanceResult rt = FitInstancePQ(pqToe, pst, mean);
      PDVR_CHECK(rt.Error.empty());
      const ModelParameters& f = rt.Model.Parameters;
      std::printf("scenario %d p-q plan on a staircase start: %d images, rise %.3f p %+.2f (truth %.3f p %+.2f)\n",
        scenario, rt.Model.ImagesUsed, SlopeK2(f, sf, l), InterceptM2(f, sf, l), SlopeK2(truth, sf, l),
        InterceptM2(truth, sf, l));
      PDVR_CHECK(rt.Model.ImagesUsed <= 10);
      PDVR_CHECK_NEAR(SlopeK2(f, sf, l), SlopeK2(truth, sf, l), 0.25);
      PDVR_CHECK_NEAR(InterceptM2(f, sf, l), InterceptM2(truth, sf, l), 3.0);
      PDVR_CHECK_NEAR(f.K1, truth.K1, 0.2);
    }

    // Hybrid: VI from images at p = 24 (the precision does not mask VI
    // here), V from the mean model.
    r = FitHybridPS(ps, 24, st, mean);
    PDVR_CHECK(r.Error.empty() && r.Model.Kind == "hybrid" && r.Model.ImagesUsed == static_cast<int>(st.S.size()));
    PDVR_CHECK_NEAR(r.Model.Parameters.M3, truth.M3, 1.5);
  }
  // A scene that never leaves 0 dB is an error naming the feature.
  auto flat = [](int, int, double) { return 0.0; };
  InstanceResult r = FitInstancePS(flat, InstanceSettings(), mean);
  PDVR_CHECK(r.Error.find("never left 0 dB") != std::string::npos);
  auto broken = [](int, int, double) { return std::nan(""); };
  r = FitInstancePQ(broken, InstanceSettings(), mean);
  PDVR_CHECK(r.Error.find("no finite SNR") != std::string::npos);
  return PDVR_TEST_RESULT();
}
