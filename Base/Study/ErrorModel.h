// The error model of Sec. 5 (eqs. 4-6, with the reading in
// docs/models.md): a landscape predicted from nine parameters.
//
//   SNR_III(q)       = k1 q + m1                       (quantization)
//   SNR_VI(s)        = k3 s^2 + k4 s + m3              (sampling, converged reference)
//   SNR_II,V(p,s,l)  = k2(s,l) p + m2(s,l)             (precision)
//   k2(s,l) = k_k2 s l + k_m2,  m2(s,l) = m_k2 s l + m_m2
//   SNR_pq  = max(0, min(SNR_III(q), SNR_II,V(p, s_f, l_f)))
//   SNR_ps  = max(0, min(SNR_VI(s),  SNR_II,V(p, s, l_f)))
//   SNR_pqs = max(0, min(SNR_III(q), SNR_VI(s), SNR_II,V(p, s, l)))
// and the ridges I and IV where the minimum switches, in closed form.
//
// The octave form (ours, docs/models.md; chosen on the training scenes), in
// octaves of the sampling rate, sigma = log2 s, and bits beyond the octaves
// of samples along a ray, w = p - log2(s l) - c0:
//   SNR_III(q)       = k1 q + m1
//   SNR_VI(s)        = k3 sigma^2 + k4 sigma + m3
//   SNR_V(p,s,l)     = m2 + k2 w + k5 w^2 while its slope k2 + 2 k5 w is below
//                      20 log10(2) = 6.02 dB/bit (one more bit halves the
//                      rounding error), then 6.02 dB/bit; nothing for w < 0
//   SNR              = 0 for w < 0, else max(0, -10 log10(sum of 10^(-SNR_X/10)))
// over the terms X that apply: the errors add as noise powers.
#pragma once

#include "LandscapeFeatures.h"

#include <string>
#include <vector>

namespace pdvr
{

enum class ModelForm
{
  Paper,  // eqs. 4-6: lines and a quadratic in s, combined by min
  Octave, // ours: octaves of s and of samples per ray, noise powers added
};

struct ModelParameters
{
  ModelForm Form = ModelForm::Paper;
  // III, both forms.
  double K1 = 6.34, M1 = -1.53;
  // V of the paper's form (Table 3's means: the paper's mean model).
  double KK2 = 6.96e-4, KM2 = 4.92, MK2 = -1.13e-2, MM2 = -19.8;
  // VI: a quadratic in s (paper) or in sigma = log2 s (octave).
  double K3 = -0.106, K4 = 3.50, M3 = 34.0;
  // V of the octave form: its start c0 (bits beyond log2 of the samples
  // along a ray), the SNR m2 and slope k2 at the start, the curvature k5.
  double C0 = 0.0, M2 = 10.0, K2 = 3.0, K5 = 0.2;
};

// The mean model of each form: Table 3's means (paper), or the means of
// the octave form over our training scenes (docs/models.md).
ModelParameters MeanParameters(ModelForm form);
const char* FormName(ModelForm form);
// False for an unknown name.
bool FormByName(const std::string& name, ModelForm* form);
// The parameter names of a form, in the JSON's order (nine each).
std::vector<std::string> ParameterNames(ModelForm form);
// The field of a named parameter of the form; nullptr if it has none.
double* ParameterField(ModelParameters& m, const std::string& name);

// The mean |model - rendered| of a form and kind of p-s model on the
// held-out scenarios (our Table 4, scripts/validate_models.sh,
// docs/models.md): the advisor's uncertainty margin unless the fit itself
// shows a larger one. 10 dB for an unknown kind.
double ValidatedErrorDb(ModelForm form, const std::string& kind);

// The octave form's rise at w bits beyond its start (w >= 0).
double OctaveRise(const ModelParameters& m, double w);
// The p below which the octave form predicts 0 dB (a sample's contribution
// is lost in the accumulator's rounding); NaN for the paper's form.
double PrecisionStart(const ModelParameters& m, double s, double l);

double SnrIII(const ModelParameters& m, double q);
double SnrVI(const ModelParameters& m, double s);
double SlopeK2(const ModelParameters& m, double s, double l);
double InterceptM2(const ModelParameters& m, double s, double l);
double SnrIIV(const ModelParameters& m, double p, double s, double l);
double PredictPQ(const ModelParameters& m, double p, double q, double s, double l);
double PredictPS(const ModelParameters& m, double p, double s, double l);
double PredictPQS(const ModelParameters& m, double p, double q, double s, double l);
// Against a reference at the same s (no truncation, Fig. 1b): the sampling
// term VI drops out; q <= 0 (the data as is) drops III too.
double PredictSameS(const ModelParameters& m, double p, double q, double s, double l);
// p of ridge I at q (fixed s, l) and of ridge IV at s: where the rise meets
// the plateau. NaN where k2 <= 0 (no rise).
double RidgeI(const ModelParameters& m, double q, double s, double l);
double RidgeIV(const ModelParameters& m, double s, double l);

struct ErrorModel
{
  // mean, instance, hybrid, or descriptor (a mean model whose parameters
  // came from the scene's descriptors, docs/models.md)
  std::string Kind = "mean";
  ModelParameters Parameters;
  std::string Scenario;      // what it was fitted to (data, TF, camera)
  double RayLength = 0.0;    // l of the scenario (largest lattice dimension)
  int ImagesUsed = 0;        // renders the fit needed (mean: 0)
  double FitResidual = 0.0;  // rms of the fits it came from (dB)
  std::vector<std::string> Notes;
  std::string CodeVersion;
};

std::string ModelToJson(const ErrorModel& m);
// Empty string or the problem (not JSON, a missing or non-finite parameter).
std::string ModelFromJson(const std::string& text, ErrorModel* m);

// Parameters from extracted features: III from a p-q landscape, V's
// co-dependency and VI from a p-s landscape with a converged reference.
// Where a feature is missing, the parameter keeps its value in `base`;
// notes say which.
ModelParameters ParametersFromFeatures(const LandscapeFeatures* pq, const LandscapeFeatures* ps,
  const ModelParameters& base, std::vector<std::string>* notes);

// What the model says for one sampling rate: the smallest pipeline
// precision whose predicted SNR, less the uncertainty, reaches the target
// (0: none up to 53 bits), ridge IV (beyond it more precision buys
// nothing), and each named format's prediction (p only: a format's exponent
// range is not in the model). Cheapest: the named format of smallest p that
// meets the target ("" if none).
struct FormatAdvice
{
  std::string Name;
  int P = 0;
  double PredictedSNR = 0.0;
  bool Meets = false;
};
struct PrecisionAdvice
{
  int SmallestP = 0;
  double Ridge = 0.0;
  std::vector<FormatAdvice> Formats;
  std::string Cheapest;
};
PrecisionAdvice AdvisePrecision(const ModelParameters& m, double s, double l, double targetSNR, double uncertainty);

} // namespace pdvr
