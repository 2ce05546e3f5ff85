#include "vtkPrecisionAudit.h"

#include "PrecisionAuditImage.h"
#include "PrecisionIceT.h"
#include "PrecisionRealRenderers.h"

#include "Json.h"
#include "NumberText.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDiscretizableColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkImageCast.h"
#include "vtkImageData.h"
#include "vtkLightCollection.h"
#include "vtkLightKit.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPipelineProfileRenderer.h"
#include "vtkPointData.h"
#include "vtkPrecisionTransferFunction.h"
#include "vtkPrecisionRenderSettings.h"
#include "vtkPrecisionVolumeMapper.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkContourValues.h"
#include "vtkVolumeProperty.h"
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <sstream>
#include <vector>

#include <unistd.h>

#ifndef PRECISIONDVR_VERSION
#define PRECISIONDVR_VERSION "unknown"
#endif

vtkStandardNewMacro(vtkPrecisionAudit);

using pdvr::json::Value;
namespace audit = pdvr::audit;

namespace
{
// Each stage in the order the attribution makes it exact, with the profile
// setting that does ("s": the reference's sampling).
struct Stage
{
  const char* Name;
  const char* Change;
};
const std::vector<Stage> GpuStages = { { "table width", "table=exact" }, { "texture quantization", "storage=exact" },
  { "sampling s", "s" }, { "arithmetic", "arithmetic=fp64" }, { "output", "output=float" } };
// A lit scene's: the shader's lighting made the exact renderer's (its
// gradient of texture fetches, its frames and arithmetic) before the output.
const std::vector<Stage> LitGpuStages = { { "table width", "table=exact" },
  { "texture quantization", "storage=exact" }, { "sampling s", "s" }, { "arithmetic", "arithmetic=fp64" },
  { "shading", "shading=exact" }, { "output", "output=float" } };
// N ranks of the GPU mapper composited by IceT: compositing of the ranks'
// RGBA8 images comes before the output's 8 bits.
const std::vector<Stage> IceTStages = { { "table width", "table=exact" }, { "texture quantization", "storage=exact" },
  { "sampling s", "s" }, { "arithmetic", "arithmetic=fp64" }, { "compositing", "compositing=float" },
  { "output", "output=float" } };
// The fixed-point mapper's (FixedPointStages in Base/Pipeline): its 15-bit
// tables, the truncated table index of the sample's scalar, the sampling,
// its 15-bit loop, and its 16-bit image's display into RGBA8.
const std::vector<Stage> FixedPointStages = { { "table", "table=exact" },
  { "texture quantization (the scalar index)", "storage=exact" }, { "sampling s", "s" },
  { "arithmetic", "arithmetic=fp64" }, { "output", "output=float" } };
// A fixed-point scene whose loop the emulation makes exact only as a whole
// (Shade, or a blend mode but Composite: its table, storage and arithmetic
// stages are refused there), so the sampling and the output only; the
// rest stays in the last SNR (docs/audit.md, "Shade under
// vtk-fixed-point").
const std::vector<Stage> FixedPointOuterStages = { { "sampling s", "s" }, { "output", "output=float" } };

int RanksOf(const std::string& renderer, std::string* error)
{
  const std::string prefix = "paraview-icet-";
  if (renderer.compare(0, prefix.size(), prefix) != 0)
  {
    return 0;
  }
  long long n = 0;
  const std::string text = renderer.substr(prefix.size());
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || !pdvr::ParseInteger(text, n) ||
    n < 1 || n > 1024)
  {
    *error = "renderer '" + renderer + "': N in paraview-icet-N must be a number of ranks, 1..1024";
    return -1;
  }
  return static_cast<int>(n);
}

std::string FamilyOf(const std::string& renderer)
{
  if (renderer == "vtk-gpu" || renderer.compare(0, 14, "paraview-icet-") == 0)
  {
    return "vtk-gpu";
  }
  return renderer == "vtk-fixed-point" ? renderer : std::string();
}

Value Number(double v)
{
  return Value::MakeNumber(v);
}

Value Text(const std::string& s)
{
  return Value::MakeString(s);
}

std::string G(double v, int digits = 6)
{
  return pdvr::FormatDouble(v, digits); // printf's %g, in the C locale
}

std::string Fixed2(double v)
{
  pdvr::TextStream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  if (std::isinf(v))
  {
    return v > 0 ? "inf" : "-inf";
  }
  s << v;
  return s.str();
}

std::string SignedFixed2(double v)
{
  return (v >= 0 ? "+" : "") + Fixed2(v);
}

std::string Now()
{
  char text[64];
  const std::time_t t = std::time(nullptr);
  std::tm local{};
  localtime_r(&t, &local);
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%S%z", &local);
  return text;
}

