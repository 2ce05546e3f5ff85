#include "vtkPrecisionErrorModel.h"

#include "Json.h"
#include "SceneDescriptors.h"

#include "ErrorModel.h"
#include "InstanceModel.h"
#include "OctaveModel.h"
#include "NumberText.h"
#include "vtkFixedPointQuantizer.h"
#include "vtkSNRLandscape.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

vtkStandardNewMacro(vtkPrecisionErrorModel);

struct vtkPrecisionErrorModel::Internals
{
  pdvr::InstanceSettings Plan;
  pdvr::PrecisionAdvice Advice;
  pdvr::ErrorModel Model;
  vtkNew<vtkSNRLandscape> Landscape;
  std::vector<std::array<double, 4>> Images;
  std::vector<pdvr::LandscapePoint> Points;
  std::atomic<bool> Cancel{ false };
  std::atomic<int> PointsDone{ 0 };
};

const pdvr::ModelParameters& vtkPrecisionErrorModel::GetModelParameters() const
{
  return this->Internal->Model.Parameters;
}

vtkPrecisionErrorModel::vtkPrecisionErrorModel()
  : Internal(new Internals)
{
  // A cancel reaches the render in progress: the filter's mapper checks
  // the flag between tiles.
  this->Internal->Landscape->SetCancelFlag(&this->Internal->Cancel);
}

void vtkPrecisionErrorModel::RequestCancel()
{
  this->Internal->Cancel = true;
}

void vtkPrecisionErrorModel::ClearCancel()
{
  this->Internal->Cancel = false;
}

bool vtkPrecisionErrorModel::GetCancelRequested() const
{
  return this->Internal->Cancel;
}

int vtkPrecisionErrorModel::GetPointsDone() const
{
  return this->Internal->PointsDone;
}

namespace
{
bool ParseRates(const char* list, std::vector<double>& out, std::string& err)
{
  // Whitespace-separated decimals, read the same in every locale.
  std::vector<double> v;
  const std::string text = list ? list : "";
  size_t i = 0;
  bool bad = false;
  while (!bad)
  {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i])))
    {
      ++i;
    }
    if (i == text.size())
    {
      break;
    }
    size_t end = i;
    while (end < text.size() && !std::isspace(static_cast<unsigned char>(text[end])))
    {
      ++end;
    }
    double x = 0.0;
    bad = !pdvr::ParseDouble(std::string_view(text).substr(i, end - i), x);
    if (!bad && (!(x > 0) || !std::isfinite(x)))
    {
      err = "sampling rates must be positive numbers";
      return false;
    }
    v.push_back(x);
    i = end;
  }
  if (bad || v.empty())
  {
    err = "'" + text + "' is not a list of sampling rates";
    return false;
  }
  out = v;
  return true;
}
}

void vtkPrecisionErrorModel::SetVIRates(const char* list)
{
  if (!ParseRates(list, this->Internal->Plan.S, this->LastError))
  {
    vtkErrorMacro(<< this->LastError);
  }
  this->Modified();
}

void vtkPrecisionErrorModel::SetTracedRates(const char* list)
{
  if (!ParseRates(list, this->Internal->Plan.RiseS, this->LastError))
  {
    vtkErrorMacro(<< this->LastError);
  }
  this->Modified();
}

vtkPrecisionErrorModel::~vtkPrecisionErrorModel() = default;

void vtkPrecisionErrorModel::SetParameter(const char* name, double value)
{
  double* f = pdvr::ParameterField(this->Internal->Model.Parameters, name ? name : "");
  if (!f)
  {
    std::string names;
    for (const std::string& n : pdvr::ParameterNames(this->Internal->Model.Parameters.Form))
    {
      names += (names.empty() ? "" : " ") + n;
    }
    vtkErrorMacro(<< "unknown parameter '" << (name ? name : "") << "' of the " << this->GetForm()
                  << " form (" << names << ")");
    return;
  }
  *f = value;
  this->Modified();
}

double vtkPrecisionErrorModel::GetParameter(const char* name)
{
  double* f = pdvr::ParameterField(this->Internal->Model.Parameters, name ? name : "");
  return f ? *f : std::numeric_limits<double>::quiet_NaN();
}

