// Private to vtkPrecisionVolumeMapper: which image a frame in a render
// window casts (level of detail, as vtkFixedPointVolumeRayCastMapper does
// it) from the measured cost of a ray: the view's (tile's) size, whether the
// frame is interactive, its image sample distance and share of samples.
// It owns the costs it measured and forgets them when what they were
// measured for (formats, back-end, s, data size) changes.
#pragma once

#include <string>

namespace pdvr
{
namespace vtkglue
{

// How one frame is cast.
struct FramePlan
{
  int ViewSize[2] = { 0, 0 };
  int ImageSampleDistance = 1;
  int ImageSize[2] = { 0, 0 };
  bool Interactive = false;
  // The share of the samples per voxel an interactive frame takes when even
  // the largest image sample distance would not fit its time (1: all).
  double SampleFraction = 1.0;

  // Rays one per ImageSampleDistance^2 pixels: the image of the view.
  void SizeImage();
};

// The mapper's level-of-detail settings (vtkPrecisionVolumeMapper's
// properties of the same names).
struct LevelOfDetail
{
  bool AutoAdjustSampleDistances = true;
  int ImageSampleDistance = 1;
  int MaximumImageSampleDistance = 16;
  double InteractiveUpdateRate = 1.0;
  double InteractiveFrameRate = 10.0;
};

class FramePlanner
{
public:
  // Forgets the measured costs when key differs from the last one's.
  void UseCostKey(const std::string& key);

  // The plan of a frame of a view of viewSize pixels when the window asks
  // for desiredRate frames per second and the renderer allocated
  // allocatedSeconds (0: none) to the volume.
  FramePlan Plan(const int viewSize[2], double desiredRate, double allocatedSeconds, const LevelOfDetail& lod) const;

  // A coarse frame at an effective distance (pixels per ray in each
  // direction, over the square root of the share of samples): up to
  // maximum, beyond which it takes fewer samples (down to an eighth).
  static void CoarsenTo(double wanted, int maximum, FramePlan& plan);
  // The coarsest frame that fits seconds by the measured cost of a ray
  // (the coarsest there is when that is not known yet).
  void PlanCoarse(double seconds, int maximum, FramePlan& plan) const;

  // The render of a frame starts and ends (now, in seconds): between two
  // interactive frames of a drag the window did the rest of its frame,
  // which the next interactive frame's time leaves to it.
  void StartRender(double now, bool interactive);
  void EndRender(double now, bool interactive);

  // A cast of plan's image took seconds (prepareSeconds of them preparing).
  void RecordCast(const FramePlan& plan, double seconds, double prepareSeconds);

  // Seconds per ray of the last casts for the current cost key (preparation
  // left out); 0 when not known.
  double SecondsPerRay() const { return this->MeasuredSecondsPerRay; }

private:
  double FrameOverhead() const;

  std::string CostKey;
  double MeasuredSecondsPerRay = 0.0;
  // The last interactive cast, for the next one's distance (feedback: a
  // sparse ray costs more than a ray of a full image, up to 2x at distance
  // 16, so the still frames' cost per ray alone makes drags too slow).
  int LastInteractiveView[2] = { 0, 0 };
  double LastInteractiveDistance = 0.0;
  double LastInteractiveSeconds = 0.0;
  double LastRenderEnd = -1.0;
  bool LastRenderWasInteractive = false;
  double OverheadGaps[8] = { 0, 0, 0, 0, 0, 0, 0, 0 };
  int OverheadGapCount = 0;
};

} // namespace vtkglue
} // namespace pdvr
