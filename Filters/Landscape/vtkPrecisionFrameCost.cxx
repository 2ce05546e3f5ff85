#include "vtkPrecisionFrameCost.h"

#include "Advice.h"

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

namespace
{
// A first render prepares (rounds the voxels, starts the threads); the best
// of the next runs is the cost: the least disturbed by the rest of the
// machine.
bool BestRenderSeconds(vtkPrecisionVolumeMapper* mapper, vtkVolume* volume, vtkCamera* camera, int width,
  int height, int runs, double* seconds, long long* samples)
{
  for (int run = 0; run <= runs; ++run)
  {
    if (!mapper->ComputeImage(volume, camera, width, height))
    {
      return false;
    }
    if (run > 0 && (run == 1 || mapper->GetLastRenderSeconds() < *seconds))
    {
      *seconds = mapper->GetLastRenderSeconds();
      *samples = mapper->GetLastSamples();
    }
  }
  return true;
}
} // namespace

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
  double seconds = nan;
  long long samples = 0;
  if (!BestRenderSeconds(mapper, volume, camera, size, size, 3, &seconds, &samples) || samples <= 0)
  {
    return nan;
  }
  return seconds / static_cast<double>(samples);
}

bool vtkPrecisionFrameCost::MeasureScene(vtkImageData* image, vtkVolumeProperty* property, vtkCamera* camera,
  int width, int height, const char* format, int threads)
{
  this->LastError.clear();
  if (!image || !property || !camera)
  {
    this->LastError = "a volume, a property and a camera are required";
    return false;
  }
  vtkNew<vtkPrecisionVolumeMapper> mapper;
  mapper->SetInputData(image);
  mapper->SetNumberOfThreads(threads);
  mapper->GetRenderSettings()->SetFormat(format);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  double seconds[2] = { 0.0, 0.0 };
  long long samples = 0;
  const double rates[2] = { 1.0, 4.0 };
  for (int k = 0; k < 2; ++k)
  {
    mapper->GetRenderSettings()->SetSamplesPerVoxel(rates[k]);
    if (!BestRenderSeconds(mapper, volume, camera, width, height, 2, &seconds[k], &samples))
    {
      this->LastError = mapper->GetLastError();
      return false;
    }
  }
  const pdvr::CostLine line = pdvr::CostLineFromRates(seconds[0], seconds[1]);
  this->LastSecondsAtS1 = line.SecondsAtS1;
  this->LastSecondsPerUnitS = line.SecondsPerUnitS;
  this->LastSamplesAtS4 = samples;
  return true;
}

double vtkPrecisionFrameCost::PredictFrameSeconds(double seconds, double costFrom, double costTo)
{
  const bool valid = seconds > 0 && costFrom > 0 && costTo > 0 && std::isfinite(seconds) &&
    std::isfinite(costFrom) && std::isfinite(costTo);
  return valid ? seconds * costTo / costFrom : std::numeric_limits<double>::quiet_NaN();
}
