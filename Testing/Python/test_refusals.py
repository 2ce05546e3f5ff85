"""pvpython: a setting the Precision Volume does not compute is refused by
name, never ignored (issue 27, item 7).

In a ParaView render view, each stock Volume setting that changes the stock
Volume's image and that the Precision Volume does not compute yet (the
Slice blend mode, a separate opacity array, the 2-D transfer function,
volumetric scattering of a lit volume; cropping under the vtk-fixed-point
profile; Isosurface blending under the vtk-fixed-point profile, whose
mapper does not render it) is set as a user would
set it: the Precision Volume then draws nothing (the view is its
background), its render error says "not drawn" and names the setting, and
the representation's RefusedSettings (the panel's line) names it too. Set
back, the image is bit for bit the one before. ParaView's Cubic
interpolation (its default, which VTK 9.2 stores as Linear) is honoured.

Through VTK alone: the mapper's Slice blend mode, Average Intensity under
the vtk-fixed-point profile, cropping under the vtk-fixed-point profile, a
clipping plane under a renderer profile and a gradient opacity function
make ComputeImage fail with the setting's name and a zero image (the other
blend modes render, without a profile and under both; Nearest
interpolation renders under both profiles); the fixed-point profile given
Isosurface refuses it too. Both profiles compute Shade (in the view and
through VTK alone); the vtk-fixed-point profile refuses a lit scene whose
every light is off (its mapper would build no shading table)."""
import os
import tempfile

import numpy as np
from paraview import simple

from precisiondvr import paraview_support
from precisiondvr import render as R
from precisiondvr import transfer_function as TF
import precisiondvr_vtk.PrecisionDVRRendering as PR

import harness
from harness import check, finish

SIZE = [160, 160]
BACKGROUND = [0.2, 0.3, 0.4]

paraview_support.load_plugin()
view = harness.plain_view(SIZE)
view.Background = BACKGROUND
tmp = tempfile.mkdtemp(prefix="pdvr-refusals-")
shots = [0]


def grab():
    """The view's RGB pixels after a still render."""
    shots[0] += 1
    path = os.path.join(tmp, "shot%d.png" % shots[0])
    simple.Render(view)
    simple.SaveScreenshot(path, view, ImageResolution=SIZE, TransparentBackground=0)
    return harness.read_png_rgb(path)


background = np.array([round(255 * c) for c in BACKGROUND], dtype=np.float64)


def drawn_pixels(image):
    return int(np.any(image != background, axis=2).sum())


source = simple.Wavelet()
rep = simple.Show(source, view)
simple.ColorBy(rep, ("POINTS", "RTData"))
rep.RescaleTransferFunctionToDataRange(False, True)
rep.SetScalarBarVisibility(view, False)
simple.ResetCamera(view)
view.GetActiveCamera().Azimuth(25)
view.GetActiveCamera().Elevation(15)
simple.ResetCamera(view)

rep.SetRepresentationType("Volume")
stock_plain = grab()
rep.SetRepresentationType("Precision Volume")
plain = grab()
mapper = rep.GetClientSideObject().GetActiveRepresentation().GetActor().GetMapper()
check(mapper.GetLastError() == "" and drawn_pixels(plain) > 2000,
      "the Precision Volume draws the Wavelet (%d pixels, error '%s')" % (drawn_pixels(plain), mapper.GetLastError()))
rep.UpdatePropertyInformation()
check(rep.GetPropertyValue("RefusedSettings") == "", "nothing refused by default: '%s'" % rep.GetPropertyValue("RefusedSettings"))


