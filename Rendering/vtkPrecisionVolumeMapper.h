/**
 * @class vtkPrecisionVolumeMapper
 * @brief CPU ray caster of vtkImageData with every operation rounded to a
 * chosen floating-point precision (MPFR), input quantized to q bits.
 *
 * Emission-absorption, post-classified through the vtkVolumeProperty's scalar
 * opacity and grey or RGB colour transfer functions, trilinear, front to back,
 * opacity corrected a_d = 1 - (1 - a)^(d/d_r) (Kronander et al. 2010). The
 * exact order of operations is in docs/numerics.md.
 *
 * The unclamped RGBA image (double, premultiplied) is kept as vtkImageData
 * (GetOutputImage) and drawn into the render window as VTK's CPU mappers do.
 * ComputeImage renders without any window, for scripts and tests.
 */
#ifndef vtkPrecisionVolumeMapper_h
#define vtkPrecisionVolumeMapper_h

#include "PrecisionDVRRenderingModule.h"
#include "vtkCommand.h" // FrameCastEvent
#include "vtkSmartPointer.h"
#include "vtkVolumeMapper.h"

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

class vtkCamera;
class vtkDoubleArray;
class vtkImageData;
class vtkLightCollection;
class vtkPrecisionRenderSettings;
class vtkVolumeProperty;
namespace pdvr
{
struct RenderStatistics;
namespace vtkglue
{
struct FramePlan;
struct LevelOfDetail;
}
}

