#include "vtkPrecisionAdvisor.h"

#include "NumberText.h"

#include "vtkPrecisionCameraSettings.h"
#include "vtkPrecisionErrorModel.h"
#include "vtkPrecisionSceneSettings.h"
#include "vtkSNRLandscape.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

vtkStandardNewMacro(vtkPrecisionAdvisor);

namespace
{
// What a fit depends on besides the voxels: a fit made for one of these is
// not a model of another.
struct SceneKey
{
  std::string Identity, Name, Array, TransferFunction;
  int Quantization = 0;
  bool Parallel = false;
  // The lighting, blend mode, interpolation and region (a copy of the
  // caller's, never changed after), its camera-free key and its words.
  vtkSmartPointer<vtkPrecisionSceneSettings> Settings;
  std::string SettingsKey, SettingsDescription = "plain";
};

// What differs between the scene a fit was made for and the current one,
// as a phrase for the dock ("" when nothing does).
std::string Differences(const SceneKey& fitted, const SceneKey& now)
{
  std::vector<std::string> what;
  if (fitted.Array != now.Array)
  {
    what.push_back("the scalar array (" + fitted.Array + " -> " + now.Array + ")");
  }
  if (fitted.TransferFunction != now.TransferFunction)
  {
    what.push_back("the transfer function");
  }
  if (fitted.Quantization != now.Quantization)
  {
    what.push_back("the quantization q (" + std::to_string(fitted.Quantization) + " -> " +
      std::to_string(now.Quantization) + ")");
  }
  if (fitted.Parallel != now.Parallel)
  {
    what.push_back(now.Parallel ? "the camera (now parallel projection)" : "the camera (now perspective)");
  }
  if (fitted.SettingsKey != now.SettingsKey)
  {
    what.push_back("the lighting, blend mode, interpolation or region (" + fitted.SettingsDescription + " -> " +
      now.SettingsDescription + ")");
  }
  std::string text;
  for (size_t i = 0; i < what.size(); ++i)
  {
    text += (i == 0 ? "" : i + 1 == what.size() ? " and " : ", ") + what[i];
  }
  return text;
}

struct FittedModel
{
  SceneKey Scene;
  std::string ModelJSON;
  int Images = 0;
  std::vector<std::array<double, 4>> Rendered; // p, q, s, SNR of each image the fit used
};

// One background fit: its inputs (copied), its thread and its result.
struct FitJob
{
  SceneKey Scene;
  vtkSmartPointer<vtkImageData> Volume;
  vtkNew<vtkPrecisionErrorModel> Model;
  std::thread Worker;
  std::atomic<bool> Finished{ false };
  bool Ok = false;
  std::string Error, ModelJSON;
  int Images = 0;
  double Seconds = 0.0;

  ~FitJob()
  {
    if (this->Worker.joinable())
    {
      this->Model->RequestCancel();
      this->Worker.join();
    }
  }
};
std::string MeanDescription(const std::string& form)
{
  return form == "paper" ? "paper's mean model (Table 3)" : "octave form's mean model (our training scenes)";
}

// What a scene's descriptors depend on: the data set, its array and the
// transfer function (not q or the camera).
std::string DescriptorKey(const SceneKey& k)
{
  return k.Identity + "\n" + k.Array + "\n" + k.TransferFunction;
}
} // namespace

struct vtkPrecisionAdvisor::Internals
{
  SceneKey Now;
  std::map<std::string, FittedModel> Fits; // by model form, then data identity
  std::string Form = "octave";
  bool Loaded = false;
  std::string LoadedPath, LoadedJSON;
  vtkNew<vtkPrecisionErrorModel> Active;
  std::string ActiveSource = "mean"; // what Active holds now: "mean", "loaded" or a fit's JSON
  std::string Description, StaleReason, LastError;
  std::unique_ptr<FitJob> Job;
  std::string JobDataName;
  int LastPoints = 0;
  double LastFitSeconds = 0.0;
  std::unique_ptr<SceneKey> External; // the scene a fit run elsewhere is for
  std::string DescriptorsFor, Descriptors; // the descriptors of one scene (DescriptorKey), as JSON

