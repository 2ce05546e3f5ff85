// vtkPrecisionReferenceComparison's private parts shared by its two
// sources: what one run renders with (Scene) and a cached render.
// vtkPrecisionReferenceComparison.cxx: settings, the pipeline, the scene,
// the prediction and the outputs; vtkPrecisionReferenceComparisonRenders.cxx:
// the renders and this process's cache of them.
#ifndef vtkPrecisionReferenceComparisonScene_h
#define vtkPrecisionReferenceComparisonScene_h

#include "ImageFidelity.h"
#include "vtkPrecisionReferenceComparison.h"
#include "vtkPrecisionRenderSettings.h"
#include "vtkPrecisionVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkDiscretizableColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <string>
#include <vector>

namespace vtkPrecisionReferenceComparisonCache
{
struct CachedImage
{
  std::vector<double> RGB;
  std::string Backend;
  double Seconds = 0.0;
};

// One stage's share of the error: the render with it alone in fp64.
struct StageGain
{
  std::string Stage;
  int Precision; // the stage's p in the render under test
  double SnrDb;  // that render's SNR against the reference
  double GainDb; // minus the render under test's
};
} // namespace vtkPrecisionReferenceComparisonCache

// Everything one run renders with, built by RequestData's phases in turn.
struct vtkPrecisionReferenceComparison::Scene
{
  vtkNew<vtkImageData> Volume; // a shallow copy with the chosen array active
  std::string ArrayName;
  double Range[2] = { 0, 1 };
  double RayLength = 1.0;
  vtkNew<vtkPiecewiseFunction> Opacity;
  vtkNew<vtkPiecewiseFunction> Gray;
  vtkNew<vtkDiscretizableColorTransferFunction> Color; // ParaView's colour maps step
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkCamera> Camera;
  vtkNew<vtkPrecisionVolumeMapper> Mapper;
  vtkNew<vtkVolume> Actor;
  int Width = 0, Height = 0;
  double S = 2.0;          // the render under test's samples per voxel (its still frame's)
  double ReferenceS = 2.0;
  vtkNew<vtkPrecisionRenderSettings> ReferenceSettings; // the reference render's
  int LowestPrecision = 0;
  std::string StagePrecisions;
  std::string Backend;
  std::string BaseKey; // the scene's part of the keys (no numerics)
  std::string ReferenceKey, TestKey;
  std::vector<vtkPrecisionReferenceComparisonCache::StageGain> StageGains;
  std::string AttributionNote; // why nothing was attributed, if so
  std::vector<double> TestRGB;
  vtkPrecisionReferenceComparisonCache::CachedImage Reference;
  std::string ModelKind;
  pdvr::Fidelity Fid;
};

// The hash of the last input's voxels, and what it was taken of.
struct vtkPrecisionReferenceComparison::Internals
{
  std::string ScalarsHash;
  const vtkDataArray* HashedScalars = nullptr;
  vtkMTimeType HashedScalarsTime = 0;
};

#endif