class PRECISIONDVRRENDERING_EXPORT vtkPrecisionVolumeMapper : public vtkVolumeMapper
{
public:
  static vtkPrecisionVolumeMapper* New();
  vtkTypeMacro(vtkPrecisionVolumeMapper, vtkVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Invoked for every image cast into a window (on the thread that
   * renders): the call data is the cast as JSON text (const char*):
   * interactive, background, image_sample_distance, width, height and
   * sample_fraction_x1000. What a test driving the GUI with real input
   * events observes to see which frames were coarse (pqTestProbe).
   */
  enum
  {
    FrameCastEvent = vtkCommand::UserEvent + 53
  };

  ///@{
  /**
   * Everything that changes a pixel: the stage formats (a named Format, or
   * Precision with the exponent range and subnormals; per-stage precisions
   * and formats), q, s, the opacity unit-distance convention and the
   * renderer profile (vtkPrecisionRenderSettings; declared once in
   * Base/Settings/RenderSettings.h). Each mapper has its own until
   * SetRenderSettings shares one; a change of the settings is a change of
   * the mapper. Checked at render time: bad values are reported, never
   * clamped.
   */
  vtkPrecisionRenderSettings* GetRenderSettings();
  void SetRenderSettings(vtkPrecisionRenderSettings* settings);
  vtkMTimeType GetMTime() override;
  ///@}

  ///@{
  /**
   * Arithmetic back-end: 0 automatic (default; the exact fast kernels where
   * every stage has one, else MPFR), 1 MPFR for every operation, 2 fast
   * (an error if a stage needs MPFR). All give the same bits.
   */
  vtkSetClampMacro(Backend, int, 0, 2);
  vtkGetMacro(Backend, int);
  void SetBackendToAutomatic() { this->SetBackend(0); }
  void SetBackendToMpfr() { this->SetBackend(1); }
  void SetBackendToFast() { this->SetBackend(2); }
  ///@}

  ///@{
  /**
   * Skip samples in blocks whose values provably classify to opacity exactly
   * 0 (default on; the image is bit-identical either way).
   */
  vtkSetMacro(EmptySpaceSkipping, bool);
  vtkGetMacro(EmptySpaceSkipping, bool);
  vtkBooleanMacro(EmptySpaceSkipping, bool);
  ///@}

  ///@{
  /**
   * Let the fast back-end integrate several rays per instruction (AVX2 and
   * FMA processors; default on). The image is bit-identical either way.
   */
  vtkSetMacro(Vectorized, bool);
  vtkGetMacro(Vectorized, bool);
  vtkBooleanMacro(Vectorized, bool);
  ///@}

  ///@{
  /**
   * Stop a ray when accumulated opacity is exactly 1 (bit-identical).
   */
  vtkSetMacro(EarlyRayTermination, bool);
  vtkGetMacro(EarlyRayTermination, bool);
  vtkBooleanMacro(EarlyRayTermination, bool);
  ///@}

  ///@{
  /**
   * Worker threads of this process; 0 (the default) means this MPI rank's
   * share of the node's cores: every hardware thread divided by the number
   * of ranks on this node, at least 1 (see ThreadsForThisRank). Without MPI
   * that is every core. The image does not depend on it.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  /**
   * The threads a render with NumberOfThreads = requested runs on (before
   * the cap at one thread per image row): requested itself when positive;
   * for 0, std::thread::hardware_concurrency() divided by the ranks on this
   * node, at least 1. Ranks per node come from the MPI launcher's
   * environment: OMPI_COMM_WORLD_LOCAL_SIZE (Open MPI), MPI_LOCALNRANKS
   * (MPICH / Hydra), SLURM_NTASKS_PER_NODE (Slurm), in that order; 1 when
   * none is set. So mpiexec -np 4 on a 2-core machine runs 4 x 1 threads,
   * not 4 x 2.
   */
  static int ThreadsForThisRank(int requested);

  ///@{
  /**
   * Pixels per ray in each direction of still frames in a window (1, the
   * default: every pixel, the exact image). ComputeImage ignores it.
   */
  vtkSetClampMacro(ImageSampleDistance, int, 1, 64);
  vtkGetMacro(ImageSampleDistance, int);
  ///@}

  ///@{
  /**
   * Level of detail while interacting, as vtkFixedPointVolumeRayCastMapper
   * does it. A frame is interactive when the render window's desired update
   * rate is at least InteractiveUpdateRate (default 1 frame per second;
   * ParaView asks 5 while the mouse moves and 0.002 for still frames). With
   * AutoAdjustSampleDistances on (default), an interactive frame casts one
   * ray per ImageSampleDistance^2 pixels or fewer, the distance chosen from
   * the seconds per ray of the last casts so that the frame fits the
   * volume's allocated render time, up to MaximumImageSampleDistance
   * (default 16); when even that does not fit, the frame also takes fewer
   * samples per voxel (down to an eighth of SamplesPerVoxel), as
   * vtkFixedPointVolumeRayCastMapper raises its interactive sample
   * distance. Still frames always use ImageSampleDistance: screenshots
   * and GetOutputImage after a still render are the exact image.
   *
   * InteractiveFrameRate (default 10) is the rate interactive frames aim
   * at, or the window's desired rate when that is higher: ParaView asks 5,
   * at which a drag feels sluggish. The frame's time is what remains of
   * 1/rate after the rest of the window's frame (the other props, the
   * swap), measured as the shortest gap between the end of one interactive
   * frame of this mapper and the start of the next over the last 8 frames.
   */
  vtkSetMacro(AutoAdjustSampleDistances, bool);
  vtkGetMacro(AutoAdjustSampleDistances, bool);
  vtkBooleanMacro(AutoAdjustSampleDistances, bool);
  vtkSetClampMacro(MaximumImageSampleDistance, int, 1, 64);
  vtkGetMacro(MaximumImageSampleDistance, int);
  vtkSetMacro(InteractiveUpdateRate, double);
  vtkGetMacro(InteractiveUpdateRate, double);
  vtkSetClampMacro(InteractiveFrameRate, double, 0.01, 1000.0);
  vtkGetMacro(InteractiveFrameRate, double);
  ///@}

  ///@{
  /**
   * Still frames in the background (default off; ParaView's GUI turns it
   * on for the representations it shows). With it on, a still frame in a
   * window whose cast is predicted to take longer than
   * BackgroundStillFrameSeconds (default 0.3), or whose cost is not known
   * yet (new formats, back-end, s or data), is cast on a worker thread at
   * a lower scheduling priority, in levels: a coarse preview sized to one
   * interactive frame (unless the last image drawn already shows the same
   * scene), images of one ray per 8x8 and per 4x4 pixels when the frame is
   * long (over 4 s predicted, or of unknown cost), then the exact image. Render draws the best finished level meanwhile and returns
   * at once; GetStillFrameState says when a level waits to be drawn
   * (render the window again to draw it). Any change (camera, property,
   * data) cancels the work within one tile per thread. Only the exact
   * level becomes the output image and LastStillFrameSeconds: a preview is
   * never an output.
   *
   * WaitForStillFrames (set per render by the ParaView representation while
   * a screenshot is taken) makes the render wait for the exact image.
   */
  vtkSetMacro(BackgroundStillFrames, bool);
  vtkGetMacro(BackgroundStillFrames, bool);
  vtkBooleanMacro(BackgroundStillFrames, bool);
  vtkSetClampMacro(BackgroundStillFrameSeconds, double, 0.0, 1.0e9);
  vtkGetMacro(BackgroundStillFrameSeconds, double);
  vtkSetMacro(WaitForStillFrames, bool);
  vtkGetMacro(WaitForStillFrames, bool);
  ///@}

  /**
   * The background still frame: 0 nothing pending (the last still frame is
   * drawn, or was cancelled), 1 being cast, 2 a finished level waits to be
   * drawn (render the window).
   */
  int GetStillFrameState();
  /** The fraction of the exact level's tiles done (0..1), 1 when none pending. */
  double GetStillFrameProgress();
  /**
   * Stops the background still frame (within one tile per thread); the
   * best level it finished is drawn at the next render, and the same scene
   * is not cast again until something changes.
   */
  void CancelStillFrame();

  /**
   * Renders the volume as seen by the camera into an image of the given size,
   * with no window. Returns false on error (see GetLastError); the output
   * image is then zero and flagged invalid, never stale.
   */
  bool ComputeImage(vtkVolume* volume, vtkCamera* camera, int width, int height);

  ///@{
  /**
   * The lights of ComputeImage's scene when the volume property's Shade is
   * on (in a window: the renderer's). None (the default): the white
   * headlight of intensity 1 that a vtkRenderer makes when it has no light.
   * Directional lights only; a positional one fails the render by name.
   */
  void SetComputeImageLights(vtkLightCollection* lights);
  vtkLightCollection* GetComputeImageLights();
  ///@}

#ifndef __VTK_WRAP__
  /**
   * Polled between image tiles when no render window asks (ComputeImage from
   * a filter): returning true aborts the render. C++ only.
   */
  void SetAbortCallback(std::function<bool()> callback) { this->AbortCallback = std::move(callback); }
#endif

  /**
   * The last image: RGBA doubles, premultiplied, unclamped, point array
   * "RGBA", dimensions width x height x 1.
   */
  vtkImageData* GetOutputImage();

  /**
   * Empty after a successful render, else what went wrong.
   */
  const char* GetLastError() const { return this->LastError.c_str(); }

  ///@{
  /**
   * Statistics of the last render.
   */
  vtkGetMacro(LastRenderSeconds, double);
  vtkGetMacro(LastSamples, long long);
  vtkGetMacro(LastAborted, bool);
  vtkGetMacro(LastSamplesSkipped, long long);
  vtkGetMacro(LastFallbacks, long long);
  vtkGetMacro(LastPrepareSeconds, double);
  // True when the last render reused the previous render's preparation
  // (rounded voxels, empty-space blocks): same data, formats and transfer
  // function.
  vtkGetMacro(LastPreparedFromCache, bool);
  // Pixels of the last image with a NaN or infinite component (the emulated
  // format overflowed); a warning is issued whenever this is not 0.
  vtkGetMacro(LastNonFinitePixels, long long);
  // Threads the last render ran on.
  vtkGetMacro(LastThreads, int);
  // The last frame drawn into a window: interactive (coarse) or still, and
  // its image sample distance.
  vtkGetMacro(LastInteractive, bool);
  vtkGetMacro(LastImageSampleDistance, int);
  // The last render's distance between samples along a ray (world units)
  // and what that is in samples per voxel (the smallest spacing).
  vtkGetMacro(LastSampleDistance, double);
  vtkGetMacro(LastSamplesPerVoxel, double);
  // A still frame's sample distance for this input (world units), and the
  // input's smallest spacing (0 when the spacing is unusable): s per voxel,
  // or for s = 0 VTK's SpacingAdjustedSampleDistance rounded to a float, as
  // VTK's GPU ray caster takes it for a still frame.
  double StillSampleDistance(vtkImageData* input, double* voxel);
  // The same for the mapper's input in samples per voxel (0 without a
  // usable input): the s the study and the advisor take for this view.
  double GetStillSamplesPerVoxel();
  // Seconds of the last exact still frame cast into a window (every pixel;
  // 0 before one): what a frame of this scene costs at these settings.
  vtkGetMacro(LastStillFrameSeconds, double);
  // Images cast into windows since this mapper was made; a frame whose
  // inputs did not change redraws the last image and does not count.
  vtkGetMacro(NumberOfCasts, long long);
  ///@}

  /**
   * The settings of this mapper and of the given volume property that the
   * ray caster does not compute ("Blend Mode Slice: slicing through the
   * volume is not computed yet; Use Cropping: ..."), empty when every one is
   * honoured. A render with any of them fails and draws nothing: an image
   * without them would be another scene's. What is honoured depends on the
   * renderer profile (PrecisionSceneSupport.h: the idealized pipeline
   * computes Shade, every blend mode but Slice, Nearest interpolation,
   * cropping and clipping planes).
   */
  const char* DescribeRefusedSettings(vtkVolumeProperty* property, const char* separator = "; ");

  /**
   * DescribeRefusedSettings' settings and those this mapper draws but the
   * precision study does not render (SupportedSettings::Study: the
   * landscapes, the reference comparison and the advisor's fit take the
   * scene's lighting, blend mode, interpolation and region through
   * vtkPrecisionSceneSettings, so nothing beyond this mapper's own
   * refusals): what Fit and Compare refuse for this scene.
   */
  const char* DescribeStudyRefusals(vtkVolumeProperty* property, const char* separator = "; ");
  /**
   * DescribeRefusedSettings' settings and those the audit does not render
   * (SupportedSettings::Audit: its exact reference and its renderer
   * profiles draw the unlit composite trilinear scene, as yet): what the
   * audit refuses for this scene.
   */
  const char* DescribeAuditRefusals(vtkVolumeProperty* property, const char* separator = "; ");

  ///@{
  /**
   * Settings of the application that holds this mapper which reach neither
   * the mapper nor the volume property as such (ParaView's Use Separate
   * Opacity Array becomes a second component of the rendered array), refused
   * like the mapper's own, before them: named as the application names them.
   */
  void AddHostRefusal(const char* setting, const char* reason);
  void RemoveAllHostRefusals();
  ///@}

  /**
   * The back-end the last render used ("mpfr" or "fast") and the kernel of
   * each stage (0 position .. 4 compositing): native-double, native-float,
   * rounded-double, error-free-double or mpfr.
   */
  const char* GetLastBackend() const { return this->LastBackend.c_str(); }
  const char* GetLastKernel(int stage) const;
  // The vector integrator's lanes in the last render ("8 x float, rounded to
  // p", ...), or "scalar"; and the ray batches (16x16-pixel tiles) it
  // handed to the scalar integrator.
  const char* GetLastLanes() const { return this->LastLanes.c_str(); }
  vtkGetMacro(LastBatchesRedone, long long);
  // Its pows (opacity correction, specular): the lanes that asked for one,
  // and those its vector pow left to the scalar kernel (docs/numerics.md 5.6).
  vtkGetMacro(LastPowLanes, long long);
  vtkGetMacro(LastPowLanesDeclined, long long);

  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow*) override;

protected:
  vtkPrecisionVolumeMapper();
  ~vtkPrecisionVolumeMapper() override;

