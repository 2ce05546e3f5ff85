// Error landscapes (Sec. 3-4): the SNR of renders over pipeline precision p
// and either input quantization q or sampling rate s, against a reference.
//
// The plan lists every landscape point and the references they need; each
// reference is rendered once and shared by every point that uses it. The
// runner renders through a caller-supplied function (the VTK layer uses the
// mapper; tests call RenderImage directly), caches renders on disk, and
// reports progress. Points can be partitioned over MPI ranks by whole
// reference groups, so no reference is rendered twice.
#pragma once

#include "ImageFidelity.h"
#include "RenderCache.h"

#include <functional>
#include <string>
#include <vector>

namespace pdvr
{

enum class SweepKind
{
  PQ = 0,  // p x q at a fixed s
  PS = 1,  // p x s at a fixed q
  PQS = 2, // the full p x q x s volume
};

enum class ReferenceKind
{
  Same = 0,      // p = Pref, q = Qref at the point's own s: no truncation (Fig. 1b)
  Converged = 1, // p = Pref, q = Qref, s = Sref: the truncated landscape (Fig. 1a)
};


struct RenderParameters
{
  int P = 24;     // pipeline precision (bits)
  int Q = 0;      // input quantization (bits); 0 keeps the data as it is
  double S = 2.0; // samples per voxel
};

struct LandscapeSpec
{
  SweepKind Kind = SweepKind::PS;
  ReferenceKind Reference = ReferenceKind::Same;
  std::vector<int> P;    // precisions swept
  std::vector<int> Q;    // quantizations swept (PQ, PQS)
  std::vector<double> S; // sampling rates swept (PS, PQS)
  int FixedQ = 0;        // q of a PS sweep (0: the data as is)
  double FixedS = 2.0;   // s of a PQ sweep
  int ReferenceP = 100;
  int ReferenceQ = 0;    // 0: the data as is (its highest q)
  double ReferenceS = 100.0;
};

struct LandscapePlan
{
  std::vector<RenderParameters> Points;     // P fastest, then Q, then S
  std::vector<RenderParameters> References;
  std::vector<size_t> ReferenceOf;          // per point, an index into References
  int Dimensions[3] = { 1, 1, 1 };          // points along p, then q or s, then s (PQS)
};

// Integer and real ranges as the filter and CLI take them.
std::vector<int> IntegerRange(int first, int last, int step);
std::vector<double> RealRange(double first, double last, double step);

// Empty string or a message naming the bad parameter.
std::string PlanLandscape(const LandscapeSpec& spec, LandscapePlan* plan);

// Points per rank: whole reference groups, greedily balanced by the cost of
// their samples (proportional to s). Every rank's list is in plan order.
std::vector<std::vector<size_t>> PartitionPlan(const LandscapePlan& plan, int ranks);

struct LandscapeRow
{
  size_t Point = 0;
  Fidelity Fid;            // against the point's reference
  double Seconds = 0.0;    // render time (0 for a cache hit)
  bool FromCache = false;
  std::string Backend;     // arithmetic back-end of the render ("cache" on a hit)
};

// Renders one image; fills rgba (its size is the caller's business, but the
// same for every call). Returns an empty string or the error.
struct RenderOutcome
{
  double Seconds = 0.0;
  std::string Backend;
};
using LandscapeRenderFunction =
  std::function<std::string(const RenderParameters&, std::vector<double>& rgba, RenderOutcome&)>;

struct LandscapeRunner
{
  LandscapeRenderFunction Render;
  size_t ImageValues = 0;      // doubles per image
  const RenderCache* Cache = nullptr;
  std::string SceneKey;        // everything but p, q, s that affects the bits
  std::function<void(double)> Progress; // fraction of this rank's points done
  std::function<bool()> Abort;          // true stops between renders
  std::function<void(const std::string&)> Warn;

  // Renders (or loads) the references and points listed, in order. Returns
  // an empty string, "aborted", or the first render error.
  std::string Run(const LandscapePlan& plan, const std::vector<size_t>& points,
    std::vector<LandscapeRow>& rows, int* rendered = nullptr) const;

  // The cache key of one render.
  std::string KeyOf(const RenderParameters& r) const;

private:
  std::string Obtain(const RenderParameters& r, std::vector<double>& image, RenderOutcome& out,
    bool& fromCache, int* rendered, bool& cacheWritable) const;
};

// The paper's landscapes are clamped below at 0 dB; +inf (identical) stays.
double ClampedSNR(const Fidelity& f);

} // namespace pdvr
