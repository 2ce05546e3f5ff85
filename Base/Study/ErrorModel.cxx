#include "ErrorModel.h"
#include "NumberText.h"

#include "Json.h"
#include "NumberFormat.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace pdvr
{

double SnrIII(const ModelParameters& m, double q)
{
  return m.K1 * q + m.M1;
}

double SnrVI(const ModelParameters& m, double s)
{
  return (m.K3 * s + m.K4) * s + m.M3;
}

double SlopeK2(const ModelParameters& m, double s, double l)
{
  return m.KK2 * s * l + m.KM2;
}

double InterceptM2(const ModelParameters& m, double s, double l)
{
  return m.MK2 * s * l + m.MM2;
}

double SnrIIV(const ModelParameters& m, double p, double s, double l)
{
  return SlopeK2(m, s, l) * p + InterceptM2(m, s, l);
}

double PredictPQ(const ModelParameters& m, double p, double q, double s, double l)
{
  return std::max(0.0, std::min(SnrIII(m, q), SnrIIV(m, p, s, l)));
}

double PredictPS(const ModelParameters& m, double p, double s, double l)
{
  return std::max(0.0, std::min(SnrVI(m, s), SnrIIV(m, p, s, l)));
}

double PredictPQS(const ModelParameters& m, double p, double q, double s, double l)
{
  return std::max(0.0, std::min(std::min(SnrIII(m, q), SnrVI(m, s)), SnrIIV(m, p, s, l)));
}

double PredictSameS(const ModelParameters& m, double p, double q, double s, double l)
{
  const double precision = SnrIIV(m, p, s, l);
  return std::max(0.0, q > 0 ? std::min(SnrIII(m, q), precision) : precision);
}

double RidgeI(const ModelParameters& m, double q, double s, double l)
{
  const double k2 = SlopeK2(m, s, l);
  return k2 > 0 ? (SnrIII(m, q) - InterceptM2(m, s, l)) / k2 : std::numeric_limits<double>::quiet_NaN();
}

double RidgeIV(const ModelParameters& m, double s, double l)
{
  const double k2 = SlopeK2(m, s, l);
  return k2 > 0 ? (SnrVI(m, s) - InterceptM2(m, s, l)) / k2 : std::numeric_limits<double>::quiet_NaN();
}

namespace
{
struct Named
{
  const char* Name;
  double ModelParameters::*Field;
};
const Named Fields[] = { { "k1", &ModelParameters::K1 }, { "m1", &ModelParameters::M1 },
  { "k_k2", &ModelParameters::KK2 }, { "k_m2", &ModelParameters::KM2 }, { "m_k2", &ModelParameters::MK2 },
  { "m_m2", &ModelParameters::MM2 }, { "k3", &ModelParameters::K3 }, { "k4", &ModelParameters::K4 },
  { "m3", &ModelParameters::M3 } };

std::string Quote(const std::string& s)
{
  std::string o = "\"";
  for (char c : s)
  {
    if (c == '"' || c == '\\')
    {
      o += '\\';
      o += c;
    }
    else if (static_cast<unsigned char>(c) < 0x20)
    {
      static const char hex[] = "0123456789abcdef";
      o += "\\u00";
      o += hex[(c >> 4) & 0xf];
      o += hex[c & 0xf];
    }
    else
    {
      o += c;
    }
  }
  return o + "\"";
}

// 17 significant digits read back as the same double, in any locale; a
// non-finite value (no JSON number) is written as null, which the reader
// refuses by name.
std::string Exact(double v)
{
  return std::isfinite(v) ? FormatDouble(v, 17) : std::string("null");
}
}

std::string ModelToJson(const ErrorModel& m)
{
  TextStream o;
  o << "{\n  \"format\": \"precisiondvr-error-model-1\",\n  \"kind\": " << Quote(m.Kind) << ",\n";
  o << "  \"parameters\": {";
  for (size_t i = 0; i < sizeof Fields / sizeof Fields[0]; ++i)
  {
    o << (i ? ", " : "") << "\"" << Fields[i].Name << "\": " << Exact(m.Parameters.*Fields[i].Field);
  }
  o << "},\n  \"scenario\": " << Quote(m.Scenario) << ",\n  \"ray_length\": " << Exact(m.RayLength)
    << ",\n  \"images_used\": " << m.ImagesUsed << ",\n  \"fit_residual_db\": " << Exact(m.FitResidual)
    << ",\n  \"notes\": [";
  for (size_t i = 0; i < m.Notes.size(); ++i)
  {
    o << (i ? ", " : "") << Quote(m.Notes[i]);
  }
  o << "],\n  \"code_version\": " << Quote(m.CodeVersion) << "\n}\n";
  return o.str();
}

std::string ModelFromJson(const std::string& text, ErrorModel* m)
{
  *m = ErrorModel();
  json::Value doc;
  std::string err = json::Parse(text, doc);
  if (!err.empty())
  {
    return err;
  }
  if (doc.T != json::Value::Object)
  {
    return "an error model must be a JSON object";
  }
  const json::Value* kind = doc.Find("kind");
  if (!kind || kind->T != json::Value::String ||
    (kind->S != "mean" && kind->S != "instance" && kind->S != "hybrid"))
  {
    return "'kind' must be \"mean\", \"instance\" or \"hybrid\"";
  }
  m->Kind = kind->S;
  const json::Value* params = doc.Find("parameters");
  if (!params || params->T != json::Value::Object)
  {
    return "missing object 'parameters'";
  }
  for (const Named& f : Fields)
  {
    const json::Value* v = params->Find(f.Name);
    if (!v || v->T != json::Value::Number || !std::isfinite(v->N))
    {
      return std::string("parameter '") + f.Name + "' is missing or not a finite number";
    }
    m->Parameters.*f.Field = v->N;
  }
  auto number = [&](const char* key, double& out) {
    const json::Value* v = doc.Find(key);
    if (v && v->T == json::Value::Number && std::isfinite(v->N))
    {
      out = v->N;
    }
  };
  auto text_ = [&](const char* key, std::string& out) {
    const json::Value* v = doc.Find(key);
    if (v && v->T == json::Value::String)
    {
      out = v->S;
    }
  };
  double images = 0;
  number("ray_length", m->RayLength);
  number("images_used", images);
  number("fit_residual_db", m->FitResidual);
  // A count: converting an out-of-range double to int is undefined (the
  // JSON fuzzer found 1e300 here).
  if (!(images >= 0 && images <= 1e9) || images != std::floor(images))
  {
    return "'images_used' must be a whole number of images between 0 and 10^9";
  }
  m->ImagesUsed = static_cast<int>(images);
  if (!(m->RayLength >= 0))
  {
    return "'ray_length' must not be negative";
  }
  text_("scenario", m->Scenario);
  text_("code_version", m->CodeVersion);
  if (const json::Value* notes = doc.Find("notes"))
  {
    for (const json::Value& n : notes->A)
    {
      if (n.T == json::Value::String)
      {
        m->Notes.push_back(n.S);
      }
    }
  }
  return std::string();
}

ModelParameters ParametersFromFeatures(const LandscapeFeatures* pq, const LandscapeFeatures* ps,
  const ModelParameters& base, std::vector<std::string>* notes)
{
  ModelParameters m = base;
  auto note = [notes](const std::string& n) {
    if (notes)
    {
      notes->push_back(n);
    }
  };
  if (pq && pq->III.Valid)
  {
    m.K1 = pq->III.Coefficients[0];
    m.M1 = pq->III.Coefficients[1];
  }
  else
  {
    note("III (k1, m1) not fitted: no p-q landscape with a plateau in two q columns; kept from the base model");
  }
  if (ps && ps->K2.Valid && ps->M2.Valid && ps->K2.Points >= 2)
  {
    m.KK2 = ps->K2.Coefficients[0];
    m.KM2 = ps->K2.Coefficients[1];
    m.MK2 = ps->M2.Coefficients[0];
    m.MM2 = ps->M2.Coefficients[1];
  }
  else
  {
    note("V (k_k2, k_m2, m_k2, m_m2) not fitted: no p-s landscape with two rising s columns; kept from the base model");
  }
  if (ps && ps->VI.Valid)
  {
    m.K3 = ps->VI.Coefficients[0];
    m.K4 = ps->VI.Coefficients[1];
    m.M3 = ps->VI.Coefficients[2];
  }
  else
  {
    note("VI (k3, k4, m3) not fitted: needs a p-s landscape against a converged reference; kept from the base model");
  }
  return m;
}

PrecisionAdvice AdvisePrecision(const ModelParameters& m, double s, double l, double targetSNR, double uncertainty)
{
  PrecisionAdvice a;
  for (int p = 2; p <= 53; ++p)
  {
    if (PredictPS(m, p, s, l) - uncertainty >= targetSNR)
    {
      a.SmallestP = p;
      break;
    }
  }
  a.Ridge = RidgeIV(m, s, l);
  int best = 1 << 30;
  for (int i = 0; FormatNameAt(i); ++i)
  {
    NumberFormat f;
    FormatByName(FormatNameAt(i), &f);
    FormatAdvice fa;
    fa.Name = FormatNameAt(i);
    fa.P = f.Precision;
    fa.PredictedSNR = PredictPS(m, f.Precision, s, l);
    fa.Meets = fa.PredictedSNR - uncertainty >= targetSNR;
    if (fa.Meets && fa.P <= best) // ties: the later, narrower format (fp16 over tf32)
    {
      best = fa.P;
      a.Cheapest = fa.Name;
    }
    a.Formats.push_back(fa);
  }
  return a;
}

} // namespace pdvr