  vtkSmartPointer<vtkPrecisionRenderSettings> RenderSettings;
  vtkSmartPointer<vtkLightCollection> ComputeImageLights;
  double LastStillFrameSeconds = 0.0;
  bool EarlyRayTermination = true;
  int NumberOfThreads = 0;
  int ImageSampleDistance = 1;
  bool AutoAdjustSampleDistances = true;
  int MaximumImageSampleDistance = 16;
  double InteractiveUpdateRate = 1.0;
  double InteractiveFrameRate = 10.0;
  bool LastInteractive = false;
  int LastImageSampleDistance = 1;
  double LastSampleDistance = 0.0;
  double LastSamplesPerVoxel = 0.0;
  bool BackgroundStillFrames = false;
  double BackgroundStillFrameSeconds = 0.3;
  bool WaitForStillFrames = false;
  long long NumberOfCasts = 0;
  int Backend = 0;
  bool EmptySpaceSkipping = true;
  bool Vectorized = true;
  std::function<bool()> AbortCallback;
  std::string LastLanes = "scalar";
  long long LastBatchesRedone = 0;
  long long LastPowLanes = 0;
  long long LastPowLanesDeclined = 0;

  std::string LastError;
  std::string LastBackend;
  std::string LastKernels[5];
  long long LastSamplesSkipped = 0;
  long long LastFallbacks = 0;
  double LastPrepareSeconds = 0.0;
  bool LastPreparedFromCache = false;
  long long LastNonFinitePixels = 0;
  int LastThreads = 0;
  double LastRenderSeconds = 0.0;
  long long LastSamples = 0;
  bool LastAborted = false;

private:
  vtkPrecisionVolumeMapper(const vtkPrecisionVolumeMapper&) = delete;
  void operator=(const vtkPrecisionVolumeMapper&) = delete;