// The pvbatch ParaView installed beside the running program (pvpython,
// paraview, pvserver), else the first on PATH.
std::string FindPvbatch()
{
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof(self) - 1);
  if (n > 0)
  {
    self[n] = '\0';
    const std::string beside = vtksys::SystemTools::GetFilenamePath(self) + "/pvbatch";
    if (vtksys::SystemTools::FileExists(beside, true))
    {
      return beside;
    }
  }
  return vtksys::SystemTools::FindProgram("pvbatch");
}
} // namespace

struct vtkPrecisionAudit::Internals
{
  vtkPrecisionAudit* Self;
  std::string RendererName, Family;
  int Ranks = 0;
  // The scene, as the real renderers, the profile and the reference take it.
  vtkImageData* Image = nullptr;
  vtkNew<vtkPiecewiseFunction> Opacity;
  vtkNew<vtkDiscretizableColorTransferFunction> Colour;
  vtkNew<vtkCamera> Camera;
  int Size[2] = { 0, 0 };
  double Voxel = 1.0, S = 2.0, SampleDistance = 0.5, Unit = 1.0;
  bool Jitter = false;
  bool Shade = false, LightKit = false;
  int Blend = 0;                 // vtkVolumeMapper's blend mode
  std::vector<double> IsoValues; // Isosurface's
  double Material[4] = { 0.1, 0.7, 0.2, 10.0 };
  // The light kit placed for the camera (Shade with LightKit), else none:
  // every renderer's own headlight.
  vtkSmartPointer<vtkLightCollection> Lights;
  std::vector<float> Noise; // VTK's blue noise, measured (jittered and IceT audits)
  Value SceneRecord;
  std::string Error;

  bool Prepare();

  explicit Internals(vtkPrecisionAudit* self)
    : Self(self)
  {
  }

  bool Cancelled()
  {
    if (this->Self->Cancel.load())
    {
      this->Error = "the audit was cancelled";
      return true;
    }
    return false;
  }

  // A property of its own for every render: a real mapper's state (VTK's
  // fixed-point mapper adds a default gradient opacity to the property it
  // draws) must not leak into the simulation's or the reference's.
  vtkSmartPointer<vtkVolumeProperty> Property() const
  {
    auto p = vtkSmartPointer<vtkVolumeProperty>::New();
    p->SetScalarOpacity(this->Opacity);
    p->SetColor(this->Colour);
    p->SetInterpolationTypeToLinear();
    p->SetScalarOpacityUnitDistance(this->Unit);
    p->SetShade(this->Shade ? 1 : 0);
    p->SetAmbient(this->Material[0]);
    p->SetDiffuse(this->Material[1]);
    p->SetSpecular(this->Material[2]);
    p->SetSpecularPower(this->Material[3]);
    for (size_t i = 0; i < this->IsoValues.size(); ++i)
    {
      p->GetIsoSurfaceValues()->SetValue(static_cast<int>(i), this->IsoValues[i]);
    }
    return p;
  }

  audit::IceTScene IceT(vtkImageData* image) const
  {
    audit::IceTScene s;
    s.Image = image;
    s.Opacity = this->Opacity;
    s.Colour = this->Colour;
    s.Camera = this->Camera;
    s.Size[0] = this->Size[0];
    s.Size[1] = this->Size[1];
    s.UnitDistance = this->Unit;
    return s;
  }

  bool NeedNoise()
  {
    if (this->Noise.empty() && !audit::JitterNoise(&this->Noise, &this->Error))
    {
      return false;
    }
    return true;
  }

  bool Snr(const audit::RgbaImage& ref, const audit::RgbaImage& test, double* snr)
  {
    return audit::SnrDb(ref, test, snr, &this->Error);
  }

  // The real renderer's image (of other data or at another s).
  bool Real(vtkImageData* image, double s, audit::RgbaImage* out, Value* record)
  {
    if (this->Cancelled())
    {
      return false;
    }
    if (this->Ranks)
    {
      audit::IceTTools tools;
      tools.Mpiexec = this->Self->Mpiexec.empty() ? vtksys::SystemTools::FindProgram("mpiexec") : this->Self->Mpiexec;
      tools.Pvbatch = this->Self->Pvbatch.empty() ? FindPvbatch() : this->Self->Pvbatch;
      tools.Script = this->Self->IceTScript;
      return audit::RenderRealIceT(this->IceT(image), this->Ranks, tools, out, record, &this->Error);
    }
    const double d = this->Voxel / (s > 0 ? s : this->S);
    audit::RealRecord r;
    audit::RealSettings settings;
    settings.SampleDistance = d;
    settings.Jitter = this->Jitter;
    settings.LightKit = this->Shade && this->LightKit;
    settings.BlendMode = this->Blend;
    if (!audit::RenderReal(this->Family, image, this->Property(), this->Camera, this->Size[0], this->Size[1],
          settings, out, &r, &this->Error))
    {
      return false;
    }
    *record = Value::MakeObject();
    record->Set("renderer", Text(r.Renderer));
    record->Set("opengl_renderer", Text(r.OpenGLRenderer));
    record->Set("opengl_version", Text(r.OpenGLVersion));
    record->Set("frames", Number(r.Frames));
    record->Set("sample_distance", Number(r.SampleDistance));
    record->Set("jitter", Value::MakeBool(r.Jitter));
    record->Set("lights", Number(r.Lights));
    return true;
  }

