// The landscape engine (issue 4) without VTK: plans share references,
// partitions cover every point once with whole reference groups, the runner's
// SNRs equal independently rendered pairs, the render cache returns the same
// bits and misses on any other key (or a damaged file), a failing cache write
// warns once and the landscape still completes, and feature extraction
// recovers known slopes and ridges from landscapes built from the paper's
// model equations plus noise. Also the colour-map JSON parser's errors.
#include "AnalyticVolumes.h"
#include "ColourMapJson.h"
#include "FixedPointQuantizer.h"
#include "ImageFidelity.h"
#include "Landscape.h"
#include "LandscapeFeatures.h"
#include "RayCastRenderer.h"
#include "RenderCache.h"
#include "TestHarness.h"
#include "TestScenes.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <set>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

using namespace pdvr;

namespace
{
const int N = 10;     // lattice points per axis
const int Size = 24;  // image pixels per side

// Marschner-Lobb on N^3 under one opacity bump (denser than the
// "transparent" preset, so few samples already give a non-flat landscape).
Scene LandscapeScene()
{
  Scene scene;
  scene.Values = SampleLattice(N, [](double x, double y, double z) { return MarschnerLobb(x, y, z); });
  scene.Functions.Opacity.X = { 0.0, 0.3, 0.5, 1.0 };
  scene.Functions.Opacity.Y = { 0.0, 0.0, 0.3, 0.0 };
  scene.Functions.Colour.resize(1);
  scene.Functions.Colour[0].X = { 0.0, 1.0 };
  scene.Functions.Colour[0].Y = { 0.2, 1.0 };
  return scene;
}

// One render (RGB over black) at p, q, s with the CLI's default camera.
std::string RenderRGB(const Scene& scene, const RenderParameters& r, std::vector<double>& rgb)
{
  std::vector<double> values = scene.Values;
  if (r.Q != 0)
  {
    const std::string err = QuantizeFixedPoint(values.data(), values.size(), 0.0, 1.0, r.Q, 53, values.data());
    if (!err.empty())
    {
      return err;
    }
  }
  GridGeometry g;
  g.Dimensions[0] = g.Dimensions[1] = g.Dimensions[2] = N;
  g.StepWorld = 1.0 / r.S;
  CameraModel cam;
  const double c = 0.5 * (N - 1);
  const double d[3] = { 1, 1, 2 }, len = std::sqrt(6.0);
  const double dist = 0.5 * std::sqrt(3.0) * (N - 1) / std::sin(15.0 * 3.14159265358979323846 / 180.0);
  for (int k = 0; k < 3; ++k)
  {
    cam.FocalPoint[k] = c;
    cam.Position[k] = c + dist * d[k] / len;
  }
  RayGenerator rays(cam, g, Size, Size);
  RenderJob job = LatticeJob(rays, values, N, scene.Functions, StageFormats::Uniform({ r.P, -1000, 1000, false }), r.S, Size);
  job.Threads = 2;
  std::vector<double> rgba(4 * Size * Size);
  RenderStatistics st;
  const std::string err = RenderImage(job, rgba.data(), &st);
  rgb.resize(3 * Size * Size);
  for (int i = 0; i < Size * Size; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      rgb[3 * i + k] = rgba[4 * i + k];
    }
  }
  return err;
}

std::string TempDir()
{
  char tmpl[] = "/tmp/pdvr-landscape-XXXXXX";
  const char* d = mkdtemp(tmpl);
  return d ? d : "";
}