def refused(label, name, settings, restore, stock_differs=True):
    """Sets `settings` (property -> value), checks the refusal of `name`,
    then `restore` and the image of before."""
    if stock_differs:
        rep.SetRepresentationType("Volume")
        for key, value in settings.items():
            setattr(rep, key, value)
        stock = grab()
        difference = int(np.any(stock != stock_plain, axis=2).sum())
        check(difference > 100, "%s changes the stock Volume's image (%d pixels)" % (label, difference))
        rep.SetRepresentationType("Precision Volume")
    for key, value in settings.items():
        setattr(rep, key, value)
    image = grab()
    error = mapper.GetLastError()
    rep.UpdatePropertyInformation()
    panel = rep.GetPropertyValue("RefusedSettings")
    print("%s: error '%s'" % (label, error))
    check(drawn_pixels(image) == 0, "%s: nothing drawn (%d pixels differ from the background)" % (label, drawn_pixels(image)))
    check(error.startswith("not drawn") and name in error, "%s: the render error names '%s'" % (label, name))
    check(name in panel, "%s: RefusedSettings names it ('%s')" % (label, panel))
    for key, value in restore.items():
        setattr(rep, key, value)
    again = grab()
    rep.UpdatePropertyInformation()
    check(np.array_equal(again, plain) and mapper.GetLastError() == "" and rep.GetPropertyValue("RefusedSettings") == "",
          "%s set back: the image of before, bit for bit, nothing refused" % label)


# Shade is computed by the idealized pipeline (test_matches_stock_volume,
# test_shading) and both renderer profiles (test_profile_shading,
# test_profile_shading_fixed_point; honoured below), and the stock Volume's
# volumetric scattering of a lit volume not at all.
refused("volumetric scattering of a lit volume", "Volumetric Scattering Blending",
        {"Shade": 1, "VolumetricScatteringBlending": 0.5}, {"Shade": 0, "VolumetricScatteringBlending": 0.0})
rep.Shade = 1
for name in ("vtk-gpu", "vtk-fixed-point"):
    rep.RendererProfile = name
    lit_profile = grab()
    rep.UpdatePropertyInformation()
    check(mapper.GetLastError() == "" and drawn_pixels(lit_profile) > 2000
          and rep.GetPropertyValue("RefusedSettings") == "",
          "Shade under the %s profile: drawn, nothing refused ('%s', '%s')"
          % (name, mapper.GetLastError(), rep.GetPropertyValue("RefusedSettings")))
rep.RendererProfile = "idealized (the formats below)"
lit = grab()
rep.UpdatePropertyInformation()
check(mapper.GetLastError() == "" and drawn_pixels(lit) > 2000 and not np.array_equal(lit, plain)
      and rep.GetPropertyValue("RefusedSettings") == "",
      "Shade without a profile: drawn, another image, nothing refused")
# ... and so do the precision study (the advisor's fit, Compare, the
# landscapes take the scene: test_study_scene) and the audit (both renderer
# profiles light as their mappers do: test_audit).
study = rep.GetPropertyValue("StudyRefusedSettings")
audit = rep.GetPropertyValue("AuditRefusedSettings")
check(study == "", "Shade: the study refuses nothing (%s)" % study)
check(audit == "", "Shade: the audit refuses nothing (%s)" % audit)
rep.InterpolationType = "Nearest"
rep.UpdatePropertyInformation()
audit = rep.GetPropertyValue("AuditRefusedSettings")
check(audit.startswith("Interpolation Type Nearest: the audit") and "\n" not in audit,
      "Nearest: the audit refuses it by name (%s)" % audit)
rep.InterpolationType = "Cubic"
rep.Shade = 0
rep.UpdatePropertyInformation()
check(rep.GetPropertyValue("StudyRefusedSettings") == "" and rep.GetPropertyValue("AuditRefusedSettings") == "",
      "Shade off: neither the study nor the audit refuses anything")
lo, hi = source.PointData["RTData"].GetRange()
# Isosurface blending is computed by the idealized pipeline
# (test_matches_stock_volume) and the vtk-gpu profile
# (test_profile_blend_modes); VTK's fixed-point mapper does not render it.
refused("Isosurface blending under the vtk-fixed-point profile", "Blend Mode Isosurface",
        {"BlendMode": "Isosurface", "IsosurfaceValues": [0.5 * (lo + hi)], "RendererProfile": "vtk-fixed-point"},
        {"BlendMode": "Composite", "RendererProfile": "idealized (the formats below)"})
refused("Slice blending", "Blend Mode Slice", {"BlendMode": "Slice"}, {"BlendMode": "Composite"})


