// vtkPrecisionVolumeMapper's still frames on a worker thread
// (BackgroundStillFrames): which still frames go there, the levels a worker
// casts (a preview, an intermediate image, the exact one), handing them
// over to the render thread, and stopping the worker before anything it
// reads changes.
#include "vtkPrecisionVolumeMapper.h"
#include "vtkPrecisionVolumeMapperInternals.h"

#include "MpfrArithmetic.h"
#include "RayGeometry.h"

#include "vtkDoubleArray.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#if defined(__linux__)
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace
{
// Intermediate levels when the exact frame is predicted to take longer
// than this (or its cost is not known).
constexpr double IntermediateAfterSeconds = 4.0;

// The worker and the render threads it starts run at a lower priority than
// the GUI's thread, which then preempts them at once: all cores cast the
// frame, and the event loop still answers (threads inherit it on Linux).
void LowerThisThreadsPriority()
{
#if defined(__linux__)
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);
#endif
}
} // namespace

bool vtkPrecisionVolumeMapper::CastInBackground(vtkVolume* vol, vtkCamera* camera,
  const RenderInputs& inputs, const FramePlan& plan, const std::string& key)
{
  Internals& in = *this->Internal;
  if (!this->BackgroundStillFrames || plan.Interactive)
  {
    return false; // cast here (CastFrame stops a worker first)
  }
  BackgroundStillFrame* running = in.Background.get();
  if (running && running->Key == key && running->Failed)
  {
    return false; // cast here: it reports the same error, and no worker loops on it
  }
  if (running && running->Key == key)
  {
    if (this->WaitForStillFrames)
    {
      // A screenshot: the exact image, now.
      running->Thread.join();
      this->InstallBackgroundLevels();
      return in.FrameKey == key;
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
  const double rays = static_cast<double>(plan.ImageSize[0]) * plan.ImageSize[1];
  const double predicted = in.SecondsPerRay * rays; // 0: not known for these settings
  if (in.SecondsPerRay > 0.0 && predicted < this->BackgroundStillFrameSeconds)
  {
    return false;
  }
  this->StopBackgroundFrame();

  // The levels: a preview that takes about one interactive frame, unless
  // the image on screen shows this scene (the last frame of a drag); an
  // intermediate image for long frames; the exact frame.
  std::vector<BackgroundLevel> levels;
  const std::string sceneKey = this->SceneKeyOf(inputs);
  FramePlan preview = plan;
  this->PlanCoarseFrame(1.0 / this->InteractiveFrameRate, preview);
  const bool needPreview = in.Display.empty() || in.DisplaySceneKey != sceneKey;
  if (needPreview)
  {
    levels.emplace_back();
    levels.back().Plan = preview;
  }
  if (!(in.SecondsPerRay > 0.0) || predicted > IntermediateAfterSeconds)
  {
    // Long frames refine: a quarter, then a sixteenth of the pixels per
    // ray (8 and 4 pixels apart; 8% more rays than the exact frame alone),
    // where finer than the preview.
    const double previewEffective = preview.ImageSampleDistance / std::sqrt(preview.SampleFraction);
    for (const double distance : { 8.0, 4.0 })
    {
      FramePlan middle = plan;
      this->CoarsenTo(distance, middle);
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
  levels.back().Inputs = inputs;
  levels.back().Key = key;
  for (BackgroundLevel& level : levels)
  {
    level.SceneKey = sceneKey;
    if (!level.Exact && !this->GatherPlannedInputs(vol, camera, level.Plan, level.Inputs))
    {
      return false; // reported; the frame is cast here and fails the same way
    }
    if (!level.Exact)
    {
      level.Key = this->FrameKeyOf(level.Inputs, level.Plan);
    }
  }

  auto frame = std::make_unique<BackgroundStillFrame>();
  frame->Key = key;
  frame->Running = true;
  BackgroundStillFrame* bg = frame.get();
  const double* values = in.Values.data();
  int dims[3] = { in.Dimensions[0], in.Dimensions[1], in.Dimensions[2] };
  pdvr::PreparedSceneCache* cache = &in.PreparedScene;
  const unsigned long long version = in.ValuesVersion;
  const int threads = ThreadsForThisRank(this->NumberOfThreads);
  frame->Thread = std::thread([bg, values, dims, cache, version, threads, levels = std::move(levels)]() mutable {
    LowerThisThreadsPriority();
    for (BackgroundLevel& level : levels)
    {
      if (bg->Cancel.load())
      {
        break;
      }
      const int w = level.Plan.ImageSize[0], h = level.Plan.ImageSize[1];
      const pdvr::RayGenerator rays(level.Inputs.Camera, level.Inputs.Grid, w, h);
      pdvr::RenderJob job;
      job.Rays = &rays;
      job.Volume.Values = values;
      std::copy(dims, dims + 3, job.Volume.Dimensions);
      job.Functions = &level.Inputs.Functions;
      job.Settings = level.Inputs.Settings;
      job.Width = w;
      job.Height = h;
      job.Threads = threads;
      job.AbortCheck = [bg]() { return bg->Cancel.load(); };
      if (level.Exact)
      {
        job.Progress = [bg](double f) { bg->Progress.store(f); };
      }
      job.Cache = cache;
      job.VolumeVersion = version;
      level.Rgba.assign(static_cast<size_t>(w) * h * 4, 0.0);
      level.Error = pdvr::RenderImage(job, level.Rgba.data(), &level.Stats);
      if (level.Stats.Aborted)
      {
        break;
      }
      const bool failed = !level.Error.empty();
      {
        std::lock_guard<std::mutex> lock(bg->Mutex);
        bg->Finished.push_back(std::move(level));
      }
      if (failed)
      {
        break;
      }
    }
    pdvr::ReleaseThreadCaches();
    bg->Running = false;
  });
  in.Background = std::move(frame);
  return true;
}

// The levels the worker finished since the last render, in order: each is
// drawn; only the exact one becomes the output image.
void vtkPrecisionVolumeMapper::InstallBackgroundLevels()
{
  Internals& in = *this->Internal;
  BackgroundStillFrame* bg = in.Background.get();
  if (!bg)
  {
    return;
  }
  std::vector<BackgroundLevel> finished;
  {
    std::lock_guard<std::mutex> lock(bg->Mutex);
    finished.swap(bg->Finished);
  }
  for (BackgroundLevel& level : finished)
  {
    if (!level.Error.empty())
    {
      bg->Failed = true;
      this->Fail(level.Error);
      in.Display.clear();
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
    this->RecordCast(level.Plan, w, h);
    this->UpdateDisplayImage(in.Scratch);
    in.FrameKey = level.Key;
    in.DisplaySceneKey = level.SceneKey;
    vtkPrecisionVolumeMapperFrameLog::LogFrame(this, false, true, level.Plan.ImageSampleDistance, w, h, level.Plan.SampleFraction);
  }
}

void vtkPrecisionVolumeMapper::StopBackgroundFrame()
{
  Internals& in = *this->Internal;
  if (!in.Background)
  {
    return;
  }
  in.Background->Cancel = true;
  if (in.Background->Thread.joinable())
  {
    in.Background->Thread.join();
  }
  in.Background.reset(); // levels it finished and nobody drew are dropped
}

int vtkPrecisionVolumeMapper::GetStillFrameState()
{
  BackgroundStillFrame* bg = this->Internal->Background.get();
  if (!bg)
  {
    return 0;
  }
  {
    std::lock_guard<std::mutex> lock(bg->Mutex);
    if (!bg->Finished.empty())
    {
      return 2;
    }
  }
  return bg->Running.load() ? 1 : 0;
}

double vtkPrecisionVolumeMapper::GetStillFrameProgress()
{
  BackgroundStillFrame* bg = this->Internal->Background.get();
  return bg && bg->Running.load() ? bg->Progress.load() : 1.0;
}

void vtkPrecisionVolumeMapper::CancelStillFrame()
{
  Internals& in = *this->Internal;
  if (in.Background && in.Background->Running.load())
  {
    in.CancelledKey = in.Background->Key;
    this->InstallBackgroundLevels(); // the best level it finished stays on screen
    this->StopBackgroundFrame();
  }
}