  bool DescriptorModel() const
  {
    return this->Form == "octave" && !this->Descriptors.empty() && this->DescriptorsFor == DescriptorKey(this->Now);
  }

  const FittedModel* FitForNow() const
  {
    const auto it = this->Fits.find(this->FitKey(this->Now.Identity));
    return it == this->Fits.end() ? nullptr : &it->second;
  }
  std::string FitKey(const std::string& identity) const { return this->Form + "|" + identity; }
};

vtkPrecisionAdvisor::vtkPrecisionAdvisor()
  : Internal(new Internals)
{
}

vtkPrecisionAdvisor::~vtkPrecisionAdvisor() = default;

void vtkPrecisionAdvisor::SetScene(const char* dataIdentity, const char* dataName, const char* arrayName,
  const char* transferFunctionJSON, int quantization, bool parallelProjection)
{
  SceneKey k;
  k.Identity = dataIdentity ? dataIdentity : "";
  k.Name = dataName ? dataName : "";
  k.Array = arrayName ? arrayName : "";
  k.TransferFunction = transferFunctionJSON ? transferFunctionJSON : "";
  k.Quantization = quantization;
  k.Parallel = parallelProjection;
  // The scene settings stay until SetSceneSettings gives others.
  k.Settings = this->Internal->Now.Settings;
  k.SettingsKey = this->Internal->Now.SettingsKey;
  k.SettingsDescription = this->Internal->Now.SettingsDescription;
  this->Internal->Now = k;
  this->Modified();
}

void vtkPrecisionAdvisor::SetSceneSettings(vtkPrecisionSceneSettings* settings)
{
  SceneKey& k = this->Internal->Now;
  k.Settings = vtkSmartPointer<vtkPrecisionSceneSettings>::New();
  k.Settings->DeepCopy(settings);
  k.SettingsKey = k.Settings->GetKeyText(nullptr);
  k.SettingsDescription = k.Settings->GetDescription();
  this->Modified();
}

void vtkPrecisionAdvisor::SetSceneDescriptors(const char* descriptorsJSON)
{
  Internals& in = *this->Internal;
  in.Descriptors = descriptorsJSON ? descriptorsJSON : "";
  in.DescriptorsFor = DescriptorKey(in.Now);
  this->Modified();
}

bool vtkPrecisionAdvisor::HasSceneDescriptors()
{
  return this->Internal->DescriptorModel();
}

int vtkPrecisionAdvisor::GetModelState()
{
  Internals& in = *this->Internal;
  if (in.Loaded)
  {
    return LOADED;
  }
  const FittedModel* f = in.FitForNow();
  if (!f)
  {
    return MEAN;
  }
  return Differences(f->Scene, in.Now).empty() ? FITTED : STALE;
}

const char* vtkPrecisionAdvisor::GetStaleReason()
{
  Internals& in = *this->Internal;
  const FittedModel* f = in.FitForNow();
  in.StaleReason = (!in.Loaded && f) ? Differences(f->Scene, in.Now) : std::string();
  if (!in.StaleReason.empty())
  {
    in.StaleReason += " changed since the fit";
  }
  return in.StaleReason.c_str();
}