bool vtkPrecisionErrorModel::SetForm(const char* name)
{
  pdvr::ModelForm form;
  if (!pdvr::FormByName(name ? name : "", &form))
  {
    // Reported by the caller (GetLastError): the advisor checks names with it.
    this->LastError = std::string("unknown model form '") + (name ? name : "") + "' (paper or octave)";
    return false;
  }
  this->Internal->Model.Parameters = pdvr::MeanParameters(form);
  this->Internal->Model.Kind = "mean";
  this->Modified();
  return true;
}

bool vtkPrecisionErrorModel::SetFromSceneDescriptors(const char* descriptorsJSON)
{
  pdvr::json::Value doc;
  const std::string why = pdvr::json::Parse(descriptorsJSON ? descriptorsJSON : "", doc);
  pdvr::SceneDescriptors d;
  double* fields[] = { &d.Log2L, &d.Log2Depth, &d.Coverage, &d.Sharpness, &d.TfWidth, &d.DataBits };
  const char* names[] = { "log2_l", "log2_depth", "coverage", "sharpness", "tf_width", "data_bits" };
  for (int i = 0; i < 6 && why.empty(); ++i)
  {
    const pdvr::json::Value* v = doc.Find(names[i]);
    if (!v || v->T != pdvr::json::Value::Number)
    {
      this->LastError = std::string("scene descriptors: no number '") + names[i] + "'";
      return false;
    }
    *fields[i] = v->N;
  }
  if (!why.empty())
  {
    this->LastError = "scene descriptors: " + why;
    return false;
  }
  this->Internal->Model.Parameters = pdvr::MeanParameters(pdvr::ModelForm::Octave);
  for (const auto& kv : pdvr::PredictParameters(pdvr::ShippedDescriptorModel(), d))
  {
    if (double* f = pdvr::ParameterField(this->Internal->Model.Parameters, kv.first))
    {
      *f = kv.second;
    }
  }
  this->Internal->Model.Kind = "descriptor";
  this->Modified();
  return true;
}

const char* vtkPrecisionErrorModel::GetForm()
{
  return pdvr::FormName(this->Internal->Model.Parameters.Form);
}

bool vtkPrecisionErrorModel::SetKind(const char* kind)
{
  const std::string k = kind ? kind : "";
  if (k != "mean" && k != "instance" && k != "hybrid" && k != "descriptor")
  {
    this->LastError = "unknown model kind '" + k + "' (mean, instance, hybrid or descriptor)";
    return false;
  }
  this->Internal->Model.Kind = k;
  this->Modified();
  return true;
}

double vtkPrecisionErrorModel::GetValidatedError()
{
  return pdvr::ValidatedErrorDb(this->Internal->Model.Parameters.Form, this->Internal->Model.Kind);
}

void vtkPrecisionErrorModel::AddLandscapePoint(double p, double q, double s, double snr)
{
  this->Internal->Points.push_back({ p, q, s, snr });
}

void vtkPrecisionErrorModel::AddSceneLandscapePoint(
  double p, double q, double s, double snr, double rayLength, double referenceQ)
{
  this->Internal->Points.push_back({ p, q, s, snr, rayLength, referenceQ });
}

double vtkPrecisionErrorModel::FitToLandscapePoints(bool pq, double referenceQ, double fixedS)
{
  pdvr::ModelParameters base = this->Internal->Model.Parameters;
  if (base.Form != pdvr::ModelForm::Octave)
  {
    this->LastError = "only the octave form is fitted to whole landscapes (the paper's form uses the features)";
    return std::numeric_limits<double>::quiet_NaN();
  }
  double err = 0.0;
  this->Internal->Model.Parameters =
    pdvr::FitOctaveToLandscape(this->Internal->Points, pq, this->RayLength, referenceQ, fixedS, base, &err,
      this->FitRiseShape);
  this->Modified();
  return err;
}

bool vtkPrecisionErrorModel::Octave() const
{
  return this->Internal->Model.Parameters.Form == pdvr::ModelForm::Octave;
}

double vtkPrecisionErrorModel::PredictPQ(double p, double q, double s)
{
  return pdvr::PredictPQ(this->Internal->Model.Parameters, p, q, s, this->RayLength);
}