  // The profile's image (settings: stage overrides; s > 0: another s).
  bool Simulate(vtkImageData* image, const std::string& settings, double s, audit::RgbaImage* out, Value* record)
  {
    if (this->Cancelled())
    {
      return false;
    }
    if (this->Ranks)
    {
      Value unused;
      return this->NeedNoise() &&
        audit::SimulateIceT(
          this->IceT(image), this->Ranks, settings, s, this->Noise, out, record ? record : &unused, &this->Error);
    }
    vtkNew<vtkPipelineProfileRenderer> r;
    r->SetProfile(this->RendererName.c_str());
    r->SetProfileSettings(settings.c_str());
    r->SetSampleDistance(this->Voxel / (s > 0 ? s : this->S));
    r->SetLights(this->Lights);
    r->SetBlendMode(this->Blend);
    if (this->Jitter)
    {
      if (!this->NeedNoise())
      {
        return false;
      }
      r->SetJitterTable(audit::JitterArray(this->Noise));
    }
    if (!r->ComputeImage(image, this->Property(), this->Camera, this->Size[0], this->Size[1]))
    {
      this->Error = "simulation of " + this->RendererName + " (" + (settings.empty() ? std::string("as is") : settings) +
        "): " + r->GetLastError();
      return false;
    }
    *out = audit::FromVtk(r->GetOutputImage());
    if (record)
    {
      *record = Value::MakeObject();
      record->Set("profile", Text(this->RendererName));
      record->Set("settings", Text(settings));
      record->Set("description", Text(r->GetLastDescription()));
      record->Set("opacity_table", Number(r->GetLastOpacityTableWidth()));
      record->Set("colour_table", Number(r->GetLastColourTableWidth()));
    }
    return true;
  }

  // The precision ray caster at p = 53 and s, as the CLI renders.
  bool Exact(double s, audit::RgbaImage* out)
  {
    if (this->Cancelled())
    {
      return false;
    }
    vtkNew<vtkPrecisionVolumeMapper> mapper;
    mapper->SetInputData(this->Image);
    vtkPrecisionRenderSettings* settings = mapper->GetRenderSettings();
    settings->SetPrecision(53);
    settings->SetSamplesPerVoxel(s);
    settings->SetVoxelOpacityUnitDistance(false);
    mapper->SetNumberOfThreads(this->Self->NumberOfThreads);
    vtkPrecisionAudit* self = this->Self;
    mapper->SetAbortCallback([self]() { return self->Cancel.load(); });
    mapper->SetComputeImageLights(this->Lights);
    mapper->SetBlendMode(this->Blend);
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(this->Property());
    if (!mapper->ComputeImage(volume, this->Camera, this->Size[0], this->Size[1]))
    {
      if (this->Cancelled())
      {
        return false;
      }
      this->Error = mapper->GetLastError()[0] ? mapper->GetLastError() : "render failed";
      return false;
    }
    if (this->Cancelled())
    {
      return false;
    }
    *out = audit::FromVtk(mapper->GetOutputImage());
    return true;
  }

  // The converged exact image: s doubled from first until the last
  // doubling changed it by less than floor dB, or s reached last.
  bool Reference(double floorDb, audit::RgbaImage* out, double* sOut, double* convergence)
  {
    double s = 8.0;
    audit::RgbaImage previous, current;
    if (!this->Exact(s, &previous))
    {
      return false;
    }
    while (true)
    {
      if (!this->Exact(2 * s, &current))
      {
        return false;
      }
      s *= 2;
      double converged = 0.0;
      if (!this->Snr(current, previous, &converged))
      {
        return false;
      }
      if (converged >= floorDb || s >= 256.0)
      {
        *out = std::move(current);
        *sOut = s;
        *convergence = converged;
        return true;
      }
      previous = std::move(current);
    }
  }
};

vtkPrecisionAudit::vtkPrecisionAudit()
  : Simulated(vtkSmartPointer<vtkImageData>::New())
{
}

