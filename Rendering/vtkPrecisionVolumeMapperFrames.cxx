// vtkPrecisionVolumeMapper in a render window: which image a frame casts
// (the tile's size, interactive or still, the image sample distance),
// whether the last image can be drawn again, and drawing it.
#include "vtkPrecisionVolumeMapper.h"
#include "vtkPrecisionVolumeMapperInternals.h"
#include "vtkPrecisionRenderSettings.h"

#include "vtkCamera.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace
{
// Everything a cast image's bits depend on, as bytes: the stage formats,
// the opacity correction and early termination, the transfer functions,
// the grid, the camera, the image size and the voxels' version. A frame
// whose key equals the last one's draws the last image again. Values, not
// modification times: ParaView touches the camera (clipping range) and the
// volume property on every render without changing what is cast.
class FrameKeyWriter
{
public:
  template <class T>
  void Add(const T& v)
  {
    this->Text.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void Add(const std::string& v)
  {
    this->Add(v.size());
    this->Text.append(v);
  }
  void Add(const std::vector<double>& v)
  {
    this->Add(v.size());
    this->Text.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
  }
  void Add(const pdvr::PiecewiseLinear& f)
  {
    this->Add(f.X);
    this->Add(f.Y);
  }
  std::string Text;
};

// Casts with fewer rays do not update the measured cost of a ray.
constexpr double MinimumRaysForCost = 16384.0;

}

namespace
{
void AddFormats(FrameKeyWriter& key, const pdvr::StageFormats& formats)
{
  for (const pdvr::NumberFormat& f : formats.Formats)
  {
    key.Add(f.Precision);
    key.Add(f.EMin);
    key.Add(f.EMax);
    key.Add(f.Subnormals);
  }
}

// What a scene is independent of how it is sampled: the stage formats, the
// transfer functions, the grid, the camera and the voxels' version.
void AddScene(FrameKeyWriter& key, const pdvr::IntegrationSettings& s,
  const pdvr::TransferFunctions& functions, const pdvr::GridGeometry& g, const pdvr::CameraModel& c,
  unsigned long long valuesVersion)
{
  AddFormats(key, s.Formats);
  key.Add(functions.Opacity);
  key.Add(functions.Colour.size());
  for (const pdvr::PiecewiseLinear& f : functions.Colour)
  {
    key.Add(f);
  }
  key.Add(g.Dimensions);
  key.Add(g.WorldToIndex);
  key.Add(c.Position);
  key.Add(c.FocalPoint);
  key.Add(c.ViewUp);
  key.Add(c.ViewAngleDegrees);
  key.Add(c.Parallel);
  key.Add(c.ParallelScale);
  key.Add(c.WindowCenter);
  key.Add(valuesVersion);
}
} // namespace

std::string vtkPrecisionVolumeMapper::FrameKeyOf(const RenderInputs& inputs, const FramePlan& plan) const
{
  FrameKeyWriter key;
  const pdvr::IntegrationSettings& s = inputs.Settings;
  AddScene(key, s, inputs.Functions, inputs.Grid, inputs.Camera, this->Internal->ValuesVersion);
  key.Add(s.CorrectionNumerator);
  key.Add(s.CorrectionDenominator);
  key.Add(s.EarlyTermination);
  key.Add(s.EmptySpaceSkipping);
  key.Add(s.Arithmetic);
  key.Add(s.Vectorized);
  key.Add(inputs.Grid.StepWorld);
  key.Add(inputs.Camera.Aspect);
  key.Add(plan.ImageSize);
  key.Add(std::string(this->RenderSettings->GetRendererProfile()));
  key.Add(std::string(this->RenderSettings->GetRendererProfileSettings()));
  return key.Text;
}

std::string vtkPrecisionVolumeMapper::SceneKeyOf(const RenderInputs& inputs) const
{
  FrameKeyWriter key;
  AddScene(key, inputs.Settings, inputs.Functions, inputs.Grid, inputs.Camera, this->Internal->ValuesVersion);
  return key.Text;
}

// What the cost of a ray depends on most: the formats and back-end, the
// sampling rate and the opacity correction's convention (a square root or
// a power), the number of colour channels and the data's dimensions. From the
// properties, so that every frame of a scene has the same key whatever its
// plan; not the camera or the transfer functions' nodes, which change
// while a user edits them.
std::string vtkPrecisionVolumeMapper::CostKeyOf(vtkVolume* vol) const
{
  FrameKeyWriter key;
  pdvr::StageFormats formats;
  if (pdvr::ResolveStageFormats(this->RenderSettings->GetValue(), &formats).empty())
  {
    AddFormats(key, formats);
  }
  key.Add(this->Backend);
  key.Add(this->Vectorized);
  key.Add(this->EmptySpaceSkipping);
  key.Add(this->RenderSettings->GetSamplesPerVoxel());
  key.Add(this->RenderSettings->GetVoxelOpacityUnitDistance());
  key.Add(vol && vol->GetProperty() ? vol->GetProperty()->GetColorChannels(0) : 0);
  int dims[3] = { 0, 0, 0 };
  if (vtkImageData* image = vtkImageData::SafeDownCast(const_cast<vtkPrecisionVolumeMapper*>(this)->GetInput()))
  {
    image->GetDimensions(dims);
  }
  key.Add(dims);
  return key.Text;
}

namespace
{
double NowSeconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The shortest of the recorded gaps between interactive frames: the time
// the rest of the window's frame takes (a slow mouse only lengthens gaps).
double FrameOverhead(const double* gaps, int count)
{
  double shortest = 0.0;
  for (int i = 0; i < std::min(count, 8); ++i)
  {
    shortest = i == 0 ? gaps[i] : std::min(shortest, gaps[i]);
  }
  return shortest;
}
} // namespace

void vtkPrecisionVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  Internals& in = *this->Internal;
  const double start = NowSeconds();
  FramePlan plan;
  if (!this->PlanFrame(ren, vol, plan))
  {
    return;
  }
  // Between two interactive frames of a drag the window did the rest of
  // its frame (PlanFrame takes it off the next frame's time).
  if (plan.Interactive && in.LastRenderWasInteractive && in.LastRenderEnd > 0.0)
  {
    const double gap = start - in.LastRenderEnd;
    if (gap >= 0.0 && gap < 1.0)
    {
      in.OverheadGaps[in.OverheadGapCount++ % 8] = gap;
    }
  }
  this->RenderPlannedFrame(ren, vol, plan);
  in.LastRenderWasInteractive = plan.Interactive;
  in.LastRenderEnd = NowSeconds();
}

