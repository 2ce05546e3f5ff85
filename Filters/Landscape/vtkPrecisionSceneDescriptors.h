/**
 * @class vtkPrecisionSceneDescriptors
 * @brief The descriptors of a scene (Base/Study/SceneDescriptors.h: the
 * volume's size, mean optical depth, coverage, the opacity's sharpness,
 * the transfer function's width, the data's bits), from which the
 * descriptor mean model predicts the octave form's parameters without
 * rendering (docs/models.md).
 *
 * Compute() does it at once, for scripts and the validation against the
 * Python training code. As an algorithm it is what the advisor dock
 * computes where the data is (a helper proxy, built-in session or
 * pvserver): its input is the volume; StartCompute updates it, copies the
 * array on rank 0 and computes on a worker thread, so the GUI never waits
 * for a large volume; GetState and GetDescriptorsJSON are polled.
 */
#ifndef vtkPrecisionSceneDescriptors_h
#define vtkPrecisionSceneDescriptors_h

#include "PrecisionDVRLandscapeModule.h"
#include "vtkAlgorithm.h"

#include <memory>
#include <string>

class vtkImageData;

class PRECISIONDVRLANDSCAPE_EXPORT vtkPrecisionSceneDescriptors : public vtkAlgorithm
{
public:
  static vtkPrecisionSceneDescriptors* New();
  vtkTypeMacro(vtkPrecisionSceneDescriptors, vtkAlgorithm);

  /**
   * The descriptors of the volume's point array (its active scalars when
   * arrayName is empty; component 0) under a transfer function (ParaView
   * colour-map JSON; normalized: nodes on [0, 1] of the data range) as
   * JSON {"log2_l": ..., ...}; "" when they cannot be computed, and then
   * GetLastComputeError says why.
   */
  static std::string Compute(
    vtkImageData* volume, const char* arrayName, const char* transferFunctionJSON, bool normalized);
  static std::string GetLastComputeError();

  ///@{
  /** The scene of a background computation. */
  vtkSetStdStringFromCharMacro(ArrayName);
  vtkGetCharFromStdStringMacro(ArrayName);
  vtkSetStdStringFromCharMacro(TransferFunctionJSON);
  vtkGetCharFromStdStringMacro(TransferFunctionJSON);
  ///@}

  /** Starts computing the input's descriptors (a running one is abandoned). */
  void StartCompute();
  enum States
  {
    IDLE = 0,
    RUNNING = 1,
    DONE = 2,
    FAILED = 3
  };
  int GetState();
  const char* GetDescriptorsJSON() const { return this->DescriptorsJSON.c_str(); }
  const char* GetLastError() const { return this->LastError.c_str(); }

  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

protected:
  vtkPrecisionSceneDescriptors();
  ~vtkPrecisionSceneDescriptors() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

private:
  vtkPrecisionSceneDescriptors(const vtkPrecisionSceneDescriptors&) = delete;
  void operator=(const vtkPrecisionSceneDescriptors&) = delete;
  struct Work;
  std::string ArrayName, TransferFunctionJSON, DescriptorsJSON, LastError;
  int State = IDLE;
  bool Starting = false;
  std::unique_ptr<Work> Running;
};

#endif
