#include "PrecisionFramePlanner.h"

#include <algorithm>
#include <cmath>

namespace pdvr
{
namespace vtkglue
{
namespace
{
// Casts with fewer rays do not update the measured cost of a ray: a
// frame's fixed cost (threads, tiles, the display copy) is large beside
// them, and counted from the coarse frames of a drag it made rays look
// dearer with every frame and the distance climb to the maximum.
constexpr double MinimumRaysForCost = 16384.0;
} // namespace

void FramePlan::SizeImage()
{
  for (int k = 0; k < 2; ++k)
  {
    this->ImageSize[k] = std::max(1, (this->ViewSize[k] + this->ImageSampleDistance - 1) / this->ImageSampleDistance);
  }
}

void FramePlanner::UseCostKey(const std::string& key)
{
  if (key != this->CostKey)
  {
    this->CostKey = key;
    this->MeasuredSecondsPerRay = 0.0;
    this->LastInteractiveSeconds = 0.0;
  }
}

// The shortest of the recorded gaps between interactive frames: the time
// the rest of the window's frame takes (a slow mouse only lengthens gaps).
double FramePlanner::FrameOverhead() const
{
  double shortest = 0.0;
  for (int i = 0; i < std::min(this->OverheadGapCount, 8); ++i)
  {
    shortest = i == 0 ? this->OverheadGaps[i] : std::min(shortest, this->OverheadGaps[i]);
  }
  return shortest;
}

FramePlan FramePlanner::Plan(
  const int viewSize[2], double rate, double allocated, const LevelOfDetail& lod) const
{
  FramePlan plan;
  plan.ViewSize[0] = viewSize[0];
  plan.ViewSize[1] = viewSize[1];
  plan.Interactive = lod.AutoAdjustSampleDistances && rate > 0.0 && rate >= lod.InteractiveUpdateRate;
  int distance = lod.ImageSampleDistance;
  if (plan.Interactive)
  {
    // The frame's time: one frame at the target rate (InteractiveFrameRate
    // or the window's, the higher) less the rest of the window's frame, at
    // most what the renderer allocated to this volume, at least a quarter
    // of a frame; over the measured cost of a ray.
    const double frame = 1.0 / std::max(rate, lod.InteractiveFrameRate);
    double budget = std::max(frame - this->FrameOverhead(), 0.25 * frame);
    if (allocated > 0.0 && allocated < budget)
    {
      budget = allocated;
    }
    FramePlan coarse = plan;
    if (this->LastInteractiveSeconds > 0.0 && this->LastInteractiveView[0] == plan.ViewSize[0] &&
      this->LastInteractiveView[1] == plan.ViewSize[1])
    {
      // During a drag: the last interactive frame's cost scaled to the
      // budget (a frame's cost is about proportional to its rays times its
      // samples), at most a factor 2 per frame each way. A frame that fits
      // and uses most of the budget keeps its distance: a frame's cost
      // jumps between neighbouring distances (tiles, threads), and chasing
      // the budget exactly would alternate them.
      const double ratio = std::min(4.0, std::max(0.25, this->LastInteractiveSeconds / budget));
      CoarsenTo(this->LastInteractiveDistance * (ratio >= 0.6 && ratio <= 1.0 ? 1.0 : std::sqrt(ratio)),
        lod.MaximumImageSampleDistance, coarse);
    }
    else
    {
      this->PlanCoarse(budget, lod.MaximumImageSampleDistance, coarse);
    }
    plan.SampleFraction = coarse.SampleFraction;
    distance = std::max(distance, coarse.ImageSampleDistance);
  }
  plan.ImageSampleDistance = std::max(distance, 1);
  plan.SizeImage();
  return plan;
}

// Beyond the maximum distance a frame takes fewer samples along each ray
// (a ray's cost is about proportional to them), down to an eighth, as VTK's
// CPU mapper raises its interactive sample distance.
void FramePlanner::CoarsenTo(double wanted, int maximum, FramePlan& plan)
{
  maximum = std::max(maximum, 1);
  plan.ImageSampleDistance = std::min(std::max(static_cast<int>(std::ceil(wanted)), 1), maximum);
  plan.SampleFraction = 1.0;
  if (wanted > maximum)
  {
    const double m = static_cast<double>(maximum);
    plan.SampleFraction = std::max(0.125, (m * m) / (wanted * wanted));
  }
  plan.SizeImage();
}

void FramePlanner::PlanCoarse(double seconds, int maximum, FramePlan& plan) const
{
  if (!(this->MeasuredSecondsPerRay > 0.0))
  {
    CoarsenTo(1.0e9, maximum, plan);
    return;
  }
  const double pixels = static_cast<double>(plan.ViewSize[0]) * plan.ViewSize[1];
  const double rays = std::max(1.0, seconds / this->MeasuredSecondsPerRay);
  CoarsenTo(std::sqrt(pixels / rays), maximum, plan);
}

void FramePlanner::StartRender(double now, bool interactive)
{
  if (interactive && this->LastRenderWasInteractive && this->LastRenderEnd > 0.0)
  {
    const double gap = now - this->LastRenderEnd;
    if (gap >= 0.0 && gap < 1.0)
    {
      this->OverheadGaps[this->OverheadGapCount++ % 8] = gap;
    }
  }
}

void FramePlanner::EndRender(double now, bool interactive)
{
  this->LastRenderWasInteractive = interactive;
  this->LastRenderEnd = now;
}

void FramePlanner::RecordCast(const FramePlan& plan, double seconds, double prepareSeconds)
{
  const double rays = static_cast<double>(plan.ImageSize[0]) * plan.ImageSize[1];
  if (plan.Interactive)
  {
    this->LastInteractiveView[0] = plan.ViewSize[0];
    this->LastInteractiveView[1] = plan.ViewSize[1];
    this->LastInteractiveDistance = plan.ImageSampleDistance / std::sqrt(plan.SampleFraction);
    this->LastInteractiveSeconds = seconds;
  }
  // Rays of an image with fewer samples cost less: scaled to all of them.
  const double castSeconds = seconds - prepareSeconds;
  if (castSeconds > 0.0 && rays >= MinimumRaysForCost)
  {
    const double perRay = castSeconds / rays / plan.SampleFraction;
    this->MeasuredSecondsPerRay =
      this->MeasuredSecondsPerRay > 0.0 ? 0.5 * (this->MeasuredSecondsPerRay + perRay) : perRay;
  }
}

} // namespace vtkglue
} // namespace pdvr