vtkPrecisionAudit::~vtkPrecisionAudit() = default;

void vtkPrecisionAudit::SetInputData(vtkImageData* volume)
{
  this->Input = volume;
  this->Modified();
}

void vtkPrecisionAudit::SetCamera(vtkCamera* camera)
{
  if (!camera)
  {
    this->Camera = nullptr;
  }
  else
  {
    this->Camera = vtkSmartPointer<vtkCamera>::New();
    this->Camera->DeepCopy(camera);
  }
  this->Modified();
}

void vtkPrecisionAudit::RequestCancel()
{
  this->Cancel = true;
}

std::string vtkPrecisionAudit::GetLastMessage()
{
  std::lock_guard<std::mutex> guard(this->MessageMutex);
  return this->LastMessage;
}

void vtkPrecisionAudit::Log(const std::string& line)
{
  {
    std::lock_guard<std::mutex> guard(this->MessageMutex);
    this->LastMessage = line;
  }
  this->InvokeEvent(MessageEvent, const_cast<char*>(line.c_str()));
}

std::string vtkPrecisionAudit::CheckRenderer(const char* name)
{
  const std::string renderer = name ? name : "";
  std::string error;
  if (RanksOf(renderer, &error) < 0)
  {
    return error;
  }
  if (FamilyOf(renderer).empty())
  {
    return "unknown renderer '" + renderer + "' (known: vtk-gpu, vtk-fixed-point, paraview-icet-N)";
  }
  return std::string();
}

std::string vtkPrecisionAudit::MeasureJitterNoise(vtkFloatArray* values)
{
  std::vector<float> table;
  std::string why;
  if (!values)
  {
    return "no array to fill";
  }
  if (!audit::JitterNoise(&table, &why))
  {
    return why;
  }
  values->SetNumberOfComponents(1);
  values->SetNumberOfTuples(static_cast<vtkIdType>(table.size()));
  std::copy(table.begin(), table.end(), values->GetPointer(0));
  return std::string();
}

double vtkPrecisionAudit::ParaViewUnitDistance(vtkImageData* image)
{
  // vtkSMBoundsDomain's approximate_cell_length.
  double b[6];
  image->GetBounds(b);
  const double diagonal =
    std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
  const double cells = static_cast<double>(std::max<vtkIdType>(1, image->GetNumberOfCells()));
  return diagonal > 0 ? diagonal / std::pow(cells, 1.0 / 3.0) : 1.0;
}

