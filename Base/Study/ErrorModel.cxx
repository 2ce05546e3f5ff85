#include "ErrorModel.h"
#include "NumberText.h"

#include "Json.h"
#include "NumberFormat.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <sstream>

namespace pdvr
{

namespace
{
const double NaN = std::numeric_limits<double>::quiet_NaN();
const double Inf = std::numeric_limits<double>::infinity();
// 20 log10(2): the SNR one more bit buys once rounding dominates.
const double DbPerBit = 6.020599913279624;

bool Octave(const ModelParameters& m)
{
  return m.Form == ModelForm::Octave;
}

// Bits beyond the start: w = p - log2(s l) - c0.
double BitsBeyondStart(const ModelParameters& m, double p, double s, double l)
{
  return p - std::log2(s * l) - m.C0;
}

// The terms' errors as noise powers (octave) or the smallest term (paper);
// +inf terms (no such error) drop out, -inf (no signal) gives -inf.
double Combine(const ModelParameters& m, std::initializer_list<double> terms)
{
  if (!Octave(m))
  {
    double v = Inf;
    for (double t : terms)
    {
      v = std::min(v, t);
    }
    return v;
  }
  double noise = 0.0;
  for (double t : terms)
  {
    if (t == -Inf)
    {
      return -Inf;
    }
    if (t != Inf)
    {
      noise += std::pow(10.0, -t / 10.0);
    }
  }
  return noise > 0 ? -10.0 * std::log10(noise) : Inf;
}

// Where the octave rise reaches level (dB): w >= 0, in closed form.
double OctaveRiseInverse(const ModelParameters& m, double level)
{
  if (level <= m.M2)
  {
    return 0.0;
  }
  if (m.K5 > 0 && m.K2 < DbPerBit)
  {
    const double wc = (DbPerBit - m.K2) / (2.0 * m.K5);
    if (level <= OctaveRise(m, wc))
    {
      return (-m.K2 + std::sqrt(m.K2 * m.K2 + 4.0 * m.K5 * (level - m.M2))) / (2.0 * m.K5);
    }
    return wc + (level - OctaveRise(m, wc)) / DbPerBit;
  }
  return m.K2 > 0 ? (level - m.M2) / m.K2 : NaN;
}

// p where the precision term meets a plateau (ridges I and IV).
double Ridge(const ModelParameters& m, double plateau, double s, double l)
{
  if (Octave(m))
  {
    const double w = OctaveRiseInverse(m, plateau);
    return std::isfinite(w) ? w + m.C0 + std::log2(s * l) : NaN;
  }
  const double k2 = SlopeK2(m, s, l);
  return k2 > 0 ? (plateau - InterceptM2(m, s, l)) / k2 : NaN;
}
}

ModelParameters MeanParameters(ModelForm form)
{
  ModelParameters m;
  if (form == ModelForm::Octave)
  {
    // The octave form's mean model: the one parameter set that fits the
    // five training scenarios of scripts/reproduce.sh best, at 48x48
    // (bin/precision-dvr fit --fit mean --form octave; docs/models.md).
    m.Form = ModelForm::Octave;
    m.K1 = 5.546;
    m.M1 = 18.36;
    m.C0 = 0.03706;
    m.M2 = 10.28;
    m.K2 = 0.05584;
    m.K5 = 0.4531;
    m.K3 = -0.1405;
    m.K4 = 7.294;
    m.M3 = 33.05;
  }
  return m;
}

double ValidatedErrorDb(ModelForm form, const std::string& kind)
{
  // 48x48 images, six held-out scenarios (2026-12-18).
  const bool octave = form == ModelForm::Octave;
  if (kind == "instance")
  {
    return octave ? 1.00 : 2.07;
  }
  if (kind == "hybrid")
  {
    return octave ? 2.45 : 2.73;
  }
  if (kind == "mean")
  {
    return octave ? 9.63 : 10.26;
  }
  if (kind == "descriptor" && octave)
  {
    return 3.66; // the descriptor mean model (docs/models.md)
  }
  return 10.0;
}

const char* FormName(ModelForm form)
{
  return form == ModelForm::Octave ? "octave" : "paper";
}

bool FormByName(const std::string& name, ModelForm* form)
{
  if (name == "paper" || name == "octave")
  {
    *form = name == "octave" ? ModelForm::Octave : ModelForm::Paper;
    return true;
  }
  return false;
}

std::vector<std::string> ParameterNames(ModelForm form)
{
  if (form == ModelForm::Octave)
  {
    return { "k1", "m1", "c0", "m2", "k2", "k5", "k3", "k4", "m3" };
  }
  return { "k1", "m1", "k_k2", "k_m2", "m_k2", "m_m2", "k3", "k4", "m3" };
}

double* ParameterField(ModelParameters& m, const std::string& name)
{
  if (name == "k1") return &m.K1;
  if (name == "m1") return &m.M1;
  if (name == "k3") return &m.K3;
  if (name == "k4") return &m.K4;
  if (name == "m3") return &m.M3;
  if (Octave(m))
  {
    if (name == "c0") return &m.C0;
    if (name == "m2") return &m.M2;
    if (name == "k2") return &m.K2;
    if (name == "k5") return &m.K5;
    return nullptr;
  }
  if (name == "k_k2") return &m.KK2;
  if (name == "k_m2") return &m.KM2;
  if (name == "m_k2") return &m.MK2;
  if (name == "m_m2") return &m.MM2;
  return nullptr;
}

double OctaveRise(const ModelParameters& m, double w)
{
  // The slope grows by 2 k5 per bit until it reaches 6.02 dB/bit at wc.
  double wc = 0.0;
  if (m.K5 > 0 && m.K2 < DbPerBit)
  {
    wc = (DbPerBit - m.K2) / (2.0 * m.K5);
  }
  const double a = std::min(w, wc);
  const double slope = m.K5 > 0 ? m.K2 + 2.0 * m.K5 * a : m.K2;
  return m.M2 + m.K2 * a + (m.K5 > 0 ? m.K5 * a * a : 0.0) + slope * (w - a);
}

double PrecisionStart(const ModelParameters& m, double s, double l)
{
  return Octave(m) ? m.C0 + std::log2(s * l) : NaN;
}

double SnrIII(const ModelParameters& m, double q)
{
  return m.K1 * q + m.M1;
}

double SnrVI(const ModelParameters& m, double s)
{
  if (Octave(m))
  {
    const double sigma = std::log2(s);
    return (m.K3 * sigma + m.K4) * sigma + m.M3;
  }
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
  if (Octave(m))
  {
    const double w = BitsBeyondStart(m, p, s, l);
    return w < 0 ? -Inf : OctaveRise(m, w);
  }
  return SlopeK2(m, s, l) * p + InterceptM2(m, s, l);
}

double PredictPQ(const ModelParameters& m, double p, double q, double s, double l)
{
  return std::max(0.0, Combine(m, { SnrIII(m, q), SnrIIV(m, p, s, l) }));
}

double PredictPS(const ModelParameters& m, double p, double s, double l)
{
  return std::max(0.0, Combine(m, { SnrVI(m, s), SnrIIV(m, p, s, l) }));
}

double PredictPQS(const ModelParameters& m, double p, double q, double s, double l)
{
  return std::max(0.0, Combine(m, { SnrIII(m, q), SnrVI(m, s), SnrIIV(m, p, s, l) }));
}

double PredictSameS(const ModelParameters& m, double p, double q, double s, double l)
{
  const double precision = SnrIIV(m, p, s, l);
  return std::max(0.0, q > 0 ? Combine(m, { SnrIII(m, q), precision }) : Combine(m, { precision }));
}

double RidgeI(const ModelParameters& m, double q, double s, double l)
{
  return Ridge(m, SnrIII(m, q), s, l);
}

double RidgeIV(const ModelParameters& m, double s, double l)
{
  return Ridge(m, SnrVI(m, s), s, l);
}

namespace
{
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
  o << "  \"form\": " << Quote(FormName(m.Parameters.Form)) << ",\n  \"parameters\": {";
  ModelParameters copy = m.Parameters;
  const std::vector<std::string> names = ParameterNames(copy.Form);
  for (size_t i = 0; i < names.size(); ++i)
  {
    o << (i ? ", " : "") << "\"" << names[i] << "\": " << Exact(*ParameterField(copy, names[i]));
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
    (kind->S != "mean" && kind->S != "instance" && kind->S != "hybrid" && kind->S != "descriptor"))
  {
    return "'kind' must be \"mean\", \"instance\", \"hybrid\" or \"descriptor\"";
  }
  m->Kind = kind->S;
  // No "form": a file written before the octave form, in the paper's.
  const json::Value* form = doc.Find("form");
  if (form && (form->T != json::Value::String || !FormByName(form->S, &m->Parameters.Form)))
  {
    return "'form' must be \"paper\" or \"octave\"";
  }
  const json::Value* params = doc.Find("parameters");
  if (!params || params->T != json::Value::Object)
  {
    return "missing object 'parameters'";
  }
  for (const std::string& name : ParameterNames(m->Parameters.Form))
  {
    const json::Value* v = params->Find(name.c_str());
    if (!v || v->T != json::Value::Number || !std::isfinite(v->N))
    {
      return "parameter '" + name + "' is missing or not a finite number";
    }
    *ParameterField(m->Parameters, name) = v->N;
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
