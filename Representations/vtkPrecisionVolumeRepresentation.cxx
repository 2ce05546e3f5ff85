#include "vtkPrecisionVolumeRepresentation.h"

#include "vtkVolumeProperty.h"


#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPVView.h"
#include "vtkPrecisionRenderSettings.h"
#include "vtkPrecisionVolumeMapper.h"

vtkStandardNewMacro(vtkPrecisionVolumeRepresentation);

vtkPrecisionVolumeRepresentation::vtkPrecisionVolumeRepresentation()
{
  // The superclass owns the mapper through a smart pointer and drives it
  // (input, scalar array, property); only the mapper differs.
  this->VolumeMapper = vtkSmartPointer<vtkPrecisionVolumeMapper>::New();
  // The mapper's progress is deliberately not forwarded to the
  // representation (the proxy object ParaView's progress bar observes): in
  // the GUI a progress event repaints Qt's widgets in the middle of the
  // view's render, which changes the view's OpenGL state (framebuffer,
  // viewport, blending) behind VTK's state cache, and the frame is then
  // drawn nowhere. Scripts observe the mapper's ProgressEvent directly.
}

vtkPrecisionVolumeMapper* vtkPrecisionVolumeRepresentation::GetPrecisionMapper()
{
  return vtkPrecisionVolumeMapper::SafeDownCast(this->VolumeMapper);
}

#define PDVR_FORWARD(name, type)                                                                   \
  void vtkPrecisionVolumeRepresentation::Set##name(type v)                                         \
  {                                                                                                \
    this->GetPrecisionMapper()->Set##name(v);                                                      \
    this->Modified();                                                                              \
  }

PDVR_FORWARD(RenderSettings, vtkPrecisionRenderSettings*)
PDVR_FORWARD(ImageSampleDistance, int)
PDVR_FORWARD(AutoAdjustSampleDistances, bool)
PDVR_FORWARD(MaximumImageSampleDistance, int)
PDVR_FORWARD(InteractiveFrameRate, double)
PDVR_FORWARD(NumberOfThreads, int)
PDVR_FORWARD(Backend, int)
PDVR_FORWARD(EmptySpaceSkipping, bool)
#undef PDVR_FORWARD

// The representation turns a separate opacity array into a second
// component of the rendered array, which the mapper would refuse as
// multi-component data: refused here by the name the panel gives it.
void vtkPrecisionVolumeRepresentation::UpdateHostRefusals()
{
  vtkPrecisionVolumeMapper* mapper = this->GetPrecisionMapper();
  mapper->RemoveAllHostRefusals();
  if (this->UseSeparateOpacityArray)
  {
    mapper->AddHostRefusal("Use Separate Opacity Array", "opacity from a second array is not computed yet");
  }
  // The stock Volume's GPU mapper adds volumetric shadows to a lit volume
  // when the blending is above 0 (its reach and anisotropy with them).
  if (this->Property->GetShade() && this->VolumetricScatteringBlending > 0.0f)
  {
    mapper->AddHostRefusal("Volumetric Scattering Blending", "volumetric scattering (shadows) is not computed yet");
  }
}

void vtkPrecisionVolumeRepresentation::SetVolumetricScatteringBlending(float blending)
{
  if (this->VolumetricScatteringBlending != blending)
  {
    this->VolumetricScatteringBlending = blending;
    this->UpdateHostRefusals();
    this->Modified();
  }
}

void vtkPrecisionVolumeRepresentation::UpdateMapperParameters()
{
  this->Superclass::UpdateMapperParameters();
  this->UpdateHostRefusals();
}

const char* vtkPrecisionVolumeRepresentation::GetRefusedSettings()
{
  this->UpdateHostRefusals();
  return this->GetPrecisionMapper()->DescribeRefusedSettings(this->Property, "\n");
}

const char* vtkPrecisionVolumeRepresentation::GetStudyRefusedSettings()
{
  this->UpdateHostRefusals();
  return this->GetPrecisionMapper()->DescribeStudyRefusals(this->Property, "\n");
}

const char* vtkPrecisionVolumeRepresentation::GetAuditRefusedSettings()
{
  this->UpdateHostRefusals();
  return this->GetPrecisionMapper()->DescribeAuditRefusals(this->Property, "\n");
}

double vtkPrecisionVolumeRepresentation::GetLastStillFrameSeconds()
{
  return this->GetPrecisionMapper()->GetLastStillFrameSeconds();
}

double vtkPrecisionVolumeRepresentation::GetStillSamplesPerVoxel()
{
  return this->GetPrecisionMapper()->GetStillSamplesPerVoxel();
}

void vtkPrecisionVolumeRepresentation::SetBackgroundStillFrames(bool on)
{
  // Not Modified(): how a frame is scheduled changes no data or pixel.
  // Several ranks composite one image in each render, and each would
  // finish its levels at its own time (the GUI polls rank 0 only): there
  // the still frame is cast in the render, as without the option.
  vtkMultiProcessController* ranks = vtkMultiProcessController::GetGlobalController();
  const bool oneRank = !ranks || ranks->GetNumberOfProcesses() <= 1;
  this->GetPrecisionMapper()->SetBackgroundStillFrames(on && oneRank);
}

int vtkPrecisionVolumeRepresentation::GetStillFrameState()
{
  return this->GetPrecisionMapper()->GetStillFrameState();
}

double vtkPrecisionVolumeRepresentation::GetStillFrameProgress()
{
  return this->GetPrecisionMapper()->GetStillFrameProgress();
}

void vtkPrecisionVolumeRepresentation::CancelStillFrame()
{
  this->GetPrecisionMapper()->CancelStillFrame();
}

namespace
{
// vtkPVView's InCaptureScreenshot flag (set between PrepareForScreenshot
// and CleanupAfterScreenshot) has a protected getter in ParaView 5.11; a
// pointer to it formed in a subclass reads it on any view.
struct ScreenshotFlag : vtkPVView
{
  static bool Of(vtkPVView* view)
  {
    bool (vtkPVView::*get)() = &ScreenshotFlag::GetInCaptureScreenshot;
    return view && (view->*get)();
  }
};
} // namespace

int vtkPrecisionVolumeRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (request_type == vtkPVView::REQUEST_RENDER())
  {
    // A screenshot (also tiled, also from pvbatch) is the exact image.
    this->GetPrecisionMapper()->SetWaitForStillFrames(
      ScreenshotFlag::Of(vtkPVView::SafeDownCast(this->GetView())));
  }
  return this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo);
}

void vtkPrecisionVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  this->GetPrecisionMapper()->PrintSelf(os, indent.GetNextIndent());
}
