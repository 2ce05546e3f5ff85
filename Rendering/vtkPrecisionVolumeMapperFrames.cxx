// vtkPrecisionVolumeMapper in a render window: the frame's plan (the frame
// planner), whether the last image can be drawn again (the display cache),
// whether the frame is cast here or on the background caster and in which
// levels, installing what the worker finished, and drawing.
#include "vtkPrecisionVolumeMapper.h"
#include "vtkPrecisionRenderSettings.h"
#include "vtkPrecisionVolumeMapperInternals.h"

#include "NumberText.h"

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
  key.Add(s.Interpolation);
  key.Add(s.Blend);
  key.Add(s.IsoValues);
  key.Add(s.NormalizationRange);
  key.Add(s.AverageRange);
  const pdvr::LightingSettings& l = s.Lighting;
  key.Add(l.Shade);
  if (l.Shade)
  {
    key.Add(l.Ambient);
    key.Add(l.Diffuse);
    key.Add(l.Specular);
    key.Add(l.SpecularPower);
    key.Add(l.TwoSided);
    key.Add(l.Headlight);
    key.Add(l.Lights.size());
    for (const pdvr::SceneLight& light : l.Lights)
    {
      key.Add(light.Direction);
      key.Add(light.Ambient);
      key.Add(light.Diffuse);
      key.Add(light.Specular);
    }
  }
  std::vector<double> region;
  s.Region.AppendKey(&region);
  key.Add(region);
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

std::string vtkPrecisionVolumeMapper::FrameKeyOf(
  const RenderInputs& inputs, const pdvr::vtkglue::FramePlan& plan) const
{
  FrameKeyWriter key;
  const pdvr::IntegrationSettings& s = inputs.Cast.Settings;
  AddScene(key, s, inputs.Cast.Functions, inputs.Cast.Grid, inputs.Cast.Camera, this->Internal->ValuesVersion);
  key.Add(s.CorrectionNumerator);
  key.Add(s.CorrectionDenominator);
  key.Add(s.EarlyTermination);
  key.Add(s.EmptySpaceSkipping);
  key.Add(s.Arithmetic);
  key.Add(s.Vectorized);
  key.Add(inputs.Cast.Grid.StepWorld);
  key.Add(inputs.Cast.Camera.Aspect);
  key.Add(plan.ImageSize);
  key.Add(std::string(this->RenderSettings->GetRendererProfile()));
  key.Add(std::string(this->RenderSettings->GetRendererProfileSettings()));
  return key.Text;
}

std::string vtkPrecisionVolumeMapper::SceneKeyOf(const RenderInputs& inputs) const
{
  FrameKeyWriter key;
  AddScene(key, inputs.Cast.Settings, inputs.Cast.Functions, inputs.Cast.Grid, inputs.Cast.Camera,
    this->Internal->ValuesVersion);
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
using pdvr::vtkglue::BackgroundCaster;
using pdvr::vtkglue::FramePlan;
using pdvr::vtkglue::FramePlanner;

double NowSeconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Intermediate background levels when the exact frame is predicted to take
// longer than this (or its cost is not known).
constexpr double IntermediateAfterSeconds = 4.0;
} // namespace

pdvr::vtkglue::LevelOfDetail vtkPrecisionVolumeMapper::LevelOfDetailSettings() const
{
  pdvr::vtkglue::LevelOfDetail lod;
  lod.AutoAdjustSampleDistances = this->AutoAdjustSampleDistances;
  lod.ImageSampleDistance = this->ImageSampleDistance;
  lod.MaximumImageSampleDistance = this->MaximumImageSampleDistance;
  lod.InteractiveUpdateRate = this->InteractiveUpdateRate;
  lod.InteractiveFrameRate = this->InteractiveFrameRate;
  return lod;
}

void vtkPrecisionVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  Internals& in = *this->Internal;
  const double start = NowSeconds();
  // The part of the renderer's viewport in the window's current tile: a
  // screenshot larger than the view renders tile by tile, each with its own
  // camera window centre and view angle (vtkWindowToImageFilter).
  int view[2], lowerLeft[2];
  ren->GetTiledSizeAndOrigin(&view[0], &view[1], lowerLeft, lowerLeft + 1);
  if (view[0] < 1 || view[1] < 1)
  {
    return;
  }
  // The measured costs hold for the settings they were measured with.
  in.Planner.UseCostKey(this->CostKeyOf(vol));
  vtkRenderWindow* win = ren->GetRenderWindow();
  const FramePlan plan = in.Planner.Plan(
    view, win ? win->GetDesiredUpdateRate() : 0.0, vol->GetAllocatedRenderTime(), this->LevelOfDetailSettings());
  in.Planner.StartRender(start, plan.Interactive);
  this->RenderPlannedFrame(ren, vol, plan);
  in.Planner.EndRender(NowSeconds(), plan.Interactive);
}