void TestPlan()
{
  LandscapeSpec spec;
  spec.Kind = SweepKind::PS;
  spec.P = IntegerRange(2, 10, 1);
  spec.S = RealRange(0.5, 3.0, 0.5);
  LandscapePlan plan;
  PDVR_CHECK(PlanLandscape(spec, &plan).empty());
  PDVR_CHECK_EQ(plan.Points.size(), 9 * 6);
  PDVR_CHECK_EQ(plan.References.size(), 6); // one per s
  PDVR_CHECK_EQ(plan.Dimensions[0], 9);
  PDVR_CHECK_EQ(plan.Dimensions[1], 6);
  for (size_t i = 0; i < plan.Points.size(); ++i)
  {
    const RenderParameters& r = plan.References[plan.ReferenceOf[i]];
    PDVR_CHECK(r.S == plan.Points[i].S && r.P == 100 && r.Q == 0);
  }
  // s = first + k * step exactly, so extended ranges share keys.
  PDVR_CHECK_EQ(spec.S[5], 3.0);
  PDVR_CHECK_EQ(RealRange(0.1, 0.3, 0.1).size(), 3);

  spec.Reference = ReferenceKind::Converged;
  PDVR_CHECK(PlanLandscape(spec, &plan).empty());
  PDVR_CHECK_EQ(plan.References.size(), 1);
  PDVR_CHECK_EQ(plan.References[0].S, 100.0);

  spec.Kind = SweepKind::PQS;
  spec.Reference = ReferenceKind::Same;
  spec.Q = IntegerRange(4, 8, 2);
  PDVR_CHECK(PlanLandscape(spec, &plan).empty());
  PDVR_CHECK_EQ(plan.Points.size(), 9 * 3 * 6);
  PDVR_CHECK_EQ(plan.Dimensions[2], 6);

  // Partitions: every point exactly once, whole reference groups per rank.
  for (int ranks : { 1, 2, 3, 7, 40 })
  {
    const auto parts = PartitionPlan(plan, ranks);
    PDVR_CHECK_EQ(parts.size(), ranks);
    std::vector<int> seen(plan.Points.size(), 0);
    std::vector<std::set<int>> holders(plan.References.size());
    for (size_t r = 0; r < parts.size(); ++r)
    {
      for (size_t i : parts[r])
      {
        ++seen[i];
        holders[plan.ReferenceOf[i]].insert(static_cast<int>(r));
      }
    }
    for (int v : seen)
    {
      PDVR_CHECK_EQ(v, 1);
    }
    if (static_cast<size_t>(ranks) <= plan.References.size())
    {
      for (const auto& h : holders)
      {
        PDVR_CHECK_EQ(h.size(), 1); // no reference rendered twice
      }
    }
  }

  // Errors name the bad parameter.
  spec = LandscapeSpec();
  spec.Kind = SweepKind::PQ;
  spec.P = { 2, 3 };
  spec.Q = { 1 };
  PDVR_CHECK(PlanLandscape(spec, &plan).find("q = 1") != std::string::npos);
  spec.Q = { 4 };
  spec.FixedS = -1;
  PDVR_CHECK(PlanLandscape(spec, &plan).find("fixed sampling rate") != std::string::npos);
  spec.FixedS = 2;
  spec.P = {};
  PDVR_CHECK(PlanLandscape(spec, &plan).find("p range is empty") != std::string::npos);
  spec.P = { 5000 };
  PDVR_CHECK(PlanLandscape(spec, &plan).find("p = 5000") != std::string::npos);
}

