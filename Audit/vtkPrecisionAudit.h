/**
 * @class vtkPrecisionAudit
 * @brief The audit of a real renderer (docs/audit.md): how far the picture a
 * renderer people use shows is from the exact image, and which of its
 * stages costs what. The one engine behind `precision-dvr audit` and the
 * advisor dock's *Audit this Volume* (through vtkPrecisionAuditJob).
 *
 * One scene, four kinds of image, all against the same camera and size:
 *  - real: the renderer itself (VTK's GPU or fixed-point ray caster in an
 *    offscreen window of this process, or N ranks of ParaView's stock
 *    Volume composited by IceT, `mpiexec -np N pvbatch`), read back from
 *    its RGBA8 framebuffer;
 *  - reference: the exact converged image (the precision ray caster at
 *    p = 53, s doubled from 8 until one more doubling changes it by less
 *    than 75 dB, at most s = 256);
 *  - simulated: the renderer's pipeline profile (vtkPipelineProfileRenderer);
 *  - variants: the profile with stages made exact in turn (the
 *    attribution) or changed one at a time (the recommendations, rendered
 *    by the real renderer too where it can make the change).
 * Run() writes audit.json, the three images as .vti and .png and the error
 * maps into OutputDirectory (none when it is empty) and keeps the record
 * (GetResultJSON). It blocks; it may run on a worker thread (every window
 * it opens lives inside one call on that thread), and RequestCancel from
 * any thread stops it after the render in progress (the reference's
 * renders stop within a tile). Progress lines come as MessageEvent with
 * the line as call data, and as GetLastMessage.
 */
#ifndef vtkPrecisionAudit_h
#define vtkPrecisionAudit_h

#include "PrecisionDVRAuditModule.h"
#include "vtkCommand.h"
#include "vtkObject.h"
#include "vtkSmartPointer.h"

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

class vtkCamera;
class vtkFloatArray;
class vtkImageData;