// The inputs of a planned frame: a coarse image whose size does not divide
// the view's keeps the view's aspect (at distance 1 the image is the view,
// its bits as ComputeImage's); a frame may take fewer samples per voxel.
bool vtkPrecisionVolumeMapper::GatherPlannedInputs(
  vtkVolume* vol, vtkCamera* camera, const FramePlan& plan, RenderInputs& inputs)
{
  inputs.ViewAspect =
    plan.ImageSampleDistance > 1 ? static_cast<double>(plan.ViewSize[0]) / plan.ViewSize[1] : 0.0;
  if (plan.SampleFraction < 1.0)
  {
    inputs.SamplesPerVoxel = this->RenderSettings->GetSamplesPerVoxel() * plan.SampleFraction;
  }
  return this->GatherInputs(vol, camera, plan.ImageSize[0], plan.ImageSize[1], inputs);
}

void vtkPrecisionVolumeMapper::RenderPlannedFrame(vtkRenderer* ren, vtkVolume* vol, const FramePlan& plan)
{
  Internals& in = *this->Internal;
  RenderInputs inputs;
  if (!this->GatherPlannedInputs(vol, ren->GetActiveCamera(), plan, inputs))
  {
    this->StopBackgroundFrame();
    in.FrameKey.clear();
    in.Display.clear(); // the error is reported; nothing stale is drawn
    return;
  }
  this->InstallBackgroundLevels();
  const std::string key = this->FrameKeyOf(inputs, plan);
  if (key != in.FrameKey && !this->CastInBackground(vol, ren->GetActiveCamera(), inputs, plan, key))
  {
    if (this->CastFrame(inputs, plan, ren))
    {
      in.FrameKey = key;
      if (!plan.Interactive && plan.ImageSampleDistance == 1)
      {
        this->LastStillFrameSeconds = this->LastRenderSeconds;
      }
    }
    else if (!this->LastAborted)
    {
      in.FrameKey.clear();
      in.Display.clear();
      return;
    }
    // Aborted: the previous image stays and is drawn; never half an image.
  }
  if (!in.Display.empty())
  {
    this->DrawImage(ren, vol);
  }
}

