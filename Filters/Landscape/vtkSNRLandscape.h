/**
 * @class vtkSNRLandscape
 * @brief Error landscapes (Kronander et al. 2010, Sec. 3-4): the SNR of
 * renders of the input volume over pipeline precision p and either input
 * quantization q or sampling rate s (or all three), against a reference.
 *
 * Input: a vtkImageData volume (active point scalars). The transfer function
 * is ParaView's colour-map JSON (SetTransferFunctionJSON) or flat nodes
 * (AddOpacityNode / AddColorNode); in ParaView 5.11 only representations
 * take transfer-function proxies, so a filter takes them as values.
 *
 * Outputs:
 *  - port 0: vtkImageData, one point per (p, q or s[, s]) with arrays SNR_dB
 *    (clamped at 0, +inf for identical images), SNR_raw_dB, RenderSeconds,
 *    FromCache and Backend (0 mpfr, 1 fast, 2 cache);
 *  - port 1: vtkTable of the same rows (p, q, s, the reference, SNR, time,
 *    back-end, a note where the SNR is undefined);
 *  - port 2: vtkTable of the features per column (p-q and p-s sweeps), with
 *    a note where one is missing, and GetFeaturesJSON() with the global fits;
 *  - port 3: vtkTable for a line chart, SNR against p, one column per s or q;
 *  - port 4: vtkPolyData over the landscape image, its 10 dB iso-lines and
 *    the lines p = 11 and p = 24.
 *
 * Renders run through vtkPrecisionVolumeMapper; references are rendered
 * once per group of points that share them. With a cache directory every
 * render is stored keyed by everything that affects its bits, so a re-run
 * or an extended range renders only new points. Under MPI (mpiexec pvbatch)
 * points are partitioned over the ranks by whole reference groups and
 * gathered on rank 0; the result equals a serial run bit for bit.
 */
#ifndef vtkSNRLandscape_h
#define vtkSNRLandscape_h

#include "PrecisionDVRLandscapeModule.h"
#include "vtkAlgorithm.h"
#include "vtkSmartPointer.h"

#include <atomic>
#include <memory>
#include <string>

class vtkImageData;
class vtkPolyData;
class vtkPrecisionCameraSettings;
class vtkPrecisionRenderSettings;
class vtkPrecisionSceneSettings;
class vtkTable;

