#include "PrecisionBackgroundCaster.h"

#include "MpfrArithmetic.h"

#if defined(__linux__)
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace pdvr
{
namespace vtkglue
{
namespace
{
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

void BackgroundCaster::Start(const std::string& key, std::vector<Level> levels, const CastVolume& volume, int threads)
{
  this->Stop();
  auto frame = std::make_unique<Worker>();
  frame->Key = key;
  frame->Running = true;
  Worker* bg = frame.get();
  frame->Thread = std::thread([bg, volume, threads, levels = std::move(levels)]() mutable {
    LowerThisThreadsPriority();
    for (Level& level : levels)
    {
      if (bg->Cancel.load())
      {
        break;
      }
      const int w = level.Plan.ImageSize[0], h = level.Plan.ImageSize[1];
      level.Rgba.assign(static_cast<size_t>(w) * h * 4, 0.0);
      std::function<void(double)> progress;
      if (level.Exact)
      {
        progress = [bg](double f) { bg->Progress.store(f); };
      }
      level.Error = CastImage(level.Inputs, volume, w, h, threads, [bg]() { return bg->Cancel.load(); },
        progress, level.Rgba.data(), &level.Stats);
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
    ReleaseThreadCaches();
    bg->Running = false;
  });
  this->Frame = std::move(frame);
}

void BackgroundCaster::Stop()
{
  if (!this->Frame)
  {
    return;
  }
  this->Frame->Cancel = true;
  if (this->Frame->Thread.joinable())
  {
    this->Frame->Thread.join();
  }
  this->Frame.reset();
}

void BackgroundCaster::Wait()
{
  if (this->Frame && this->Frame->Thread.joinable())
  {
    this->Frame->Thread.join();
  }
}

std::vector<BackgroundCaster::Level> BackgroundCaster::TakeFinished()
{
  std::vector<Level> finished;
  if (this->Frame)
  {
    std::lock_guard<std::mutex> lock(this->Frame->Mutex);
    finished.swap(this->Frame->Finished);
  }
  return finished;
}

const std::string& BackgroundCaster::Key() const
{
  static const std::string none;
  return this->Frame ? this->Frame->Key : none;
}

void BackgroundCaster::MarkFailed()
{
  if (this->Frame)
  {
    this->Frame->Failed = true;
  }
}

int BackgroundCaster::State() const
{
  if (!this->Frame)
  {
    return 0;
  }
  {
    std::lock_guard<std::mutex> lock(this->Frame->Mutex);
    if (!this->Frame->Finished.empty())
    {
      return 2;
    }
  }
  return this->Frame->Running.load() ? 1 : 0;
}

double BackgroundCaster::Progress() const
{
  return this->Running() ? this->Frame->Progress.load() : 1.0;
}

} // namespace vtkglue
} // namespace pdvr
