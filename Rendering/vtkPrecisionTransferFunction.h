/**
 * @class   vtkPrecisionTransferFunction
 * @brief   the one path from a transfer function to the functions the
 *          precision renderer classifies with
 *
 * A transfer function reaches the renderer from ParaView's colour-map JSON
 * (a file saved by the colour-map editor, a built-in preset of the CLI, or
 * the state of the representation's lookup table and opacity function as
 * vtkSMTransferFunctionProxy::GetStateAsPreset gives it) or from nodes set
 * one by one. All of them are parsed and validated here, by the VTK-free
 * reader in Base/IO/ColourMapJson (which the fuzzer runs), and turned into
 * a vtkPiecewiseFunction opacity and a gray vtkPiecewiseFunction (the
 * luminance of the colour nodes, as the paper renders) or a
 * vtkColorTransferFunction in the preset's colour space. The CLI, the
 * Python package, the landscape filter and the advisor dock all come
 * through this class, so they accept and refuse the same inputs with the
 * same messages.
 */
#pragma once

#include "PrecisionDVRRenderingModule.h"
#include "vtkObject.h"

#include <memory>
#include <string>

class vtkColorTransferFunction;
class vtkPiecewiseFunction;

class PRECISIONDVRRENDERING_EXPORT vtkPrecisionTransferFunction : public vtkObject
{
public:
  static vtkPrecisionTransferFunction* New();
  vtkTypeMacro(vtkPrecisionTransferFunction, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Reads the first preset of ParaView colour-map JSON (a list of presets
   * or one preset object). Returns false, keeping the previous transfer
   * function, and sets LastError when the text is not a usable one.
   */
  bool SetFromJSON(const char* json);

  ///@{
  /**
   * The same transfer function from nodes: opacity (x, a, midpoint,
   * sharpness) and colour (x, r, g, b). Validate() checks them by the rules
   * SetFromJSON applies; an empty opacity list means ParaView's default
   * linear ramp over the colour nodes.
   */
  void AddOpacityNode(double x, double a, double midpoint = 0.5, double sharpness = 0.0);
  void AddColorNode(double x, double r, double g, double b);
  bool Validate();
  ///@}

  /**
   * The functions in data units. Normalized: node positions are on [0, 1]
   * and mapped linearly to [lo, hi] (the CLI's built-in presets); else they
   * are data units already (as ParaView saves them). Gray: colour is the
   * luminance of the colour nodes, into grayColor; else the colour nodes
   * into color in the preset's colour space. Either output may be null.
   * A vtkDiscretizableColorTransferFunction color gets the preset's
   * Discretize and NumberOfTableValues (ParaView's lookup table steps); a
   * discretized preset needs one. Returns false and sets LastError when the transfer function is not
   * valid.
   */
  bool Build(double lo, double hi, bool normalized, bool gray, vtkPiecewiseFunction* opacity,
    vtkPiecewiseFunction* grayColor, vtkColorTransferFunction* color);

  /**
   * The nodes as the renderer classifies with them, in data units, as text
   * that decides its bits (for render-cache keys): opacity x:a:mid:sharp,
   * then colour x:r:g:b (or x:gray), each number with 17 digits.
   */
  std::string NodesKeyText(double lo, double hi, bool normalized, bool gray);

  const char* GetColorSpace();
  const char* GetLastError() { return this->LastError.c_str(); }

  /** The luminance used for gray node values (Base/IO/ColourMapJson.h). */
  static double GrayOf(double r, double g, double b);

protected:
  vtkPrecisionTransferFunction();
  ~vtkPrecisionTransferFunction() override;

private:
  vtkPrecisionTransferFunction(const vtkPrecisionTransferFunction&) = delete;
  void operator=(const vtkPrecisionTransferFunction&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
  std::string LastError;
};