vtkPrecisionErrorModel* vtkPrecisionAdvisor::GetModel()
{
  Internals& in = *this->Internal;
  const int state = this->GetModelState();
  // Reloaded only when what it should hold changed (the dock asks often).
  std::string want = "mean:" + in.Form;
  if ((state == MEAN || state == STALE) && in.DescriptorModel())
  {
    want = "descriptors:" + in.Descriptors;
  }
  if (state == LOADED)
  {
    want = "loaded:" + in.LoadedJSON;
  }
  else if (state == FITTED)
  {
    want = in.FitForNow()->ModelJSON;
  }
  if (want != in.ActiveSource)
  {
    const double l = in.Active->GetRayLength();
    if ((state == MEAN || state == STALE) && in.DescriptorModel())
    {
      in.Active->SetFromSceneDescriptors(in.Descriptors.c_str());
      in.Active->SetScenario(("descriptor mean model of " + in.Now.Name).c_str());
    }
    else if (state == MEAN || state == STALE)
    {
      in.Active->SetForm(in.Form.c_str());
    }
    else
    {
      in.Active->FromJSON(state == LOADED ? in.LoadedJSON.c_str() : want.c_str());
    }
    in.Active->SetRayLength(l); // the scene's l, set by the caller
    in.ActiveSource = want;
  }
  return in.Active;
}

const char* vtkPrecisionAdvisor::GetModelDescription()
{
  Internals& in = *this->Internal;
  switch (this->GetModelState())
  {
    case LOADED:
      in.Description = "model loaded from " + in.LoadedPath;
      break;
    case FITTED:
      in.Description = "instance model of " + in.Now.Name + " (" + std::to_string(in.FitForNow()->Images) +
        " images)";
      break;
    case STALE:
      in.Description = (in.DescriptorModel() ? "descriptor mean model of " + in.Now.Name : MeanDescription(in.Form)) +
        "; the instance model of " + in.Now.Name + " is stale";
      break;
    default:
      in.Description = in.DescriptorModel() ? "descriptor mean model of " + in.Now.Name + " (octave form)"
                                            : MeanDescription(in.Form);
  }
  return in.Description.c_str();
}

void vtkPrecisionAdvisor::UseMeanModel()
{
  // Also leaves this data set's fit: "Mean" means the mean model here.
  this->Internal->Loaded = false;
  this->Internal->Fits.erase(this->Internal->FitKey(this->Internal->Now.Identity));
  this->Modified();
}

bool vtkPrecisionAdvisor::SetModelForm(const char* form)
{
  vtkNew<vtkPrecisionErrorModel> check;
  if (!form || !check->SetForm(form))
  {
    this->Internal->LastError = std::string("unknown model form '") + (form ? form : "") + "' (octave or paper)";
    return false;
  }
  if (this->Internal->Form != form)
  {
    this->Internal->Form = form;
    this->Modified();
  }
  return true;
}

const char* vtkPrecisionAdvisor::GetModelForm()
{
  return this->Internal->Form.c_str();
}

bool vtkPrecisionAdvisor::LoadModel(const char* path)
{
  Internals& in = *this->Internal;
  vtkNew<vtkPrecisionErrorModel> m;
  if (!path || !m->Load(path))
  {
    in.LastError = std::string("could not load ") + (path ? path : "(no file)") + ": " + m->GetLastError();
    return false;
  }
  in.Loaded = true;
  in.LoadedPath = path;
  in.LoadedJSON = m->ToJSON();
  this->Modified();
  return true;
}

