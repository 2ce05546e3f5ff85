#include "PrecisionRealRenderers.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkFixedPointRayCastImage.h"
#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLightCollection.h"
#include "vtkLightKit.h"
#include "vtkNew.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <mutex>
#include <sstream>

namespace pdvr
{
namespace audit
{

namespace
{
// An offscreen RGBA8 window with one renderer on black, alpha 0: what the
// audit reads back (premultiplied colour and alpha). Finalized when it goes
// (its X connection and GL context are released at once, not when VTK
// collects the objects: an audit renders many).
struct OffscreenWindow
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  OffscreenWindow(int width, int height)
  {
    this->Renderer->SetBackground(0.0, 0.0, 0.0);
    this->Renderer->SetBackgroundAlpha(0.0);
    this->Window->SetOffScreenRendering(1);
    this->Window->SetAlphaBitPlanes(1);
    this->Window->SetMultiSamples(0);
    this->Window->SetSize(width, height);
    this->Window->AddRenderer(this->Renderer);
  }
  ~OffscreenWindow()
  {
    this->Renderer->RemoveAllViewProps();
    this->Window->Finalize();
  }
};

// VTK's message without the object's address and the driver advice.
std::string SupportMessage(vtkRenderWindow* window)
{
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window);
  std::string message = gl ? gl->GetOpenGLSupportMessage() : std::string();
  const size_t colon = message.find("): ");
  if (colon != std::string::npos)
  {
    message = message.substr(colon + 3);
  }
  const size_t stop = message.find(". ");
  if (stop != std::string::npos)
  {
    message = message.substr(0, stop);
  }
  while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
  {
    message.pop_back();
  }
  return message;
}

bool OpenGLInfo(vtkRenderWindow* window, RealRecord* record, std::string* error)
{
  if (!window->SupportsOpenGL())
  {
    *error = "no usable OpenGL here: VTK's renderers need OpenGL 3.2 (VTK says: " + SupportMessage(window) + ")";
    return false;
  }
  window->Render(); // the capabilities are known once a context exists
  const char* caps = window->ReportCapabilities();
  std::istringstream lines(caps ? caps : "");
  std::string line;
  record->OpenGLRenderer = record->OpenGLVersion = "unknown";
  while (std::getline(lines, line))
  {
    const size_t colon = line.find(':');
    if (colon == std::string::npos)
    {
      continue;
    }
    auto trim = [](std::string s) {
      const size_t a = s.find_first_not_of(" \t");
      const size_t b = s.find_last_not_of(" \t\r");
      return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
    };
    const std::string key = trim(line.substr(0, colon));
    if (key == "OpenGL renderer string")
    {
      record->OpenGLRenderer = trim(line.substr(colon + 1));
    }
    else if (key == "OpenGL version string")
    {
      record->OpenGLVersion = trim(line.substr(colon + 1));
    }
  }
  return true;
}

RgbaImage ReadBack(vtkRenderWindow* window, int width, int height)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGBA();
  grab->ReadFrontBufferOff();
  // The frame just rendered, not a render of the filter's own: that one
  // sets the camera's view angle to degrees(2 atan(tan(radians(a) / 2))),
  // a few ulps off, which moves some of the fixed-point mapper's rays by a
  // fixed-point unit (20 of head-mr's 65536 16-bit values at 128 x 128).
  grab->ShouldRerenderOff();
  grab->Update();
  RgbaImage out;
  out.Width = width;
  out.Height = height;
  out.Rgba.assign(static_cast<size_t>(4) * width * height, 0.0);
  auto* bytes = vtkUnsignedCharArray::SafeDownCast(grab->GetOutput()->GetPointData()->GetScalars());
  if (bytes && bytes->GetNumberOfValues() == static_cast<vtkIdType>(out.Rgba.size()))
  {
    for (size_t i = 0; i < out.Rgba.size(); ++i)
    {
      out.Rgba[i] = bytes->GetValue(static_cast<vtkIdType>(i)) / 255.0;
    }
  }
  return out;
}
// The fixed-point mapper's unsigned-short image as RealRecord::RayImage.
void ReadRayImage(vtkFixedPointVolumeRayCastMapper* mapper, int width, int height, std::vector<double>* out)
{
  out->assign(static_cast<size_t>(4) * width * height, 0.0);
  vtkFixedPointRayCastImage* image = mapper->GetRayCastImage();
  const unsigned short* pixels = image ? image->GetImage() : nullptr;
  if (!pixels)
  {
    return;
  }
  int memory[2], inUse[2], origin[2];
  image->GetImageMemorySize(memory);
  image->GetImageInUseSize(inUse);
  image->GetImageOrigin(origin);
  for (int j = 0; j < inUse[1] && origin[1] + j < height; ++j)
  {
    for (int i = 0; i < inUse[0] && origin[0] + i < width; ++i)
    {
      const unsigned short* p = pixels + 4 * (i + static_cast<size_t>(memory[0]) * j);
      double* q = &(*out)[4 * (origin[0] + i + static_cast<size_t>(width) * (origin[1] + j))];
      for (int c = 0; c < 4; ++c)
      {
        q[c] = p[c] / 32767.0;
      }
    }
  }
}
} // namespace

