/**
 * @class vtkPrecisionReferenceComparison
 * @brief One view rendered at the precision under test and at the reference
 * precision, their measured SNR beside the error model's prediction, and the
 * difference image: "how wrong is what I see?" as a pipeline object.
 *
 * Input: a vtkImageData volume; the array rendered is the input array to
 * process (SetInputArrayToProcess, ParaView's SelectInputScalars), else the
 * active point scalars. The transfer function is ParaView colour-map JSON
 * (required). The camera is a vtkPrecisionCameraSettings: the view's,
 * copied by the advisor dock (UseExplicitCamera), or the commands' default
 * view from a direction (1, 1, 2) at the distance where the volume fits.
 *
 * The render under test uses a vtkPrecisionRenderSettings: the advisor dock
 * copies the Precision Volume representation's (its stage formats, q, s,
 * unit-distance convention and renderer profile: a profiled view is
 * compared as the profile draws it), so it is the image that
 * representation draws at this size; ScalarOpacityUnitDistance is the
 * representation's volume property's. The reference is p = ReferencePrecision (default 100, MPFR)
 * on the data as it is, at the same s, or at ReferenceSamplesPerVoxel when
 * that is positive (a converged reference, which adds the sampling error).
 * Renders are kept in a cache of this process (by the hash of the voxels
 * and everything else that decides their bits, 256 MiB at most): while only
 * the numerics under test change, trying another format renders one image.
 *
 * The SNR is the landscapes' (RGB premultiplied over black, 20 log10 of
 * ||reference|| / ||difference||); the prediction is the error model given
 * as JSON (ModelJSON; empty: the paper's mean model) at the lowest stage
 * precision, s, q and the volume's largest dimension as ray length: its
 * precision (and quantization) terms against a same-s reference, the whole
 * model (with the sampling term VI) against a converged one.
 *
 * Under MPI rank 0 renders and outputs; the other ranks output nothing.
 *
 * Outputs:
 *  - port 0: vtkImageData of ImageSize x 1 with point arrays Rendered and
 *    Reference (RGB), Difference (rendered - reference, RGB), Error (its
 *    length per pixel) and Log10Error (log10 of Error, -20 where exact), and
 *    field data MeasuredSNR_dB, PredictedSNR_dB, Precision, SamplesPerVoxel,
 *    Quantization, ReferencePrecision, ReferenceSamplesPerVoxel;
 *  - port 1: vtkTable, one row: the same numbers, the stage precisions, the
 *    model, the render times and back-ends.
 */
#ifndef vtkPrecisionReferenceComparison_h
#define vtkPrecisionReferenceComparison_h

#include "PrecisionDVRLandscapeModule.h"
#include "vtkAlgorithm.h"
#include "vtkSmartPointer.h"

#include <memory>
#include <string>

class vtkDataArray;
class vtkPrecisionCameraSettings;
class vtkPrecisionRenderSettings;
class vtkPrecisionSceneSettings;
class vtkImageData;
class vtkTable;

