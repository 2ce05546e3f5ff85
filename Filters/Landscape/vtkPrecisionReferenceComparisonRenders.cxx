#include "vtkPrecisionReferenceComparisonScene.h"

#include "ContentHash.h"
#include "Landscape.h"
#include "NumberText.h"
#include "NumericsRevision.h"
#include "vtkPrecisionSceneSettings.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkMatrix3x3.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <list>
#include <mutex>

using vtkPrecisionReferenceComparisonCache::CachedImage;

namespace
{
std::string Exact(double v)
{
  return pdvr::FormatDouble(v, 17);
}
} // namespace

// Renders of this process, by content key (the voxels' hash, the scene, the
// numerics): a new run that changes only the format renders one image, and
// the advisor dock's background pre-render (another instance, on a copy of
// the volume) leaves its images here for the pipeline's comparison. Least
// recently used first out, within a memory budget.
namespace
{
class ImageCache
{
public:
  bool Find(const std::string& key, CachedImage& out)
  {
    std::lock_guard<std::mutex> hold(this->Lock);
    for (auto it = this->Entries.begin(); it != this->Entries.end(); ++it)
    {
      if (it->first == key)
      {
        this->Entries.splice(this->Entries.begin(), this->Entries, it);
        out = it->second;
        return true;
      }
    }
    return false;
  }
  void Store(const std::string& key, const CachedImage& image)
  {
    const size_t bytes = image.RGB.size() * sizeof(double);
    if (bytes > Budget)
    {
      return;
    }
    std::lock_guard<std::mutex> hold(this->Lock);
    this->Entries.emplace_front(key, image);
    size_t total = 0;
    for (auto it = this->Entries.begin(); it != this->Entries.end();)
    {
      total += it->second.RGB.size() * sizeof(double);
      it = total > Budget ? this->Entries.erase(it) : std::next(it);
    }
  }

private:
  static constexpr size_t Budget = size_t(256) << 20;
  std::mutex Lock;
  std::list<std::pair<std::string, CachedImage>> Entries;
};

ImageCache& Renders()
{
  static ImageCache cache;
  return cache;
}
} // namespace

void vtkPrecisionReferenceComparison::ComposeKeys(vtkImageData* input, vtkDataArray* scalars, Scene& scene)
{
  vtkCamera* camera = scene.Camera;
  int dims[3];
  input->GetDimensions(dims);
  // What the reference is rendered from (the numerics under test are not in it).
  const double* pos = camera->GetPosition();
  const double* fp = camera->GetFocalPoint();
  const double* up = camera->GetViewUp();
  pdvr::TextStream key;
  // The voxels by the hash of their values (taken once per change of the
  // array), the lattice by value.
  Internals& state = *this->Internal;
  if (state.HashedScalars != scalars || state.HashedScalarsTime != scalars->GetMTime())
  {
    pdvr::ContentHash values;
    values.Add(static_cast<long long>(scalars->GetDataType()));
    values.Add(scalars->GetVoidPointer(0), static_cast<size_t>(scalars->GetNumberOfValues()) * scalars->GetDataTypeSize());
    state.ScalarsHash = values.Hex();
    state.HashedScalars = scalars;
    state.HashedScalarsTime = scalars->GetMTime();
  }
  double spacing[3], origin[3];
  input->GetSpacing(spacing);
  input->GetOrigin(origin);
  key << pdvr::NumericsRevision << "|" << state.ScalarsHash << "|" << dims[0] << "x" << dims[1] << "x" << dims[2];
  for (double v : { spacing[0], spacing[1], spacing[2], origin[0], origin[1], origin[2] })
  {
    key << "," << Exact(v);
  }
  for (int i = 0; i < 9; ++i)
  {
    key << "," << Exact(input->GetDirectionMatrix()->GetData()[i]);
  }
  key << "|" << scene.ArrayName << "|" << this->TransferFunctionJSON << "|grey=" << this->Grayscale
      << "|unit-distance=" << Exact(this->ScalarOpacityUnitDistance);
  for (const double* v : { pos, fp, up })
  {
    key << "|" << Exact(v[0]) << "," << Exact(v[1]) << "," << Exact(v[2]);
  }
  key << "|" << Exact(camera->GetViewAngle()) << ";" << camera->GetParallelProjection() << ";"
      << Exact(camera->GetParallelScale()) << "|" << scene.Width << "x" << scene.Height
      << this->SceneSettings->GetKeyText(camera);
  const std::string base = key.str();
  scene.BaseKey = base;
  // The reference: p bits in the paper's exponent range on the data as it
  // is, with the convention of the render under test.
  scene.ReferenceSettings->SetPrecision(this->ReferencePrecision);
  // The same s as a render under test at the stock distance (s = 0) is that
  // very distance.
  scene.ReferenceSettings->SetSamplesPerVoxel(
    this->ReferenceSamplesPerVoxel > 0 ? this->ReferenceSamplesPerVoxel : this->RenderSettings->GetSamplesPerVoxel());
  scene.ReferenceSettings->SetVoxelOpacityUnitDistance(this->RenderSettings->GetVoxelOpacityUnitDistance());
  scene.ReferenceKey = base + "|reference" + scene.ReferenceSettings->GetKeyText();
  pdvr::TextStream test;
  test << base << "|test" << this->RenderSettings->GetKeyText();
  scene.TestKey = test.str();
}