// The inputs of a planned frame: a coarse image whose size does not divide
// the view's keeps the view's aspect (at distance 1 the image is the view,
// its bits as ComputeImage's); a frame may take fewer samples per voxel.
bool vtkPrecisionVolumeMapper::GatherPlannedInputs(
  vtkVolume* vol, vtkRenderer* ren, const FramePlan& plan, RenderInputs& inputs)
{
  inputs.ViewAspect =
    plan.ImageSampleDistance > 1 ? static_cast<double>(plan.ViewSize[0]) / plan.ViewSize[1] : 0.0;
  if (plan.SampleFraction < 1.0)
  {
    // The still frame's samples per voxel, times the plan's fraction.
    double voxel = 0.0, still = 0.0;
    if (vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput()))
    {
      still = this->StillSampleDistance(input, &voxel);
    }
    inputs.SamplesPerVoxel = (still > 0.0 ? voxel / still : this->RenderSettings->GetSamplesPerVoxel()) * plan.SampleFraction;
  }
  return this->GatherInputs(vol, ren->GetActiveCamera(), ren, plan.ImageSize[0], plan.ImageSize[1], inputs);
}

void vtkPrecisionVolumeMapper::RenderPlannedFrame(vtkRenderer* ren, vtkVolume* vol, const FramePlan& plan)
{
  Internals& in = *this->Internal;
  RenderInputs inputs;
  if (!this->GatherPlannedInputs(vol, ren, plan, inputs))
  {
    in.Background.Stop();
    in.Display.Clear(); // the error is reported; nothing stale is drawn
    return;
  }
  this->InstallBackgroundLevels();
  const std::string key = this->FrameKeyOf(inputs, plan);
  if (key != in.Display.FrameKey() && !this->CastInBackground(vol, ren, inputs, plan, key))
  {
    if (this->CastFrame(inputs, plan, ren, key))
    {
      if (!plan.Interactive && plan.ImageSampleDistance == 1)
      {
        this->LastStillFrameSeconds = this->LastRenderSeconds;
      }
    }
    else if (!this->LastAborted)
    {
      in.Display.Clear();
      return;
    }
    // Aborted: the previous image stays and is drawn; never half an image.
  }
  in.Display.Draw(ren, vol);
}

bool vtkPrecisionVolumeMapper::CastFrame(
  RenderInputs& inputs, const FramePlan& plan, vtkRenderer* ren, const std::string& key)
{
  Internals& in = *this->Internal;
  in.Background.Stop(); // one cast at a time uses the preparation cache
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
  this->RecordCast(plan);
  in.Display.Show(in.Output, key, this->SceneKeyOf(inputs));
  vtkPrecisionVolumeMapperFrameLog::LogFrame(this, plan.Interactive, false, plan.ImageSampleDistance, w, h, plan.SampleFraction);
  return true;
}

// A cast's bookkeeping: the count, what the window drew last, the cost.
void vtkPrecisionVolumeMapper::RecordCast(const FramePlan& plan)
{
  ++this->NumberOfCasts;
  this->LastInteractive = plan.Interactive;
  this->LastImageSampleDistance = plan.ImageSampleDistance;
  this->Internal->Planner.RecordCast(plan, this->LastRenderSeconds, this->LastPrepareSeconds);
}