bool vtkPrecisionVolumeMapper::PlanFrame(vtkRenderer* ren, vtkVolume* vol, FramePlan& plan)
{
  // The part of the renderer's viewport in the window's current tile: a
  // screenshot larger than the view renders tile by tile, each with its own
  // camera window centre and view angle (vtkWindowToImageFilter).
  int lowerLeft[2];
  ren->GetTiledSizeAndOrigin(&plan.ViewSize[0], &plan.ViewSize[1], lowerLeft, lowerLeft + 1);
  if (plan.ViewSize[0] < 1 || plan.ViewSize[1] < 1)
  {
    return false;
  }
  // The measured costs hold for the settings they were measured with.
  Internals& in = *this->Internal;
  const std::string costKey = this->CostKeyOf(vol);
  if (costKey != in.CostKey)
  {
    in.CostKey = costKey;
    in.SecondsPerRay = 0.0;
    in.LastInteractiveSeconds = 0.0;
  }
  vtkRenderWindow* win = ren->GetRenderWindow();
  const double rate = win ? win->GetDesiredUpdateRate() : 0.0;
  plan.Interactive = this->AutoAdjustSampleDistances && rate > 0.0 && rate >= this->InteractiveUpdateRate;
  int distance = this->ImageSampleDistance;
  if (plan.Interactive)
  {
    // The frame's time: one frame at the target rate (InteractiveFrameRate
    // or the window's, the higher) less the rest of the window's frame, at
    // most what the renderer allocated to this volume, at least a quarter
    // of a frame; over the measured cost of a ray.
    const double frame = 1.0 / std::max(rate, this->InteractiveFrameRate);
    double budget = std::max(frame - FrameOverhead(in.OverheadGaps, in.OverheadGapCount), 0.25 * frame);
    const double allocated = vol->GetAllocatedRenderTime();
    if (allocated > 0.0 && allocated < budget)
    {
      budget = allocated;
    }
    FramePlan coarse = plan;
    if (in.LastInteractiveSeconds > 0.0 && in.LastInteractiveView[0] == plan.ViewSize[0] &&
      in.LastInteractiveView[1] == plan.ViewSize[1])
    {
      // During a drag: the last interactive frame's cost scaled to the
      // budget (a frame's cost is about proportional to its rays times its
      // samples), at most a factor 2 per frame each way.
      // A frame that fits and uses most of the budget keeps its distance:
      // a frame's cost jumps between neighbouring distances (tiles,
      // threads), and chasing the budget exactly would alternate them.
      const double ratio = std::min(4.0, std::max(0.25, in.LastInteractiveSeconds / budget));
      this->CoarsenTo(in.LastInteractiveDistance * (ratio >= 0.6 && ratio <= 1.0 ? 1.0 : std::sqrt(ratio)), coarse);
    }
    else
    {
      this->PlanCoarseFrame(budget, coarse);
    }
    plan.SampleFraction = coarse.SampleFraction;
    distance = std::max(distance, coarse.ImageSampleDistance);
  }
  plan.ImageSampleDistance = std::max(distance, 1);
  SizeImage(plan);
  return true;
}

// The image of a plan at its distance: one ray per distance^2 pixels.
void vtkPrecisionVolumeMapper::SizeImage(FramePlan& plan)
{
  for (int k = 0; k < 2; ++k)
  {
    plan.ImageSize[k] = std::max(1, (plan.ViewSize[k] + plan.ImageSampleDistance - 1) / plan.ImageSampleDistance);
  }
}

// A coarse frame at an effective distance (pixels per ray in each
// direction, over the square root of the share of samples): up to
// MaximumImageSampleDistance, beyond which it takes fewer samples along each
// ray (a ray's cost is about proportional to them), down to an eighth, as
// VTK's CPU mapper raises its interactive sample distance.
void vtkPrecisionVolumeMapper::CoarsenTo(double wanted, FramePlan& plan) const
{
  const int maximum = std::max(this->MaximumImageSampleDistance, 1);
  plan.ImageSampleDistance = std::min(std::max(static_cast<int>(std::ceil(wanted)), 1), maximum);
  plan.SampleFraction = 1.0;
  if (wanted > maximum)
  {
    const double m = static_cast<double>(maximum);
    plan.SampleFraction = std::max(0.125, (m * m) / (wanted * wanted));
  }
  SizeImage(plan);
}

// The coarsest frame that fits a time, from the measured cost of a ray for
// these settings; when it is not known (the first frame, another format or
// back-end) the coarsest frame there is, an eighth of the samples at the
// largest distance.
void vtkPrecisionVolumeMapper::PlanCoarseFrame(double seconds, FramePlan& plan) const
{
  const double secondsPerRay = this->Internal->SecondsPerRay;
  if (!(secondsPerRay > 0.0))
  {
    this->CoarsenTo(1.0e9, plan);
    return;
  }
  const double pixels = static_cast<double>(plan.ViewSize[0]) * plan.ViewSize[1];
  const double rays = std::max(1.0, seconds / secondsPerRay);
  this->CoarsenTo(std::sqrt(pixels / rays), plan);
}

