#include "vtkSNRLandscape.h"

#include "ContentHash.h"
#include "Landscape.h"
#include "LandscapeFeatures.h"
#include "ColourMapJson.h"
#include "NumericsRevision.h"
#include "NumberText.h"
#include "RenderCache.h"
#include "vtkFixedPointQuantizer.h"
#include "vtkPrecisionVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMatrix3x3.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

vtkStandardNewMacro(vtkSNRLandscape);

struct vtkSNRLandscape::Internals
{
  std::vector<std::array<double, 2>> OpacityNodes;
  std::vector<std::array<double, 4>> ColourNodes;
  // The hash of the last input's voxel values, and what it was taken of.
  std::string ScalarsHash;
  const vtkDataArray* HashedScalars = nullptr;
  vtkMTimeType HashedScalarsTime = 0;
};

namespace
{
// Backend codes of the landscape's Backend array.
int BackendCode(const std::string& name)
{
  return name == "mpfr" ? 0 : name == "fast" ? 1 : name == "cache" ? 2 : -1;
}
const char* BackendNameOf(int code)
{
  return code == 0 ? "mpfr" : code == 1 ? "fast" : code == 2 ? "cache" : "?";
}

// Why an SNR is undefined, carried across ranks as a number.
int NoteCode(const pdvr::Fidelity& f)
{
  if (f.Defined)
  {
    return 0;
  }
  return f.Message.find("all zero") != std::string::npos ? 1
    : f.Message.find("not finite") != std::string::npos  ? 2
                                                          : 3;
}
const char* NoteText(int code)
{
  switch (code)
  {
    case 1:
      return "SNR undefined: the reference image is all zero";
    case 2:
      return "SNR undefined: the image has NaN or infinite pixels (the format overflowed)";
    case 3:
      return "SNR undefined";
  }
  return "";
}

std::string Exact(double v)
{
  return pdvr::FormatDouble(v, 17);
}
}

vtkSNRLandscape::vtkSNRLandscape()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(3);
}

vtkSNRLandscape::~vtkSNRLandscape() = default;

void vtkSNRLandscape::AddOpacityNode(double x, double a)
{
  this->Internal->OpacityNodes.push_back({ x, a });
  this->Modified();
}

void vtkSNRLandscape::RemoveAllOpacityNodes()
{
  this->Internal->OpacityNodes.clear();
  this->Modified();
}

void vtkSNRLandscape::AddColourNode(double x, double r, double g, double b)
{
  this->Internal->ColourNodes.push_back({ x, r, g, b });
  this->Modified();
}

void vtkSNRLandscape::RemoveAllColourNodes()
{
  this->Internal->ColourNodes.clear();
  this->Modified();
}

bool vtkSNRLandscape::Fail(const std::string& message)
{
  this->LastError = message;
  vtkErrorMacro(<< message);
  return false;
}

int vtkSNRLandscape::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkSNRLandscape::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkImageData" : "vtkTable");
  return 1;
}

vtkImageData* vtkSNRLandscape::GetLandscape()
{
  return vtkImageData::SafeDownCast(this->GetOutputDataObject(0));
}

vtkTable* vtkSNRLandscape::GetTable()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

vtkTable* vtkSNRLandscape::GetFeatures()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(2));
}

vtkTypeBool vtkSNRLandscape::ProcessRequest(
  vtkInformation* request, vtkInformationVector** in, vtkInformationVector* out)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_INFORMATION()))
  {
    return this->RequestInformation(request, in, out);
  }
  if (request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_UPDATE_EXTENT()))
  {
    return this->RequestUpdateExtent(request, in, out);
  }
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    return this->RequestData(request, in, out);
  }
  return this->Superclass::ProcessRequest(request, in, out);
}