void TestRunnerAndCache()
{
  const Scene scene = LandscapeScene();
  LandscapeSpec spec;
  spec.Kind = SweepKind::PQ;
  spec.P = IntegerRange(3, 14, 1);
  spec.Q = IntegerRange(4, 10, 3);
  spec.FixedS = 1.5;
  LandscapePlan plan;
  PDVR_CHECK(PlanLandscape(spec, &plan).empty());
  int calls = 0;
  LandscapeRunner runner;
  runner.ImageValues = 3 * Size * Size;
  runner.SceneKey = "test-scene";
  runner.Render = [&](const RenderParameters& r, std::vector<double>& rgb, RenderOutcome& out) {
    ++calls;
    out.Backend = "test";
    return RenderRGB(scene, r, rgb);
  };
  const std::string dir = TempDir();
  RenderCache cache;
  PDVR_CHECK(cache.Open(dir + "/cache").empty());
  runner.Cache = &cache;
  std::vector<LandscapeRow> rows;
  int rendered = 0;
  PDVR_CHECK(runner.Run(plan, PartitionPlan(plan, 1)[0], rows, &rendered).empty());
  PDVR_CHECK_EQ(rows.size(), plan.Points.size());
  PDVR_CHECK_EQ(rendered, plan.Points.size() + 1); // one shared reference
  PDVR_CHECK_EQ(calls, rendered);

  // Each SNR equals an independently rendered pair.
  std::vector<double> ref, img;
  PDVR_CHECK(RenderRGB(scene, plan.References[0], ref).empty());
  int rising = 0;
  for (const LandscapeRow& row : rows)
  {
    PDVR_CHECK(RenderRGB(scene, plan.Points[row.Point], img).empty());
    const Fidelity f = CompareImages(ref.data(), img.data(), img.size());
    PDVR_CHECK_EQ(row.Fid.SNRdB, f.SNRdB);
    PDVR_CHECK(!row.FromCache);
    rising += f.SNRdB > 20;
  }
  PDVR_CHECK(rising > 5); // the scene is not trivially flat

  // A re-run is all cache hits with the same bits.
  calls = 0;
  std::vector<LandscapeRow> again;
  PDVR_CHECK(runner.Run(plan, PartitionPlan(plan, 1)[0], again, nullptr).empty());
  PDVR_CHECK_EQ(calls, 0);
  for (size_t i = 0; i < rows.size(); ++i)
  {
    PDVR_CHECK(again[i].FromCache);
    PDVR_CHECK(std::memcmp(&again[i].Fid.SNRdB, &rows[i].Fid.SNRdB, sizeof(double)) == 0);
  }
  std::vector<double> cached;
  PDVR_CHECK(cache.Load(runner.KeyOf(plan.Points[7]), runner.ImageValues, cached));
  PDVR_CHECK(RenderRGB(scene, plan.Points[7], img).empty());
  PDVR_CHECK(PdvrSameBits(cached, img));

  // An extended range renders only the new points.
  LandscapeSpec wider = spec;
  wider.P = IntegerRange(3, 16, 1);
  LandscapePlan widerPlan;
  PlanLandscape(wider, &widerPlan);
  calls = 0;
  PDVR_CHECK(runner.Run(widerPlan, PartitionPlan(widerPlan, 1)[0], again, nullptr).empty());
  PDVR_CHECK_EQ(calls, 2 * 3);

  // Another scene key misses; so do a wrong size, a damaged and a foreign file.
  PDVR_CHECK(!cache.Load(runner.KeyOf(plan.Points[7]) + "x", runner.ImageValues, cached));
  PDVR_CHECK(!cache.Load(runner.KeyOf(plan.Points[7]), runner.ImageValues + 3, cached));
  const std::string path = cache.PathOf(runner.KeyOf(plan.Points[7]));
  {
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), bytes.size() / 2);
  }
  PDVR_CHECK(!cache.Load(runner.KeyOf(plan.Points[7]), runner.ImageValues, cached));
  std::ofstream(path, std::ios::binary | std::ios::trunc) << "not a cache entry";
  PDVR_CHECK(!cache.Load(runner.KeyOf(plan.Points[7]), runner.ImageValues, cached));
  // The damaged entry is re-rendered and rewritten.
  calls = 0;
  PDVR_CHECK(runner.Run(plan, PartitionPlan(plan, 1)[0], again, nullptr).empty());
  PDVR_CHECK_EQ(calls, 1);
  PDVR_CHECK(cache.Load(runner.KeyOf(plan.Points[7]), runner.ImageValues, cached));

  // A cache that cannot be written (here: removed under our feet) warns
  // once and the landscape still completes.
  std::system(("rm -rf '" + dir + "/cache'").c_str());
  int warnings = 0;
  std::string warning;
  runner.Warn = [&](const std::string& w) {
    ++warnings;
    warning = w;
  };
  PDVR_CHECK(runner.Run(plan, PartitionPlan(plan, 1)[0], again, nullptr).empty());
  PDVR_CHECK_EQ(warnings, 1);
  PDVR_CHECK(warning.find("not cached") != std::string::npos);
  std::printf("unwritable cache: %s\n", warning.c_str());
  PDVR_CHECK_EQ(again.size(), plan.Points.size());

  // Abort between renders: "aborted", no partial rows reported as done.
  RenderCache fresh;
  PDVR_CHECK(fresh.Open(dir + "/fresh").empty());
  runner.Cache = &fresh;
  int polls = 0;
  runner.Abort = [&]() { return ++polls > 4; };
  PDVR_CHECK(runner.Run(plan, PartitionPlan(plan, 1)[0], again, nullptr) == "aborted");
  runner.Abort = nullptr;
  // No temporary files left behind.
  const std::string leftovers = dir + "/leftovers.txt";
  std::system(("ls -a '" + dir + "/fresh' | grep -c tmp > '" + leftovers + "'").c_str());
  std::ifstream lf(leftovers);
  int tmpCount = -1;
  lf >> tmpCount;
  PDVR_CHECK_EQ(tmpCount, 0);

  // Full-disk path, where the machine allows a small tmpfs (root in CI).
  const std::string small = dir + "/small";
  ::mkdir(small.c_str(), 0755);
  if (::geteuid() == 0 && std::system(("mount -t tmpfs -o size=12k tmpfs '" + small + "' 2>/dev/null").c_str()) == 0)
  {
    RenderCache full;
    PDVR_CHECK(full.Open(small).empty());
    runner.Cache = &full;
    warnings = 0;
    PDVR_CHECK(runner.Run(plan, PartitionPlan(plan, 1)[0], again, nullptr).empty());
    PDVR_CHECK_EQ(warnings, 1);
    PDVR_CHECK(warning.find("No space left") != std::string::npos);
    std::printf("full cache: %s\n", warning.c_str());
    std::system(("ls -a '" + small + "' | grep -c tmp > '" + leftovers + "'").c_str());
    std::ifstream lf2(leftovers);
    lf2 >> tmpCount;
    PDVR_CHECK_EQ(tmpCount, 0);
    std::system(("umount '" + small + "'").c_str());
  }
  else
  {
    std::printf("full-disk case not run here (needs root and tmpfs)\n");
  }
  // A cache path that is a file is refused with its name.
  std::ofstream(dir + "/file") << "x";
  RenderCache bad;
  PDVR_CHECK(bad.Open(dir + "/file").find("not a directory") != std::string::npos);
  std::system(("rm -rf '" + dir + "'").c_str());
}