bool vtkPrecisionVolumeMapper::CastFrame(RenderInputs& inputs, const FramePlan& plan, vtkRenderer* ren)
{
  Internals& in = *this->Internal;
  this->StopBackgroundFrame(); // one cast at a time uses the preparation cache
  const int w = plan.ImageSize[0], h = plan.ImageSize[1];
  vtkDoubleArray* rgba = ResetImage(in.Scratch, w, h);
  if (!this->RunRenderJob(inputs, w, h, ren, rgba))
  {
    return false;
  }
  // The complete image becomes the output (ResetImage gives the scratch
  // image a new array next time, so the two never share one).
  in.Output->ShallowCopy(in.Scratch);
  in.Output->Modified();
  this->RecordCast(plan, w, h);
  this->UpdateDisplayImage(in.Output);
  in.DisplaySceneKey = this->SceneKeyOf(inputs);
  vtkPrecisionVolumeMapperFrameLog::LogFrame(plan.Interactive, false, plan.ImageSampleDistance, w, h, plan.SampleFraction);
  return true;
}

// A cast's bookkeeping: the count, what the window drew last, and the cost
// of a ray, from casts large enough that a frame's fixed cost (threads,
// tiles, the display copy) is small beside it: counted from the coarse
// frames of a drag, that fixed cost made rays look dearer with every frame
// and the distance climb to the maximum.
void vtkPrecisionVolumeMapper::RecordCast(const FramePlan& plan, int w, int h)
{
  Internals& in = *this->Internal;
  ++this->NumberOfCasts;
  this->LastInteractive = plan.Interactive;
  this->LastImageSampleDistance = plan.ImageSampleDistance;
  const double castSeconds = this->LastRenderSeconds - this->LastPrepareSeconds;
  if (plan.Interactive)
  {
    in.LastInteractiveView[0] = plan.ViewSize[0];
    in.LastInteractiveView[1] = plan.ViewSize[1];
    in.LastInteractiveDistance = plan.ImageSampleDistance / std::sqrt(plan.SampleFraction);
    in.LastInteractiveSeconds = this->LastRenderSeconds;
  }
  // Rays of an image with fewer samples cost less: scaled to all of them.
  if (castSeconds > 0.0 && static_cast<double>(w) * h >= MinimumRaysForCost)
  {
    const double perRay = castSeconds / (static_cast<double>(w) * h) / plan.SampleFraction;
    in.SecondsPerRay = in.SecondsPerRay > 0.0 ? 0.5 * (in.SecondsPerRay + perRay) : perRay;
  }
}

// 8-bit copy for display only; the double image keeps full precision.
void vtkPrecisionVolumeMapper::UpdateDisplayImage(vtkImageData* image)
{
  Internals& in = *this->Internal;
  int dims[3];
  image->GetDimensions(dims);
  const double* src = vtkDoubleArray::SafeDownCast(image->GetPointData()->GetScalars())->GetPointer(0);
  in.Display.resize(static_cast<size_t>(dims[0]) * dims[1] * 4);
  for (size_t i = 0; i < in.Display.size(); ++i)
  {
    const double v = std::min(1.0, std::max(0.0, src[i]));
    in.Display[i] = static_cast<unsigned char>(std::lround(v * 255.0));
  }
  in.DisplaySize[0] = dims[0];
  in.DisplaySize[1] = dims[1];
  ++in.DisplayVersion;
}

// The image over the renderer's (tiled) viewport, blended premultiplied.
void vtkPrecisionVolumeMapper::DrawImage(vtkRenderer* ren, vtkVolume* vol)
{
  Internals& in = *this->Internal;
  in.Screen.Draw(ren, vol, in.DisplaySize[0], in.DisplaySize[1], in.Display.data(), in.DisplayVersion);
}

// With PDVR_FRAME_LOG set (GUI tests), one line per cast image: whether it
// was interactive, its image sample distance and size. The GUI's own
// process is the only place a test driving it with real input events can
// see which frames were coarse.
void vtkPrecisionVolumeMapperFrameLog::LogFrame(bool interactive, bool background, int distance, int width, int height, double sampleFraction)
{
  const char* path = std::getenv("PDVR_FRAME_LOG");
  if (!path || !*path)
  {
    return;
  }
  if (FILE* f = std::fopen(path, "a"))
  {
    std::fprintf(f,
      "{\"interactive\": %s, \"background\": %s, \"image_sample_distance\": %d, \"width\": %d, "
      "\"height\": %d, \"sample_fraction_x1000\": %d}\n",
      interactive ? "true" : "false", background ? "true" : "false", distance, width, height, static_cast<int>(std::lround(1000 * sampleFraction)));
    std::fclose(f);
  }
}