def honoured(label, settings, restore):
    """Sets `settings`: drawn, another image than the plain one, nothing
    refused; then `restore`."""
    for key, value in settings.items():
        setattr(rep, key, value)
    image = grab()
    rep.UpdatePropertyInformation()
    check(mapper.GetLastError() == "" and drawn_pixels(image) > 2000 and not np.array_equal(image, plain)
          and rep.GetPropertyValue("RefusedSettings") == "",
          "%s: drawn, another image, nothing refused (error '%s')" % (label, mapper.GetLastError()))
    for key, value in restore.items():
        setattr(rep, key, value)


# Nearest interpolation is computed by the idealized pipeline
# (test_matches_stock_volume) and both renderer profiles
# (test_profile_blend_modes).
honoured("Nearest interpolation without a profile", {"InterpolationType": "Nearest"}, {"InterpolationType": "Cubic"})
for name in ("vtk-gpu", "vtk-fixed-point"):
    honoured("Nearest interpolation under the %s profile" % name,
             {"InterpolationType": "Nearest", "RendererProfile": name},
             {"InterpolationType": "Cubic", "RendererProfile": "idealized (the formats below)"})
honoured("Shade under the vtk-gpu profile (the view's light kit)",
         {"Shade": 1, "Ambient": 0.2, "Diffuse": 0.7, "Specular": 0.3, "SpecularPower": 20.0, "RendererProfile": "vtk-gpu"},
         {"Shade": 0, "RendererProfile": "idealized (the formats below)"})
honoured("Isosurface blending under the vtk-gpu profile",
         {"BlendMode": "Isosurface", "IsosurfaceValues": [0.5 * (lo + hi)], "RendererProfile": "vtk-gpu"},
         {"BlendMode": "Composite", "RendererProfile": "idealized (the formats below)"})
# The audit blends as the mappers do (test_audit): an Isosurface view is
# not refused there (the fixed-point mapper's refusal is the audit's own).
rep.BlendMode = "Isosurface"
rep.IsosurfaceValues = [0.5 * (lo + hi)]
rep.UpdatePropertyInformation()
check(rep.GetPropertyValue("AuditRefusedSettings") == "",
      "Isosurface: the audit refuses nothing (%s)" % rep.GetPropertyValue("AuditRefusedSettings"))
rep.BlendMode = "Composite"
# Cropping is computed by the idealized pipeline (test_clipping_cropping,
# test_matches_stock_volume), rendered by the precision study and by the
# vtk-gpu profile; not yet by the vtk-fixed-point profile, nor by the audit.
honoured("Cropping without a profile", {"UseCropping": 1, "CroppingScale": [0.5, 0.5, 0.5]}, {"UseCropping": 0})
rep.UseCropping = 1
rep.UpdatePropertyInformation()
study = rep.GetPropertyValue("StudyRefusedSettings")
audit = rep.GetPropertyValue("AuditRefusedSettings")
check(study == "", "Cropping: the study refuses nothing (%s)" % study)
check(audit.startswith("Use Cropping: the audit"), "Cropping: the audit refuses it by name (%s)" % audit)
rep.UseCropping = 0
refused("Cropping under the vtk-fixed-point profile", "Use Cropping",
        {"UseCropping": 1, "CroppingScale": [0.5, 0.5, 0.5], "RendererProfile": "vtk-fixed-point"},
        {"UseCropping": 0, "RendererProfile": "idealized (the formats below)"})
# The vtk-gpu profile crops as VTK's GPU mapper does (test_profile_cropping).
honoured("Cropping under the vtk-gpu profile", {"UseCropping": 1, "CroppingScale": [0.5, 0.5, 0.5],
                                                "RendererProfile": "vtk-gpu"},
         {"UseCropping": 0, "RendererProfile": "idealized (the formats below)"})
refused("a separate opacity array", "Use Separate Opacity Array",
        {"UseSeparateOpacityArray": 1, "OpacityArrayName": ["POINTS", "RTData"]}, {"UseSeparateOpacityArray": 0},
        stock_differs=False)
refused("the 2-D transfer function", "Use Transfer 2D", {"UseTransfer2D": 1}, {"UseTransfer2D": 0}, stock_differs=False)