// Checks the inputs and builds the scene every render takes: the voxel s
// counts samples per, the sample and unit distances, the transfer
// functions over the data range, the camera with the volume's clipping
// range, the scene record. False with Error.
bool vtkPrecisionAudit::Internals::Prepare()
{
  vtkPrecisionAudit* self = this->Self;
  this->Error = CheckRenderer(self->Renderer.c_str());
  if (!this->Error.empty())
  {
    return false;
  }
  this->RendererName = self->Renderer;
  this->Ranks = RanksOf(self->Renderer, &this->Error);
  this->Family = FamilyOf(self->Renderer);
  this->Jitter = self->Jitter;
  if (this->Jitter && this->Family != "vtk-gpu")
  {
    this->Error = "jitter: VTK's " + self->Renderer + " has no ray jitter (only the GPU ray caster has)";
    return false;
  }
  this->Shade = self->Shade;
  this->LightKit = self->LightKit;
  std::copy(self->Material, self->Material + 4, this->Material);
  if (this->Shade && this->Ranks)
  {
    this->Error = "Shade: the " + self->Renderer + " audit renders the unlit scene only, as yet (its ranks' "
      "pvbatch scene and the IceT simulation are not lit)";
    return false;
  }
  const std::string shadeRefusal = this->Shade ? vtkPipelineProfileRenderer::ShadeRefusal(self->Renderer.c_str()) : "";
  if (!shadeRefusal.empty())
  {
    this->Error = "Shade: " + shadeRefusal + " (renderer " + self->Renderer + ")";
    return false;
  }
  if (this->LightKit && !this->Shade)
  {
    this->Error = "the light kit lights a shaded scene only (turn Shade on)";
    return false;
  }
  this->Blend = self->BlendMode;
  this->IsoValues = self->IsoValues;
  if (this->Blend != 0 && this->Ranks)
  {
    this->Error = "Blend Mode " + std::to_string(this->Blend) + ": the " + self->Renderer +
      " audit composites the ranks' Composite images only, as yet";
    return false;
  }
  const std::string blendRefusal = vtkPipelineProfileRenderer::BlendModeRefusal(self->Renderer.c_str(), this->Blend);
  if (!this->Ranks && !blendRefusal.empty())
  {
    this->Error = blendRefusal + " (renderer " + self->Renderer + ")";
    return false;
  }
  if (this->Blend == 5 && this->IsoValues.empty())
  {
    this->Error = "Blend Mode Isosurface needs at least one iso-value (AddIsoValue, --iso-values)";
    return false;
  }
  vtkImageData* image = self->Input;
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars || scalars->GetNumberOfComponents() != 1 || image->GetNumberOfPoints() < 2)
  {
    this->Error = "the audit needs a volume with one-component point scalars";
    return false;
  }
  if (!self->Camera)
  {
    this->Error = "the audit needs a camera";
    return false;
  }
  if (self->ImageSize[0] < 1 || self->ImageSize[1] < 1)
  {
    this->Error = "the image size must be at least 1 x 1";
    return false;
  }
  this->Image = image;
  this->Size[0] = self->ImageSize[0];
  this->Size[1] = self->ImageSize[1];
  // The voxel s counts samples per: the smallest spacing over the axes
  // with more than one point.
  double spacing[3];
  int dims[3];
  image->GetSpacing(spacing);
  image->GetDimensions(dims);
  this->Voxel = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
  {
    if (dims[k] > 1)
    {
      this->Voxel = std::min(this->Voxel, std::fabs(spacing[k]));
    }
  }
  if (!std::isfinite(this->Voxel))
  {
    this->Voxel = std::fabs(spacing[0]);
  }
  this->S = self->SampleDistance > 0 ? this->Voxel / self->SampleDistance : self->SamplesPerVoxel;
  if (!(this->S > 0) || !std::isfinite(this->S))
  {
    this->Error = "the samples per voxel must be positive";
    return false;
  }
  this->SampleDistance = this->Voxel / this->S;
  this->Unit = self->UnitDistance > 0 ? self->UnitDistance : ParaViewUnitDistance(image);
  double range[2];
  scalars->GetRange(range, 0);
  vtkNew<vtkPrecisionTransferFunction> tf;
  if (!tf->SetFromJSON(self->TransferFunctionJSON.c_str()) ||
    !tf->Build(range[0], range[1], self->NormalizedTransferFunction, false, this->Opacity, nullptr, this->Colour))
  {
    this->Error = std::string("transfer function: ") + tf->GetLastError();
    return false;
  }
  this->SceneRecord = Value::MakeObject();
  if (!self->SceneRecordJSON.empty())
  {
    const std::string why = pdvr::json::Parse(self->SceneRecordJSON, this->SceneRecord);
    if (!why.empty())
    {
      this->Error = "the scene record: " + why;
      return false;
    }
  }
  // The clipping range the real renderers give this camera for this volume
  // (they reset it before they render, and the fixed-point mapper's rays
  // depend on it): the simulation and the reference get the same.
  this->Camera->DeepCopy(self->Camera);
  {
    vtkNew<vtkPrecisionVolumeMapper> mapper;
    mapper->SetInputData(image);
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    vtkNew<vtkRenderer> ren;
    ren->AddVolume(volume);
    ren->SetActiveCamera(this->Camera);
    ren->ResetCameraClippingRange();
  }
  this->Lights = nullptr;
  if (this->Shade && this->LightKit)
  {
    // As a render view places its camera lights (precisiondvr.render.scene_lights).
    vtkNew<vtkRenderer> ren;
    ren->SetActiveCamera(this->Camera);
    vtkNew<vtkLightKit> kit;
    kit->AddLightsToRenderer(ren);
    ren->UpdateLightsGeometryToFollowCamera();
    this->Lights = ren->GetLights();
  }
  return true;
}