bool vtkPrecisionAdvisor::StartFit(vtkImageData* volume, int imageSize, const char* cacheDirectory)
{
  Internals& in = *this->Internal;
  if (in.Job)
  {
    in.LastError = "a fit is already running (for " + in.JobDataName + ")";
    return false;
  }
  if (!volume || volume->GetNumberOfPoints() == 0 || in.Now.TransferFunction.empty())
  {
    in.LastError = "the fit needs image data and a transfer function";
    return false;
  }
  auto job = std::make_unique<FitJob>();
  job->Scene = in.Now;
  // A copy: the pipeline may replace or modify its data while the fit runs.
  job->Volume = vtkSmartPointer<vtkImageData>::New();
  job->Volume->DeepCopy(volume);
  vtkPrecisionErrorModel* m = job->Model;
  m->SetForm(in.Form.c_str());
  m->SetInputData(job->Volume);
  m->SetFitQuantization(in.Now.Quantization);
  vtkSNRLandscape* L = m->GetLandscapeFilter();
  L->SetTransferFunctionJSON(in.Now.TransferFunction.c_str());
  L->SetNormalizedTransferFunction(false);
  L->SetImageSize(imageSize, imageSize);
  L->GetCameraSettings()->SetParallelProjection(in.Now.Parallel);
  if (in.Now.Settings)
  {
    L->GetSceneSettings()->DeepCopy(in.Now.Settings);
  }
  L->SetCacheDirectory(cacheDirectory ? cacheDirectory : "");
  // One process fits (rank 0 of a pvserver): sharing the renders out over
  // the ranks would wait for ranks that do not take part.
  L->SetDistributeOverRanks(false);
  // One core is left to the caller (the GUI's event loop): with every core
  // rendering, the loop stalled up to 120 ms on 2 cores under load.
  L->SetNumberOfThreads(std::max(1, static_cast<int>(std::thread::hardware_concurrency()) - 1));
  // The worker thread must not print: in the GUI, VTK's messages go to
  // ParaView's Output Messages window, a Qt widget of the GUI thread (a
  // message from the worker left the GUI deaf to clicks). The fit's own
  // error (GetLastError) says what went wrong.
  vtkNew<vtkCallbackCommand> quiet;
  for (vtkObject* o : { static_cast<vtkObject*>(L), static_cast<vtkObject*>(L->GetExecutive()) })
  {
    o->AddObserver(vtkCommand::ErrorEvent, quiet);
    o->AddObserver(vtkCommand::WarningEvent, quiet);
  }
  FitJob* j = job.get();
  job->Worker = std::thread([j]() {
    const auto t0 = std::chrono::steady_clock::now();
    j->Ok = j->Model->FitInstancePS();
    j->Error = j->Ok ? std::string() : j->Model->GetLastError();
    if (j->Ok)
    {
      j->ModelJSON = j->Model->ToJSON();
      j->Images = j->Model->GetImagesUsed();
    }
    j->Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    j->Finished = true;
  });
  in.JobDataName = in.Now.Name;
  in.Job = std::move(job);
  in.LastError.clear();
  return true;
}

int vtkPrecisionAdvisor::PollFit()
{
  Internals& in = *this->Internal;
  if (!in.Job)
  {
    return FIT_IDLE;
  }
  if (!in.Job->Finished)
  {
    return FIT_RUNNING;
  }
  if (in.Job->Worker.joinable())
  {
    in.Job->Worker.join();
  }
  std::unique_ptr<FitJob> job = std::move(in.Job);
  in.LastPoints = job->Model->GetPointsDone();
  in.LastFitSeconds = job->Seconds;
  if (job->Model->GetCancelRequested())
  {
    in.LastError = "the fit was cancelled";
    return FIT_CANCELLED;
  }
  if (!job->Ok)
  {
    in.LastError = job->Error;
    return FIT_FAILED;
  }
  FittedModel f;
  f.Scene = job->Scene;
  f.ModelJSON = job->ModelJSON;
  f.Images = job->Images;
  for (int i = 0; i < job->Model->GetNumberOfFitImages(); ++i)
  {
    f.Rendered.push_back({ job->Model->GetFitImage(i, 0), job->Model->GetFitImage(i, 1),
      job->Model->GetFitImage(i, 2), job->Model->GetFitImage(i, 3) });
  }
  // Under the form it was fitted in (the form may have changed since).
  in.Fits[std::string(job->Model->GetForm()) + "|" + f.Scene.Identity] = f;
  in.Loaded = false; // a fit replaces a loaded model
  this->Modified();
  return FIT_DONE;
}

int vtkPrecisionAdvisor::GetNumberOfFitImages()
{
  const FittedModel* f = this->GetModelState() == FITTED ? this->Internal->FitForNow() : nullptr;
  return f ? static_cast<int>(f->Rendered.size()) : 0;
}