# ParaView's Cubic is VTK 9.2's Linear: honoured, the same image.
rep.InterpolationType = "Linear"
linear = grab()
check(np.array_equal(linear, plain) and mapper.GetLastError() == "",
      "Interpolation Type Linear gives the image of ParaView's default Cubic (VTK 9.2 keeps Linear)")
rep.InterpolationType = "Cubic"

# VTK alone: the mapper's own settings.
image = source.GetClientSideObject().GetOutput()
op, col = TF.build(TF.load("transparent"), image.GetPointData().GetScalars().GetRange())


def vtk_refusal(label, name, configure):
    volume, m = R.make_volume(image, op, col, {"Format": "fp32"})
    configure(m, volume.GetProperty())
    ok = m.ComputeImage(volume, R.default_camera(image), 32, 32)
    out = m.GetOutputImage().GetPointData().GetScalars()
    zero = all(out.GetRange(c) == (0.0, 0.0) for c in range(4))
    check(not ok and m.GetLastError().startswith("not drawn") and name in m.GetLastError() and zero,
          "VTK: %s refused by name, zero image (%s)" % (label, m.GetLastError()))


volume, m = R.make_volume(image, op, col, {"Format": "fp32"})
check(m.ComputeImage(volume, R.default_camera(image), 32, 32), "VTK: the plain scene renders (%s)" % m.GetLastError())
# The mapper's other blend modes are computed (test_blend_modes), under
# the vtk-gpu profile too, and under vtk-fixed-point those its mapper
# renders (test_profile_blend_modes); Slice is not.
# (VTK's GPU mapper tables RGB colour: the profiles get an RGB function.)
op_rgb, col_rgb = TF.build(TF.load("transparent"), image.GetPointData().GetScalars().GetRange(), grey=False)
for label, mode in (("maximum intensity", 1), ("minimum intensity", 2), ("average intensity", 3), ("additive", 4)):
    for profile in ("", "vtk-gpu", "vtk-fixed-point"):
        if profile == "vtk-fixed-point" and mode == 3:
            continue
        volume, m = R.make_volume(image, op_rgb, col_rgb, {"Format": "fp32"})
        m.SetBlendMode(mode)
        m.GetRenderSettings().SetRendererProfile(profile)
        check(m.ComputeImage(volume, R.default_camera(image), 32, 32),
              "VTK: %s rendered (profile '%s'; %s)" % (label, profile, m.GetLastError()))
vtk_refusal("average intensity under the vtk-fixed-point profile", "Blend Mode Average Intensity",
            lambda m, p: (m.SetBlendMode(3), m.GetRenderSettings().SetRendererProfile("vtk-fixed-point")))
vtk_refusal("slice", "Blend Mode Slice", lambda m, p: m.SetBlendModeToSlice())
vtk_refusal("an unknown blend mode", "Blend Mode 9", lambda m, p: m.SetBlendMode(9))
vtk_refusal("cropping under the vtk-fixed-point profile", "Use Cropping",
            lambda m, p: (m.CroppingOn(), m.GetRenderSettings().SetRendererProfile("vtk-fixed-point")))


def add_plane(m, p):
    from vtkmodules.vtkCommonDataModel import vtkPlane
    plane = vtkPlane()
    plane.SetOrigin(0.0, 0.0, 0.0)
    plane.SetNormal(1.0, 0.0, 0.0)
    m.AddClippingPlane(plane)


vtk_refusal("a clipping plane under a renderer profile", "clipping planes (1)",
            lambda m, p: (add_plane(m, p), m.GetRenderSettings().SetRendererProfile("vtk-fixed-point")))
vtk_refusal("a clipped voxel intensity", "clipped voxel intensity",
            lambda m, p: (add_plane(m, p), p.SetUseClippedVoxelIntensity(1)))
# Without a profile both are computed (test_clipping_cropping).
for label, configure in (("cropping", lambda m: m.CroppingOn()), ("a clipping plane", lambda m: add_plane(m, None))):
    volume, m = R.make_volume(image, op, col, {"Format": "fp32"})
    configure(m)
    check(m.ComputeImage(volume, R.default_camera(image), 32, 32) and m.GetLastError() == "",
          "VTK: %s renders without a profile (%s)" % (label, m.GetLastError()))


