/**
 * @class vtkPrecisionSceneSettings
 * @brief The scene beyond the transfer function and the camera, for a
 * render that has no view of its own (vtkSNRLandscape,
 * vtkPrecisionReferenceComparison, the advisor's fit, the command line):
 * Shade with its material and the lights, the blend mode with its
 * iso-values, the interpolation, the cropping region and the clipping
 * planes. Declared once here, as VTK's volume property, mapper and
 * renderer hold them; Apply puts them on a vtkPrecisionVolumeMapper and its
 * volume property, so a study renders the scene the view draws
 * (docs/numerics.md 3.10-3.12).
 *
 * Defaults are the plain scene (unlit, composite, trilinear, the whole
 * volume), whose key text is empty: renders cached before the scene had
 * settings stay valid, and a lit, non-composite, nearest or cut scene's
 * key always differs from the plain one.
 */
#ifndef vtkPrecisionSceneSettings_h
#define vtkPrecisionSceneSettings_h

#include "PrecisionDVRRenderingModule.h"
#include "vtkObject.h"
#include "vtkSmartPointer.h"

#include <array>
#include <string>
#include <vector>

class vtkCamera;
class vtkLight;
class vtkLightCollection;
class vtkPrecisionVolumeMapper;
class vtkVolumeProperty;

