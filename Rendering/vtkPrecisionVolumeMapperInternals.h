// Private to vtkPrecisionVolumeMapper (vtkPrecisionVolumeMapper.cxx, the
// numerics of one image, and vtkPrecisionVolumeMapperFrames.cxx, what the
// render window sees: frame plan, image reuse, level of detail, display).
#pragma once

#include "vtkPrecisionVolumeMapper.h"

#include "RayCastRenderer.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "PrecisionImageDisplay.h"

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

struct vtkPrecisionVolumeMapper::Internals
{
  // Voxel values in data units after quantization, x fastest.
  std::vector<double> Values;
  int Dimensions[3] = { 0, 0, 0 };
  int DataBits = 0;
  vtkMTimeType PreparedInput = 0;
  vtkMTimeType PreparedScalars = 0;
  int PreparedQuantization = -1;
  std::string PreparedArray;
  bool Prepared = false;

  // The last complete image (GetOutputImage), and the one being cast into:
  // they swap when a cast completes, so an aborted frame never replaces it.
  vtkNew<vtkImageData> Output;
  vtkNew<vtkImageData> Scratch;
  // Everything the displayed image was cast from (FrameKey), to redraw it
  // without re-casting; empty when there is nothing valid to draw.
  std::string FrameKey;
  std::vector<unsigned char> Display;
  int DisplaySize[2] = { 0, 0 };
  unsigned long long DisplayVersion = 0; // bumped whenever Display changes
  PrecisionImageDisplay Screen;
  // Seconds per ray of the last casts (preparation left out), for the image
  // sample distance of interactive frames; 0 until a frame was cast.
  double SecondsPerRay = 0.0;
  // The last interactive cast, for the next one's distance (feedback: a
  // sparse ray costs more than a ray of a full image, up to 2x at distance
  // 16, so the still frames' cost per ray alone makes drags too slow): its
  // view size, its effective distance (distance / sqrt(sample fraction))
  // and the seconds it took.
  int LastInteractiveView[2] = { 0, 0 };
  double LastInteractiveDistance = 0.0;
  double LastInteractiveSeconds = 0.0;
  // The rest of an interactive frame of the window (FrameOverhead): when
  // this mapper's last Render ended and whether it was interactive, and the
  // last gaps from the end of one interactive Render to the next one.
  double LastRenderEnd = -1.0;
  bool LastRenderWasInteractive = false;
  double OverheadGaps[8] = { 0, 0, 0, 0, 0, 0, 0, 0 };
  int OverheadGapCount = 0;
  // The last render's preparation, reused while data and formats stay.
  pdvr::PreparedSceneCache PreparedScene;
  unsigned long long ValuesVersion = 0; // bumped whenever Values is rebuilt
  // What SecondsPerRay was measured for (CostKeyOf: formats, back-end, s,
  // the data's size): another cost key makes it unknown, so a switch to MPFR is not
  // planned with the fast path's cost.
  std::string CostKey;
  // The scene of the image on screen without its size or sampling
  // (SceneKeyOf): a background still frame of the same scene needs no
  // preview.
  std::string DisplaySceneKey;
  // The still frame on a worker thread (BackgroundStillFrames), and the
  // key of one the user cancelled (not cast again until something changes).
  std::unique_ptr<BackgroundStillFrame> Background;
  std::string CancelledKey;
};

// What the phases of RenderInternal build for the render job.
struct vtkPrecisionVolumeMapper::RenderInputs
{
  pdvr::IntegrationSettings Settings;
  pdvr::TransferFunctions Functions;
  pdvr::GridGeometry Grid;
  pdvr::CameraModel Camera;
  // Width / height of the view the image covers (0: the image's own).
  double ViewAspect = 0.0;
  // Samples per voxel of this image (0: the SamplesPerVoxel property).
  double SamplesPerVoxel = 0.0;
  // For a renderer profile (RunProfileJob): the VTK objects it reads.
  vtkVolumeProperty* Property = nullptr;
  vtkCamera* CameraObject = nullptr;
};

// How one frame in a render window is cast: the view's (tile's) size, and
// the image sample distance this frame uses.
struct vtkPrecisionVolumeMapper::FramePlan
{
  int ViewSize[2] = { 0, 0 };
  int ImageSampleDistance = 1;
  int ImageSize[2] = { 0, 0 };
  bool Interactive = false;
  // The share of the property's samples per voxel an interactive frame
  // takes when even MaximumImageSampleDistance would not fit its time (1:
  // all of them).
  double SampleFraction = 1.0;
};

// One level of a background still frame (a preview or the exact image) and,
// once cast, its pixels. Owned by the worker until it hands it over.
struct vtkPrecisionVolumeMapper::BackgroundLevel
{
  FramePlan Plan;
  std::string Key;
  std::string SceneKey;
  bool Exact = false;
  RenderInputs Inputs;
  std::vector<double> Rgba;
  pdvr::RenderStatistics Stats;
  std::string Error;
};

// The worker thread of a background still frame: it casts its levels in
// order and hands each finished one over (Finished, under Mutex); the
// render thread installs them. It reads the mapper's voxels and preparation
// cache, so the mapper joins it (StopBackgroundFrame) before changing them.
struct vtkPrecisionVolumeMapper::BackgroundStillFrame
{
  std::thread Thread;
  std::string Key; // the exact level's frame key
  std::atomic<bool> Cancel{ false };
  std::atomic<bool> Running{ false };
  std::atomic<double> Progress{ 0.0 };
  bool Failed = false; // a level's cast reported an error (render thread only)
  std::mutex Mutex;
  std::vector<BackgroundLevel> Finished;
};

namespace vtkPrecisionVolumeMapperFrameLog
{
// FrameCastEvent for one image cast into a window: interactive or not,
// cast in the background or not, its image sample distance, size and share
// of samples.
void LogFrame(vtkPrecisionVolumeMapper* mapper, bool interactive, bool background, int distance, int width,
  int height, double sampleFraction);
}
