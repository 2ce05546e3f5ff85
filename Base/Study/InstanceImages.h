// What the instance procedures of both model forms share (InstanceModel.cxx,
// OctaveModel.cxx): the memoized images a fit renders, and the search for
// the start of a rise. Internal to Base/Study.
#pragma once

#include "InstanceModel.h"
#include "NumberText.h"

#include <cmath>
#include <map>
#include <tuple>

namespace pdvr
{

// Memoized SNR lookups: every distinct image is rendered (and counted) once.
class Images
{
public:
  Images(const SnrFunction& f, InstanceResult& r) : F(f), R(r) {}

  double At(int p, int q, double s)
  {
    const auto key = std::make_tuple(p, q, s);
    auto it = this->Memo.find(key);
    if (it != this->Memo.end())
    {
      return it->second;
    }
    const double v = this->F(p, q, s);
    this->Memo[key] = v;
    this->R.Images.push_back({ static_cast<double>(p), static_cast<double>(q), s, v });
    if (!std::isfinite(v) && this->R.Error.empty())
    {
      TextStream msg;
      msg << "the image at p=" << p << " q=" << q << " s=" << s << " has no finite SNR";
      this->R.Error = msg.str();
    }
    return v;
  }

private:
  const SnrFunction& F;
  InstanceResult& R;
  std::map<std::tuple<int, int, double>, double> Memo;
};

// The start of a rise at (q, s): the first p whose SNR exceeds
// st.StartThreshold, searched from a guess (stepping down while the SNR is
// above the threshold, up in steps of two while it is not); the paper:
// "render images with increasing p until a change is detected". -1 when
// the SNR stays at the threshold up to st.MaxP.
int TraceStart(Images& img, int q, double s, const InstanceSettings& st, double guess);

// Feature III (k1, m1 of m): a line in q through images at precision
// st.HighP for the plan's q (st.Q) at st.FixedS; false when it cannot be
// fitted.
bool FitIII(Images& img, const InstanceSettings& st, ModelParameters& m);

// Feature VI (k3, k4, m3 of m): a quadratic in s (paper's form) or in
// log2 s (octave form) through images at precision p for the plan's s
// (st.S, at least three); false when it cannot be fitted.
bool FitVI(Images& img, int p, const InstanceSettings& st, ModelParameters& m);

} // namespace pdvr
