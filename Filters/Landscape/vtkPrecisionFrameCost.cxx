#include "vtkPrecisionFrameCost.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkMarschnerLobbSource.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPrecisionRenderSettings.h"
#include "vtkPrecisionVolumeMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <limits>
#include <string>

vtkStandardNewMacro(vtkPrecisionFrameCost);

double vtkPrecisionFrameCost::MeasureSecondsPerSample(const char* format, int precision, int threads)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const int n = 32, size = 64;
  vtkNew<vtkMarschnerLobbSource> source;
  source->SetResolution(n);
  source->Update();
  // A faint ramp over the whole range, and neither skipping nor early ray
  // termination: every format takes every sample (in fp8 the ramp's
  // opacities round to 0, which skipping would turn into no samples).
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.01);
  opacity->AddPoint(1.0, 0.03);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.2, 0.4, 0.8);
  color->AddRGBPoint(1.0, 1.0, 0.9, 0.7);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  property->SetInterpolationTypeToLinear();
  vtkNew<vtkPrecisionVolumeMapper> mapper;
  mapper->SetInputData(source->GetOutput());
  mapper->SetNumberOfThreads(threads);
  mapper->SetEmptySpaceSkipping(false);
  mapper->SetEarlyRayTermination(false);
  vtkPrecisionRenderSettings* settings = mapper->GetRenderSettings();
  settings->SetSamplesPerVoxel(2.0);
  settings->SetFormat(format);
  settings->SetPrecision(precision);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkCamera> camera;
  double b[6];
  source->GetOutput()->GetBounds(b);
  const double c[3] = { (b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2 };
  camera->SetFocalPoint(c);
  camera->SetPosition(c[0] + 1.2 * (b[1] - b[0]), c[1] + 0.9 * (b[3] - b[2]), c[2] + 1.6 * (b[5] - b[4]));
  double best = nan;
  // A first render prepares (rounds the voxels, starts the threads); the
  // best of the next three is the cost.
  for (int run = 0; run < 4; ++run)
  {
    if (!mapper->ComputeImage(volume, camera, size, size) || mapper->GetLastSamples() <= 0)
    {
      return nan;
    }
    const double perSample = mapper->GetLastRenderSeconds() / static_cast<double>(mapper->GetLastSamples());
    if (run > 0)
    {
      best = std::isnan(best) ? perSample : std::min(best, perSample);
    }
  }
  return best;
}

double vtkPrecisionFrameCost::PredictFrameSeconds(double seconds, double costFrom, double costTo)
{
  const bool valid = seconds > 0 && costFrom > 0 && costTo > 0 && std::isfinite(seconds) &&
    std::isfinite(costFrom) && std::isfinite(costTo);
  return valid ? seconds * costTo / costFrom : std::numeric_limits<double>::quiet_NaN();
}
