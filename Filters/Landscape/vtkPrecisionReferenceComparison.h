/**
 * @class vtkPrecisionReferenceComparison
 * @brief One view rendered at the precision under test and at the reference
 * precision, their measured SNR beside the error model's prediction, and the
 * difference image: "how wrong is what I see?" as a pipeline object.
 *
 * Input: a vtkImageData volume; the array rendered is the input array to
 * process (SetInputArrayToProcess, ParaView's SelectInputScalars), else the
 * active point scalars. The transfer function is ParaView colour-map JSON
 * (required). The camera is explicit (the view's, copied by the advisor
 * dock); with CameraPosition equal to CameraFocalPoint it is the landscape's
 * default, from direction (1, 1, 2) at the distance where the volume fits.
 *
 * The render under test takes the Precision Volume representation's
 * numerics under the same names (Precision, Format, per-stage precisions
 * and formats, exponent range, subnormals, Quantization, SamplesPerVoxel,
 * VoxelOpacityUnitDistance, ScalarOpacityUnitDistance), so it is the image
 * that representation draws at this size. (VoxelOpacityUnitDistance is on
 * by default here, as in the mapper; the server-manager XML defaults it
 * off, as the representation.) The reference is p = ReferencePrecision (default 100, MPFR)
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

#include <memory>
#include <string>

class vtkDataArray;
class vtkImageData;
class vtkTable;

class PRECISIONDVRLANDSCAPE_EXPORT vtkPrecisionReferenceComparison : public vtkAlgorithm
{
public:
  static vtkPrecisionReferenceComparison* New();
  vtkTypeMacro(vtkPrecisionReferenceComparison, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The numerics under test, as vtkPrecisionVolumeMapper takes them. */
  vtkSetMacro(Precision, int);
  vtkGetMacro(Precision, int);
  vtkSetMacro(PositionPrecision, int);
  vtkGetMacro(PositionPrecision, int);
  vtkSetMacro(InterpolationPrecision, int);
  vtkGetMacro(InterpolationPrecision, int);
  vtkSetMacro(ClassificationPrecision, int);
  vtkGetMacro(ClassificationPrecision, int);
  vtkSetMacro(CorrectionPrecision, int);
  vtkGetMacro(CorrectionPrecision, int);
  vtkSetMacro(CompositingPrecision, int);
  vtkGetMacro(CompositingPrecision, int);
  vtkSetMacro(ExponentMin, int);
  vtkGetMacro(ExponentMin, int);
  vtkSetMacro(ExponentMax, int);
  vtkGetMacro(ExponentMax, int);
  vtkSetMacro(Subnormals, bool);
  vtkGetMacro(Subnormals, bool);
  vtkSetMacro(Quantization, int);
  vtkGetMacro(Quantization, int);
  vtkSetMacro(SamplesPerVoxel, double);
  vtkGetMacro(SamplesPerVoxel, double);
  vtkSetMacro(VoxelOpacityUnitDistance, bool);
  vtkGetMacro(VoxelOpacityUnitDistance, bool);
  // The representation's (the volume property's): used when
  // VoxelOpacityUnitDistance is off.
  vtkSetMacro(ScalarOpacityUnitDistance, double);
  vtkGetMacro(ScalarOpacityUnitDistance, double);
  ///@}

  ///@{
  /**
   * Named formats by index, as the representation's enumerations: 0 none,
   * then the formats in pdvr's order (1 fp64, 2 fp32, ...). SetFormatName
   * etc. take the names ("fp16"; "" for none).
   */
  void SetFormat(int index);
  void SetPositionFormat(int index);
  void SetInterpolationFormat(int index);
  void SetClassificationFormat(int index);
  void SetCorrectionFormat(int index);
  void SetCompositingFormat(int index);
  void SetFormatName(const char* name);
  const char* GetFormatName() const { return this->StageFormat[0].c_str(); }
  ///@}

  ///@{
  /** The reference: p (default 100) and s (0, default: the same s). */
  vtkSetMacro(ReferencePrecision, int);
  vtkGetMacro(ReferencePrecision, int);
  vtkSetMacro(ReferenceSamplesPerVoxel, double);
  vtkGetMacro(ReferenceSamplesPerVoxel, double);
  ///@}

  ///@{
  /** The view. */
  vtkSetVector3Macro(CameraPosition, double);
  vtkGetVector3Macro(CameraPosition, double);
  vtkSetVector3Macro(CameraFocalPoint, double);
  vtkGetVector3Macro(CameraFocalPoint, double);
  vtkSetVector3Macro(CameraViewUp, double);
  vtkGetVector3Macro(CameraViewUp, double);
  vtkSetMacro(CameraViewAngle, double);
  vtkGetMacro(CameraViewAngle, double);
  vtkSetMacro(CameraParallelProjection, bool);
  vtkGetMacro(CameraParallelProjection, bool);
  vtkSetMacro(CameraParallelScale, double);
  vtkGetMacro(CameraParallelScale, double);
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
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

protected:
  vtkPrecisionReferenceComparison();
  ~vtkPrecisionReferenceComparison() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

  int Precision = 24;
  int PositionPrecision = 0;
  int InterpolationPrecision = 0;
  int ClassificationPrecision = 0;
  int CorrectionPrecision = 0;
  int CompositingPrecision = 0;
  int ExponentMin = -1000;
  int ExponentMax = 1000;
  bool Subnormals = false;
  int Quantization = 0;
  double SamplesPerVoxel = 2.0;
  bool VoxelOpacityUnitDistance = true;
  double ScalarOpacityUnitDistance = 1.0;
  std::string StageFormat[6]; // the base format, then the five stages
  int ReferencePrecision = 100;
  double ReferenceSamplesPerVoxel = 0.0;
  double CameraPosition[3] = { 0, 0, 0 };
  double CameraFocalPoint[3] = { 0, 0, 0 };
  double CameraViewUp[3] = { 0, 1, 0 };
  double CameraViewAngle = 30.0;
  bool CameraParallelProjection = false;
  double CameraParallelScale = 1.0;
  int ImageSize[2] = { 256, 256 };
  std::string TransferFunctionJSON;
  bool Grayscale = false;
  std::string ModelJSON;
  int Backend = 0;
  int NumberOfThreads = 0;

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
  void SetStageFormat(int stage, int index);
  bool Fail(const std::string& message);
  double ProgressBase = 0.0, ProgressShare = 1.0; // this render's part of the run

  // RequestData's phases (vtkPrecisionReferenceComparison.cxx).
  struct Scene;
  std::string PrepareScene(vtkImageData* input, vtkInformationVector** in, Scene& scene);
  // vtkPrecisionReferenceComparisonRenders.cxx: the camera, the renders' cache keys, the renders.
  std::string PlaceCamera(Scene& scene);
  void ComposeKeys(vtkImageData* input, vtkDataArray* scalars, Scene& scene);
  std::string RenderBoth(Scene& scene);
  std::string Predict(Scene& scene);
  void WriteOutputs(Scene& scene, vtkInformationVector* out);
  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
