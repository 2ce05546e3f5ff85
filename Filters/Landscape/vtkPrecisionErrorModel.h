/**
 * @class vtkPrecisionErrorModel
 * @brief The error model of Kronander et al. 2010, Sec. 5: predicts an SNR
 * landscape from nine parameters, and fits them to a scenario.
 *
 * Two forms (docs/models.md): "paper" (eqs. 4-6, the default) and "octave"
 * (ours: octaves of s and of the samples along a ray, errors added as noise
 * powers), nine parameters each.
 *
 * Kinds: "mean" (Table 3's parameters, or any loaded set; no images),
 * "instance" (fitted to a few images of the input volume and transfer
 * function, FitInstancePS / FitInstancePQ) and "hybrid" (VI from images at
 * one standard precision, V from the mean model; FitHybridPS).
 *
 * Fitting renders through vtkSNRLandscape (so through the render cache):
 * set the input, the transfer function, camera and image size as on the
 * landscape filter (GetLandscapeFilter() gives it). Models save to and load
 * from JSON (parameters, scenario, images used, code version).
 */
#ifndef vtkPrecisionErrorModel_h
#define vtkPrecisionErrorModel_h

#include "PrecisionDVRLandscapeModule.h"
#include "vtkObject.h"

#include <functional>
#include <memory>
#include <string>

class vtkImageData;
class vtkSNRLandscape;
namespace pdvr
{
struct InstanceResult;
struct ModelParameters;
struct InstanceSettings;
using SnrFunction = std::function<double(int p, int q, double s)>;
}