double vtkPrecisionErrorModel::PredictPS(double p, double s)
{
  return pdvr::PredictPS(this->Internal->Model.Parameters, p, s, this->RayLength);
}

double vtkPrecisionErrorModel::PredictPQS(double p, double q, double s)
{
  return pdvr::PredictPQS(this->Internal->Model.Parameters, p, q, s, this->RayLength);
}

double vtkPrecisionErrorModel::PredictSameS(double p, double q, double s)
{
  return pdvr::PredictSameS(this->Internal->Model.Parameters, p, q, s, this->RayLength);
}

double vtkPrecisionErrorModel::RidgeI(double q, double s)
{
  return pdvr::RidgeI(this->Internal->Model.Parameters, q, s, this->RayLength);
}

double vtkPrecisionErrorModel::RidgeIV(double s)
{
  return pdvr::RidgeIV(this->Internal->Model.Parameters, s, this->RayLength);
}

void vtkPrecisionErrorModel::SetInputData(vtkImageData* volume)
{
  this->Internal->Landscape->SetInputDataObject(0, volume);
  if (volume)
  {
    int d[3];
    volume->GetDimensions(d);
    this->RayLength = std::max(d[0], std::max(d[1], d[2]));
  }
  this->Modified();
}

vtkSNRLandscape* vtkPrecisionErrorModel::GetLandscapeFilter()
{
  return this->Internal->Landscape;
}

namespace
{
// One landscape point through the filter (and its render cache).
struct PointRenderer
{
  vtkSNRLandscape* L;
  std::string* Error;
  const std::atomic<bool>* Cancel;
  std::atomic<int>* Done;
  // NaN and the error "cancelled" once a cancel was requested (before the
  // render, or during it: an aborted render's result is not used).
  bool Cancelled() const
  {
    if (*Cancel && Error->empty())
    {
      *Error = "the fit was cancelled";
    }
    return *Cancel;
  }
  double operator()(int p, int q, double s, int kind) const
  {
    if (this->Cancelled())
    {
      return std::numeric_limits<double>::quiet_NaN();
    }
    L->SetSweepKind(kind);
    L->SetPrecisionRange(p, p);
    L->SetPrecisionStep(1);
    if (kind == vtkSNRLandscape::SWEEP_PS)
    {
      L->SetSamplesPerVoxelRange(s, s);
      L->SetFixedQuantization(q);
    }
    else
    {
      L->SetQuantizationRange(q, q);
      L->SetFixedSamplesPerVoxel(s);
    }
    L->Update();
    if (this->Cancelled())
    {
      return std::numeric_limits<double>::quiet_NaN();
    }
    ++*Done;
    if (*L->GetLastError())
    {
      if (Error->empty())
      {
        *Error = L->GetLastError();
      }
      return std::numeric_limits<double>::quiet_NaN();
    }
    vtkDataArray* a = L->GetLandscape()->GetPointData()->GetArray("SNR_dB");
    return a && a->GetNumberOfTuples() == 1 ? a->GetTuple1(0) : std::numeric_limits<double>::quiet_NaN();
  }
};
}

// The steps every fit shares: an input, the reference kind, the sampling
// plan, then the procedure, its errors, and the model it fitted (the
// scenario text and code version set by the caller survive).
bool vtkPrecisionErrorModel::RunFit(int referenceKind, int sweep,
  const std::function<pdvr::InstanceResult(const pdvr::SnrFunction&, pdvr::InstanceSettings&)>& procedure)
{
  this->LastError.clear();
  vtkSNRLandscape* L = this->Internal->Landscape;
  if (!L->GetInputDataObject(0, 0))
  {
    this->LastError = "no input volume to fit to";
    return false;
  }
  L->SetReferenceKind(referenceKind);
  PointRenderer r{ L, &this->LastError, &this->Internal->Cancel, &this->Internal->PointsDone };
  pdvr::InstanceSettings st = this->Internal->Plan;
  st.RisePoints = this->RisePoints;
  st.FixedQ = this->FitQuantization;
  st.RayLength = this->RayLength;
  const pdvr::InstanceResult res =
    procedure([&](int p, int q, double s) { return r(p, q, s, sweep); }, st);
  if (!this->LastError.empty() || !res.Error.empty())
  {
    this->LastError = this->LastError.empty() ? res.Error : this->LastError;
    return false;
  }
  const std::string scenario = this->Internal->Model.Scenario, version = this->Internal->Model.CodeVersion;
  this->Internal->Model = res.Model;
  this->Internal->Model.Scenario = scenario;
  this->Internal->Model.CodeVersion = version;
  this->Internal->Images = res.Images;
  this->Modified();
  return true;
}