def gradient_opacity(m, p):
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    g = vtkPiecewiseFunction()
    g.AddPoint(0.0, 0.0)
    g.AddPoint(10.0, 1.0)
    p.SetGradientOpacity(g)


vtk_refusal("a gradient opacity function", "gradient opacity", gradient_opacity)


def disabled_gradient_opacity(m, p):
    gradient_opacity(m, p)
    p.DisableGradientOpacityOn()


volume, m = R.make_volume(image, op, col, {"Format": "fp32"})
disabled_gradient_opacity(m, volume.GetProperty())
check(m.ComputeImage(volume, R.default_camera(image), 32, 32),
      "VTK: a disabled gradient opacity function changes nothing and is honoured (%s)" % m.GetLastError())
# The constant 1 that vtkVolumeProperty::GetGradientOpacity creates (VTK's
# fixed-point mapper asks for it on every render) changes nothing either.
volume, m = R.make_volume(image, op, col, {"Format": "fp32"})
volume.GetProperty().GetGradientOpacity()
check(volume.GetProperty().HasGradientOpacity() and m.ComputeImage(volume, R.default_camera(image), 32, 32),
      "VTK: the default constant-1 gradient opacity is honoured (%s)" % m.GetLastError())

# The renderer profiles on a shaded property: both light it (another image
# than the unlit one); the vtk-fixed-point profile refuses it when every
# light is off. (VTK's GPU mapper tables RGB colour: the blend-mode tests'
# RGB ramp.)
profile = PR.vtkPipelineProfileRenderer()
profile.SetProfile("vtk-gpu")
unlit_property = harness.blend_scene_property(*image.GetPointData().GetScalars().GetRange())
check(profile.ComputeImage(image, unlit_property, R.default_camera(image), 32, 32),
      "the vtk-gpu profile renders the unlit property (%s)" % profile.GetLastError())
unlit = R.to_numpy(profile.GetOutputImage()).copy()
shaded = harness.blend_scene_property(*image.GetPointData().GetScalars().GetRange())
shaded.ShadeOn()
check(profile.ComputeImage(image, shaded, R.default_camera(image), 32, 32)
      and not np.array_equal(R.to_numpy(profile.GetOutputImage()), unlit),
      "the vtk-gpu profile lights a shaded property: another image (%s)" % profile.GetLastError())
profile.SetProfile("vtk-fixed-point")
check(profile.ComputeImage(image, unlit_property, R.default_camera(image), 32, 32),
      "the vtk-fixed-point profile renders the unlit property (%s)" % profile.GetLastError())
unlit = R.to_numpy(profile.GetOutputImage()).copy()
check(profile.ComputeImage(image, shaded, R.default_camera(image), 32, 32)
      and not np.array_equal(R.to_numpy(profile.GetOutputImage()), unlit),
      "the vtk-fixed-point profile lights a shaded property: another image (%s)" % profile.GetLastError())
dark = R.scene_lights(R.default_camera(image), True)
for i in range(dark.GetNumberOfItems()):
    dark.GetItemAsObject(i).SwitchOff()
profile.SetLights(dark)
check(not profile.ComputeImage(image, shaded, R.default_camera(image), 32, 32)
      and "every light switched off" in profile.GetLastError(),
      "the vtk-fixed-point profile refuses Shade with every light off by name (%s)" % profile.GetLastError())
profile.SetLights(None)
# The fixed-point profile given a blend mode its mapper does not render.
profile.SetProfile("vtk-fixed-point")
profile.SetBlendMode(5)
plain_property = R.make_volume(image, op, col, {})[0].GetProperty()
check(not profile.ComputeImage(image, plain_property, R.default_camera(image), 32, 32)
      and "Blend Mode Isosurface" in profile.GetLastError() and "Selected blend mode not supported" in profile.GetLastError(),
      "the fixed-point profile refuses Isosurface by name (%s)" % profile.GetLastError())
finish("test_refusals")
