// Private to vtkPrecisionVolumeMapper: a still frame cast on a worker thread
// at a lower scheduling priority, in levels (a preview, intermediate images,
// the exact image), each handed over to the render thread as it finishes.
// The worker reads the mapper's voxels and preparation cache, so the mapper
// stops it (Stop: cancel within one tile per thread, join) before it
// changes them.
#pragma once

#include "PrecisionCast.h"
#include "PrecisionFramePlanner.h"

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace pdvr
{
namespace vtkglue
{

class BackgroundCaster
{
public:
  // One level of a frame and, once cast, its pixels.
  struct Level
  {
    FramePlan Plan;
    std::string Key;      // everything its bits depend on
    std::string SceneKey; // the same without size and sampling
    bool Exact = false;   // the frame itself (the last level)
    CastInputs Inputs;
    std::vector<double> Rgba;
    RenderStatistics Stats;
    std::string Error;
  };

  BackgroundCaster() = default;
  ~BackgroundCaster() { this->Stop(); }
  BackgroundCaster(const BackgroundCaster&) = delete;
  BackgroundCaster& operator=(const BackgroundCaster&) = delete;

  // Casts the levels in order on a new worker (after stopping any other);
  // key names the exact level.
  void Start(const std::string& key, std::vector<Level> levels, const CastVolume& volume, int threads);
  // Cancels and joins the worker; levels nobody took are dropped.
  void Stop();
  // Waits for the worker to finish every level (a screenshot's exact image).
  void Wait();

  // The levels finished since the last call, in order.
  std::vector<Level> TakeFinished();

  // A frame was started and not stopped (running or finished).
  bool HasFrame() const { return this->Frame != nullptr; }
  // The exact level's key of that frame ("" without one).
  const std::string& Key() const;
  // A level of it reported an error (noted by the render thread).
  bool Failed() const { return this->Frame && this->Frame->Failed; }
  void MarkFailed();
  // 0 nothing pending, 1 being cast, 2 a finished level waits to be taken.
  int State() const;
  bool Running() const { return this->Frame && this->Frame->Running.load(); }
  // The exact level's fraction of tiles done (1 when nothing runs).
  double Progress() const;

private:
  struct Worker
  {
    std::thread Thread;
    std::string Key;
    std::atomic<bool> Cancel{ false };
    std::atomic<bool> Running{ false };
    std::atomic<double> Progress{ 0.0 };
    bool Failed = false; // render thread only
    std::mutex Mutex;
    std::vector<Level> Finished;
  };
  std::unique_ptr<Worker> Frame;
};

} // namespace vtkglue
} // namespace pdvr
