#include "PrecisionProfileCast.h"

#include "RayCastRenderer.h"
#include "RenderSettings.h"
#include "vtkPipelineProfileRenderer.h"

#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <algorithm>

namespace pdvr
{
namespace vtkglue
{

std::string CastThroughProfile(const RenderSettings& settings, vtkImageData* input, vtkVolumeProperty* property,
  vtkCamera* camera, int width, int height, double sampleDistance, int blendMode, const double averageRange[2],
  double* rgba, RenderStatistics* stats, vtkLightCollection* lights)
{
  vtkNew<vtkPipelineProfileRenderer> renderer;
  renderer->SetProfile(settings.RendererProfile.c_str());
  renderer->SetProfileSettings(settings.RendererProfileSettings.c_str());
  renderer->SetSampleDistance(sampleDistance);
  renderer->SetBlendMode(blendMode);
  renderer->SetAverageIPScalarRange(averageRange[0], averageRange[1]);
  renderer->SetLights(lights);
  if (!renderer->ComputeImage(input, property, camera, width, height))
  {
    return "profile " + settings.RendererProfile + ": " + renderer->GetLastError();
  }
  const double* out =
    vtkDoubleArray::SafeDownCast(renderer->GetOutputImage()->GetPointData()->GetScalars())->GetPointer(0);
  std::copy(out, out + 4 * static_cast<size_t>(width) * height, rgba);
  *stats = RenderStatistics();
  stats->Seconds = renderer->GetLastSeconds();
  stats->Samples = renderer->GetLastSamples();
  return std::string();
}

} // namespace vtkglue
} // namespace pdvr
