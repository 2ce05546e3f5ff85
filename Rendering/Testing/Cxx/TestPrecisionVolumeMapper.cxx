// Regression image of vtkPrecisionVolumeMapper in a VTK render window, the
// way a VTK project tests a mapper: the Marschner-Lobb volume (40^3) at
// p = 6, s = 2 under the "transparent" preset, 200 x 200 pixels over black,
// compared by vtkRegressionTestImage with the -V baseline
// (Testing/Data/Baseline/TestPrecisionVolumeMapper.png).
//
// The pixels are rounded in software (the same on every machine); GL only
// draws them as a texture, so VTK's usual tolerance holds. That tolerance
// (pixel shifts, a per-pixel threshold) lets p = 8 pass for 7, 9 or 24
// (mean differences of 4 levels); at p = 6 the transparent envelope is
// breaking up and p = 5 and 7 differ by far more, so ctest also runs
// "--precision <p>" with 5 and 7 and requires the image test to fail.
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMarschnerLobbSource.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPrecisionRenderSettings.h"
#include "vtkPrecisionVolumeMapper.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

int TestPrecisionVolumeMapper(int argc, char* argv[])
{
  int precision = 6;
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], "--precision") == 0)
    {
      precision = std::stoi(argv[i + 1]);
    }
  }

  vtkNew<vtkMarschnerLobbSource> source;
  source->Update();
  double range[2];
  source->GetOutput()->GetPointData()->GetScalars()->GetRange(range);
  const double lo = range[0], width = range[1] - range[0];

  // The "transparent" preset (Data/TransferFunctions/transparent.json) on
  // the data range: a low opacity envelope, white.
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(lo, 0.0);
  opacity->AddPoint(lo + 0.15 * width, 0.0);
  opacity->AddPoint(lo + 0.5 * width, 0.05);
  opacity->AddPoint(lo + 0.85 * width, 0.0);
  opacity->AddPoint(lo + width, 0.0);
  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(lo, 1.0, 1.0, 1.0);
  colour->AddRGBPoint(lo + width, 1.0, 1.0, 1.0);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(colour);
  property->SetInterpolationTypeToLinear();

  vtkNew<vtkPrecisionVolumeMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  mapper->GetRenderSettings()->SetPrecision(precision);
  mapper->GetRenderSettings()->SetSamplesPerVoxel(2.0);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->AddVolume(volume);
  vtkCamera* camera = renderer->GetActiveCamera();
  // Seen along (1, 1, 2), the whole volume in view.
  camera->SetPosition(1.0, 1.0, 2.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetViewAngle(30.0);
  renderer->ResetCamera();
  vtkNew<vtkRenderWindow> window;
  window->SetSize(200, 200);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  window->Render();
  if (mapper->GetLastError() && *mapper->GetLastError())
  {
    std::cerr << "ERROR: the mapper failed: " << mapper->GetLastError() << "\n";
    return EXIT_FAILURE;
  }

  const int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return !result; // FAILED is 0; PASSED, NOT_RUN and DO_INTERACTOR are not failures
}