  bool Fail(const std::string& message);
  bool PrepareVolume();
  bool RenderInternal(vtkVolume* vol, vtkCamera* camera, int width, int height,
    vtkRenderer* renForAbort);

  // The phases of RenderInternal, in order; each returns false after Fail.
  // RenderInputs (vtkPrecisionVolumeMapperInternals.h) carries what they
  // build for the job.
  struct RenderInputs;
  static vtkDoubleArray* ResetImage(vtkImageData* image, int width, int height);
  bool GatherInputs(
    vtkVolume* vol, vtkCamera* camera, vtkRenderer* ren, int width, int height, RenderInputs& inputs);
  bool CheckRequest(vtkVolume* vol, vtkCamera* camera, int width, int height);
  bool CheckSceneSettings(vtkVolume* vol);
  // The host's refusals and then FindRefusals' (PrecisionSceneSupport.h).
  std::vector<std::pair<std::string, std::string>> HostRefusals;
  std::string RefusedSettingsText;
  std::string StudyRefusalsText;
  std::string AuditRefusalsText;
  // The failure last reported to VTK's output window (Fail reports each
  // once until a scene is accepted again).
  std::string ReportedError;
  bool ConvertStageFormats(RenderInputs& inputs);
  bool ConvertVolumeProperty(vtkVolumeProperty* property, RenderInputs& inputs);
  bool ConvertBlendMode(vtkVolumeProperty* property, RenderInputs& inputs);
  bool ComputeGeometry(vtkVolume* vol, vtkCamera* camera, RenderInputs& inputs);