class PRECISIONDVRLANDSCAPE_EXPORT vtkPrecisionErrorModel : public vtkObject
{
public:
  static vtkPrecisionErrorModel* New();
  vtkTypeMacro(vtkPrecisionErrorModel, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The nine parameters of the form: paper (Table 3's names: k1 m1 k_k2
   * k_m2 m_k2 m_m2 k3 k4 m3) or octave (k1 m1 c0 m2 k2 k5 k3 k4 m3). */
  void SetParameter(const char* name, double value);
  double GetParameter(const char* name);
  /** "paper" or "octave": switches to that form's mean model (false, with
   * GetLastError, for an unknown name). The fits then run the form's own
   * procedure and plan (SetVIRates, SetTracedRates and RisePoints are the
   * paper procedure's). */
  bool SetForm(const char* name);
  const char* GetForm();
  /**
   * The descriptor mean model of a scene (docs/models.md): the octave form,
   * the shipped descriptor model's parameters predicted from the scene's
   * descriptors (JSON as vtkPrecisionSceneDescriptors gives them), kind
   * "descriptor". False with GetLastError for descriptors that do not parse.
   */
  bool SetFromSceneDescriptors(const char* descriptorsJSON);
  ///@}

  ///@{
  /**
   * The octave form fitted to a whole rendered landscape (the mean model's
   * training): add its points (q = 0 for a p-s landscape), then fit; pq
   * for a landscape against the same s at fixedS (reference at referenceQ).
   * Returns the mean |model - landscape| (dB); NaN for the paper's form.
   */
  void AddLandscapePoint(double p, double q, double s, double snr);
  /** A point of one of several scenes, with its l and reference q: the fit
   * is then the one parameter set for all of them (the mean model). */
  void AddSceneLandscapePoint(double p, double q, double s, double snr, double rayLength, double referenceQ);
  double FitToLandscapePoints(bool pq, double referenceQ, double fixedS);
  /** Off: FitToLandscapePoints keeps the rise's shape (k2, k5) and fits
   * only its start, level and the plateau (default on). */
  vtkSetMacro(FitRiseShape, bool);
  vtkGetMacro(FitRiseShape, bool);
  ///@}

  ///@{
  /** l: the lattice resolution along the rays (largest dimension) of the scenario. */
  vtkSetMacro(RayLength, double);
  vtkGetMacro(RayLength, double);
#ifndef __VTK_WRAP__
  /** The model's form and parameters, for the advisor (vtkPrecisionAdvice). */
  const pdvr::ModelParameters& GetModelParameters() const;
#endif
  ///@}

  ///@{
  /** Predictions (dB, clamped at 0) and ridges (p). */
  double PredictPQ(double p, double q, double s);
  double PredictPS(double p, double s);
  double PredictPQS(double p, double q, double s);
  // Against a reference at the same s: no sampling term (q <= 0: no
  // quantization term either).
  double PredictSameS(double p, double q, double s);
  double RidgeI(double q, double s);
  double RidgeIV(double s);
  ///@}

  ///@{
  /** The scenario to fit: a volume; the rest is set on GetLandscapeFilter(). */
  void SetInputData(vtkImageData* volume);
  vtkSNRLandscape* GetLandscapeFilter();
  ///@}

  ///@{
  /**
   * Fit to the input by rendering a few images; false on error (see
   * GetLastError). The model's other parameters start from the current
   * ones (by default the paper's mean model).
   */
  /**
   * Cancels a fit running on another thread (vtkPrecisionAdvisor): the
   * render in progress stops at its next abort check (within a tile), no
   * further image starts, and the fit returns false with "the fit was
   * cancelled". The images already rendered stay in the render cache. The
   * request lasts until ClearCancel (a fit does not clear it itself, so a
   * cancel that comes before the fit starts is not lost).
   */
  void RequestCancel();
  void ClearCancel();
  bool GetCancelRequested() const;
  /** Landscape points (images) the fits of this object have rendered or
   * found in the cache, counted as they finish (any thread may read it). */
  int GetPointsDone() const;

  bool FitInstancePS();
  bool FitInstancePQ(double fixedS);
  bool FitHybridPS(int precision);
  ///@}

  ///@{
  /**
   * The instance procedure's sampling plan (p-s): the s values of feature
   * VI's images (default "1 2 4 8 14 20"), the s values whose rise V is
   * traced (default "2 14"), and the images on each rise (default 2).
   */
  void SetVIRates(const char* list);
  void SetTracedRates(const char* list);
  vtkSetClampMacro(RisePoints, int, 2, 10);
  vtkGetMacro(RisePoints, int);
  /** The quantization q of the images of a p-s fit (0, the default: the
   * data as it is), as the representation's Quantization. */
  vtkSetClampMacro(FitQuantization, int, 0, 53);
  vtkGetMacro(FitQuantization, int);
  ///@}

  /** Images rendered (or found in the cache) by the last fit. */
  int GetImagesUsed();
  /** p, q, s, SNR of each image of the last fit, as a flat list. */
  int GetNumberOfFitImages();
  double GetFitImage(int i, int component);

  ///@{
  /**
   * The advice for sampling rate s and a target SNR (dB), predictions less
   * the uncertainty (dB): the smallest p that reaches it (0: none up to 53),
   * ridge IV, and each named format's predicted SNR; the cheapest named
   * format that meets it ("" if none).
   */
  void Advise(double s, double targetSNR, double uncertainty);
  int GetAdvisedSmallestPrecision();
  double GetAdvisedRidge();
  const char* GetAdvisedCheapestFormat();
  int GetNumberOfAdvisedFormats();
  const char* GetAdvisedFormatName(int i);
  int GetAdvisedFormatPrecision(int i);
  double GetAdvisedFormatSNR(int i);
  bool GetAdvisedFormatMeetsTarget(int i);
  ///@}

  const char* GetKind();
  /** The validated mean error (dB) of this model's form and kind on
   * held-out scenarios (docs/models.md): the advisor's default margin. */
  double GetValidatedError();
  const char* GetLastError() const { return this->LastError.c_str(); }

  ///@{
  /** JSON save/load; false with GetLastError on a bad file. */
  std::string ToJSON();
  bool FromJSON(const char* text);
  bool Save(const char* path);
  bool Load(const char* path);
  ///@}

  /** Free text kept in the JSON: what the model was fitted to. */
  void SetScenario(const char* text);
  /** What the parameters came from: mean, instance, hybrid or descriptor
   * (set by the fits; descriptor for a mean model predicted from the
   * scene's descriptors). False for another name. */
  bool SetKind(const char* kind);
  const char* GetScenario();
  void SetCodeVersion(const char* text);

protected:
  vtkPrecisionErrorModel();
  ~vtkPrecisionErrorModel() override;

  double RayLength = 40.0;
  int RisePoints = 2;
  bool FitRiseShape = true;
  std::string LastError;

private:
  bool Octave() const;
#ifndef __VTK_WRAP__
  bool RunFit(int referenceKind, int sweep,
    const std::function<pdvr::InstanceResult(const pdvr::SnrFunction&, pdvr::InstanceSettings&)>& procedure);
#endif
  vtkPrecisionErrorModel(const vtkPrecisionErrorModel&) = delete;
  void operator=(const vtkPrecisionErrorModel&) = delete;
  struct Internals;
  int FitQuantization = 0;
  std::unique_ptr<Internals> Internal;
};

#endif
