/**
 * @class vtkPrecisionAuditJob
 * @brief *Audit this Volume* where the data is: the advisor dock drives this
 * through a proxy (built-in session or pvserver alike) and never holds the
 * data or waits for the audit.
 *
 * Its input is the volume. StartAudit updates it (the whole extent) and, on
 * rank 0, copies the point array named ArrayName as the scalars of a volume
 * of its own and runs vtkPrecisionAudit on it on a worker thread (the
 * reference renders leave one core to the GUI); it returns at once. The
 * client polls GetAuditState, the last progress line and the seconds, and
 * at the end audit.json's text and the folder its files went to, all
 * information-only properties: each poll is one short round trip.
 * CancelAudit stops it after the render in progress. The scene comes as
 * the view gives it: the camera's position, focal point, view up and
 * angle, the image size, the sample distance (0: ParaView's still-render
 * rule for the input's spacing and extent, which vtkSmartVolumeMapper locks
 * its mappers to) and the unit distance, the colour map and opacity as
 * ParaView colour-map JSON in data units.
 */
#ifndef vtkPrecisionAuditJob_h
#define vtkPrecisionAuditJob_h

#include "PrecisionDVRAuditModule.h"
#include "vtkAlgorithm.h"

#include <atomic>
#include <memory>
#include <string>
#include <thread>
#include <vector>

class vtkPrecisionAudit;

class PRECISIONDVRAUDIT_EXPORT vtkPrecisionAuditJob : public vtkAlgorithm
{
public:
  static vtkPrecisionAuditJob* New();
  vtkTypeMacro(vtkPrecisionAuditJob, vtkAlgorithm);

  ///@{
  /** The scene (vtkPrecisionAudit's, as a view gives it). */
  vtkSetStdStringFromCharMacro(ArrayName);
  vtkSetStdStringFromCharMacro(TransferFunctionJSON);
  vtkSetStdStringFromCharMacro(Renderer);
  vtkSetVector2Macro(ImageSize, int);
  vtkSetVector3Macro(CameraPosition, double);
  vtkSetVector3Macro(CameraFocalPoint, double);
  vtkSetVector3Macro(CameraViewUp, double);
  vtkSetMacro(CameraViewAngle, double);
  vtkSetMacro(SampleDistance, double);
  vtkSetMacro(UnitDistance, double);
  vtkSetMacro(Jitter, bool);
  /**
   * Shade with the material (ambient, diffuse, specular, specular power)
   * and the lights: VTK's light kit placed for the camera (ParaView's
   * default lights) or, without LightKit, the headlight a renderer makes
   * (vtkPrecisionAudit's).
   */
  vtkSetMacro(Shade, bool);
  vtkSetMacro(LightKit, bool);
  vtkSetVector4Macro(Material, double);
  /** The blend mode (vtkVolumeMapper's number) and Isosurface's iso-values (vtkPrecisionAudit's). */
  vtkSetClampMacro(BlendMode, int, 0, 5);
  void AddIsoValue(double value) { this->IsoValues.push_back(value); }
  void RemoveAllIsoValues() { this->IsoValues.clear(); }
  /** What the scene is, in words (recorded in audit.json's scene). */
  vtkSetStdStringFromCharMacro(Source);
  ///@}

  /** Starts an audit of the input (returns at once); a running one is cancelled first. */
  void StartAudit();
  void CancelAudit();

  enum AuditStates
  {
    AUDIT_IDLE = 0,
    AUDIT_RUNNING = 1,
    AUDIT_DONE = 2,
    AUDIT_FAILED = 3,
    AUDIT_CANCELLED = 4
  };
  ///@{
  /** Where the audit stands (a finished one's thread is joined here). */
  int GetAuditState();
  const char* GetAuditMessage();
  double GetElapsedSeconds();
  /** audit.json's text, once done. */
  const char* GetResultJSON();
  /** The folder of this audit's files ($TMPDIR/precisiondvr-audit-*, the previous one's goes). */
  const char* GetOutputFolder() const { return this->Folder.c_str(); }
  const char* GetLastError();
  ///@}

  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

protected:
  vtkPrecisionAuditJob();
  ~vtkPrecisionAuditJob() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

private:
  vtkPrecisionAuditJob(const vtkPrecisionAuditJob&) = delete;
  void operator=(const vtkPrecisionAuditJob&) = delete;
  void Stop();
  bool Begin(vtkInformationVector** in);

  std::string ArrayName, TransferFunctionJSON, Renderer = "vtk-gpu", Source;
  int ImageSize[2] = { 200, 200 };
  double CameraPosition[3] = { 0, 0, 1 }, CameraFocalPoint[3] = { 0, 0, 0 }, CameraViewUp[3] = { 0, 1, 0 };
  double CameraViewAngle = 30.0, SampleDistance = 0.0, UnitDistance = 0.0;
  bool Jitter = false;
  bool Shade = false, LightKit = false;
  double Material[4] = { 0.1, 0.7, 0.2, 10.0 };
  int BlendMode = 0;
  std::vector<double> IsoValues;
  bool Starting = false;
  int State = AUDIT_IDLE;
  std::string Folder, ResultJSON, LastError, Message;
  struct Run;
  std::unique_ptr<Run> Running;
};

#endif