// Whether this still frame is cast on the background caster (and starting
// it there): slow or of unknown cost, unless a screenshot waits for it.
bool vtkPrecisionVolumeMapper::CastInBackground(vtkVolume* vol, vtkRenderer* ren,
  const RenderInputs& inputs, const FramePlan& plan, const std::string& key)
{
  Internals& in = *this->Internal;
  if (!this->BackgroundStillFrames || plan.Interactive)
  {
    return false; // cast here (CastFrame stops a worker first)
  }
  BackgroundCaster& caster = in.Background;
  if (caster.HasFrame() && caster.Key() == key && caster.Failed())
  {
    return false; // cast here: it reports the same error, and no worker loops on it
  }
  if (caster.HasFrame() && caster.Key() == key)
  {
    if (this->WaitForStillFrames)
    {
      // A screenshot: the exact image, now.
      caster.Wait();
      this->InstallBackgroundLevels();
      return in.Display.FrameKey() == key;
    }
    return true; // being cast: draw what there is
  }
  if (this->WaitForStillFrames)
  {
    return false;
  }
  if (key == in.CancelledKey)
  {
    return true; // the user stopped this frame; keep what is on screen
  }
  const double secondsPerRay = in.Planner.SecondsPerRay(); // 0: not known for these settings
  const double predicted = secondsPerRay * plan.ImageSize[0] * plan.ImageSize[1];
  if (secondsPerRay > 0.0 && predicted < this->BackgroundStillFrameSeconds)
  {
    return false;
  }
  caster.Stop();

  // The levels: a preview that takes about one interactive frame, unless
  // the image on screen shows this scene (the last frame of a drag); an
  // intermediate image for long frames; the exact frame.
  std::vector<BackgroundCaster::Level> levels;
  const std::string sceneKey = this->SceneKeyOf(inputs);
  FramePlan preview = plan;
  in.Planner.PlanCoarse(1.0 / this->InteractiveFrameRate, this->MaximumImageSampleDistance, preview);
  const bool needPreview = in.Display.Empty() || in.Display.SceneKey() != sceneKey;
  if (needPreview)
  {
    levels.emplace_back();
    levels.back().Plan = preview;
  }
  if (!(secondsPerRay > 0.0) || predicted > IntermediateAfterSeconds)
  {
    // Long frames refine: a quarter, then a sixteenth of the pixels per
    // ray (8 and 4 pixels apart; 8% more rays than the exact frame alone),
    // where finer than the preview.
    const double previewEffective = preview.ImageSampleDistance / std::sqrt(preview.SampleFraction);
    for (const double distance : { 8.0, 4.0 })
    {
      FramePlan middle = plan;
      FramePlanner::CoarsenTo(distance, this->MaximumImageSampleDistance, middle);
      if (middle.ImageSampleDistance < previewEffective || !needPreview)
      {
        levels.emplace_back();
        levels.back().Plan = middle;
      }
    }
  }
  levels.emplace_back();
  levels.back().Plan = plan;
  levels.back().Exact = true;
  levels.back().Inputs = inputs.Cast;
  levels.back().Key = key;
  for (BackgroundCaster::Level& level : levels)
  {
    level.SceneKey = sceneKey;
    if (level.Exact)
    {
      continue;
    }
    RenderInputs coarse;
    if (!this->GatherPlannedInputs(vol, ren, level.Plan, coarse))
    {
      return false; // reported; the frame is cast here and fails the same way
    }
    level.Inputs = coarse.Cast;
    level.Key = this->FrameKeyOf(coarse, level.Plan);
  }
  caster.Start(key, std::move(levels), in.Volume(), ThreadsForThisRank(this->NumberOfThreads));
  return true;
}

// The levels the worker finished since the last render, in order: each is
// drawn; only the exact one becomes the output image.
void vtkPrecisionVolumeMapper::InstallBackgroundLevels()
{
  Internals& in = *this->Internal;
  for (BackgroundCaster::Level& level : in.Background.TakeFinished())
  {
    if (!level.Error.empty())
    {
      in.Background.MarkFailed();
      this->Fail(level.Error);
      in.Display.Clear();
      continue;
    }
    const int w = level.Plan.ImageSize[0], h = level.Plan.ImageSize[1];
    vtkDoubleArray* rgba = ResetImage(in.Scratch, w, h);
    std::copy(level.Rgba.begin(), level.Rgba.end(), rgba->GetPointer(0));
    this->ApplyStatistics(level.Stats);
    this->LastError.clear();
    if (level.Exact)
    {
      in.Output->ShallowCopy(in.Scratch);
      in.Output->Modified();
      this->LastStillFrameSeconds = level.Stats.Seconds;
    }
    if (level.Stats.NonFinitePixels > 0)
    {
      vtkWarningMacro(<< level.Stats.NonFinitePixels << " of " << w * h
                      << " pixels are NaN or infinite: the format overflowed");
    }
    this->RecordCast(level.Plan);
    in.Display.Show(in.Scratch, level.Key, level.SceneKey);
    vtkPrecisionVolumeMapperFrameLog::LogFrame(this, false, true, level.Plan.ImageSampleDistance, w, h, level.Plan.SampleFraction);
  }
}

int vtkPrecisionVolumeMapper::GetStillFrameState()
{
  return this->Internal->Background.State();
}

double vtkPrecisionVolumeMapper::GetStillFrameProgress()
{
  return this->Internal->Background.Progress();
}

void vtkPrecisionVolumeMapper::CancelStillFrame()
{
  Internals& in = *this->Internal;
  if (in.Background.Running())
  {
    in.CancelledKey = in.Background.Key();
    this->InstallBackgroundLevels(); // the best level it finished stays on screen
    in.Background.Stop();
  }
}

// One FrameCastEvent per cast image: whether it was interactive, its image
// sample distance and size. The GUI's own process is the only place a test
// driving it with real input events can see which frames were coarse.
void vtkPrecisionVolumeMapperFrameLog::LogFrame(vtkPrecisionVolumeMapper* mapper, bool interactive, bool background,
  int distance, int width, int height, double sampleFraction)
{
  if (!mapper->HasObserver(vtkPrecisionVolumeMapper::FrameCastEvent))
  {
    return;
  }
  pdvr::TextStream text;
  text << "{\"interactive\": " << (interactive ? "true" : "false") << ", \"background\": "
       << (background ? "true" : "false") << ", \"image_sample_distance\": " << distance << ", \"width\": " << width
       << ", \"height\": " << height << ", \"sample_fraction_x1000\": " << std::lround(1000 * sampleFraction) << "}";
  const std::string json = text.str();
  mapper->InvokeEvent(vtkPrecisionVolumeMapper::FrameCastEvent, const_cast<char*>(json.c_str()));
}
