#include "SceneDescriptors.h"

#include "Json.h"

#include <algorithm>
#include <cmath>

namespace pdvr
{

// Data/descriptor-model.json, compiled in (ShippedDescriptorModelData.cxx).
extern const char* const ShippedDescriptorModelJson;

double SceneDescriptors::Get(const std::string& name, bool* known) const
{
  const std::pair<const char*, double> all[] = { { "log2_l", this->Log2L }, { "log2_depth", this->Log2Depth },
    { "coverage", this->Coverage }, { "sharpness", this->Sharpness }, { "tf_width", this->TfWidth },
    { "data_bits", this->DataBits } };
  for (const auto& kv : all)
  {
    if (name == kv.first)
    {
      if (known)
      {
        *known = true;
      }
      return kv.second;
    }
  }
  if (known)
  {
    *known = false;
  }
  return 0.0;
}

namespace
{
// numpy.interp: linear between nodes, the end values beyond them.
double Interpolate(const std::vector<std::array<double, 2>>& nodes, double x)
{
  if (x <= nodes.front()[0])
  {
    return nodes.front()[1];
  }
  if (x >= nodes.back()[0])
  {
    return nodes.back()[1];
  }
  const auto hi = std::upper_bound(nodes.begin(), nodes.end(), x,
    [](double v, const std::array<double, 2>& n) { return v < n[0]; });
  const auto lo = hi - 1;
  // In numpy's order: the slope first.
  const double slope = ((*hi)[1] - (*lo)[1]) / ((*hi)[0] - (*lo)[0]);
  return slope * (x - (*lo)[0]) + (*lo)[1];
}

// The derivative along one axis as numpy.gradient takes it (unit spacing,
// first order at the faces).
double Derivative(const std::vector<double>& f, size_t at, size_t stride, int i, int n)
{
  if (i == 0)
  {
    return f[at + stride] - f[at];
  }
  if (i == n - 1)
  {
    return f[at] - f[at - stride];
  }
  return (f[at + stride] - f[at - stride]) / 2.0;
}
} // namespace

bool ComputeSceneDescriptors(const std::vector<double>& values, const int dims[3],
  const std::vector<std::array<double, 2>>& opacityNodes, int bits, SceneDescriptors* out, std::string* error)
{
  const size_t n = static_cast<size_t>(dims[0]) * dims[1] * dims[2];
  if (n == 0 || values.size() != n)
  {
    *error = "the volume is empty";
    return false;
  }
  double lo = values[0], hi = values[0];
  for (double v : values)
  {
    if (!std::isfinite(v))
    {
      *error = "the volume has non-finite values";
      return false;
    }
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  std::vector<std::array<double, 2>> nodes = opacityNodes;
  if (nodes.empty())
  {
    nodes = { { { lo, 1.0 } }, { { hi, 1.0 } } }; // no opacity function: opaque, as the renderer
  }
  std::vector<double> alpha(n);
  double sumAlpha = 0.0;
  size_t visible = 0;
  for (size_t i = 0; i < n; ++i)
  {
    alpha[i] = Interpolate(nodes, values[i]);
    sumAlpha += alpha[i];
    visible += alpha[i] > 1e-3 ? 1 : 0;
  }
  const double l = std::max(dims[0], std::max(dims[1], dims[2]));
  const double meanAlpha = sumAlpha / static_cast<double>(n);
  double sharp = 0.0;
  if (visible > 0)
  {
    double sumMagnitude = 0.0, sumVisible = 0.0;
    const bool flat = std::min(dims[0], std::min(dims[1], dims[2])) <= 1;
    const size_t sx = 1, sy = static_cast<size_t>(dims[0]), sz = static_cast<size_t>(dims[0]) * dims[1];
    for (int k = 0; k < dims[2]; ++k)
    {
      for (int j = 0; j < dims[1]; ++j)
      {
        for (int i = 0; i < dims[0]; ++i)
        {
          const size_t at = i * sx + j * sy + k * sz;
          if (!(alpha[at] > 1e-3))
          {
            continue;
          }
          sumVisible += alpha[at];
          if (!flat)
          {
            // The order numpy sums them in: z, then y, then x.
            const double gz = Derivative(alpha, at, sz, k, dims[2]);
            const double gy = Derivative(alpha, at, sy, j, dims[1]);
            const double gx = Derivative(alpha, at, sx, i, dims[0]);
            sumMagnitude += std::sqrt(((0.0 + gz * gz) + gy * gy) + gx * gx);
          }
        }
      }
    }
    sharp = (sumMagnitude / static_cast<double>(visible)) / (sumVisible / static_cast<double>(visible));
  }
  // The transfer function over the data range, finely sampled.
  const int samples = 4097;
  std::vector<double> tf(samples);
  double top = 0.0;
  for (int i = 0; i < samples; ++i)
  {
    // numpy.linspace: lo + i * (hi - lo) / (samples - 1), the last exactly hi.
    const double x = i == samples - 1 ? hi : lo + i * ((hi - lo) / (samples - 1));
    tf[static_cast<size_t>(i)] = Interpolate(nodes, x);
    top = std::max(top, tf[static_cast<size_t>(i)]);
  }
  const double floor = 1e-3 * std::max(top, 1e-30);
  size_t wide = 0;
  for (double a : tf)
  {
    wide += a > floor ? 1 : 0;
  }
  out->Log2L = std::log2(l);
  out->Log2Depth = std::log2(l * meanAlpha + std::ldexp(1.0, -20));
  out->Coverage = static_cast<double>(visible) / static_cast<double>(n);
  out->Sharpness = sharp;
  out->TfWidth = static_cast<double>(wide) / samples;
  out->DataBits = std::min(24, bits);
  return true;
}

std::string ParseDescriptorModel(const std::string& text, DescriptorModel* model)
{
  json::Value doc;
  const std::string why = json::Parse(text, doc);
  if (!why.empty())
  {
    return why;
  }
  const json::Value* format = doc.Find("format");
  if (!format || format->S != "precisiondvr-descriptor-model-1")
  {
    return "not a descriptor model (format precisiondvr-descriptor-model-1)";
  }
  DescriptorModel m;
  const json::Value* terms = doc.Find("terms");
  for (const char* name : { "c0", "m2", "k3", "k4", "m3" })
  {
    const json::Value* t = terms ? terms->Find(name) : nullptr;
    const json::Value* names = t ? t->Find("descriptors") : nullptr;
    const json::Value* intercept = t ? t->Find("intercept") : nullptr;
    const json::Value* slopes = t ? t->Find("slopes") : nullptr;
    if (!names || !intercept || !slopes || intercept->T != json::Value::Number || names->A.size() != slopes->A.size())
    {
      return std::string("the term for ") + name + " is missing or invalid";
    }
    DescriptorModel::Term term;
    term.Intercept = intercept->N;
    for (size_t i = 0; i < names->A.size(); ++i)
    {
      bool known = false;
      SceneDescriptors().Get(names->A[i].S, &known);
      if (!known || slopes->A[i].T != json::Value::Number || !std::isfinite(slopes->A[i].N))
      {
        return std::string("the term for ") + name + " names an unknown descriptor or a bad slope";
      }
      term.Descriptors.push_back(names->A[i].S);
      term.Slopes.push_back(slopes->A[i].N);
    }
    m.Terms[name] = term;
  }
  if (const json::Value* base = doc.Find("base"))
  {
    for (const auto& kv : base->O)
    {
      if (kv.second.T == json::Value::Number)
      {
        m.Base[kv.first] = kv.second.N;
      }
    }
  }
  *model = m;
  return std::string();
}

const DescriptorModel& ShippedDescriptorModel()
{
  static const DescriptorModel model = []() {
    DescriptorModel m;
    ParseDescriptorModel(ShippedDescriptorModelJson, &m); // checked by TestSceneDescriptors
    return m;
  }();
  return model;
}

std::map<std::string, double> PredictParameters(const DescriptorModel& model, const SceneDescriptors& d)
{
  std::map<std::string, double> out = model.Base;
  for (const auto& kv : model.Terms)
  {
    double v = kv.second.Intercept;
    for (size_t i = 0; i < kv.second.Descriptors.size(); ++i)
    {
      v += kv.second.Slopes[i] * d.Get(kv.second.Descriptors[i]);
    }
    out[kv.first] = v;
  }
  return out;
}

} // namespace pdvr