// Landscapes from the paper's model (eqs. 4-6) plus noise.
void TestFeaturesRecoverModel()
{
  std::mt19937 rng(20101);
  std::normal_distribution<double> noise(0.0, 0.5);
  std::vector<double> p;
  for (int v = 2; v <= 40; ++v)
  {
    p.push_back(v);
  }
  // p-q: II slope 6.0, offset -20; III: 6.3 q - 1.5.
  std::vector<double> q, pq;
  for (int v = 4; v <= 24; v += 2)
  {
    q.push_back(v);
  }
  for (double qv : q)
  {
    for (double pv : p)
    {
      const double model = std::max(0.0, std::min(6.3 * qv - 1.5, 6.0 * pv - 20.0));
      pq.push_back(std::max(0.0, model + (model > 0 ? noise(rng) : 0.0)));
    }
  }
  LandscapeFeatures f = ExtractFeatures(pq, p, q, true);
  std::printf("p-q: II %.3f +- %.3f dB/bit, III k1 %.3f m1 %.3f (rms %.2f), ridge I p = %.3f q %+.3f\n",
    f.MeanRiseSlope, f.RiseSlopeStd, f.III.Coefficients[0], f.III.Coefficients[1], f.III.Residual,
    f.RidgeI.Coefficients[0], f.RidgeI.Coefficients[1]);
  PDVR_CHECK_NEAR(f.MeanRiseSlope, 6.0, 0.15);
  PDVR_CHECK(f.III.Valid);
  PDVR_CHECK_NEAR(f.III.Coefficients[0], 6.3, 0.1);
  PDVR_CHECK_NEAR(f.III.Coefficients[1], -1.5, 1.5);
  // Ridge I: p = (6.3 q - 1.5 + 20) / 6.0.
  PDVR_CHECK_NEAR(f.RidgeI.Coefficients[0], 6.3 / 6.0, 0.05);
  PDVR_CHECK_NEAR(f.RidgeI.Coefficients[1], 18.5 / 6.0, 0.8);
  PDVR_CHECK_NEAR(f.Columns[3].Start, 20.0 / 6.0, 0.5);

  // p-s: V with k2 = 6.96e-4 s l + 4.92, m2 = -1.13e-2 s l - 19.8 (Table 3,
  // READING-NOTES pairing), VI = -0.106 s^2 + 3.5 s + 34, l = 128.
  const double l = 128;
  std::vector<double> s, ps;
  for (int v = 1; v <= 20; ++v)
  {
    s.push_back(v);
  }
  for (double sv : s)
  {
    const double k2 = 6.96e-4 * sv * l + 4.92, m2 = -1.13e-2 * sv * l - 19.8;
    for (double pv : p)
    {
      const double model = std::max(0.0, std::min(-0.106 * sv * sv + 3.5 * sv + 34.0, k2 * pv + m2));
      ps.push_back(std::max(0.0, model + (model > 0 ? noise(rng) : 0.0)));
    }
  }
  f = ExtractFeatures(ps, p, s, false, l);
  std::printf("p-s: VI %.4f s^2 %+.3f s %+.2f (rms %.2f); k2 = %.3g sl %+.3f; m2 = %.3g sl %+.2f\n",
    f.VI.Coefficients[0], f.VI.Coefficients[1], f.VI.Coefficients[2], f.VI.Residual, f.K2.Coefficients[0],
    f.K2.Coefficients[1], f.M2.Coefficients[0], f.M2.Coefficients[1]);
  PDVR_CHECK(f.VI.Valid && f.K2.Valid && f.M2.Valid && f.RidgeIV.Valid);
  PDVR_CHECK_NEAR(f.VI.Coefficients[0], -0.106, 0.02);
  PDVR_CHECK_NEAR(f.VI.Coefficients[1], 3.5, 0.4);
  PDVR_CHECK_NEAR(f.VI.Coefficients[2], 34.0, 2.0);
  PDVR_CHECK_NEAR(f.K2.Coefficients[0], 6.96e-4, 2e-4);
  PDVR_CHECK_NEAR(f.K2.Coefficients[1], 4.92, 0.3);
  PDVR_CHECK_NEAR(f.M2.Coefficients[0], -1.13e-2, 3e-3);
  PDVR_CHECK_NEAR(f.M2.Coefficients[1], -19.8, 2.0);
  // The ridge of column s: where VI meets V.
  for (const ColumnFeatures& c : f.Columns)
  {
    const double k2 = 6.96e-4 * c.X * l + 4.92, m2 = -1.13e-2 * c.X * l - 19.8;
    const double ridge = (-0.106 * c.X * c.X + 3.5 * c.X + 34.0 - m2) / k2;
    PDVR_CHECK_NEAR(c.Ridge, ridge, 1.0);
    PDVR_CHECK(c.Note.empty());
  }
  // A column that only rises (no plateau in range) has no ridge.
  std::vector<double> rise;
  for (double pv : p)
  {
    rise.push_back(std::max(0.0, 6.0 * pv - 30.0 + noise(rng)));
  }
  f = ExtractFeatures(rise, p, { 2.0 }, false);
  PDVR_CHECK(std::isnan(f.Columns[0].Ridge));
  PDVR_CHECK(f.Columns[0].Note.find("no plateau: the SNR still rises at the last p") != std::string::npos);
  PDVR_CHECK(!f.VI.Valid && !f.Notes.empty());
  // A column at 0 dB throughout: nothing but the flat region, and why.
  f = ExtractFeatures(std::vector<double>(p.size(), 0.0), p, { 2.0 }, false);
  PDVR_CHECK(std::isnan(f.Columns[0].Plateau) && f.Columns[0].Note.find("0 dB at every p") == 0);
  PDVR_CHECK(FeaturesToJson(f).find("\"note\": \"0 dB at every p") != std::string::npos);
  PDVR_CHECK(FeaturesToJson(f).find("\"ridge_p\": null") != std::string::npos);
}