namespace
{
// The RGB of the mapper's last image (premultiplied, over black), as the
// landscapes compare.
std::vector<double> RGBOf(vtkPrecisionVolumeMapper* m, int width, int height)
{
  const double* src = static_cast<vtkDoubleArray*>(m->GetOutputImage()->GetPointData()->GetScalars())->GetPointer(0);
  std::vector<double> rgb(static_cast<size_t>(width) * height * 3);
  for (size_t i = 0; i < static_cast<size_t>(width) * height; ++i)
  {
    rgb[3 * i] = src[4 * i];
    rgb[3 * i + 1] = src[4 * i + 1];
    rgb[3 * i + 2] = src[4 * i + 2];
  }
  return rgb;
}
} // namespace

std::string vtkPrecisionReferenceComparison::RenderBoth(Scene& scene)
{
  vtkPrecisionVolumeMapper* mapper = scene.Mapper;
  this->LastReferenceReused = Renders().Find(scene.ReferenceKey, scene.Reference);
  CachedImage test;
  const bool testCached = Renders().Find(scene.TestKey, test);
  // Progress: the reference (MPFR at p = 100) costs most of a run.
  const double share = this->LastReferenceReused ? 1.0 : 0.1;
  this->ProgressBase = 0.0;
  this->ProgressShare = share;
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(this);
  progress->SetCallback([](vtkObject* caller, unsigned long, void* self, void*) {
    auto* me = static_cast<vtkPrecisionReferenceComparison*>(self);
    me->UpdateProgress(me->ProgressBase + me->ProgressShare * static_cast<vtkAlgorithm*>(caller)->GetProgress());
  });
  const unsigned long tag = mapper->AddObserver(vtkCommand::ProgressEvent, progress);

  mapper->GetRenderSettings()->DeepCopy(this->RenderSettings);
  scene.LowestPrecision = this->RenderSettings->GetLowestPrecision();
  scene.StagePrecisions = this->RenderSettings->GetEffectivePrecisions();
  std::string err;
  if (!testCached && !mapper->ComputeImage(scene.Actor, scene.Camera, scene.Width, scene.Height))
  {
    err = mapper->GetLastAborted() ? "aborted" : std::string("render under test: ") + mapper->GetLastError();
  }
  else if (!testCached)
  {
    test.RGB = RGBOf(mapper, scene.Width, scene.Height);
    test.Backend = mapper->GetLastBackend();
    test.Seconds = mapper->GetLastRenderSeconds();
    Renders().Store(scene.TestKey, test);
  }
  this->LastRenderSeconds = test.Seconds;
  scene.Backend = test.Backend;
  scene.TestRGB = test.RGB;
  if (err.empty() && !this->LastReferenceReused)
  {
    this->ProgressBase = share;
    this->ProgressShare = 1.0 - share;
    mapper->GetRenderSettings()->DeepCopy(scene.ReferenceSettings);
    if (!mapper->ComputeImage(scene.Actor, scene.Camera, scene.Width, scene.Height))
    {
      err = mapper->GetLastAborted() ? "aborted" : std::string("reference render: ") + mapper->GetLastError();
    }
    else
    {
      scene.Reference.RGB = RGBOf(mapper, scene.Width, scene.Height);
      scene.Reference.Backend = mapper->GetLastBackend();
      scene.Reference.Seconds = mapper->GetLastRenderSeconds();
      Renders().Store(scene.ReferenceKey, scene.Reference);
    }
  }
  this->LastReferenceSeconds = scene.Reference.Seconds;
  mapper->RemoveObserver(tag);
  if (err.empty())
  {
    scene.Fid = pdvr::CompareImages(scene.Reference.RGB.data(), scene.TestRGB.data(), scene.TestRGB.size());
    if (!scene.Fid.Defined)
    {
      err = "the SNR is undefined: " + scene.Fid.Message;
    }
  }
  return err;
}

