/**
 * @class vtkPrecisionRemoteFit
 * @brief The advisor's Fit where the data is: on a pvserver (one or several
 * ranks) the advisor dock drives this through a proxy and never holds the
 * data itself.
 *
 * Its input is the volume. StartFit updates it (the whole extent, on every
 * rank: a pipeline request like any filter's) and, on rank 0, starts a
 * background fit (vtkPrecisionAdvisor::StartFit) with the transfer
 * function, q, camera kind and image size set here; it returns at once.
 * The client polls GetFitState (which installs a finished fit), the images
 * done, and at the end the model as JSON and the fit's images as text, all
 * information-only properties: each poll is one short round trip, so the
 * GUI never waits for the fit. CancelFit stops it within one render tile.
 */
#ifndef vtkPrecisionRemoteFit_h
#define vtkPrecisionRemoteFit_h

#include "PrecisionDVRLandscapeModule.h"
#include "vtkAlgorithm.h"
#include "vtkSmartPointer.h"

#include <string>

class vtkPrecisionAdvisor;
class vtkPrecisionSceneSettings;

class PRECISIONDVRLANDSCAPE_EXPORT vtkPrecisionRemoteFit : public vtkAlgorithm
{
public:
  static vtkPrecisionRemoteFit* New();
  vtkTypeMacro(vtkPrecisionRemoteFit, vtkAlgorithm);

  ///@{
  /** The scene of the fit (as the dock's vtkPrecisionAdvisor::SetScene takes it). */
  vtkSetStdStringFromCharMacro(TransferFunctionJSON);
  vtkGetCharFromStdStringMacro(TransferFunctionJSON);
  vtkSetMacro(FitQuantization, int);
  vtkGetMacro(FitQuantization, int);
  vtkSetMacro(ParallelProjection, bool);
  vtkGetMacro(ParallelProjection, bool);
  vtkSetClampMacro(ImageSize, int, 8, 1024);
  vtkGetMacro(ImageSize, int);
  /** The scene's lighting, blend mode, interpolation and region (the view's, copied by the dock). */
  vtkPrecisionSceneSettings* GetSceneSettings();
  void SetSceneSettings(vtkPrecisionSceneSettings* settings);
  /** The model form fitted: "octave" (default) or "paper" (vtkPrecisionAdvisor::SetModelForm). */
  vtkSetStdStringFromCharMacro(ModelForm);
  vtkGetCharFromStdStringMacro(ModelForm);
  /** The server's render cache; empty: its $XDG_CACHE_HOME or ~/.cache/precisiondvr/renders. */
  vtkSetStdStringFromCharMacro(CacheDirectory);
  vtkGetCharFromStdStringMacro(CacheDirectory);
  ///@}

  /** Starts a fit of the input (returns at once); a running fit is cancelled first. */
  void StartFit();
  void CancelFit();

  ///@{
  /** vtkPrecisionAdvisor's FitStates; polling installs a finished fit. */
  int GetFitState();
  int GetFitPointsDone();
  const char* GetModelJSON() const { return this->ModelJSON.c_str(); }
  /** The fit's images, one "p q s snr" line each (17 significant digits). */
  const char* GetFitImagesText() const { return this->FitImagesText.c_str(); }
  int GetImagesUsed() const { return this->ImagesUsed; }
  double GetFitSeconds() const { return this->FitSeconds; }
  const char* GetLastError() const { return this->LastError.c_str(); }
  ///@}

  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

protected:
  vtkPrecisionRemoteFit();
  ~vtkPrecisionRemoteFit() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

private:
  vtkPrecisionRemoteFit(const vtkPrecisionRemoteFit&) = delete;
  void operator=(const vtkPrecisionRemoteFit&) = delete;

  vtkPrecisionAdvisor* Advisor;
  vtkSmartPointer<vtkPrecisionSceneSettings> SceneSettings;
  std::string TransferFunctionJSON;
  int FitQuantization = 0;
  bool ParallelProjection = false;
  int ImageSize = 32;
  std::string ModelForm = "octave";
  std::string CacheDirectory;
  int State = 0;
  bool Starting = false;
  std::string ModelJSON, FitImagesText, LastError;
  int ImagesUsed = 0;
  double FitSeconds = 0.0;
};

#endif