bool vtkPrecisionErrorModel::FitInstancePS()
{
  const pdvr::ModelParameters base = this->Internal->Model.Parameters;
  return this->RunFit(vtkSNRLandscape::REFERENCE_CONVERGED, vtkSNRLandscape::SWEEP_PS,
    [&](const pdvr::SnrFunction& snr, pdvr::InstanceSettings& st) {
      if (this->Octave())
      {
        pdvr::PlanInstanceOctavePS(st);
        return pdvr::FitOctaveInstancePS(snr, st, base);
      }
      return pdvr::FitInstancePS(snr, st, base);
    });
}

bool vtkPrecisionErrorModel::FitInstancePQ(double fixedS)
{
  // III at two q >= 8 (the paper: q below 8 is masked) that stay below the
  // data's own resolution (the reference's q).
  vtkImageData* volume = vtkImageData::SafeDownCast(this->Internal->Landscape->GetInputDataObject(0, 0));
  vtkDataArray* scalars = volume ? volume->GetPointData()->GetScalars() : nullptr;
  const int bits = scalars ? vtkFixedPointQuantizer::ResolutionBits(scalars->GetDataType()) : 0;
  if (volume && bits - 2 < 9)
  {
    this->LastError = "the p-q model needs data with at least 11 bits of resolution (feature III at two q >= 8 "
                      "below the data's own); this data has " + std::to_string(bits);
    return false;
  }
  const pdvr::ModelParameters base = this->Internal->Model.Parameters;
  return this->RunFit(vtkSNRLandscape::REFERENCE_SAME, vtkSNRLandscape::SWEEP_PQ,
    [&](const pdvr::SnrFunction& snr, pdvr::InstanceSettings& st) {
      const int maxQ = this->Internal->Landscape->GetQuantizationRange()[1];
      if (this->Octave())
      {
        pdvr::PlanInstanceOctavePQ(st, bits, maxQ, fixedS);
        return pdvr::FitOctaveInstancePQ(snr, st, base);
      }
      pdvr::PlanInstancePQ(st, bits, maxQ, fixedS);
      return pdvr::FitInstancePQ(snr, st, base);
    });
}

bool vtkPrecisionErrorModel::FitHybridPS(int precision)
{
  // The reference: high s at the same (standard) precision; no MPFR.
  vtkSNRLandscape* L = this->Internal->Landscape;
  const int savedP = L->GetReferencePrecision();
  L->SetReferencePrecision(precision);
  const pdvr::ModelParameters base = this->Internal->Model.Parameters;
  const bool ok = this->RunFit(vtkSNRLandscape::REFERENCE_CONVERGED, vtkSNRLandscape::SWEEP_PS,
    [&](const pdvr::SnrFunction& snr, pdvr::InstanceSettings& st) {
      if (this->Octave())
      {
        pdvr::PlanInstanceOctavePS(st);
        return pdvr::FitOctaveHybridPS(snr, precision, st, base);
      }
      return pdvr::FitHybridPS(snr, precision, st, base);
    });
  L->SetReferencePrecision(savedP);
  return ok;
}

int vtkPrecisionErrorModel::GetImagesUsed()
{
  return this->Internal->Model.ImagesUsed;
}

int vtkPrecisionErrorModel::GetNumberOfFitImages()
{
  return static_cast<int>(this->Internal->Images.size());
}

double vtkPrecisionErrorModel::GetFitImage(int i, int component)
{
  if (i < 0 || i >= this->GetNumberOfFitImages() || component < 0 || component > 3)
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return this->Internal->Images[static_cast<size_t>(i)][static_cast<size_t>(component)];
}

void vtkPrecisionErrorModel::Advise(double s, double targetSNR, double uncertainty)
{
  this->Internal->Advice =
    pdvr::AdvisePrecision(this->Internal->Model.Parameters, s, this->RayLength, targetSNR, uncertainty);
}