std::string vtkPrecisionReferenceComparison::AttributeStages(Scene& scene)
{
  // The audit's question for a real renderer's stages (docs/audit.md),
  // asked of the Precision Volume's own: which stage's rounding costs the
  // most here? Each stage alone is moved to fp64 (53 bits, IEEE range: at
  // p <= 24 elsewhere its own error is then below the rest by 2^-29 or
  // more) and the gain in SNR against the same reference is that stage's
  // share. The gains need not add up: errors of several stages can cancel
  // or compound.
  scene.StageGains.clear();
  scene.AttributionNote.clear();
  this->LastStageGains.clear();
  const pdvr::RenderSettings tested = this->RenderSettings->GetValue();
  if (!tested.RendererProfile.empty())
  {
    scene.AttributionNote = "a renderer profile ignores the stage formats: its stages are attributed by the audit";
    return std::string();
  }
  pdvr::StageFormats formats;
  const std::string bad = pdvr::ResolveStageFormats(tested, &formats);
  if (!bad.empty())
  {
    return "stage attribution: " + bad;
  }
  vtkPrecisionVolumeMapper* mapper = scene.Mapper;
  const bool shaded = scene.Property->GetShade(0) != 0;
  pdvr::TextStream gains;
  for (int k = 0; k < pdvr::NumberOfStages; ++k)
  {
    const auto stage = static_cast<pdvr::Stage>(k);
    if (formats.Formats[k].Precision >= 53 || (stage == pdvr::Stage::Shading && !shaded))
    {
      continue;
    }
    pdvr::RenderSettings alone = tested;
    // A stage's named format replaces its precision override (the
    // resolution's order), so naming fp64 is enough; the override is
    // cleared too so that the key says plainly what was rendered.
    const std::string stageName = pdvr::StageName(stage);
    std::string err = pdvr::SetSettingText(alone, std::string(1, static_cast<char>(std::toupper(stageName[0]))) +
        stageName.substr(1) + "Format", "fp64");
    if (err.empty())
    {
      err = pdvr::SetSettingText(alone, std::string(1, static_cast<char>(std::toupper(stageName[0]))) +
          stageName.substr(1) + "Precision", "0");
    }
    if (!err.empty())
    {
      return "stage attribution: " + err;
    }
    vtkNew<vtkPrecisionRenderSettings> holder;
    holder->SetValue(alone);
    const std::string key = scene.BaseKey + "|test" + holder->GetKeyText();
    CachedImage image;
    if (!Renders().Find(key, image))
    {
      mapper->GetRenderSettings()->SetValue(alone);
      if (!mapper->ComputeImage(scene.Actor, scene.Camera, scene.Width, scene.Height))
      {
        return mapper->GetLastAborted() ? "aborted"
                                        : "stage attribution (" + stageName + " in fp64): " + mapper->GetLastError();
      }
      image.RGB = RGBOf(mapper, scene.Width, scene.Height);
      image.Backend = mapper->GetLastBackend();
      image.Seconds = mapper->GetLastRenderSeconds();
      Renders().Store(key, image);
    }
    const pdvr::Fidelity fid =
      pdvr::CompareImages(scene.Reference.RGB.data(), image.RGB.data(), image.RGB.size());
    if (!fid.Defined)
    {
      return "stage attribution (" + stageName + " in fp64): the SNR is undefined: " + fid.Message;
    }
    const double snr = pdvr::ClampedSNR(fid);
    const double gain = snr - pdvr::ClampedSNR(scene.Fid);
    scene.StageGains.push_back({ stageName, formats.Formats[k].Precision, snr, gain });
    gains << (gains.str().empty() ? "" : ",") << stageName << "=" << pdvr::FormatDouble(gain, 6);
  }
  this->LastStageGains = gains.str();
  if (scene.StageGains.empty())
  {
    scene.AttributionNote = "every stage computes in 53 bits or more: nothing to attribute";
  }
  return std::string();
}