double vtkPrecisionAdvisor::GetFitImage(int i, int component)
{
  const FittedModel* f = this->GetModelState() == FITTED ? this->Internal->FitForNow() : nullptr;
  if (!f || i < 0 || i >= static_cast<int>(f->Rendered.size()) || component < 0 || component > 3)
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return f->Rendered[static_cast<size_t>(i)][static_cast<size_t>(component)];
}

void vtkPrecisionAdvisor::CancelFit()
{
  if (this->Internal->Job)
  {
    this->Internal->Job->Model->RequestCancel();
  }
}

int vtkPrecisionAdvisor::WaitForFit()
{
  if (this->Internal->Job)
  {
    this->Internal->Job->Worker.join(); // PollFit then finds it finished
  }
  return this->PollFit();
}

bool vtkPrecisionAdvisor::IsFitting()
{
  return this->Internal->Job != nullptr;
}

int vtkPrecisionAdvisor::GetFitPointsDone()
{
  Internals& in = *this->Internal;
  return in.Job ? in.Job->Model->GetPointsDone() : in.LastPoints;
}

void vtkPrecisionAdvisor::BeginExternalFit()
{
  Internals& in = *this->Internal;
  in.External = std::make_unique<SceneKey>(in.Now);
  in.JobDataName = in.Now.Name;
}

bool vtkPrecisionAdvisor::InstallExternalFit(
  const char* modelJSON, int images, double seconds, const char* imagesText)
{
  Internals& in = *this->Internal;
  vtkNew<vtkPrecisionErrorModel> check;
  if (!in.External)
  {
    in.LastError = "no fit was begun elsewhere";
    return false;
  }
  if (!modelJSON || !check->FromJSON(modelJSON))
  {
    in.LastError = std::string("the fit's model does not parse: ") + check->GetLastError();
    in.External.reset();
    return false;
  }
  FittedModel f;
  f.Scene = *in.External;
  f.ModelJSON = modelJSON;
  f.Images = images;
  std::istringstream lines(imagesText ? imagesText : "");
  std::string line;
  while (std::getline(lines, line))
  {
    // "p q s snr", each number as pdvr::FormatDouble writes it (locale-free).
    std::array<double, 4> v{};
    std::istringstream fields(line);
    std::string field;
    int n = 0;
    while (n < 4 && fields >> field && pdvr::ParseDouble(field, v[static_cast<size_t>(n)]))
    {
      ++n;
    }
    if (n == 4)
    {
      f.Rendered.push_back(v);
    }
  }
  in.Fits[std::string(check->GetForm()) + "|" + f.Scene.Identity] = f;
  in.External.reset();
  in.Loaded = false;
  in.LastPoints = images;
  in.LastFitSeconds = seconds;
  this->Modified();
  return true;
}

const char* vtkPrecisionAdvisor::GetFitDataName()
{
  return this->Internal->JobDataName.c_str();
}

double vtkPrecisionAdvisor::GetLastFitSeconds()
{
  return this->Internal->LastFitSeconds;
}

const char* vtkPrecisionAdvisor::GetLastError()
{
  return this->Internal->LastError.c_str();
}

void vtkPrecisionAdvisor::Forget(const char* dataIdentity)
{
  for (const char* form : { "octave", "paper" })
  {
    this->Internal->Fits.erase(std::string(form) + "|" + (dataIdentity ? dataIdentity : ""));
  }
  this->Modified();
}

void vtkPrecisionAdvisor::ForgetAll()
{
  this->Internal->Fits.clear();
  this->Internal->Loaded = false;
  this->Modified();
}

void vtkPrecisionAdvisor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scene: " << this->Internal->Now.Name << " (" << this->Internal->Now.Identity << ")\n";
  os << indent << "ModelState: " << this->GetModelState() << "\n";
  os << indent << "Fits: " << this->Internal->Fits.size() << "\n";
  os << indent << "Fitting: " << (this->Internal->Job ? "yes" : "no") << "\n";
}