int vtkPrecisionErrorModel::GetAdvisedSmallestPrecision()
{
  return this->Internal->Advice.SmallestP;
}

double vtkPrecisionErrorModel::GetAdvisedRidge()
{
  return this->Internal->Advice.Ridge;
}

const char* vtkPrecisionErrorModel::GetAdvisedCheapestFormat()
{
  return this->Internal->Advice.Cheapest.c_str();
}

int vtkPrecisionErrorModel::GetNumberOfAdvisedFormats()
{
  return static_cast<int>(this->Internal->Advice.Formats.size());
}

namespace
{
const pdvr::FormatAdvice* AdviceAt(const pdvr::PrecisionAdvice& a, int i)
{
  return i >= 0 && i < static_cast<int>(a.Formats.size()) ? &a.Formats[static_cast<size_t>(i)] : nullptr;
}
}

const char* vtkPrecisionErrorModel::GetAdvisedFormatName(int i)
{
  const pdvr::FormatAdvice* f = AdviceAt(this->Internal->Advice, i);
  return f ? f->Name.c_str() : "";
}

int vtkPrecisionErrorModel::GetAdvisedFormatPrecision(int i)
{
  const pdvr::FormatAdvice* f = AdviceAt(this->Internal->Advice, i);
  return f ? f->P : 0;
}

double vtkPrecisionErrorModel::GetAdvisedFormatSNR(int i)
{
  const pdvr::FormatAdvice* f = AdviceAt(this->Internal->Advice, i);
  return f ? f->PredictedSNR : std::numeric_limits<double>::quiet_NaN();
}

bool vtkPrecisionErrorModel::GetAdvisedFormatMeetsTarget(int i)
{
  const pdvr::FormatAdvice* f = AdviceAt(this->Internal->Advice, i);
  return f && f->Meets;
}

const char* vtkPrecisionErrorModel::GetKind()
{
  return this->Internal->Model.Kind.c_str();
}

std::string vtkPrecisionErrorModel::ToJSON()
{
  this->Internal->Model.RayLength = this->RayLength;
  return pdvr::ModelToJson(this->Internal->Model);
}

bool vtkPrecisionErrorModel::FromJSON(const char* text)
{
  pdvr::ErrorModel m;
  const std::string err = pdvr::ModelFromJson(text ? text : "", &m);
  if (!err.empty())
  {
    this->LastError = "error model JSON: " + err;
    return false;
  }
  this->Internal->Model = m;
  if (m.RayLength > 0)
  {
    this->RayLength = m.RayLength;
  }
  this->LastError.clear();
  this->Modified();
  return true;
}

bool vtkPrecisionErrorModel::Save(const char* path)
{
  const std::string target = path ? path : "";
  const std::string tmp = target + ".tmp";
  {
    std::ofstream out(tmp);
    out << this->ToJSON();
    if (!out.good())
    {
      std::remove(tmp.c_str());
      this->LastError = "cannot write " + target;
      return false;
    }
  }
  if (std::rename(tmp.c_str(), target.c_str()) != 0)
  {
    std::remove(tmp.c_str());
    this->LastError = "cannot write " + target;
    return false;
  }
  return true;
}

bool vtkPrecisionErrorModel::Load(const char* path)
{
  std::ifstream in(path ? path : "");
  if (!in)
  {
    this->LastError = std::string("cannot read error model ") + (path ? path : "");
    return false;
  }
  std::stringstream text;
  text << in.rdbuf();
  return this->FromJSON(text.str().c_str());
}

void vtkPrecisionErrorModel::SetScenario(const char* text)
{
  this->Internal->Model.Scenario = text ? text : "";
}

const char* vtkPrecisionErrorModel::GetScenario()
{
  return this->Internal->Model.Scenario.c_str();
}

void vtkPrecisionErrorModel::SetCodeVersion(const char* text)
{
  this->Internal->Model.CodeVersion = text ? text : "";
}

void vtkPrecisionErrorModel::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Kind: " << this->Internal->Model.Kind << "\n";
  os << indent << "RayLength: " << this->RayLength << "\n";
}