  bool ConvertLighting(vtkVolumeProperty* property, vtkRenderer* ren, RenderInputs& inputs);
  // Clipping planes and cropping as the sample region (pdvr::SampleRegion),
  // in the index space of ComputeGeometry.
  bool ConvertSampleRegion(RenderInputs& inputs);
  bool RunRenderJob(RenderInputs& inputs, int width, int height, vtkRenderer* renForAbort,
    vtkDoubleArray* rgba);
  // The Last* statistics of a finished cast (this thread or the worker's).
  void ApplyStatistics(const pdvr::RenderStatistics& stats);

  // Render's phases (vtkPrecisionVolumeMapperFrames.cxx), over the frame
  // planner, the background caster and the display cache: the plan, the
  // inputs at its size and sampling, casting here or on the worker (which
  // levels), installing what the worker finished, and drawing.
  bool GatherPlannedInputs(vtkVolume* vol, vtkRenderer* ren, const pdvr::vtkglue::FramePlan& plan,
    RenderInputs& inputs);
  void RenderPlannedFrame(vtkRenderer* ren, vtkVolume* vol, const pdvr::vtkglue::FramePlan& plan);
  bool CastFrame(RenderInputs& inputs, const pdvr::vtkglue::FramePlan& plan, vtkRenderer* ren,
    const std::string& key);
  bool CastInBackground(vtkVolume* vol, vtkRenderer* ren, const RenderInputs& inputs,
    const pdvr::vtkglue::FramePlan& plan, const std::string& key);
  void InstallBackgroundLevels();
  void RecordCast(const pdvr::vtkglue::FramePlan& plan);
  std::string FrameKeyOf(const RenderInputs& inputs, const pdvr::vtkglue::FramePlan& plan) const;
  std::string SceneKeyOf(const RenderInputs& inputs) const;
  std::string CostKeyOf(vtkVolume* vol) const;
  pdvr::vtkglue::LevelOfDetail LevelOfDetailSettings() const;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