void TestColourMapJson()
{
  ColourMapPreset p;
  PDVR_CHECK(ParseColourMapJson(
    "[{\"Name\": \"x\", \"ColorSpace\": \"Lab\", \"RGBPoints\": [0, 0, 0, 0, 1, 1, 1, 1],"
    " \"Points\": [0, 0, 0.5, 0, 1, 1e-1, 0.5, 0]}]", &p).empty());
  PDVR_CHECK(p.RGBPoints.size() == 2 && p.Points.size() == 2 && p.ColorSpace == "Lab" && p.Name == "x");
  PDVR_CHECK_EQ(p.Points[1][1], 0.1);
  PDVR_CHECK(!p.Discretize && p.NumberOfTableValues == 256);
  // The steps of a ParaView lookup table, as the plugin writes them.
  PDVR_CHECK(ParseColourMapJson(
    "{\"RGBPoints\": [0, 0, 0, 0, 1, 1, 1, 1], \"Discretize\": 1, \"NumberOfTableValues\": 16}", &p).empty());
  PDVR_CHECK(p.Discretize && p.NumberOfTableValues == 16);
  struct Case
  {
    const char* Text;
    const char* Expect;
  } cases[] = {
    { "", "unexpected end" },
    { "[]", "empty" },
    { "{\"RGBPoints\": [0,0,0,0], \"Discretize\": 2}", "'Discretize' must be" },
    { "{\"RGBPoints\": [0,0,0,0], \"NumberOfTableValues\": 0}", "'NumberOfTableValues' must be" },
    { "{\"RGBPoints\": [0,0,0,0], \"NumberOfTableValues\": 2.5}", "'NumberOfTableValues' must be" },
    { "{\"RGBPoints\": [0,0,0,0], \"NumberOfTableValues\": \"8\"}", "'NumberOfTableValues' must be" },
    { "{\"Points\": [0,0,0.5,0]}", "missing key 'RGBPoints'" },
    { "{\"RGBPoints\": [0, 0, 0]}", "4-tuples" },
    { "{\"RGBPoints\": [1, 0, 0, 0, 0, 1, 1, 1]}", "sorted" },
    { "{\"RGBPoints\": [0, 0, 0, 2]}", "outside [0, 1]" },
    { "{\"RGBPoints\": [0, 0, 0, \"a\"]}", "non-numeric" },
    { "{\"RGBPoints\": [0, 0, 0, 1e999]}", "non-finite" },
    { "{\"RGBPoints\": [0, 0, 0, 0], \"Points\": [0, 1.5, 0.5, 0]}", "outside [0, 1]" },
    { "{\"RGBPoints\": [0, 0, 0, 0]} x", "after the JSON" },
    { "{\"RGBPoints\": [0, 0, 0, 0], \"ColorSpace\": 3}", "ColorSpace" },
    { "{\"RGBPoints\": [0, 0, 0, 0,]}", "not valid JSON" },
    { "{\"RGBPoints\": [0, 0, 0, nul]}", "unknown literal" },
    { "\"unterminated", "unterminated" },
  };
  for (const Case& c : cases)
  {
    const std::string err = ParseColourMapJson(c.Text, &p);
    if (err.find(c.Expect) == std::string::npos)
    {
      std::printf("JSON %s: got '%s', expected '%s'\n", c.Text, err.c_str(), c.Expect);
      ++pdvrFailures;
    }
  }
  // Deep nesting is refused, not a stack overflow.
  PDVR_CHECK(ParseColourMapJson(std::string(100000, '['), &p).find("deeper than 64") != std::string::npos);
}
} // namespace

int main()
{
  TestPlan();
  TestRunnerAndCache();
  TestFeaturesRecoverModel();
  TestColourMapJson();
  return PDVR_TEST_RESULT();
}
