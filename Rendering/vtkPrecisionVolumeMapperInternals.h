// Private to vtkPrecisionVolumeMapper: its state (the rounded voxels and
// their preparation, the output images) and the types it composes for a
// render window (the frame planner, the background caster, the display
// cache), shared by vtkPrecisionVolumeMapper.cxx (the numerics of one
// image) and vtkPrecisionVolumeMapperFrames.cxx (what a window sees).
#pragma once

#include "vtkPrecisionVolumeMapper.h"

#include "PrecisionBackgroundCaster.h"
#include "PrecisionCast.h"
#include "PrecisionDisplayCache.h"
#include "PrecisionFramePlanner.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

struct vtkPrecisionVolumeMapper::Internals
{
  // The voxels in data units after quantization, x fastest: a view of the
  // input's scalars in their own type (held here, so that a background
  // cast never reads a freed array), or of Converted, a binary64 copy made
  // only where the view cannot serve (quantization; 64-bit integers, which
  // are rounded to binary64; arrays not laid out as one contiguous block:
  // docs/numerics.md section 1). And what they were made from.
  vtkSmartPointer<vtkDataArray> Scalars;
  std::vector<double> Converted;
  pdvr::VolumeSamples Samples;
  int DataBits = 0;
  vtkMTimeType PreparedInput = 0;
  vtkMTimeType PreparedScalars = 0;
  int PreparedQuantization = -1;
  std::string PreparedArray;
  bool Prepared = false;
  unsigned long long ValuesVersion = 0; // bumped whenever Values is rebuilt
  // The last render's preparation, reused while data and formats stay.
  pdvr::PreparedSceneCache PreparedScene;

  // The last complete image (GetOutputImage), and the one being cast into:
  // they swap when a cast completes, so an aborted frame never replaces it.
  vtkNew<vtkImageData> Output;
  vtkNew<vtkImageData> Scratch;

  // In a render window.
  pdvr::vtkglue::FramePlanner Planner;
  pdvr::vtkglue::BackgroundCaster Background;
  pdvr::vtkglue::DisplayCache Display;
  // The exact key of a background frame the user cancelled: not cast again
  // until something changes.
  std::string CancelledKey;

  pdvr::vtkglue::CastVolume Volume()
  {
    pdvr::vtkglue::CastVolume v;
    v.Samples = this->Samples;
    v.Cache = &this->PreparedScene;
    v.Version = this->ValuesVersion;
    return v;
  }
};

// What the phases of RenderInternal build for one image.
struct vtkPrecisionVolumeMapper::RenderInputs
{
  pdvr::vtkglue::CastInputs Cast;
  // Width / height of the view the image covers (0: the image's own).
  double ViewAspect = 0.0;
  // Samples per voxel of this image (0: the render settings' s).
  double SamplesPerVoxel = 0.0;
  // For a renderer profile: the VTK objects it reads.
  vtkVolumeProperty* Property = nullptr;
  vtkCamera* CameraObject = nullptr;
};

namespace vtkPrecisionVolumeMapperFrameLog
{
// FrameCastEvent for one image cast into a window: interactive or not,
// cast in the background or not, its image sample distance, size and share
// of samples.
void LogFrame(vtkPrecisionVolumeMapper* mapper, bool interactive, bool background, int distance, int width,
  int height, double sampleFraction);
}
