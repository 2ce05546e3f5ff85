// The octave form (issue 15): its closed forms (start, capped rise, ridges,
// the power sum), its JSON, and its procedures on synthetic scenarios whose
// true landscape is the form itself plus noise: the instance fits recover
// the parameters with few images, and the whole-landscape fit (the mean
// model's training) recovers them from every point.
#include "ErrorModel.h"
#include "OctaveModel.h"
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
  return SyntheticNoise(p, q, s, 0.5); // +-0.5 dB
}

ModelParameters Truth(int scenario)
{
  ModelParameters t = MeanParameters(ModelForm::Octave);
  t.C0 = -0.3 + 0.4 * scenario;
  t.M2 = 8.0 + 3.0 * scenario;
  t.K2 = 1.0 + 1.5 * scenario;
  t.K5 = 0.35 - 0.1 * scenario;
  t.K3 = -0.2 + 0.1 * scenario;
  t.K4 = 9.0 - 1.5 * scenario;
  t.M3 = 20.0 + 10.0 * scenario;
  t.K1 = 6.0 + 0.1 * scenario;
  t.M1 = -4.0 + 4.0 * scenario;
  return t;
}

double MeanError(const ModelParameters& m, const ModelParameters& truth, bool ps, double l, double sf, int qRef)
{
  if (ps)
  {
    return MeanGridError([&](int p, int s) { return PredictPS(m, p, s, l); },
      [&](int p, int s) { return PredictPS(truth, p, s, l); }, 1, 20);
  }
  // At the reference's own q the model is the rise alone.
  auto at = [&](const ModelParameters& x) {
    return [&, x](int p, int q) { return PredictSameS(x, p, q >= qRef ? 0.0 : q, sf, l); };
  };
  return MeanGridError(at(m), at(truth), 8, qRef);
}

void TestClosedForms()
{
  ModelParameters m = Truth(1);
  const double l = 128, s = 4;
  const double start = PrecisionStart(m, s, l);
  PDVR_CHECK(std::fabs(start - (m.C0 + std::log2(s * l))) < 1e-12);
  // Nothing below the start; the rise's SNR m2 just past it.
  PDVR_CHECK(PredictPS(m, std::floor(start), s, l) == 0.0 || std::floor(start) >= start);
  PDVR_CHECK(std::fabs(OctaveRise(m, 0.0) - m.M2) < 1e-12);
  // The slope grows by 2 k5 per bit, then stays at 6.02 dB/bit.
  const double wc = (20 * std::log10(2.0) - m.K2) / (2 * m.K5);
  PDVR_CHECK(std::fabs((OctaveRise(m, wc + 5) - OctaveRise(m, wc + 4)) - 20 * std::log10(2.0)) < 1e-9);
  PDVR_CHECK(std::fabs((OctaveRise(m, 1.0) - OctaveRise(m, 0.0)) - (m.K2 + m.K5)) < 1e-9);
  // Ridge IV in closed form: there the rise equals the plateau, so the
  // power sum is 3.01 dB below it; two bits on, within 0.5 dB of it.
  const double ridge = RidgeIV(m, s, l), plateau = SnrVI(m, s);
  PDVR_CHECK(std::fabs(SnrIIV(m, ridge, s, l) - plateau) < 1e-9);
  PDVR_CHECK(std::fabs(PredictPS(m, ridge, s, l) - (plateau - 10 * std::log10(2.0))) < 1e-9);
  PDVR_CHECK(plateau - PredictPS(m, ridge + 2, s, l) < 0.5);
  // Ridge I likewise against III; VI is a quadratic in log2 s.
  PDVR_CHECK(std::fabs(SnrIIV(m, RidgeI(m, 12, s, l), s, l) - SnrIII(m, 12)) < 1e-9);
  PDVR_CHECK(std::fabs(SnrVI(m, 8) - (9 * m.K3 + 3 * m.K4 + m.M3)) < 1e-12);
  // At the data's own q (no III) the same-s prediction is the rise alone.
  PDVR_CHECK(std::fabs(PredictSameS(m, 30, 0, 2, l) - SnrIIV(m, 30, 2, l)) < 1e-12);

  // JSON: the form and its nine parameters survive exactly; a file without
  // "form" is read in the paper's; an unknown form is refused by name.
  ErrorModel e;
  e.Kind = "instance";
  e.Parameters = m;
  ErrorModel back;
  PDVR_CHECK(ModelFromJson(ModelToJson(e), &back).empty());
  PDVR_CHECK(back.Parameters.Form == ModelForm::Octave);
  for (const std::string& name : ParameterNames(ModelForm::Octave))
  {
    PDVR_CHECK(*ParameterField(back.Parameters, name) == *ParameterField(m, name));
  }
  std::string text = ModelToJson(e);
  PDVR_CHECK(ModelFromJson(text.replace(text.find("\"octave\""), 8, "\"cubic\""), &back).find("'form'") !=
    std::string::npos);
  ErrorModel paper;
  std::string old = ModelToJson(paper);
  old.erase(old.find("  \"form\""), old.find("\"parameters\"") - old.find("  \"form\""));
  PDVR_CHECK(ModelFromJson(old, &back).empty() && back.Parameters.Form == ModelForm::Paper);
  std::string missing = ModelToJson(e);
  missing.replace(missing.find("\"k5\""), 4, "\"kx\"");
  PDVR_CHECK(ModelFromJson(missing, &back).find("'k5'") != std::string::npos);
}