namespace
{
// The swept axes; q capped at the data's own resolution (dataBits; 0 when
// unknown).
std::string BuildSpec(
  const vtkSNRLandscape* self, int kind, int dataBits, pdvr::LandscapeSpec& spec, pdvr::LandscapePlan& plan)
{
  spec = pdvr::LandscapeSpec();
  spec.Kind = static_cast<pdvr::SweepKind>(kind);
  spec.Reference = static_cast<pdvr::ReferenceKind>(const_cast<vtkSNRLandscape*>(self)->GetReferenceKind());
  auto* s = const_cast<vtkSNRLandscape*>(self);
  const int* pr = s->GetPrecisionRange();
  spec.P = pdvr::IntegerRange(pr[0], pr[1], s->GetPrecisionStep());
  if (spec.P.empty())
  {
    pdvr::TextStream msg;
    msg << "precision range " << pr[0] << ".." << pr[1] << " step " << s->GetPrecisionStep() << " is empty";
    return msg.str();
  }
  if (kind != vtkSNRLandscape::SWEEP_PS)
  {
    const int* qr = s->GetQuantizationRange();
    int hi = qr[1];
    if (dataBits > 0 && hi > dataBits)
    {
      hi = dataBits; // the data resolves no more
    }
    spec.Q = pdvr::IntegerRange(qr[0], hi, s->GetQuantizationStep());
    if (spec.Q.empty())
    {
      pdvr::TextStream msg;
      msg << "quantization range " << qr[0] << ".." << qr[1] << " (capped at the data's " << dataBits
          << " bits) step " << s->GetQuantizationStep() << " is empty";
      return msg.str();
    }
  }
  if (kind != vtkSNRLandscape::SWEEP_PQ)
  {
    const double* sr = s->GetSamplesPerVoxelRange();
    spec.S = pdvr::RealRange(sr[0], sr[1], s->GetSamplesPerVoxelStep());
    if (spec.S.empty())
    {
      pdvr::TextStream msg;
      msg << "sampling-rate range " << sr[0] << ".." << sr[1] << " step " << s->GetSamplesPerVoxelStep()
          << " is empty";
      return msg.str();
    }
  }
  spec.FixedQ = s->GetFixedQuantization();
  if (dataBits > 0 && spec.FixedQ > dataBits)
  {
    pdvr::TextStream msg;
    msg << "fixed quantization q=" << spec.FixedQ << " exceeds the data's own resolution of " << dataBits
        << " bits";
    return msg.str();
  }
  spec.FixedS = s->GetFixedSamplesPerVoxel();
  spec.ReferenceP = s->GetReferencePrecision();
  spec.ReferenceQ = 0;
  spec.ReferenceS = s->GetReferenceSamplesPerVoxel();
  return pdvr::PlanLandscape(spec, &plan);
}

int DataBitsOf(vtkInformation* inInfo)
{
  vtkInformation* scalars =
    vtkDataObject::GetActiveFieldInformation(inInfo, vtkDataObject::FIELD_ASSOCIATION_POINTS,
      vtkDataSetAttributes::SCALARS);
  if (scalars && scalars->Has(vtkDataObject::FIELD_ARRAY_TYPE()))
  {
    return vtkFixedPointQuantizer::ResolutionBits(scalars->Get(vtkDataObject::FIELD_ARRAY_TYPE()));
  }
  return 0;
}

void Geometry(const pdvr::LandscapeSpec& spec, const pdvr::LandscapePlan& plan, int extent[6], double origin[3],
  double spacing[3])
{
  for (int k = 0; k < 3; ++k)
  {
    extent[2 * k] = 0;
    extent[2 * k + 1] = std::max(plan.Dimensions[k], 1) - 1;
    origin[k] = 0.0;
    spacing[k] = 1.0;
  }
  auto axis = [&](int k, double first, double step) {
    origin[k] = first;
    spacing[k] = step;
  };
  axis(0, spec.P.empty() ? 0 : spec.P[0], spec.P.size() > 1 ? spec.P[1] - spec.P[0] : 1);
  if (spec.Kind == pdvr::SweepKind::PS)
  {
    axis(1, spec.S.empty() ? 0 : spec.S[0], spec.S.size() > 1 ? spec.S[1] - spec.S[0] : 1);
  }
  else
  {
    axis(1, spec.Q.empty() ? 0 : spec.Q[0], spec.Q.size() > 1 ? spec.Q[1] - spec.Q[0] : 1);
    if (spec.Kind == pdvr::SweepKind::PQS)
    {
      axis(2, spec.S.empty() ? 0 : spec.S[0], spec.S.size() > 1 ? spec.S[1] - spec.S[0] : 1);
    }
  }
}
}