bool RenderReal(const std::string& renderer, vtkImageData* image, vtkVolumeProperty* property, vtkCamera* camera,
  int width, int height, const RealSettings& settings, RgbaImage* out, RealRecord* record, std::string* error)
{
  const double sampleDistance = settings.SampleDistance;
  const bool jitter = settings.Jitter;
  vtkSmartPointer<vtkVolumeMapper> mapper;
  vtkFixedPointVolumeRayCastMapper* fixedMapper = nullptr;
  if (renderer == "vtk-gpu")
  {
    auto gpu = vtkSmartPointer<vtkOpenGLGPUVolumeRayCastMapper>::New();
    gpu->SetUseJittering(jitter ? 1 : 0);
    gpu->SetAutoAdjustSampleDistances(0);
    gpu->SetSampleDistance(static_cast<float>(sampleDistance));
    mapper = gpu;
  }
  else if (renderer == "vtk-fixed-point")
  {
    if (jitter)
    {
      *error = renderer + " has no ray jitter (only VTK's GPU ray caster has)";
      return false;
    }
    auto fixed = vtkSmartPointer<vtkFixedPointVolumeRayCastMapper>::New();
    fixed->SetNumberOfThreads(1);
    fixed->SetAutoAdjustSampleDistances(0);
    fixed->SetSampleDistance(static_cast<float>(sampleDistance));
    mapper = fixed;
    fixedMapper = fixed;
  }
  else
  {
    *error = "unknown real renderer '" + renderer + "' (known: vtk-gpu, vtk-fixed-point)";
    return false;
  }
  OffscreenWindow w(width, height);
  // The lights before the first render: a renderer without lights makes
  // itself a headlight then, which would light the scene beside the kit.
  if (settings.LightKit)
  {
    vtkNew<vtkLightKit> kit;
    kit->AddLightsToRenderer(w.Renderer);
  }
  if (!OpenGLInfo(w.Window, record, error))
  {
    return false;
  }
  mapper->SetInputData(image);
  mapper->SetBlendMode(settings.BlendMode);
  for (const std::array<double, 6>& plane : settings.ClippingPlanes)
  {
    vtkNew<vtkPlane> p;
    p->SetOrigin(plane[0], plane[1], plane[2]);
    p->SetNormal(plane[3], plane[4], plane[5]);
    mapper->AddClippingPlane(p);
  }
  mapper->SetCropping(settings.Cropping ? 1 : 0);
  mapper->SetCroppingRegionPlanes(settings.CroppingRegionPlanes);
  mapper->SetCroppingRegionFlags(settings.CroppingRegionFlags);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  w.Renderer->AddVolume(volume);
  w.Renderer->GetActiveCamera()->DeepCopy(camera);
  w.Renderer->ResetCameraClippingRange();
  const int maxFrames = 4;
  RgbaImage previous;
  for (int frame = 1; frame <= maxFrames; ++frame)
  {
    w.Window->Render();
    RgbaImage current = ReadBack(w.Window, width, height);
    if (frame > 1 && current.Rgba == previous.Rgba)
    {
      *out = std::move(current);
      record->Renderer = renderer;
      record->Frames = frame;
      record->SampleDistance = sampleDistance;
      record->Jitter = jitter;
      record->BlendMode = settings.BlendMode;
      record->Lights = w.Renderer->GetLights()->GetNumberOfItems();
      record->RayImage.clear();
      if (fixedMapper)
      {
        ReadRayImage(fixedMapper, width, height, &record->RayImage);
      }
      return true;
    }
    previous = std::move(current);
  }
  *error = renderer + ": " + std::to_string(maxFrames) + " frames of the same scene still differ (an unstable renderer)";
  return false;
}