bool vtkPrecisionAudit::Run()
{
  this->ResultJSON.clear();
  this->LastError.clear();
  Internals in(this);
  auto fail = [this, &in]() {
    this->LastError = in.Error.empty() ? "the audit failed" : in.Error;
    return false;
  };
  if (!in.Prepare())
  {
    return fail();
  }
  vtkImageData* image = in.Image;
  Value sceneRecord = in.SceneRecord;
  // The modes each mapper lights (VTK's GPU shader Composite and
  // Isosurface; the fixed-point mapper's composite and additive loops).
  const bool gpuLit = in.Shade && (in.Blend == 0 || in.Blend == 5);
  const bool fixedPointLit = in.Shade && (in.Blend == 0 || in.Blend == 4);
  const std::vector<Stage>& stages = in.Ranks ? IceTStages
    : in.Family == "vtk-gpu"                  ? (gpuLit ? LitGpuStages : GpuStages)
    : fixedPointLit || in.Blend != 0          ? FixedPointOuterStages
                                              : FixedPointStages;
  const auto t0 = std::chrono::steady_clock::now();

  audit::RgbaImage real, simulated, ref;
  Value realRecord, simRecord;
  if (!in.Real(image, 0.0, &real, &realRecord))
  {
    return fail();
  }
  const Value* gl = realRecord.Find("opengl_renderer");
  const std::string glName = gl && gl->T == Value::String ? gl->S : "?";
  const Value* frames = realRecord.Find("frames");
  this->Log("real " + this->Renderer + ": " + glName +
    (frames && frames->T == Value::Number ? ", " + std::to_string(static_cast<int>(frames->N)) + " frame(s)" : ""));
  if (in.Family == "vtk-gpu" && gl && gl->T == Value::String && gl->S.find("llvmpipe") == std::string::npos)
  {
    const std::string note = "the vtk-gpu profile emulates Mesa llvmpipe's texture unit; this OpenGL (" + gl->S +
      ") filters differently, so expect the simulation to differ more";
    realRecord.Set("note", Text(note));
    this->Log("note: " + note);
  }
  if (!in.Simulate(image, "", 0.0, &simulated, &simRecord))
  {
    return fail();
  }
  const Value* described = simRecord.Find("description");
  this->Log("simulated: " + (described ? described->S : std::string()));
  double refS = 0.0, convergence = 0.0;
  if (!in.Reference(75.0, &ref, &refS, &convergence))
  {
    return fail();
  }
  double realSnr = 0.0, simSnr = 0.0;
  if (!in.Snr(ref, real, &realSnr) || !in.Snr(ref, simulated, &simSnr))
  {
    return fail();
  }
  double identical = 0.0;
  int largest = 0;
  audit::PixelAgreement(real, simulated, &identical, &largest);
  this->Log("reference: p = 53, s = " + G(refS) + " (last doubling " + [&]() {
    pdvr::TextStream t;
    t.setf(std::ios::fixed);
    t.precision(1);
    t << convergence;
    return t.str();
  }() + " dB)");
  this->Log("real " + Fixed2(realSnr) + " dB, simulated " + Fixed2(simSnr) + " dB against the reference (difference " +
    SignedFixed2(simSnr - realSnr) + " dB); " + Fixed2(100 * identical) + "% of pixels identical, largest difference " +
    std::to_string(largest) + "/255");

  // Attribution: each stage made exact in turn, and alone.
  Value steps = Value::MakeArray();
  {
    std::string settings;
    double s = 0.0, previous = simSnr;
    for (const Stage& stage : stages)
    {
      const bool sampling = std::string(stage.Change) == "s";
      if (sampling)
      {
        s = refS;
      }
      else
      {
        settings += (settings.empty() ? "" : ",") + std::string(stage.Change);
      }
      audit::RgbaImage img, alone;
      double snr = 0.0, aloneSnr = 0.0;
      if (!in.Simulate(image, settings, s, &img, nullptr) || !in.Snr(ref, img, &snr) ||
        !in.Simulate(image, sampling ? "" : stage.Change, sampling ? refS : 0.0, &alone, nullptr) ||
        !in.Snr(ref, alone, &aloneSnr))
      {
        return fail();
      }
      Value step = Value::MakeObject();
      step.Set("stage", Text(stage.Name));
      step.Set("made_exact_by", Text(sampling ? "s=" + G(refS) : std::string(stage.Change)));
      step.Set("snr_db", Number(snr));
      step.Set("gain_db", Number(snr - previous));
      step.Set("gain_alone_db", Number(aloneSnr - simSnr));
      steps.Append(step);
      this->Log("attribution: " + std::string(stage.Name) + " " + SignedFixed2(snr - previous) + " dB");
      previous = snr;
    }
  }

  // Recommendations: single changes, simulated; rendered for real too where
  // the real renderer can make them (a higher s, the data cast to float).
  struct Candidate
  {
    std::string Label, Settings;
    double S;
    std::string Check; // "", "s" or "float data"
  };
  std::vector<Candidate> candidates;
  // The texture format the profile resolved ("storage=unorm8,filter=...").
  std::string storage;
  if (const Value* description = simRecord.Find("description"))
  {
    std::istringstream items(description->S);
    std::string item;
    while (std::getline(items, item, ','))
    {
      if (item.compare(0, 8, "storage=") == 0)
      {
        storage = item.substr(8);
      }
    }
  }
  vtkDataArray* values = image->GetPointData()->GetScalars();
  if (in.Family == "vtk-gpu")
  {
    const Value* o = simRecord.Find("opacity_table");
    const Value* c = simRecord.Find("colour_table");
    const double width = std::max(o ? o->N : 0.0, c ? c->N : 0.0);
    if (width > 0 && width < 4096)
    {
      candidates.push_back({ "transfer-function table 4096", "table=4096", 0.0, "" });
    }
    if (storage == "unorm8" || storage == "snorm8" || storage == "unorm16" || storage == "snorm16")
    {
      candidates.push_back({ "float volume texture (data cast to float)", "storage=fp32", 0.0, "float data" });
    }
    if (in.Ranks > 1)
    {
      candidates.push_back({ "float compositing (IceT RGBA_FLOAT; ParaView 5.11 composites volumes in bytes)",
        "compositing=float", 0.0, "" });
      candidates.push_back({ "float framebuffer and compositing (no such option in VTK 9.2)",
        "output=float,compositing=float", 0.0, "" });
    }
    else
    {
      candidates.push_back({ "float framebuffer (no such option in VTK 9.2)", "output=float", 0.0, "" });
    }
  }
  else
  {
    // One table entry per integer value (a range up to 32767) for these
    // types: cast to float, the data get 32768 entries.
    const int type = values->GetDataType();
    double lohi[2];
    values->GetRange(lohi, 0);
    const bool integerTable = (type == VTK_UNSIGNED_CHAR || type == VTK_SIGNED_CHAR || type == VTK_CHAR ||
                                type == VTK_UNSIGNED_SHORT || type == VTK_SHORT) &&
      lohi[1] - lohi[0] <= 32767;
    if (integerTable)
    {
      candidates.push_back({ "float data (32768-entry tables instead of one per integer value)", "", 0.0, "float data" });
    }
    candidates.push_back({ "float output (no such option in VTK 9.2)", "output=float", 0.0, "" });
  }
  // ParaView's Volume representation has no sample-distance setting: the
  // ranks' s is simulated only.
  std::string sCheck = "s";
  double base = in.S;
  if (in.Ranks)
  {
    sCheck.clear();
    base = 0.0;
    const Value* pieces = simRecord.Find("pieces");
    for (size_t i = 0; pieces && i < pieces->A.size(); ++i)
    {
      const Value* d = pieces->A[i].Find("sample_distance");
      base = std::max(base, in.Voxel / (d ? d->N : 1.0));
    }
  }
  for (int factor : { 2, 4 })
  {
    double s = 0.0;
    pdvr::ParseDouble(G(base * factor, 3), s);
    candidates.push_back({ "s = " + G(s), "", s, sCheck });
  }
  vtkSmartPointer<vtkImageData> asFloat;
  auto castToFloat = [&]() {
    if (!asFloat)
    {
      vtkNew<vtkImageCast> cast;
      cast->SetInputData(image);
      cast->SetOutputScalarTypeToFloat();
      cast->Update();
      asFloat = cast->GetOutput();
    }
    return asFloat.Get();
  };
  struct Recommendation
  {
    double Gain;
    Value Entry;
  };
  std::vector<Recommendation> recs;
  for (const Candidate& c : candidates)
  {
    audit::RgbaImage img;
    // The fixed-point simulation's tables follow the data type: simulate the cast data.
    vtkImageData* simulatedData = c.Check == "float data" && in.Family == "vtk-fixed-point" ? castToFloat() : image;
    double predicted = 0.0;
    if (!in.Simulate(simulatedData, c.Settings, c.S, &img, nullptr) || !in.Snr(ref, img, &predicted))
    {
      return fail();
    }
    Value entry = Value::MakeObject();
    entry.Set("change", Text(c.Label));
    entry.Set("settings", c.Settings.empty() ? Value() : Text(c.Settings));
    entry.Set("s", c.S > 0 ? Number(c.S) : Value());
    entry.Set("predicted_snr_db", Number(predicted));
    entry.Set("predicted_gain_db", Number(predicted - simSnr));
    if (!c.Check.empty())
    {
      audit::RgbaImage realImage;
      Value unused;
      double snr = 0.0;
      if (!in.Real(c.Check == "float data" ? castToFloat() : image, c.S, &realImage, &unused) ||
        !in.Snr(ref, realImage, &snr))
      {
        return fail();
      }
      entry.Set("real_snr_db", Number(snr));
      entry.Set("real_gain_db", Number(snr - realSnr));
    }
    this->Log("recommendation: " + c.Label + " " + SignedFixed2(predicted - simSnr) + " dB");
    recs.push_back({ predicted - simSnr, entry });
  }
  std::stable_sort(
    recs.begin(), recs.end(), [](const Recommendation& a, const Recommendation& b) { return a.Gain > b.Gain; });
  Value recommendations = Value::MakeArray();
  for (Recommendation& r : recs)
  {
    recommendations.Append(std::move(r.Entry));
  }

  Value reference = Value::MakeObject();
  reference.Set("precision", Number(53));
  reference.Set("s", Number(refS));
  reference.Set("last_doubling_snr_db", Number(convergence));
  reference.Set("unit_distance", Number(in.Unit));
  Value record = Value::MakeObject();
  record.Set("command", Text("audit"));
  record.Set("renderer", Text(this->Renderer));
  record.Set("scene", sceneRecord);
  {
    Value lighting = Value::MakeObject();
    lighting.Set("shade", Value::MakeBool(in.Shade));
    if (in.Shade)
    {
      lighting.Set("lights", Text(in.LightKit ? "light kit" : "headlight"));
      lighting.Set("ambient", Number(in.Material[0]));
      lighting.Set("diffuse", Number(in.Material[1]));
      lighting.Set("specular", Number(in.Material[2]));
      lighting.Set("specular_power", Number(in.Material[3]));
    }
    record.Set("lighting", lighting);
  }
  {
    static const char* const modes[] = { "composite", "maximum", "minimum", "average", "additive", "isosurface" };
    Value blend = Value::MakeObject();
    blend.Set("mode", Text(modes[in.Blend]));
    if (in.Blend == 5)
    {
      Value iso = Value::MakeArray();
      for (double v : in.IsoValues)
      {
        iso.Append(Number(v));
      }
      blend.Set("iso_values", iso);
    }
    record.Set("blend", blend);
  }
  record.Set("real_snr_db", Number(realSnr));
  record.Set("simulated_snr_db", Number(simSnr));
  record.Set("difference_db", Number(simSnr - realSnr));
  record.Set("pixels_identical", Number(identical));
  record.Set("largest_pixel_difference_255", Number(largest));
  record.Set("real", realRecord);
  record.Set("simulation", simRecord);
  record.Set("reference", reference);
  record.Set("sample_distance",
    in.Ranks ? Text("ParaView's still-render rule per piece") : Number(in.SampleDistance));
  record.Set("s", in.Ranks ? Value() : Number(in.S));
  record.Set("attribution", steps);
  record.Set("recommendations", recommendations);
  record.Set("seconds", Number(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()));
  record.Set("code_version", Text(this->CodeVersion.empty() ? PRECISIONDVR_VERSION : this->CodeVersion));
  record.Set("created", Text(Now()));
  const std::string text = pdvr::json::Write(record, 2) + "\n";

  if (!this->OutputDirectory.empty())
  {
    const std::string dir = this->OutputDirectory;
    if (!vtksys::SystemTools::MakeDirectory(dir))
    {
      in.Error = "cannot make the output folder " + dir;
      return fail();
    }
    std::string why;
    const std::pair<const char*, const audit::RgbaImage*> images[] = { { "real", &real }, { "reference", &ref },
      { "simulated", &simulated } };
    for (const auto& named : images)
    {
      why = audit::WriteVti(*named.second, dir + "/" + named.first + ".vti");
      why = why.empty() ? audit::WritePng(*named.second, dir + "/" + named.first + ".png") : why;
      if (!why.empty())
      {
        break;
      }
    }
    // Errors of 1/255 show as 1/16 grey, 16/255 and more as white.
    why = why.empty() ? audit::WriteErrorMap(ref, real, 16.0, dir + "/error-real.png") : why;
    why = why.empty() ? audit::WriteErrorMap(ref, simulated, 16.0, dir + "/error-simulated.png") : why;
    why = why.empty() ? audit::WriteErrorMap(real, simulated, 16.0, dir + "/real-vs-simulated.png") : why;
    why = why.empty() ? audit::WriteText(text, dir + "/audit.json") : why;
    if (!why.empty())
    {
      in.Error = why;
      return fail();
    }
  }
  this->ResultJSON = text;
  return true;
}

bool vtkPrecisionAudit::SimulateProfile(const char* settings)
{
  this->LastError.clear();
  Internals in(this);
  pdvr::audit::RgbaImage image;
  Value record;
  if (!in.Prepare() || !in.Simulate(in.Image, settings ? settings : "", 0.0, &image, &record))
  {
    this->LastError = in.Error;
    return false;
  }
  pdvr::audit::ToVtk(image, this->Simulated);
  this->SimulationRecordJSON = pdvr::json::Write(record, 0);
  return true;
}

vtkImageData* vtkPrecisionAudit::GetSimulatedImage()
{
  return this->Simulated;
}

void vtkPrecisionAudit::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Renderer: " << this->Renderer << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1] << "\n";
  os << indent << "OutputDirectory: " << this->OutputDirectory << "\n";
}

void vtkPrecisionAudit::AddIsoValue(double value)
{
  this->IsoValues.push_back(value);
  this->Modified();
}

void vtkPrecisionAudit::RemoveAllIsoValues()
{
  this->IsoValues.clear();
  this->Modified();
}