class PRECISIONDVRLANDSCAPE_EXPORT vtkPrecisionReferenceComparison : public vtkAlgorithm
{
public:
  static vtkPrecisionReferenceComparison* New();
  vtkTypeMacro(vtkPrecisionReferenceComparison, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The render under test: every setting that changes its pixels (shared
   * with the ParaView proxy's settings subproxy), and the volume property's
   * scalar opacity unit distance, used when the settings'
   * VoxelOpacityUnitDistance is off.
   */
  vtkPrecisionRenderSettings* GetRenderSettings();
  void SetRenderSettings(vtkPrecisionRenderSettings* settings);
  vtkSetMacro(ScalarOpacityUnitDistance, double);
  vtkGetMacro(ScalarOpacityUnitDistance, double);
  ///@}

  ///@{
  /** The reference: p (default 100) and s (0, default: the same s). */
  vtkSetMacro(ReferencePrecision, int);
  vtkGetMacro(ReferencePrecision, int);
  vtkSetMacro(ReferenceSamplesPerVoxel, double);
  vtkGetMacro(ReferenceSamplesPerVoxel, double);
  ///@}

  ///@{
  /**
   * How both renders see the volume, and their size in pixels.
   */
  vtkPrecisionCameraSettings* GetCameraSettings();
  void SetCameraSettings(vtkPrecisionCameraSettings* settings);
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
  ///@}

  ///@{
  /**
   * The scene beyond the transfer function and the camera, for both
   * renders (vtkPrecisionSceneSettings: Shade, its material and lights,
   * the blend mode, interpolation, cropping and clipping planes; default
   * the plain scene): the dock copies the view's. Part of both renders'
   * cache keys.
   */
  vtkPrecisionSceneSettings* GetSceneSettings();
  void SetSceneSettings(vtkPrecisionSceneSettings* settings);
  ///@}

  ///@{
  /** ParaView colour-map JSON, in data units. */
  vtkSetStdStringFromCharMacro(TransferFunctionJSON);
  vtkGetCharFromStdStringMacro(TransferFunctionJSON);
  /** Render the colours' luminance (as the paper and the fit) instead of RGB (default off: what the view shows). */
  vtkSetMacro(Grayscale, bool);
  vtkGetMacro(Grayscale, bool);
  ///@}

  ///@{
  /**
   * Where the error comes from (default off): after the two renders, each
   * stage of the render under test that computes in fewer than 53 bits is
   * rendered once more with that stage alone in fp64, and its gain over the
   * render under test is reported (StageGains_dB, the summary table's
   * <Stage>AloneInFp64Gain_dB columns, and the summary's last sentence):
   * the per-stage attribution of the audit, applied to the Precision
   * Volume's own stages. The shading stage counts only in a shaded scene;
   * under a renderer profile (which ignores the stage formats) nothing is
   * attributed and the summary says so. At most six more renders at the
   * cost of the one under test.
   */
  vtkSetMacro(StageAttribution, bool);
  vtkGetMacro(StageAttribution, bool);
  vtkBooleanMacro(StageAttribution, bool);
  /** The last run's gains as "position=38.2,interpolation=0.1,..." (dB; empty: none attributed). */
  const char* GetStageGains() const { return this->LastStageGains.c_str(); }
  ///@}

  ///@{
  /** The error model that predicts (vtkPrecisionErrorModel JSON; empty: the paper's mean model). */
  vtkSetStdStringFromCharMacro(ModelJSON);
  vtkGetCharFromStdStringMacro(ModelJSON);
  ///@}

  ///@{
  /** Arithmetic back-end and threads of both renders (never change a bit). */
  vtkSetClampMacro(Backend, int, 0, 2);
  vtkGetMacro(Backend, int);
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /** Results of the last run (NaN before one, or after an error). */
  vtkGetMacro(MeasuredSNR, double);
  vtkGetMacro(PredictedSNR, double);
  vtkGetMacro(LastRenderSeconds, double);
  vtkGetMacro(LastReferenceSeconds, double);
  vtkGetMacro(LastReferenceReused, bool);
  const char* GetLastError() const { return this->LastError.c_str(); }
  const char* GetLastSummary() const { return this->LastSummary.c_str(); }
  ///@}

  /**
   * Every setting of another comparison (not its input or array): the
   * advisor dock pre-renders a pipeline comparison's images in the
   * background with a copy, and the pipeline's run then finds them in this
   * process's render cache.
   */
  void CopySettings(vtkPrecisionReferenceComparison* from);

  vtkImageData* GetDifference();
  vtkTable* GetSummary();

  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  vtkMTimeType GetMTime() override;

protected:
  vtkPrecisionReferenceComparison();
  ~vtkPrecisionReferenceComparison() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

  vtkSmartPointer<vtkPrecisionRenderSettings> RenderSettings;
  vtkSmartPointer<vtkPrecisionCameraSettings> CameraSettings;
  vtkSmartPointer<vtkPrecisionSceneSettings> SceneSettings;
  double ScalarOpacityUnitDistance = 1.0;
  int ReferencePrecision = 100;
  double ReferenceSamplesPerVoxel = 0.0;
  int ImageSize[2] = { 256, 256 };
  std::string TransferFunctionJSON;
  bool Grayscale = false;
  std::string ModelJSON;
  int Backend = 0;
  int NumberOfThreads = 0;
  bool StageAttribution = false;
  std::string LastStageGains;

  double MeasuredSNR;
  double PredictedSNR;
  double LastRenderSeconds = 0.0;
  double LastReferenceSeconds = 0.0;
  bool LastReferenceReused = false;
  std::string LastError;
  std::string LastSummary;

private:
  vtkPrecisionReferenceComparison(const vtkPrecisionReferenceComparison&) = delete;
  void operator=(const vtkPrecisionReferenceComparison&) = delete;
  bool Fail(const std::string& message);
  double ProgressBase = 0.0, ProgressShare = 1.0; // this render's part of the run

  // RequestData's phases (vtkPrecisionReferenceComparison.cxx).
  struct Scene;
  std::string PrepareScene(vtkImageData* input, vtkInformationVector** in, Scene& scene);
  // vtkPrecisionReferenceComparisonRenders.cxx: the renders' cache keys,
  // the renders and this process's cache of them.
  void ComposeKeys(vtkImageData* input, vtkDataArray* scalars, Scene& scene);
  std::string RenderBoth(Scene& scene);
  // Each stage alone in fp64 (vtkPrecisionReferenceComparisonRenders.cxx).
  std::string AttributeStages(Scene& scene);
  std::string Predict(Scene& scene);
  void WriteOutputs(Scene& scene, vtkInformationVector* out);
  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
