#include "Landscape.h"
#include "NumberText.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <sstream>

namespace pdvr
{

std::vector<int> IntegerRange(int first, int last, int step)
{
  std::vector<int> v;
  if (step <= 0)
  {
    return v;
  }
  for (long long x = first; x <= last; x += step)
  {
    v.push_back(static_cast<int>(x));
  }
  return v;
}

std::vector<double> RealRange(double first, double last, double step)
{
  std::vector<double> v;
  if (!(step > 0) || !std::isfinite(first) || !std::isfinite(last) || !std::isfinite(step))
  {
    return v;
  }
  // first + k * step (not repeated addition): the same s values on every
  // machine and for every range that shares them, so cache keys match.
  const double n = std::floor((last - first) / step * (1 + 1e-12) + 1e-9);
  for (long long k = 0; k <= static_cast<long long>(n) && k < 1000000; ++k)
  {
    v.push_back(first + static_cast<double>(k) * step);
  }
  return v;
}

namespace
{
std::string CheckAxis(const std::vector<int>& v, const char* name, int lo, int hi)
{
  if (v.empty())
  {
    return std::string("the ") + name + " range is empty";
  }
  for (int x : v)
  {
    if (x < lo || x > hi)
    {
      TextStream msg;
      msg << name << " = " << x << " is outside " << lo << ".." << hi;
      return msg.str();
    }
  }
  return std::string();
}
}

std::string PlanLandscape(const LandscapeSpec& spec, LandscapePlan* plan)
{
  *plan = LandscapePlan();
  std::string err = CheckAxis(spec.P, "p", 2, 4096);
  if (err.empty() && spec.Kind != SweepKind::PS)
  {
    err = CheckAxis(spec.Q, "q", 2, 53);
  }
  if (!err.empty())
  {
    return err;
  }
  const bool sweepS = spec.Kind != SweepKind::PQ;
  if (sweepS && spec.S.empty())
  {
    return "the s range is empty";
  }
  auto goodRate = [](double s) { return s > 0 && std::isfinite(s) && s <= 1e6; };
  for (double s : spec.S)
  {
    if (sweepS && !goodRate(s))
    {
      TextStream msg;
      msg << "sampling rate s = " << s << " must be positive, finite and at most 1e6";
      return msg.str();
    }
  }
  if (!sweepS && !goodRate(spec.FixedS))
  {
    return "the fixed sampling rate s = " + FormatDouble(spec.FixedS) + " must be positive";
  }
  if (spec.Kind == SweepKind::PS && spec.FixedQ != 0 && (spec.FixedQ < 2 || spec.FixedQ > 53))
  {
    return "the fixed quantization q = " + std::to_string(spec.FixedQ) + " is outside 2..53 (0: the data)";
  }
  if (spec.ReferenceP < 2 || spec.ReferenceP > 4096)
  {
    return "reference precision " + std::to_string(spec.ReferenceP) + " is outside 2..4096";
  }
  if (spec.ReferenceQ != 0 && (spec.ReferenceQ < 2 || spec.ReferenceQ > 53))
  {
    return "reference quantization " + std::to_string(spec.ReferenceQ) + " is outside 2..53 (0: the data)";
  }
  if (spec.Reference == ReferenceKind::Converged && !goodRate(spec.ReferenceS))
  {
    return "reference sampling rate " + FormatDouble(spec.ReferenceS) + " must be positive";
  }

  const std::vector<int> qs = spec.Kind == SweepKind::PS ? std::vector<int>{ spec.FixedQ } : spec.Q;
  const std::vector<double> ss = sweepS ? spec.S : std::vector<double>{ spec.FixedS };
  plan->Dimensions[0] = static_cast<int>(spec.P.size());
  if (spec.Kind == SweepKind::PQ)
  {
    plan->Dimensions[1] = static_cast<int>(qs.size());
  }
  else if (spec.Kind == SweepKind::PS)
  {
    plan->Dimensions[1] = static_cast<int>(ss.size());
  }
  else
  {
    plan->Dimensions[1] = static_cast<int>(qs.size());
    plan->Dimensions[2] = static_cast<int>(ss.size());
  }
  std::map<std::pair<int, double>, size_t> refIndex; // (q, s) of a reference
  auto referenceFor = [&](double s) {
    RenderParameters r;
    r.P = spec.ReferenceP;
    r.Q = spec.ReferenceQ;
    r.S = spec.Reference == ReferenceKind::Same ? s : spec.ReferenceS;
    auto it = refIndex.find({ r.Q, r.S });
    if (it != refIndex.end())
    {
      return it->second;
    }
    plan->References.push_back(r);
    refIndex[{ r.Q, r.S }] = plan->References.size() - 1;
    return plan->References.size() - 1;
  };
  for (double s : ss)
  {
    const size_t ref = referenceFor(s);
    for (int q : qs)
    {
      for (int p : spec.P)
      {
        plan->Points.push_back({ p, q, s });
        plan->ReferenceOf.push_back(ref);
      }
    }
  }
  return std::string();
}

std::vector<std::vector<size_t>> PartitionPlan(const LandscapePlan& plan, int ranks)
{
  ranks = std::max(ranks, 1);
  std::vector<std::vector<size_t>> out(static_cast<size_t>(ranks));
  // Groups of points sharing a reference; cost ~ samples ~ s (plus the
  // reference's own cost, paid once by the rank that takes the group).
  std::map<size_t, std::vector<size_t>> groups;
  for (size_t i = 0; i < plan.Points.size(); ++i)
  {
    groups[plan.ReferenceOf[i]].push_back(i);
  }
  std::vector<std::pair<double, size_t>> order; // (cost, reference)
  for (const auto& g : groups)
  {
    double c = plan.References[g.first].S * 4.0; // the reference runs in MPFR
    for (size_t i : g.second)
    {
      c += plan.Points[i].S;
    }
    order.push_back({ c, g.first });
  }
  std::vector<double> load(out.size(), 0.0);
  if (order.size() < out.size())
  {
    // Fewer groups than ranks (one shared reference): split the points
    // round-robin; each rank renders the shared reference itself.
    for (size_t i = 0; i < plan.Points.size(); ++i)
    {
      out[i % out.size()].push_back(i);
    }
    return out;
  }
  std::stable_sort(order.begin(), order.end(),
    [](const std::pair<double, size_t>& a, const std::pair<double, size_t>& b) { return a.first > b.first; });
  for (const auto& o : order)
  {
    const size_t r = static_cast<size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    load[r] += o.first;
    const auto& g = groups[o.second];
    out[r].insert(out[r].end(), g.begin(), g.end());
  }
  for (auto& v : out)
  {
    std::sort(v.begin(), v.end());
  }
  return out;
}

double ClampedSNR(const Fidelity& f)
{
  if (!f.Defined)
  {
    return f.SNRdB; // NaN: the caller reports f.Message
  }
  return std::max(0.0, f.SNRdB);
}

std::string LandscapeRunner::KeyOf(const RenderParameters& r) const
{
  return this->SceneKey + "|p=" + std::to_string(r.P) + "|q=" + std::to_string(r.Q) + "|s=" + FormatDouble(r.S, 17);
}

std::string LandscapeRunner::Obtain(const RenderParameters& r, std::vector<double>& image,
  RenderOutcome& out, bool& fromCache, int* rendered, bool& cacheWritable) const
{
  fromCache = false;
  const std::string key = this->KeyOf(r);
  if (this->Cache && this->Cache->Load(key, this->ImageValues, image))
  {
    fromCache = true;
    out = RenderOutcome();
    out.Backend = "cache";
    return std::string();
  }
  image.assign(this->ImageValues, 0.0);
  out = RenderOutcome();
  std::string err = this->Render(r, image, out);
  if (!err.empty())
  {
    return err;
  }
  if (image.size() != this->ImageValues)
  {
    return "the renderer returned " + std::to_string(image.size()) + " values, expected " +
      std::to_string(this->ImageValues);
  }
  if (rendered)
  {
    ++*rendered;
  }
  if (this->Cache && cacheWritable)
  {
    // One warning, then no more attempts: a full disk stays full.
    const std::string warning = this->Cache->Store(key, image);
    if (!warning.empty())
    {
      cacheWritable = false;
      if (this->Warn)
      {
        this->Warn(warning + "; caching is off for the rest of this landscape");
      }
    }
  }
  return std::string();
}

std::string LandscapeRunner::Run(const LandscapePlan& plan, const std::vector<size_t>& points,
  std::vector<LandscapeRow>& rows, int* rendered) const
{
  rows.clear();
  if (!this->Render || this->ImageValues == 0)
  {
    return "the landscape has no renderer or an empty image size";
  }
  size_t currentRef = static_cast<size_t>(-1);
  std::vector<double> reference, image;
  bool cacheWritable = true;
  for (size_t n = 0; n < points.size(); ++n)
  {
    if (this->Abort && this->Abort())
    {
      return "aborted";
    }
    const size_t i = points[n];
    if (i >= plan.Points.size())
    {
      return "point index " + std::to_string(i) + " is outside the plan";
    }
    RenderOutcome out;
    bool hit = false;
    if (plan.ReferenceOf[i] != currentRef)
    {
      currentRef = plan.ReferenceOf[i];
      std::string err = this->Obtain(plan.References[currentRef], reference, out, hit, rendered, cacheWritable);
      if (!err.empty())
      {
        return "reference p=" + std::to_string(plan.References[currentRef].P) + ": " + err;
      }
      if (this->Abort && this->Abort())
      {
        return "aborted";
      }
    }
    std::string err = this->Obtain(plan.Points[i], image, out, hit, rendered, cacheWritable);
    if (!err.empty())
    {
      const RenderParameters& r = plan.Points[i];
      TextStream msg;
      msg << "point p=" << r.P << " q=" << r.Q << " s=" << r.S << ": " << err;
      return msg.str();
    }
    LandscapeRow row;
    row.Point = i;
    row.Fid = CompareImages(reference.data(), image.data(), image.size());
    row.Seconds = out.Seconds;
    row.FromCache = hit;
    row.Backend = out.Backend;
    rows.push_back(row);
    if (this->Progress)
    {
      this->Progress(static_cast<double>(n + 1) / static_cast<double>(points.size()));
    }
  }
  return std::string();
}

} // namespace pdvr