class PRECISIONDVRLANDSCAPE_EXPORT vtkSNRLandscape : public vtkAlgorithm
{
public:
  static vtkSNRLandscape* New();
  vtkTypeMacro(vtkSNRLandscape, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SweepKinds
  {
    SWEEP_PQ = 0,
    SWEEP_PS = 1,
    SWEEP_PQS = 2
  };
  enum ReferenceKinds
  {
    REFERENCE_SAME = 0,
    REFERENCE_CONVERGED = 1
  };

  ///@{
  /** Sweep kind: 0 p-q (at FixedSamplesPerVoxel), 1 p-s (at FixedQuantization), 2 p-q-s. */
  vtkSetClampMacro(SweepKind, int, 0, 2);
  vtkGetMacro(SweepKind, int);
  /**
   * Reference: 0 "same" (p = ReferencePrecision, the data's own q, at the
   * point's s: no truncation, Fig. 1b); 1 "converged" (also s =
   * ReferenceSamplesPerVoxel: the truncated landscape, Fig. 1a).
   */
  vtkSetClampMacro(ReferenceKind, int, 0, 1);
  vtkGetMacro(ReferenceKind, int);
  ///@}

  ///@{
  /** Swept ranges (inclusive) and steps. q is capped at the data's resolution. */
  vtkSetVector2Macro(PrecisionRange, int);
  vtkGetVector2Macro(PrecisionRange, int);
  vtkSetMacro(PrecisionStep, int);
  vtkGetMacro(PrecisionStep, int);
  vtkSetVector2Macro(QuantizationRange, int);
  vtkGetVector2Macro(QuantizationRange, int);
  vtkSetMacro(QuantizationStep, int);
  vtkGetMacro(QuantizationStep, int);
  vtkSetVector2Macro(SamplesPerVoxelRange, double);
  vtkGetVector2Macro(SamplesPerVoxelRange, double);
  vtkSetMacro(SamplesPerVoxelStep, double);
  vtkGetMacro(SamplesPerVoxelStep, double);
  ///@}

  ///@{
  /** The parameter held fixed: q of a p-s sweep (0: the data), s of a p-q sweep. */
  vtkSetMacro(FixedQuantization, int);
  vtkGetMacro(FixedQuantization, int);
  vtkSetMacro(FixedSamplesPerVoxel, double);
  vtkGetMacro(FixedSamplesPerVoxel, double);
  ///@}

  ///@{
  /** The reference's precision (default 100) and, for "converged", its s (default 100). */
  vtkSetMacro(ReferencePrecision, int);
  vtkGetMacro(ReferencePrecision, int);
  vtkSetMacro(ReferenceSamplesPerVoxel, double);
  vtkGetMacro(ReferenceSamplesPerVoxel, double);
  ///@}

  ///@{
  /** Image size of every render (default 250 x 250, the paper's). */
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
  ///@}

  ///@{
  /**
   * Camera (vtkPrecisionCameraSettings): by default it looks at the
   * volume's centre from CameraDirection (1, 1, 2), far enough that the
   * bounding sphere fits ViewAngle, as the command line does; with
   * UseExplicitCamera the position, focal point and view-up are used as given.
   */
  vtkPrecisionCameraSettings* GetCameraSettings();
  void SetCameraSettings(vtkPrecisionCameraSettings* settings);
  ///@}

  ///@{
  /**
   * The scene beyond the transfer function and the camera
   * (vtkPrecisionSceneSettings: Shade with its material and lights, the
   * blend mode and iso-values, the interpolation, cropping and clipping
   * planes; default the plain unlit composite trilinear scene), the same
   * for every point and its reference. It enters the render-cache key, so
   * a render of one scene is never handed to another. What the mapper does
   * not compute for it (a renderer profile's unlit emulation, Slice) fails
   * the run by name.
   */
  vtkPrecisionSceneSettings* GetSceneSettings();
  void SetSceneSettings(vtkPrecisionSceneSettings* settings);
  ///@}

  ///@{
  /**
   * The transfer function as ParaView colour-map JSON (its first preset).
   * With NormalizedTransferFunction its node positions are on [0, 1] and
   * scaled to the data range (the CLI's built-in presets); else in data
   * units as ParaView saves them. Grayscale (default on, as the paper):
   * colour is the luminance of the RGB nodes. Parsed and validated by
   * vtkPrecisionTransferFunction, as everywhere else.
   */
  vtkSetStdStringFromCharMacro(TransferFunctionJSON);
  vtkGetCharFromStdStringMacro(TransferFunctionJSON);
  vtkSetMacro(NormalizedTransferFunction, bool);
  vtkGetMacro(NormalizedTransferFunction, bool);
  vtkSetMacro(Grayscale, bool);
  vtkGetMacro(Grayscale, bool);
  ///@}

  ///@{
  /**
   * Flat transfer-function nodes, used when TransferFunctionJSON is empty:
   * opacity (x, a) and colour (x, r, g, b; gray when r = g = b or Grayscale).
   */
  void AddOpacityNode(double x, double a);
  void RemoveAllOpacityNodes();
  void AddColorNode(double x, double r, double g, double b);
  void RemoveAllColorNodes();
  ///@}

  ///@{
  /**
   * The settings every render starts from (vtkPrecisionRenderSettings):
   * each point sets its p (for every stage: Format and the per-stage
   * precisions and formats must be empty, or the run is refused), q and s.
   * The exponent range and subnormals are the swept formats'; the opacity
   * unit-distance convention is kept. With a renderer profile
   * ("vtk-gpu", "vtk-fixed-point"; docs/audit.md) the swept p is the ray
   * loop's precision (with the exponent range), every other stage stays the
   * profile's, and the colour is RGB whatever Grayscale says; the profile
   * fixes how the volume is stored, so p-q and p-q-s sweeps are refused.
   */
  vtkPrecisionRenderSettings* GetRenderSettings();
  void SetRenderSettings(vtkPrecisionRenderSettings* settings);
  ///@}

  ///@{
  /** Arithmetic back-end (0 automatic, 1 MPFR, 2 fast; same bits) and threads per render. */
  vtkSetClampMacro(Backend, int, 0, 2);
  vtkGetMacro(Backend, int);
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * On-disk render cache. Empty: none, unless UseDefaultCache is on (off by
   * default here, on in ParaView's panel): then the CLI's folder,
   * $XDG_CACHE_HOME/precisiondvr/renders or ~/.cache/precisiondvr/renders.
   */
  vtkSetStdStringFromCharMacro(CacheDirectory);
  vtkGetCharFromStdStringMacro(CacheDirectory);
  vtkSetMacro(UseDefaultCache, bool);
  vtkGetMacro(UseDefaultCache, bool);
  /**
   * Any new value makes the next update run again (after an abort, when no
   * setting changed: the GUI sets it so that Apply goes on from the cache).
   */
  vtkSetMacro(RunToken, int);
  vtkGetMacro(RunToken, int);
  /** The folder the last run cached in (empty: no cache). */
  const char* GetLastCacheDirectory() const { return this->LastCacheDirectory.c_str(); }
  ///@}

  ///@{
  /** Partition the points over the MPI ranks of the global controller (default on). */
  vtkSetMacro(DistributeOverRanks, bool);
  vtkGetMacro(DistributeOverRanks, bool);
  ///@}

  /** Empty after success, else what went wrong (also reported as a VTK error). */
  const char* GetLastError() const { return this->LastError.c_str(); }
  /** Warnings of the last run (e.g. the cache directory filled up), newline separated. */
  const char* GetLastWarnings() const { return this->LastWarnings.c_str(); }
  /** Renders done by the last run, over all ranks (cache hits not counted). */
  vtkGetMacro(LastImagesRendered, int);
  vtkGetMacro(LastCacheHits, int);
  vtkGetMacro(LastSeconds, double);
  /** The features of the last 2-D landscape (p-q or p-s) as JSON. */
  const char* GetFeaturesJSON() const { return this->FeaturesJSON.c_str(); }
  /** The cache key text of everything but p, q, s (for tests and reports). */
  const char* GetLastSceneKey() const { return this->LastSceneKey.c_str(); }

  vtkImageData* GetLandscape();
  vtkTable* GetTable();
  vtkTable* GetFeatures();
  /** Port 3: SNR against p, a column per s (or q). Port 4: 10 dB iso-lines and the p = 11 / 24 lines. */
  vtkTable* GetCurves();
  vtkPolyData* GetContours();

  ///@{
  /**
   * The plan of the current settings for a volume of nx x ny x nz voxels
   * whose scalars resolve dataBits bits (0: unknown), without rendering
   * (vtkSNRLandscapePlan.cxx): the points, the reference renders, and the
   * samples they cast at most (every ray of the image through the volume's
   * longest axis), split into those the exact fast path renders and those
   * MPFR renders (p > 53, or Backend MPFR). False when the settings are
   * invalid; GetPlanError says why. For the panel's count and estimate.
   */
  bool PlanRenders(int nx, int ny, int nz, int dataBits);
  int GetPlannedPoints() const { return this->PlannedPoints; }
  int GetPlannedReferences() const { return this->PlannedReferences; }
  double GetPlannedFastSamples() const { return this->PlannedFastSamples; }
  double GetPlannedMpfrSamples() const { return this->PlannedMpfrSamples; }
  const char* GetPlanError() const { return this->PlanError.c_str(); }
  /**
   * Seconds per planned sample of a fast-path (p = 24) and an MPFR
   * (p = 100) render on this machine with all its cores, measured once per
   * process by a 32 x 32 landscape of a 24^3 Marschner-Lobb volume (about a
   * tenth of a second), then remembered.
   */
  static double GetFastSecondsPerSample();
  static double GetMpfrSecondsPerSample();
  ///@}

  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  vtkMTimeType GetMTime() override;

#ifndef __VTK_WRAP__
  /**
   * A flag another thread may set to stop the run as the abort flag does
   * (between tiles of a render, and before the next point): the abort
   * flag itself is neither atomic nor kept across Update.
   * (vtkPrecisionErrorModel's RequestCancel.) nullptr: none.
   */
  void SetCancelFlag(const std::atomic<bool>* flag) { this->CancelFlag = flag; }
#endif

protected:
  vtkSNRLandscape();
  ~vtkSNRLandscape() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

  int SweepKind = SWEEP_PS;
  int ReferenceKind = REFERENCE_SAME;
  int PrecisionRange[2] = { 2, 40 };
  int PrecisionStep = 1;
  int QuantizationRange[2] = { 2, 40 };
  int QuantizationStep = 1;
  double SamplesPerVoxelRange[2] = { 1, 20 };
  double SamplesPerVoxelStep = 1;
  int FixedQuantization = 0;
  double FixedSamplesPerVoxel = 2.0;
  int ReferencePrecision = 100;
  double ReferenceSamplesPerVoxel = 100.0;
  int ImageSize[2] = { 250, 250 };
  vtkSmartPointer<vtkPrecisionCameraSettings> CameraSettings;
  vtkSmartPointer<vtkPrecisionSceneSettings> SceneSettings;
  std::string TransferFunctionJSON;
  bool NormalizedTransferFunction = false;
  bool Grayscale = true;
  // Grey colour unless a renderer profile renders (their tables are RGB).
  bool UsesGrayscale() const;
  vtkSmartPointer<vtkPrecisionRenderSettings> RenderSettings;
  int Backend = 0;
  int NumberOfThreads = 0;
  std::string CacheDirectory;
  int PlannedPoints = 0, PlannedReferences = 0;
  double PlannedFastSamples = 0.0, PlannedMpfrSamples = 0.0;
  std::string PlanError;
  bool UseDefaultCache = false;
  int RunToken = 0;
  std::string LastCacheDirectory;
  std::string EffectiveCacheDirectory() const;
public:
  /** The CLI's render cache: $XDG_CACHE_HOME or ~/.cache, then precisiondvr/renders ("" without either). */
  static std::string DefaultCacheDirectory();

protected:
  bool DistributeOverRanks = true;

  std::string LastError;
  std::string LastWarnings;
  std::string FeaturesJSON;
  std::string LastSceneKey;
  int LastImagesRendered = 0;
  int LastCacheHits = 0;
  double LastSeconds = 0.0;

private:
  bool Stopping() { return this->GetAbortExecute() != 0 || (this->CancelFlag && *this->CancelFlag); }
  const std::atomic<bool>* CancelFlag = nullptr;

  vtkSNRLandscape(const vtkSNRLandscape&) = delete;
  void operator=(const vtkSNRLandscape&) = delete;
  struct Internals;
  std::unique_ptr<Internals> Internal;
  bool Fail(const std::string& message);

  // RequestData's phases (vtkSNRLandscape.cxx), over what one run renders.
  struct Scene;
  std::string PrepareTransferFunction(Scene& scene);
  std::string ConfigureMapper(Scene& scene);
  std::string ComposeSceneKey(Scene& scene);
  std::string RenderShare(Scene& scene, std::vector<double>& gathered, bool& holdsResult);
  // After the renders: a cancel, an abort (partial outputs and a warning),
  // an error, or the outputs.
  int FinishRun(Scene& scene, const std::string& renderError, const std::vector<double>& gathered, bool holdsResult,
    vtkInformationVector* out);
  std::string WriteOutputs(Scene& scene, const std::vector<double>& gathered, vtkInformationVector* out, bool partial);
};

#endif