bool JitterNoise(std::vector<float>* table, std::string* error)
{
  static std::mutex lock;
  static std::vector<float> measured;
  std::lock_guard<std::mutex> guard(lock);
  if (!measured.empty())
  {
    *table = measured;
    return true;
  }
  const int n = 68;
  vtkNew<vtkImageData> image;
  image->SetDimensions(n, n, 2);
  image->SetOrigin(-2.0, -2.0, 0.0);
  image->SetSpacing(1.0, 1.0, 1.0);
  vtkNew<vtkFloatArray> ramp;
  ramp->SetName("ramp");
  ramp->SetNumberOfTuples(2 * n * n);
  for (vtkIdType i = 0; i < 2 * n * n; ++i)
  {
    ramp->SetValue(i, i < n * n ? 0.0f : 1.0f);
  }
  image->GetPointData()->SetScalars(ramp);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 1.0);
  opacity->AddPoint(1.0, 1.0);
  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
  colour->AddRGBPoint(1.0, 1.0, 1.0, 1.0);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(colour);
  property->SetInterpolationTypeToLinear();
  OffscreenWindow w(64, 64);
  RealRecord info;
  if (!OpenGLInfo(w.Window, &info, error))
  {
    return false;
  }
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> mapper;
  mapper->SetInputData(image);
  mapper->SetUseJittering(1);
  mapper->SetAutoAdjustSampleDistances(0);
  mapper->SetLockSampleDistanceToInputSpacing(0);
  mapper->SetSampleDistance(1.0);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  w.Renderer->AddVolume(volume);
  vtkCamera* camera = w.Renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(32.0, 32.0, 0.5);
  camera->SetPosition(32.0, 32.0, 10.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelScale(32.0);
  w.Renderer->ResetCameraClippingRange();
  w.Window->Render();
  w.Window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(w.Window);
  grab->SetInputBufferTypeToRGBA();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto* px = vtkUnsignedCharArray::SafeDownCast(grab->GetOutput()->GetPointData()->GetScalars());
  if (!px || px->GetNumberOfValues() != 64 * 64 * 4)
  {
    *error = "the jitter calibration render could not be read back";
    return false;
  }
  std::vector<float> values(64 * 64);
  for (vtkIdType p = 0; p < 64 * 64; ++p)
  {
    const int r = px->GetValue(4 * p), g = px->GetValue(4 * p + 1), b = px->GetValue(4 * p + 2),
              a = px->GetValue(4 * p + 3);
    if (a != 255 || r != g || r != b)
    {
      *error = "the jitter calibration render is not opaque grey: this OpenGL does not render the calibration "
               "scene as VTK's GPU mapper on llvmpipe does";
      return false;
    }
    values[static_cast<size_t>(p)] = static_cast<float>(255 - r) / 255.0f;
  }
  measured = values;
  *table = values;
  return true;
}

vtkSmartPointer<vtkFloatArray> JitterArray(const std::vector<float>& table)
{
  if (table.empty())
  {
    return nullptr;
  }
  auto values = vtkSmartPointer<vtkFloatArray>::New();
  values->SetName("jitter");
  values->SetNumberOfTuples(static_cast<vtkIdType>(table.size()));
  std::copy(table.begin(), table.end(), values->GetPointer(0));
  return values;
}

} // namespace audit
} // namespace pdvr