void TestInstanceFits()
{
  const ModelParameters mean = MeanParameters(ModelForm::Octave);
  for (int scenario = 0; scenario < 3; ++scenario)
  {
    const ModelParameters truth = Truth(scenario);
    const double l = scenario == 0 ? 40 : scenario == 1 ? 128 : 256;
    InstanceSettings st;
    st.RayLength = l;
    PlanInstanceOctavePS(st);
    auto ps = [&](int p, int, double s) { return std::max(0.0, PredictPS(truth, p, s, l) + Noise(p, 0, s)); };
    const InstanceResult r = FitOctaveInstancePS(ps, st, mean);
    PDVR_CHECK(r.Error.empty());
    PDVR_CHECK(r.Model.Parameters.Form == ModelForm::Octave);
    const double eps = MeanError(r.Model.Parameters, truth, true, l, 0, 0);
    std::printf("scenario %d (l = %g) octave p-s instance: %d images, mean |model - truth| %.2f dB (mean model "
                "%.2f dB); k2 %.2f (%.2f) k5 %.3f (%.3f) c0 %.2f (%.2f)\n",
      scenario, l, r.Model.ImagesUsed, eps, MeanError(mean, truth, true, l, 0, 0), r.Model.Parameters.K2, truth.K2,
      r.Model.Parameters.K5, truth.K5, r.Model.Parameters.C0, truth.C0);
    PDVR_CHECK(r.Model.ImagesUsed <= 15);
    PDVR_CHECK(eps <= 1.0);
    PDVR_CHECK(std::fabs(r.Model.Parameters.M3 - truth.M3) < 1.0);
    PDVR_CHECK(std::fabs(r.Model.Parameters.C0 - truth.C0) <= 1.0);

    const double sf = 2.0;
    const int bits = 16;
    InstanceSettings pqs;
    pqs.RayLength = l;
    PlanInstanceOctavePQ(pqs, bits, bits, sf);
    auto pq = [&](int p, int q, double s) {
      return std::max(0.0, PredictSameS(truth, p, q >= bits ? 0.0 : q, s, l) + Noise(p, q, s));
    };
    const InstanceResult rq = FitOctaveInstancePQ(pq, pqs, mean);
    PDVR_CHECK(rq.Error.empty());
    const double epq = MeanError(rq.Model.Parameters, truth, false, l, sf, bits);
    std::printf("scenario %d octave p-q instance: %d images, mean |model - truth| %.2f dB; k1 %.2f (%.2f)\n", scenario,
      rq.Model.ImagesUsed, epq, rq.Model.Parameters.K1, truth.K1);
    PDVR_CHECK(rq.Model.ImagesUsed <= 10);
    PDVR_CHECK(epq <= 1.0);

    // Hybrid: VI from images at one precision; V stays the base's.
    auto hybrid = [&](int, int, double s) { return SnrVI(truth, s) + Noise(53, 0, s); };
    const InstanceResult rh = FitOctaveHybridPS(hybrid, 53, st, mean);
    PDVR_CHECK(rh.Error.empty() && rh.Model.ImagesUsed == 5);
    PDVR_CHECK(std::fabs(SnrVI(rh.Model.Parameters, 6) - SnrVI(truth, 6)) < 0.5);
    PDVR_CHECK(rh.Model.Parameters.M2 == mean.M2 && rh.Model.Parameters.K5 == mean.K5);
  }
  // A scene whose SNR never leaves the low region: a clear error.
  InstanceSettings st;
  PlanInstanceOctavePS(st);
  const InstanceResult flat = FitOctaveInstancePS([](int, int, double) { return 0.5; }, st, mean);
  PDVR_CHECK(flat.Error.find("never left") != std::string::npos);
}

void TestLandscapeFit()
{
  // Every point of two scenes with their own l: the joint fit recovers the
  // one parameter set they share (the mean model's training).
  const ModelParameters truth = Truth(1);
  std::vector<LandscapePoint> points;
  for (double l : { 40.0, 128.0 })
  {
    for (int p = 2; p <= 40; ++p)
    {
      for (int s = 1; s <= 20; ++s)
      {
        points.push_back({ double(p), 0, double(s), std::max(0.0, PredictPS(truth, p, s, l) + Noise(p, 0, s)), l, 0 });
      }
    }
  }
  double err = 0;
  const ModelParameters fit =
    FitOctaveToLandscape(points, false, 0, 0, 2.0, MeanParameters(ModelForm::Octave), &err);
  const double e40 = MeanError(fit, truth, true, 40, 0, 0), e128 = MeanError(fit, truth, true, 128, 0, 0);
  std::printf("joint octave fit: mean |error| %.2f dB at the points; against the truth %.2f dB (l 40), %.2f dB (l 128)\n",
    err, e40, e128);
  PDVR_CHECK(err < 0.5 && e40 < 0.3 && e128 < 0.3);
  // From every point the parameters themselves come back.
  std::printf("  c0 %.3f (%.3f) m2 %.2f (%.2f) k2 %.3f (%.3f) k5 %.4f (%.4f) k3 %.3f (%.3f) k4 %.3f (%.3f) m3 %.2f (%.2f)\n",
    fit.C0, truth.C0, fit.M2, truth.M2, fit.K2, truth.K2, fit.K5, truth.K5, fit.K3, truth.K3, fit.K4, truth.K4, fit.M3,
    truth.M3);
  PDVR_CHECK(std::fabs(fit.C0 - truth.C0) < 0.2 && std::fabs(fit.M2 - truth.M2) < 1.0);
  PDVR_CHECK(std::fabs(fit.K2 - truth.K2) < 0.3 && std::fabs(fit.K5 - truth.K5) < 0.05);
  PDVR_CHECK(std::fabs(fit.K3 - truth.K3) < 0.05 && std::fabs(fit.K4 - truth.K4) < 0.3 && std::fabs(fit.M3 - truth.M3) < 0.5);
}
}

int main()
{
  TestClosedForms();
  TestInstanceFits();
  TestLandscapeFit();
  return PDVR_TEST_RESULT();
}