class PRECISIONDVRAUDIT_EXPORT vtkPrecisionAudit : public vtkObject
{
public:
  static vtkPrecisionAudit* New();
  vtkTypeMacro(vtkPrecisionAudit, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** A progress line (call data: the line, const char*). */
  enum
  {
    MessageEvent = vtkCommand::UserEvent + 71
  };

  ///@{
  /**
   * The scene: the volume (its active point scalars, one component), the
   * transfer function as ParaView colour-map JSON (nodes in data units, or
   * on [0, 1] of the data range when normalized: the CLI's presets), the
   * camera (copied; its clipping range is reset to the volume as the real
   * renderers reset it), the image size.
   */
  void SetInputData(vtkImageData* volume);
  vtkSetStdStringFromCharMacro(TransferFunctionJSON);
  vtkGetCharFromStdStringMacro(TransferFunctionJSON);
  vtkSetMacro(NormalizedTransferFunction, bool);
  vtkGetMacro(NormalizedTransferFunction, bool);
  void SetCamera(vtkCamera* camera);
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
  ///@}

  ///@{
  /**
   * The real renderer: "vtk-gpu", "vtk-fixed-point" or "paraview-icet-N";
   * its samples per smallest voxel spacing s (default 2: ParaView's still
   * renders step half the mean spacing), or its sample distance in world
   * units (> 0 replaces s: s = smallest spacing / distance); the scalar
   * opacity unit distance (0, the default: ParaView's, the bounds' diagonal
   * over the cube root of the number of cells); ray jitter as ParaView's
   * Volume representation always has it (vtk-gpu only).
   */
  vtkSetStdStringFromCharMacro(Renderer);
  vtkGetCharFromStdStringMacro(Renderer);
  vtkSetMacro(SamplesPerVoxel, double);
  vtkGetMacro(SamplesPerVoxel, double);
  vtkSetMacro(SampleDistance, double);
  vtkGetMacro(SampleDistance, double);
  vtkSetMacro(UnitDistance, double);
  vtkGetMacro(UnitDistance, double);
  vtkSetMacro(Jitter, bool);
  vtkGetMacro(Jitter, bool);
  ///@}

  ///@{
  /**
   * Lighting (the volume property's Shade, off by default) with the
   * material (ambient, diffuse, specular, specular power; default VTK's
   * 0.1, 0.7, 0.2, 10) by the headlight a renderer makes when it has no
   * light, or by VTK's light kit (ParaView's default lights) placed for the
   * camera: the same lights for the real renderer, the simulation and the
   * reference. The vtk-gpu attribution then has a shading stage
   * (shading=exact, after the arithmetic). paraview-icet-N audits are unlit.
   */
  vtkSetMacro(Shade, bool);
  vtkGetMacro(Shade, bool);
  vtkSetMacro(LightKit, bool);
  vtkGetMacro(LightKit, bool);
  vtkSetVector4Macro(Material, double);
  vtkGetVector4Macro(Material, double);
  ///@}

  ///@{
  /**
   * The blend mode (vtkVolumeMapper's number: 0 Composite, the default, 1
   * Maximum, 2 Minimum, 3 Average Intensity, 4 Additive, 5 Isosurface with
   * the iso-values below) of the real mapper, its simulation and the
   * reference alike. A profile whose mapper does not render the mode (the
   * fixed-point mapper: Average, Isosurface) refuses it before any render,
   * as do paraview-icet-N audits (their ranks composite).
   */
  vtkSetClampMacro(BlendMode, int, 0, 5);
  vtkGetMacro(BlendMode, int);
  void AddIsoValue(double value);
  void RemoveAllIsoValues();
  ///@}

  ///@{
  /**
   * Where the files go ("": none), the scene as the caller names it (JSON,
   * recorded as audit.json's "scene"), the code version recorded, and the
   * threads of the reference renders (0: every core).
   */
  vtkSetStdStringFromCharMacro(OutputDirectory);
  vtkGetCharFromStdStringMacro(OutputDirectory);
  vtkSetStdStringFromCharMacro(SceneRecordJSON);
  vtkGetCharFromStdStringMacro(SceneRecordJSON);
  vtkSetStdStringFromCharMacro(CodeVersion);
  vtkGetCharFromStdStringMacro(CodeVersion);
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * The tools paraview-icet-N starts: mpiexec (default: on PATH), pvbatch
   * (default: beside the running program, else on PATH) and the ranks'
   * script (precisiondvr/icet_ranks.py of the installed Python package).
   */
  vtkSetStdStringFromCharMacro(Mpiexec);
  vtkGetCharFromStdStringMacro(Mpiexec);
  vtkSetStdStringFromCharMacro(Pvbatch);
  vtkGetCharFromStdStringMacro(Pvbatch);
  vtkSetStdStringFromCharMacro(IceTScript);
  vtkGetCharFromStdStringMacro(IceTScript);
  ///@}

  /** The whole audit; false with GetLastError (nothing written then). */
  bool Run();
  /**
   * One image of the renderer's profile with these stage settings (its
   * simulation alone, as `precision-dvr render --profile` draws it): false
   * with GetLastError.
   */
  bool SimulateProfile(const char* settings);
  vtkImageData* GetSimulatedImage();
  const char* GetSimulationRecordJSON() const { return this->SimulationRecordJSON.c_str(); }
  /** Stops a running Run after the render in progress (any thread). */
  void RequestCancel();
  bool GetCancelRequested() const { return this->Cancel.load(); }
  /** audit.json's text after a successful Run. */
  const char* GetResultJSON() const { return this->ResultJSON.c_str(); }
  const char* GetLastError() const { return this->LastError.c_str(); }
  /** The last progress line (any thread). */
  std::string GetLastMessage();

  /** "" for a renderer name Run takes, else why not (checked before any render). */
  static std::string CheckRenderer(const char* name);
  /**
   * VTK's 64 x 64 ray-jitter noise as the real GPU mapper on this machine's
   * OpenGL draws it (4096 values k / 255.0f, rows from the bottom; measured
   * once per process): what vtkPipelineProfileRenderer::SetJitterTable
   * takes. "" when values holds it, else why it cannot be measured.
   */
  static std::string MeasureJitterNoise(vtkFloatArray* values);
  /** ParaView's default ScalarOpacityUnitDistance of an image. */
  static double ParaViewUnitDistance(vtkImageData* image);

protected:
  vtkPrecisionAudit();
  ~vtkPrecisionAudit() override;

private:
  vtkPrecisionAudit(const vtkPrecisionAudit&) = delete;
  void operator=(const vtkPrecisionAudit&) = delete;
  struct Internals;
  friend struct Internals;
  void Log(const std::string& line);

  vtkSmartPointer<vtkImageData> Input;
  vtkSmartPointer<vtkCamera> Camera;
  std::string TransferFunctionJSON;
  bool NormalizedTransferFunction = false;
  int ImageSize[2] = { 200, 200 };
  std::string Renderer = "vtk-gpu";
  double SamplesPerVoxel = 2.0;
  double SampleDistance = 0.0;
  double UnitDistance = 0.0;
  bool Jitter = false;
  bool Shade = false;
  bool LightKit = false;
  double Material[4] = { 0.1, 0.7, 0.2, 10.0 };
  int BlendMode = 0;
  std::vector<double> IsoValues;
  std::string OutputDirectory, SceneRecordJSON, CodeVersion;
  int NumberOfThreads = 0;
  std::string Mpiexec, Pvbatch, IceTScript;
  std::atomic<bool> Cancel{ false };
  std::mutex MessageMutex;
  std::string LastMessage;
  std::string ResultJSON, LastError;
  vtkSmartPointer<vtkImageData> Simulated;
  std::string SimulationRecordJSON;
};

#endif
