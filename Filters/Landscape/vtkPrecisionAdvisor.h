/**
 * @class vtkPrecisionAdvisor
 * @brief What the Precision Advisor dock advises with: the error model that
 * fits the current scene, fits of instance models run in the background,
 * and whether a fitted model still describes the scene.
 *
 * A fitted model is tied to the scene it was fitted on: the data set (an
 * identity the caller chooses, e.g. the source proxy's global id, and a
 * name for messages), the scalar array, the transfer function (its JSON
 * text), the quantization q and the camera kind. SetScene gives the current
 * scene; GetModelState then says whether the model for this data set is
 * fitted to exactly this scene (FITTED), was fitted to it before something
 * changed (STALE, with GetStaleReason), or whether there is none (MEAN). A
 * stale model is never used: GetModel() then is the mean model of the
 * model form (SetModelForm; the octave form's by default; the scene's
 * descriptor model when SetSceneDescriptors gave the scene's descriptors),
 * as for a data set that never had a fit, so another data set's or another
 * transfer function's fit never shows. Each data set keeps its own fit, so
 * returning to it (or undoing the change) restores it. A model loaded from
 * a file (LoadModel) applies to every scene until UseMeanModel or a fit: it
 * was fitted elsewhere and cannot be checked against this one (LOADED).
 *
 * StartFit fits an instance model (vtkPrecisionErrorModel::FitInstancePS) to
 * a copy of the volume on a worker thread; the caller polls PollFit from
 * its own thread (the GUI's event loop), which also installs the result.
 * CancelFit stops it within one render. Not thread-safe otherwise: call
 * everything from one thread.
 */
#ifndef vtkPrecisionAdvisor_h
#define vtkPrecisionAdvisor_h

#include "PrecisionDVRLandscapeModule.h"
#include "vtkObject.h"

#include <memory>

class vtkImageData;
class vtkPrecisionErrorModel;
class vtkPrecisionSceneSettings;

class PRECISIONDVRLANDSCAPE_EXPORT vtkPrecisionAdvisor : public vtkObject
{
public:
  static vtkPrecisionAdvisor* New();
  vtkTypeMacro(vtkPrecisionAdvisor, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The scene advice is for (identity: what tells data sets apart). */
  void SetScene(const char* dataIdentity, const char* dataName, const char* arrayName,
    const char* transferFunctionJSON, int quantization, bool parallelProjection);
  /**
   * The scene's lighting, blend mode, interpolation and region (copied;
   * kept across SetScene until given again; default the plain scene): a
   * fit renders them, and a fit of other settings is stale.
   */
  void SetSceneSettings(vtkPrecisionSceneSettings* settings);

  /**
   * The descriptors of the current scene's data, array and transfer
   * function (JSON as vtkPrecisionSceneDescriptors computes them; "" when
   * they are not known). While they belong to the current scene the mean
   * model of the octave form is the descriptor mean model of this scene
   * (docs/models.md: 3.7 dB on held-out scenes, against 9.7 dB for the one
   * constant mean); the paper's form keeps Table 3's mean.
   */
  void SetSceneDescriptors(const char* descriptorsJSON);
  /** Whether the descriptor mean model of the current scene is known. */
  bool HasSceneDescriptors();

  enum ModelStates
  {
    MEAN = 0,   // the form's mean model: no fit for this data set
    FITTED = 1, // an instance model fitted to exactly this scene
    STALE = 2,  // a fit of this data set before its scene changed (not used)
    LOADED = 3  // a model from a file, for every scene
  };
  int GetModelState();
  /** What changed since the fit, when STALE ("" otherwise). */
  const char* GetStaleReason();
  /** The model in use, described for the dock ("instance model of ..."). */
  const char* GetModelDescription();
  /** The model predictions use now (the fitted, loaded or mean one). */
  vtkPrecisionErrorModel* GetModel();

  void UseMeanModel();
  bool LoadModel(const char* path);

  /**
   * The model form of the mean model and of fits: "octave" (the default:
   * ours, which beat the paper's on held-out data, docs/models.md) or
   * "paper" (eqs. 4-6). Fits are kept per form: switching back finds the
   * earlier form's fit again. False for an unknown name.
   */
  bool SetModelForm(const char* form);
  const char* GetModelForm();

  /**
   * Fits an instance model to volume (copied) with the transfer function
   * of the current scene, imageSize^2 pixels per render, through the render
   * cache in cacheDirectory ("" for none). False (GetLastError) when a fit
   * is running or the inputs are unusable.
   */
  bool StartFit(vtkImageData* volume, int imageSize, const char* cacheDirectory);
  enum FitStates
  {
    FIT_IDLE = 0,
    FIT_RUNNING = 1,
    FIT_DONE = 2,      // reported once; the model is installed for its scene
    FIT_FAILED = 3,    // reported once; GetLastError says why
    FIT_CANCELLED = 4  // reported once
  };
  /** Where the fit stands; installs a finished fit's model. */
  int PollFit();
  void CancelFit();
  /** Blocks until the running fit ends (scripts and tests); then PollFit. */
  int WaitForFit();
  bool IsFitting();
  /** Images the running (or last) fit rendered or took from the cache. */
  int GetFitPointsDone();

  /**
   * The images the fit in use rendered (p, q, s and measured SNR of each;
   * component 0..3): none unless the model in use is a current fit.
   */
  int GetNumberOfFitImages();
  double GetFitImage(int i, int component);
  ///@{
  /**
   * A fit run elsewhere (on a pvserver, vtkPrecisionRemoteFit): Begin
   * remembers the current scene as the one it is for; Install puts its
   * model there (with the fit's images as text, "p q s snr" per line), as
   * PollFit does for a local fit. Install returns false (GetLastError) for
   * a model that does not parse or without a Begin.
   */
  void BeginExternalFit();
  bool InstallExternalFit(const char* modelJSON, int images, double seconds, const char* imagesText);
  ///@}
  /** The data set the running (or last) fit is for. */
  const char* GetFitDataName();
  /** Wall seconds of the last finished fit. */
  double GetLastFitSeconds();
  const char* GetLastError();

  /** Drops the fits of one data set (it was deleted), or of all. */
  void Forget(const char* dataIdentity);
  void ForgetAll();

protected:
  vtkPrecisionAdvisor();
  ~vtkPrecisionAdvisor() override;

private:
  vtkPrecisionAdvisor(const vtkPrecisionAdvisor&) = delete;
  void operator=(const vtkPrecisionAdvisor&) = delete;
  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
