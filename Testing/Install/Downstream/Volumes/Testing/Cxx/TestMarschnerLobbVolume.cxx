// The project's volume in a VTK render window against its baseline, as any
// VTK regression test: 200 x 200 over black, seen along (1, 1, 2).
#include "vtkCamera.h"
#include "vtkMarschnerLobbVolume.h"
#include "vtkNew.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"

#include <cstdlib>
#include <iostream>

int TestMarschnerLobbVolume(int argc, char* argv[])
{
  vtkNew<vtkMarschnerLobbVolume> volume;
  volume->SetPrecision(6);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->AddVolume(volume);
  vtkCamera* camera = renderer->GetActiveCamera();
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
  if (volume->GetLastError() && *volume->GetLastError())
  {
    std::cerr << "ERROR: the mapper failed: " << volume->GetLastError() << "\n";
    return EXIT_FAILURE;
  }
  const int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return !result;
}