int vtkSNRLandscape::RequestInformation(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out)
{
  pdvr::LandscapeSpec spec;
  pdvr::LandscapePlan plan;
  const int bits = DataBitsOf(in[0]->GetInformationObject(0));
  if (!BuildSpec(this, this->SweepKind, bits, spec, plan).empty())
  {
    // A one-point placeholder; RequestData reports the error.
    spec.P = { 2 };
    spec.Q = { 2 };
    spec.S = { 1 };
    pdvr::PlanLandscape(spec, &plan);
  }
  int extent[6];
  double origin[3], spacing[3];
  Geometry(spec, plan, extent, origin, spacing);
  vtkInformation* info = out->GetInformationObject(0);
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  info->Set(vtkDataObject::ORIGIN(), origin, 3);
  info->Set(vtkDataObject::SPACING(), spacing, 3);
  info->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 0);
  return 1;
}

int vtkSNRLandscape::RequestUpdateExtent(vtkInformation*, vtkInformationVector** in, vtkInformationVector*)
{
  // Every rank renders whole images, so every rank needs the whole volume.
  vtkInformation* inInfo = in[0]->GetInformationObject(0);
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::EXACT_EXTENT(), 1);
  return 1;
}

int vtkSNRLandscape::RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out)
{
  const auto t0 = std::chrono::steady_clock::now();
  this->LastError.clear();
  this->LastWarnings.clear();
  this->FeaturesJSON.clear();
  this->LastImagesRendered = 0;
  this->LastCacheHits = 0;
  vtkImageData* volumeIn = vtkImageData::GetData(in[0]);
  vtkImageData* landscape = vtkImageData::GetData(out, 0);
  vtkTable* table = vtkTable::GetData(out, 1);
  vtkTable* features = vtkTable::GetData(out, 2);
  landscape->Initialize();
  table->Initialize();
  features->Initialize();
  if (!volumeIn || volumeIn->GetNumberOfPoints() == 0 || !volumeIn->GetPointData()->GetScalars())
  {
    return this->Fail("the input must be a non-empty vtkImageData with point scalars") ? 1 : 0;
  }
  vtkDataArray* scalars = volumeIn->GetPointData()->GetScalars();
  const int dataBits = vtkFixedPointQuantizer::ResolutionBits(scalars->GetDataType());
  pdvr::LandscapeSpec spec;
  pdvr::LandscapePlan plan;
  std::string err = BuildSpec(this, this->SweepKind, dataBits, spec, plan);
  if (!err.empty())
  {
    return this->Fail(err) ? 1 : 0;
  }
  if (this->ImageSize[0] < 1 || this->ImageSize[1] < 1 || this->ImageSize[0] > 16384 ||
    this->ImageSize[1] > 16384)
  {
    pdvr::TextStream msg;
    msg << "image size " << this->ImageSize[0] << "x" << this->ImageSize[1] << " must be 1..16384 pixels a side";
    return this->Fail(msg.str()) ? 1 : 0;
  }

  // The volume as the mapper sees it (a shallow copy: the pipeline's data is
  // never modified).
  vtkNew<vtkImageData> volumeData;
  volumeData->ShallowCopy(volumeIn);
  double range[2];
  scalars->GetRange(range, 0);

  // Transfer function.
  vtkNew<vtkPiecewiseFunction> opacity;
  vtkNew<vtkPiecewiseFunction> grey;
  vtkNew<vtkColorTransferFunction> colour;
  std::vector<std::array<double, 4>> opacityNodes, colourNodes; // x, a, mid, sharp / x, r, g, b
  std::string colorSpace = "RGB";
  if (!this->TransferFunctionJSON.empty())
  {
    pdvr::ColourMapPreset preset;
    err = pdvr::ParseColourMapJson(this->TransferFunctionJSON, &preset);
    if (!err.empty())
    {
      return this->Fail("transfer function JSON: " + err) ? 1 : 0;
    }
    colourNodes = preset.RGBPoints;
    opacityNodes = preset.Points;
    colorSpace = preset.ColorSpace;
    if (opacityNodes.empty())
    {
      // ParaView saves colour maps without opacity: a linear ramp, its default.
      opacityNodes.push_back({ colourNodes.front()[0], 0.0, 0.5, 0.0 });
      opacityNodes.push_back({ colourNodes.back()[0], 1.0, 0.5, 0.0 });
    }
  }
  else
  {
    for (const auto& n : this->Internal->OpacityNodes)
    {
      opacityNodes.push_back({ n[0], n[1], 0.5, 0.0 });
    }
    colourNodes = this->Internal->ColourNodes;
    if (opacityNodes.empty() || colourNodes.empty())
    {
      return this->Fail("no transfer function: set TransferFunctionJSON or add opacity and colour nodes") ? 1 : 0;
    }
  }
  for (size_t j = 1; j < opacityNodes.size(); ++j)
  {
    if (!(opacityNodes[j][0] > opacityNodes[j - 1][0]))
    {
      return this->Fail("opacity nodes must be sorted by increasing x (node " + std::to_string(j) + ")") ? 1 : 0;
    }
  }
  for (size_t j = 1; j < colourNodes.size(); ++j)
  {
    if (!(colourNodes[j][0] > colourNodes[j - 1][0]))
    {
      return this->Fail("colour nodes must be sorted by increasing x (node " + std::to_string(j) + ")") ? 1 : 0;
    }
  }
  auto xOf = [&](double v) { return this->NormalizedTransferFunction ? range[0] + v * (range[1] - range[0]) : v; };
  for (const auto& n : opacityNodes)
  {
    if (!std::isfinite(n[0]) || !(n[1] >= 0.0 && n[1] <= 1.0))
    {
      return this->Fail("opacity node (" + Exact(n[0]) + ", " + Exact(n[1]) + ") must have a finite x and a in [0, 1]")
        ? 1 : 0;
    }
    opacity->AddPoint(xOf(n[0]), n[1], n[2], n[3]);
  }
  const bool greyscale = this->Greyscale;
  for (const auto& n : colourNodes)
  {
    for (int k = 1; k < 4; ++k)
    {
      if (!std::isfinite(n[0]) || !(n[k] >= 0.0 && n[k] <= 1.0))
      {
        return this->Fail("colour node at x=" + Exact(n[0]) + " must have a finite x and r, g, b in [0, 1]") ? 1 : 0;
      }
    }
    // Luminance of the colour: the paper renders greyscale.
    grey->AddPoint(xOf(n[0]), std::min(1.0, std::max(0.0, 0.2126 * n[1] + 0.7152 * n[2] + 0.0722 * n[3])));
    colour->AddRGBPoint(xOf(n[0]), n[1], n[2], n[3]);
  }
  if (colorSpace == "Lab" || colorSpace == "lab")
  {
    colour->SetColorSpaceToLab();
  }
  else if (colorSpace == "Diverging" || colorSpace == "diverging")
  {
    colour->SetColorSpaceToDiverging();
  }
  else if (colorSpace == "HSV" || colorSpace == "hsv")
  {
    colour->SetColorSpaceToHSV();
  }
  else
  {
    colour->SetColorSpaceToRGB();
  }

  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  if (greyscale)
  {
    property->SetColor(grey);
  }
  else
  {
    property->SetColor(colour);
  }
  property->SetInterpolationTypeToLinear();

  // Camera.
  vtkNew<vtkCamera> camera;
  double b[6];
  volumeData->GetBounds(b);
  const double centre[3] = { (b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2 };
  double radius = 0.5 * std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
                          (b[5] - b[4]) * (b[5] - b[4]));
  if (!(radius > 0))
  {
    radius = 1.0;
  }
  if (!(this->ViewAngle > 0 && this->ViewAngle < 180))
  {
    return this->Fail("view angle " + Exact(this->ViewAngle) + " must be between 0 and 180 degrees") ? 1 : 0;
  }
  if (this->UseExplicitCamera)
  {
    camera->SetPosition(this->CameraPosition);
    camera->SetFocalPoint(this->CameraFocalPoint);
    camera->SetViewUp(this->CameraViewUp);
  }
  else
  {
    const double* d = this->CameraDirection;
    const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(n > 0) || !std::isfinite(n))
    {
      return this->Fail("camera direction must be finite and not zero") ? 1 : 0;
    }
    const double dist = radius / std::sin(this->ViewAngle * M_PI / 180.0 / 2);
    camera->SetFocalPoint(centre[0], centre[1], centre[2]);
    camera->SetPosition(centre[0] + dist * d[0] / n, centre[1] + dist * d[1] / n, centre[2] + dist * d[2] / n);
    if (std::fabs(d[1]) > 0.99 * n)
    {
      camera->SetViewUp(0, 0, 1);
    }
    else
    {
      camera->SetViewUp(0, 1, 0);
    }
  }
  camera->OrthogonalizeViewUp();
  camera->SetViewAngle(this->ViewAngle);
  if (this->ParallelProjection)
  {
    camera->ParallelProjectionOn();
    camera->SetParallelScale(radius);
  }

  vtkNew<vtkPrecisionVolumeMapper> mapper;
  mapper->SetInputData(volumeData);
  mapper->SetExponentMin(this->ExponentMin);
  mapper->SetExponentMax(this->ExponentMax);
  mapper->SetSubnormals(this->Subnormals);
  mapper->SetBackend(this->Backend);
  mapper->SetNumberOfThreads(this->NumberOfThreads);
  mapper->SetAbortCallback([this]() { return this->GetAbortExecute() != 0; });
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  const int width = this->ImageSize[0], height = this->ImageSize[1];

  // The cache key: everything but p, q, s that decides the bits. Threads,
  // back-end and skipping are left out: they never change a bit.
  // The voxels are hashed once per change of the scalars (a model fit
  // updates this filter once per image); the geometry every time.
  Internals& state = *this->Internal;
  if (state.HashedScalars != scalars || state.HashedScalarsTime != scalars->GetMTime())
  {
    pdvr::ContentHash values;
    values.Add(static_cast<long long>(scalars->GetDataType()));
    values.Add(static_cast<long long>(scalars->GetNumberOfComponents()));
    values.Add(scalars->GetVoidPointer(0),
      static_cast<size_t>(scalars->GetNumberOfValues()) * scalars->GetDataTypeSize());
    state.ScalarsHash = values.Hex();
    state.HashedScalars = scalars;
    state.HashedScalarsTime = scalars->GetMTime();
  }
  pdvr::ContentHash dataHash;
  {
    int dims[3];
    double spacing[3], origin[3];
    volumeData->GetDimensions(dims);
    volumeData->GetSpacing(spacing);
    volumeData->GetOrigin(origin);
    dataHash.Add(dims, sizeof dims);
    dataHash.Add(spacing, sizeof spacing);
    dataHash.Add(origin, sizeof origin);
    dataHash.Add(volumeData->GetDirectionMatrix()->GetData(), 9 * sizeof(double));
    dataHash.Add(state.ScalarsHash);
  }
  pdvr::TextStream key;
  key << pdvr::NumericsRevision << "|data=" << dataHash.Hex() << "|grey=" << greyscale
      << "|space=" << (greyscale ? "-" : colorSpace) << "|opacity=";
  for (const auto& n : opacityNodes)
  {
    key << Exact(xOf(n[0])) << ":" << Exact(n[1]) << ":" << Exact(n[2]) << ":" << Exact(n[3]) << ",";
  }
  key << "|colour=";
  for (const auto& n : colourNodes)
  {
    key << Exact(xOf(n[0])) << ":" << Exact(n[1]) << ":" << Exact(n[2]) << ":" << Exact(n[3]) << ",";
  }
  {
    const double* pos = camera->GetPosition();
    const double* fp = camera->GetFocalPoint();
    const double* up = camera->GetViewUp();
    key << "|camera=" << Exact(pos[0]) << "," << Exact(pos[1]) << "," << Exact(pos[2]) << ";" << Exact(fp[0])
        << "," << Exact(fp[1]) << "," << Exact(fp[2]) << ";" << Exact(up[0]) << "," << Exact(up[1]) << ","
        << Exact(up[2]) << ";" << Exact(camera->GetViewAngle()) << ";" << camera->GetParallelProjection()
        << ";" << Exact(camera->GetParallelScale());
  }
  key << "|size=" << width << "x" << height << "|emin=" << this->ExponentMin << "|emax=" << this->ExponentMax
      << "|sub=" << this->Subnormals << "|rgb-over-black";
  this->LastSceneKey = key.str();

  pdvr::RenderCache cache;
  err = cache.Open(this->CacheDirectory);
  if (!err.empty())
  {
    return this->Fail(err) ? 1 : 0;
  }

  pdvr::LandscapeRunner runner;
  runner.ImageValues = static_cast<size_t>(width) * height * 3;
  runner.Cache = cache.Enabled() ? &cache : nullptr;
  runner.SceneKey = this->LastSceneKey;
  runner.Render = [&](const pdvr::RenderParameters& r, std::vector<double>& rgb, pdvr::RenderOutcome& outcome) {
    mapper->SetPrecision(r.P);
    mapper->SetQuantization(r.Q);
    mapper->SetSamplesPerVoxel(r.S);
    if (!mapper->ComputeImage(volume, camera, width, height))
    {
      return std::string(mapper->GetLastError());
    }
    vtkDataArray* rgba = mapper->GetOutputImage()->GetPointData()->GetScalars();
    const double* src = static_cast<vtkDoubleArray*>(rgba)->GetPointer(0);
    for (size_t i = 0; i < static_cast<size_t>(width) * height; ++i)
    {
      rgb[3 * i] = src[4 * i];
      rgb[3 * i + 1] = src[4 * i + 1];
      rgb[3 * i + 2] = src[4 * i + 2];
    }
    outcome.Seconds = mapper->GetLastRenderSeconds();
    outcome.Backend = mapper->GetLastBackend();
    return std::string();
  };
  runner.Abort = [this]() { return this->GetAbortExecute() != 0; };
  runner.Progress = [this](double f) { this->UpdateProgress(f); };
  runner.Warn = [this](const std::string& w) {
    this->LastWarnings += w + "\n";
    vtkWarningMacro(<< w);
  };

  // Partition over MPI ranks (whole reference groups), run, gather on rank 0.
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const int ranks = (this->DistributeOverRanks && controller) ? controller->GetNumberOfProcesses() : 1;
  const int rank = ranks > 1 ? controller->GetLocalProcessId() : 0;
  const std::vector<std::vector<size_t>> parts = pdvr::PartitionPlan(plan, ranks);
  std::vector<pdvr::LandscapeRow> rows;
  int rendered = 0;
  err = runner.Run(plan, parts[static_cast<size_t>(rank)], rows, &rendered);

  constexpr int Fields = 7; // point, raw SNR, note, identical, seconds, from cache, backend
  std::vector<double> mine;
  for (const auto& row : rows)
  {
    mine.insert(mine.end(), { static_cast<double>(row.Point), row.Fid.SNRdB, static_cast<double>(NoteCode(row.Fid)),
                              row.Fid.Identical ? 1.0 : 0.0, row.Seconds, row.FromCache ? 1.0 : 0.0,
                              static_cast<double>(BackendCode(row.Backend)) });
  }
  std::vector<double> all = mine;
  int failed = err.empty() ? 0 : 1;
  int totalRendered = rendered;
  if (ranks > 1)
  {
    int flags[2] = { failed, rendered }, maxFlags[2] = { 0, 0 }, sums[2] = { 0, 0 };
    controller->AllReduce(flags, maxFlags, 1, vtkCommunicator::MAX_OP);
    controller->AllReduce(flags + 1, sums + 1, 1, vtkCommunicator::SUM_OP);
    if (maxFlags[0] && !failed)
    {
      err = "another MPI rank failed (see its error)";
    }
    failed = maxFlags[0];
    totalRendered = sums[1];
    vtkIdType length = static_cast<vtkIdType>(mine.size());
    std::vector<vtkIdType> lengths(static_cast<size_t>(ranks)), offsets(static_cast<size_t>(ranks));
    controller->Gather(&length, lengths.data(), 1, 0);
    vtkIdType total = 0;
    for (int r = 0; r < ranks; ++r)
    {
      offsets[r] = total;
      total += lengths[r];
    }
    all.assign(rank == 0 ? static_cast<size_t>(total) : 0, 0.0);
    controller->GatherV(mine.data(), all.data(), length, lengths.data(), offsets.data(), 0);
  }
  this->LastImagesRendered = totalRendered;
  this->LastSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (failed)
  {
    if (err == "aborted")
    {
      this->LastError = "landscape aborted; completed renders are in the cache";
      return 1;
    }
    return this->Fail("landscape: " + err) ? 1 : 0;
  }
  if (rank != 0)
  {
    return 1; // rank 0 holds the gathered landscape
  }

  // Assemble the outputs on rank 0.
  const size_t n = plan.Points.size();
  std::vector<double> raw(n, std::numeric_limits<double>::quiet_NaN()), clamped(raw), seconds(n, 0.0);
  std::vector<int> notes(n, 3), fromCache(n, 0), backends(n, -1);
  std::vector<char> seen(n, 0);
  for (size_t i = 0; i + Fields <= all.size(); i += Fields)
  {
    const size_t p = static_cast<size_t>(all[i]);
    if (p >= n)
    {
      continue;
    }
    seen[p] = 1;
    raw[p] = all[i + 1];
    notes[p] = static_cast<int>(all[i + 2]);
    clamped[p] = notes[p] ? raw[p] : std::max(0.0, raw[p]);
    seconds[p] = all[i + 4];
    fromCache[p] = static_cast<int>(all[i + 5]);
    backends[p] = static_cast<int>(all[i + 6]);
  }
  for (size_t p = 0; p < n; ++p)
  {
    if (!seen[p])
    {
      return this->Fail("landscape point " + std::to_string(p) + " was not computed by any rank") ? 1 : 0;
    }
  }
  int extent[6];
  double origin[3], spacing[3];
  Geometry(spec, plan, extent, origin, spacing);
  landscape->SetExtent(extent);
  landscape->SetOrigin(origin);
  landscape->SetSpacing(spacing);
  auto doubles = [&](const char* name, const std::vector<double>& v) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
    for (size_t i = 0; i < v.size(); ++i)
    {
      a->SetValue(static_cast<vtkIdType>(i), v[i]);
    }
    return a;
  };
  auto ints = [&](const char* name, const std::vector<int>& v) {
    vtkNew<vtkIntArray> a;
    a->SetName(name);
    a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
    for (size_t i = 0; i < v.size(); ++i)
    {
      a->SetValue(static_cast<vtkIdType>(i), v[i]);
    }
    return a;
  };
  {
    auto snr = doubles("SNR_dB", clamped);
    landscape->GetPointData()->SetScalars(snr);
    landscape->GetPointData()->AddArray(doubles("SNR_raw_dB", raw));
    landscape->GetPointData()->AddArray(doubles("RenderSeconds", seconds));
    landscape->GetPointData()->AddArray(ints("FromCache", fromCache));
    landscape->GetPointData()->AddArray(ints("Backend", backends));
    vtkNew<vtkStringArray> names;
    names->SetName("BackendNames");
    names->InsertNextValue("0 mpfr, 1 fast, 2 cache");
    landscape->GetFieldData()->AddArray(names);
  }
  {
    std::vector<double> pv(n), qv(n), sv(n), rp(n), rq(n), rs(n);
    for (size_t i = 0; i < n; ++i)
    {
      pv[i] = plan.Points[i].P;
      qv[i] = plan.Points[i].Q;
      sv[i] = plan.Points[i].S;
      const pdvr::RenderParameters& r = plan.References[plan.ReferenceOf[i]];
      rp[i] = r.P;
      rq[i] = r.Q;
      rs[i] = r.S;
    }
    table->AddColumn(doubles("p", pv));
    table->AddColumn(doubles("q", qv));
    table->AddColumn(doubles("s", sv));
    table->AddColumn(doubles("SNR_dB", clamped));
    table->AddColumn(doubles("SNR_raw_dB", raw));
    table->AddColumn(doubles("render_seconds", seconds));
    vtkNew<vtkStringArray> backendColumn, noteColumn;
    backendColumn->SetName("backend");
    noteColumn->SetName("note");
    for (size_t i = 0; i < n; ++i)
    {
      backendColumn->InsertNextValue(BackendNameOf(backends[i]));
      noteColumn->InsertNextValue(NoteText(notes[i]));
    }
    table->AddColumn(backendColumn);
    table->AddColumn(ints("from_cache", fromCache));
    table->AddColumn(doubles("reference_p", rp));
    table->AddColumn(doubles("reference_q", rq));
    table->AddColumn(doubles("reference_s", rs));
    table->AddColumn(noteColumn);
  }
  for (int v : fromCache)
  {
    this->LastCacheHits += v;
  }

  // Features of a 2-D landscape.
  if (spec.Kind != pdvr::SweepKind::PQS)
  {
    const bool pq = spec.Kind == pdvr::SweepKind::PQ;
    std::vector<double> pAxis(spec.P.begin(), spec.P.end()), xAxis;
    if (pq)
    {
      xAxis.assign(spec.Q.begin(), spec.Q.end());
    }
    else
    {
      xAxis = spec.S;
    }
    // l: the lattice resolution along the view, as the paper's s*l.
    int dims[3];
    volumeData->GetDimensions(dims);
    const double l = std::max(dims[0], std::max(dims[1], dims[2]));
    const pdvr::LandscapeFeatures f = pdvr::ExtractFeatures(clamped, pAxis, xAxis, pq, l);
    this->FeaturesJSON = pdvr::FeaturesToJson(f);
    std::vector<double> x, flat, start, k, m, res, plateau, ridge;
    for (const auto& c : f.Columns)
    {
      x.push_back(c.X);
      flat.push_back(c.FlatEnd);
      start.push_back(c.Start);
      k.push_back(c.Rise.Valid ? c.Rise.Coefficients[0] : std::numeric_limits<double>::quiet_NaN());
      m.push_back(c.Rise.Valid ? c.Rise.Coefficients[1] : std::numeric_limits<double>::quiet_NaN());
      res.push_back(c.Rise.Valid ? c.Rise.Residual : std::numeric_limits<double>::quiet_NaN());
      plateau.push_back(c.Plateau);
      ridge.push_back(c.Ridge);
    }
    features->AddColumn(doubles(pq ? "q" : "s", x));
    features->AddColumn(doubles("flat_end_p", flat));
    features->AddColumn(doubles("start_p", start));
    features->AddColumn(doubles(pq ? "II_slope_db_per_bit" : "V_slope_db_per_bit", k));
    features->AddColumn(doubles(pq ? "II_intercept_db" : "V_intercept_db", m));
    features->AddColumn(doubles("rise_residual_db", res));
    features->AddColumn(doubles("plateau_db", plateau));
    features->AddColumn(doubles("ridge_p", ridge));
    vtkNew<vtkStringArray> json;
    json->SetName("FeaturesJSON");
    json->InsertNextValue(this->FeaturesJSON);
    features->GetFieldData()->AddArray(json);
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSNRLandscape::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SweepKind: " << this->SweepKind << "\n";
  os << indent << "ReferenceKind: " << this->ReferenceKind << "\n";
  os << indent << "PrecisionRange: " << this->PrecisionRange[0] << " " << this->PrecisionRange[1] << "\n";
  os << indent << "QuantizationRange: " << this->QuantizationRange[0] << " " << this->QuantizationRange[1] << "\n";
  os << indent << "SamplesPerVoxelRange: " << this->SamplesPerVoxelRange[0] << " "
     << this->SamplesPerVoxelRange[1] << " step " << this->SamplesPerVoxelStep << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << "x" << this->ImageSize[1] << "\n";
  os << indent << "CacheDirectory: " << this->CacheDirectory << "\n";
}