class PRECISIONDVRRENDERING_EXPORT vtkPrecisionSceneSettings : public vtkObject
{
public:
  static vtkPrecisionSceneSettings* New();
  vtkTypeMacro(vtkPrecisionSceneSettings, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Shade (default off) and the material of the volume property's
   * component 0 (VTK's defaults: ambient 0.1, diffuse 0.7, specular 0.2,
   * specular power 10), which only a lit image depends on.
   */
  vtkSetMacro(Shade, bool);
  vtkGetMacro(Shade, bool);
  vtkSetMacro(Ambient, double);
  vtkGetMacro(Ambient, double);
  vtkSetMacro(Diffuse, double);
  vtkGetMacro(Diffuse, double);
  vtkSetMacro(Specular, double);
  vtkGetMacro(Specular, double);
  vtkSetMacro(SpecularPower, double);
  vtkGetMacro(SpecularPower, double);
  ///@}

  enum LightingKinds
  {
    HEADLIGHT = 0, // the white headlight of intensity 1 a vtkRenderer makes without lights
    LIGHT_KIT = 1, // VTK's light kit with its defaults (ParaView's default lights), placed for the camera
    EXPLICIT = 2   // the lights added with AddLight (a view's: ParaView's Light Inspector)
  };
  ///@{
  /** Which lights light a shaded volume (default HEADLIGHT). */
  vtkSetMacro(Lighting, int);
  vtkGetMacro(Lighting, int);
  /**
   * An explicit light: its type (VTK's: 1 headlight, 2 camera light, 3
   * scene light), position and focal point (a camera light's in the
   * camera's frame, as vtkLight keeps it), its ambient, diffuse and
   * specular colours (ParaView's light kit has a black ambient colour),
   * intensity, and whether it is positional (a positional light is
   * refused by the render, by name). All doubles: ParaView's repeated
   * property (SceneLights) calls it with 18 doubles, and the client-server
   * stream does not turn a double into an int argument.
   */
  void AddLight(double type, double px, double py, double pz, double fx, double fy, double fz, double ar, double ag,
    double ab, double dr, double dg, double db, double sr, double sg, double sb, double intensity, double positional);
  /** A copy of a vtkLight (its three colours kept apart); switched-off lights are left out. */
  void AddLightCopy(vtkLight* light);
  void RemoveAllLights();
  int GetNumberOfLights();
  /** Light i as AddLight's 18 numbers, for a proxy's property. */
  void GetLight(int i, double values[18]);
  ///@}

  ///@{
  /**
   * The blend mode as vtkVolumeMapper numbers it (0 composite .. 5
   * isosurface; default 0) and the iso-values an isosurface blend needs
   * (data units).
   */
  vtkSetMacro(BlendMode, int);
  vtkGetMacro(BlendMode, int);
  void AddIsoValue(double v);
  void RemoveAllIsoValues();
  int GetNumberOfIsoValues();
  double GetIsoValue(int i);
  ///@}

  ///@{
  /** Interpolation as vtkVolumeProperty numbers it: 0 nearest, 1 linear (default). */
  vtkSetMacro(InterpolationType, int);
  vtkGetMacro(InterpolationType, int);
  ///@}

  ///@{
  /**
   * Cropping (default off): the region planes x0, x1, y0, y1, z0, z1 in
   * the volume's data coordinates and VTK's 27 region flags (default
   * 0x2000: the sub-volume).
   */
  vtkSetMacro(Cropping, bool);
  vtkGetMacro(Cropping, bool);
  vtkSetVector6Macro(CroppingRegionPlanes, double);
  vtkGetVector6Macro(CroppingRegionPlanes, double);
  vtkSetMacro(CroppingRegionFlags, int);
  vtkGetMacro(CroppingRegionFlags, int);
  ///@}

  ///@{
  /** Clipping planes in world coordinates: an origin and a normal (the side it points to is kept). */
  void AddClippingPlane(double ox, double oy, double oz, double nx, double ny, double nz);
  void RemoveAllClippingPlanes();
  int GetNumberOfClippingPlanes();
  ///@}

  /** True for the default scene: unlit, composite, trilinear, uncut. */
  bool IsPlain();

  /**
   * Why these settings describe no scene ("" when they do): an isosurface
   * blend without iso-values, iso-values without it, a zero clipping
   * normal, region flags beyond 27 bits, a non-finite number, a lighting
   * kind, blend mode (Slice is the mapper's to refuse) or interpolation
   * out of range (never clamped).
   */
  const char* GetValidationError();

  /**
   * Puts the scene on a mapper and its volume property (the blend mode,
   * iso-values, cropping, clipping planes, the lights for this camera;
   * Shade, the material and the interpolation): every setting here is set,
   * so a mapper used before holds nothing of an earlier scene. False with
   * GetLastError when the settings are invalid.
   */
  bool Apply(vtkPrecisionVolumeMapper* mapper, vtkVolumeProperty* property, vtkCamera* camera);
  const char* GetLastError() { return this->LastError.c_str(); }

  /**
   * The lights Apply gives the mapper for this camera (placed as a
   * renderer that follows the camera places them), or null for the
   * headlight.
   */
  vtkSmartPointer<vtkLightCollection> LightsFor(vtkCamera* camera);

  /**
   * The scene's part of a render-cache key, exact (17 digits), with the
   * lights as placed for this camera; empty for the plain scene. Settings
   * a scene does not use (the material while unlit, iso-values of another
   * blend mode, flags without cropping) are left out: they change no bit.
   * Without a camera the lights are given as set, not placed (what a fit
   * is for, whatever the view).
   */
  const char* GetKeyText(vtkCamera* camera);

  /** The settings in words for reports ("shade light-kit ambient=0.1 ... blend=maximum"); "plain" for none. */
  const char* GetDescription();

  void DeepCopy(vtkPrecisionSceneSettings* other);

protected:
  vtkPrecisionSceneSettings();
  ~vtkPrecisionSceneSettings() override;

  bool Shade = false;
  double Ambient = 0.1;
  double Diffuse = 0.7;
  double Specular = 0.2;
  double SpecularPower = 10.0;
  int Lighting = HEADLIGHT;
  int BlendMode = 0;
  int InterpolationType = 1;
  bool Cropping = false;
  double CroppingRegionPlanes[6] = { 0, 1, 0, 1, 0, 1 };
  int CroppingRegionFlags = 0x2000;

private:
  vtkPrecisionSceneSettings(const vtkPrecisionSceneSettings&) = delete;
  void operator=(const vtkPrecisionSceneSettings&) = delete;

  struct Light
  {
    int Type = 3;
    std::array<double, 3> Position{ { 0, 0, 1 } }, FocalPoint{ { 0, 0, 0 } };
    std::array<double, 3> Ambient{ { 1, 1, 1 } }, Diffuse{ { 1, 1, 1 } }, Specular{ { 1, 1, 1 } };
    double Intensity = 1.0;
    bool Positional = false;
  };
  std::vector<Light> Lights;
  std::vector<double> IsoValues;
  std::vector<std::array<double, 6>> ClippingPlanes;
  std::string LastError, Validation, Key, Description;
};

#endif
