"""pvpython: the Precision Reference Comparison (issue 14, item 4).

For a Precision Volume in a render view: the comparison's Rendered image has
the bits the representation drew at the view's size, and its Reference the
bits of an independent p = 100 render; the measured SNR is the SNR of the
two (numpy), the prediction the error model's at the lowest stage precision;
another format re-renders only the image under test; a converged reference
costs more SNR; the abort button's flag stops it with nothing half-written
and the next run works; bad settings give clear errors.
"""
import json
import math

import numpy as np
from paraview import simple
from paraview import servermanager as sm
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkRenderingCore import vtkCamera, vtkVolume

from precisiondvr import paraview_support
from precisiondvr_vtk.PrecisionDVRLandscape import vtkPrecisionErrorModel, vtkPrecisionReferenceComparison
from precisiondvr_vtk.PrecisionDVRRendering import vtkPrecisionVolumeMapper
from harness import check, finish

paraview_support.load_plugin()

view = simple.CreateRenderView()
view.ViewSize = [150, 120]
view.OrientationAxesVisibility = 0
src = simple.MarschnerLobb(Resolution=28)
rep = paraview_support.show_precision_volume(src, view, Format=4)  # fp16
rep.SetScalarBarVisibility(view, False)
simple.ResetCamera(view)
view.GetActiveCamera().Azimuth(30)
view.GetActiveCamera().Elevation(20)
simple.Render(view)
mapper = rep.GetClientSideObject().GetActiveRepresentation().GetActor().GetMapper()
drawn = vtk_to_numpy(mapper.GetOutputImage().GetPointData().GetScalars()).copy()


def arrays(proxy):
    out = sm.Fetch(proxy, arg2=0)
    pd = out.GetPointData()
    get = lambda name: vtk_to_numpy(pd.GetArray(name)).copy()
    field = lambda name: out.GetFieldData().GetArray(name).GetValue(0)
    return out, get, field


# 1. The image under test is the representation's; the reference and SNR are independent.
cmp = paraview_support.compare_with_reference(src, view, longest=None)
cmp.UpdatePipeline()
out, get, field = arrays(cmp)
check(out.GetDimensions()[:2] == (150, 120), "the comparison has the view's size (%s)" % (out.GetDimensions(),))
rendered = get("Rendered")
check(np.array_equal(rendered, drawn[:, :3]), "Rendered has the bits the Precision Volume drew (fp16)")
# An independent reference: the same volume, transfer function and camera at p = 100.
alg = cmp.GetClientSideObject()
ref_mapper = vtkPrecisionVolumeMapper()
vtk_rep = rep.GetClientSideObject().GetActiveRepresentation()
actor = vtk_rep.GetActor()
ref_mapper.SetInputData(src.GetClientSideObject().GetOutput())
ref_mapper.GetRenderSettings().SetPrecision(100)
ref_mapper.GetRenderSettings().SetSamplesPerVoxel(rep.SamplesPerVoxel)
ref_mapper.GetRenderSettings().SetVoxelOpacityUnitDistance(rep.VoxelOpacityUnitDistance)
volume = vtkVolume()
volume.SetMapper(ref_mapper)
volume.SetProperty(actor.GetProperty())
view_camera = view.GetActiveCamera()  # a ParaView wrapper: copy it into a vtkCamera
camera = vtkCamera()
camera.SetPosition(view_camera.GetPosition())
camera.SetFocalPoint(view_camera.GetFocalPoint())
camera.SetViewUp(view_camera.GetViewUp())
camera.SetViewAngle(view_camera.GetViewAngle())
ok = ref_mapper.ComputeImage(volume, camera, 150, 120)
reference = vtk_to_numpy(ref_mapper.GetOutputImage().GetPointData().GetScalars())[:, :3].copy()
check(ok and np.array_equal(get("Reference"), reference), "Reference has the bits of an independent p = 100 render")
noise = float(np.sum((reference - rendered) ** 2))
measured = 10 * math.log10(float(np.sum(reference ** 2)) / noise)
check(abs(field("MeasuredSNR_dB") - measured) < 1e-9,
      "measured SNR %.6f dB = numpy's %.6f dB" % (field("MeasuredSNR_dB"), measured))
check(np.allclose(get("Difference"), rendered - reference, rtol=0, atol=0), "Difference = rendered - reference")
check(np.allclose(get("Error"), np.sqrt(np.sum((rendered - reference) ** 2, axis=1))), "Error is its length per pixel")
mean = vtkPrecisionErrorModel()
mean.SetRayLength(28)
# The representation's s is 0 (its default): the stock Volume's distance,
# which the comparison reads as the view's s (7.24 per voxel at 28^3).
still_s = actor.GetMapper().GetStillSamplesPerVoxel()
check(rep.SamplesPerVoxel == 0 and field("SamplesPerVoxel") == still_s and still_s > 2,
      "the comparison's s is the view's still frame's, the stock distance (%.4f per voxel)" % still_s)
check(abs(field("PredictedSNR_dB") - mean.PredictSameS(11, 0, still_s)) < 1e-12 and field("Precision") == 11,
      "predicted %.2f dB: the mean model's precision term at fp16's p = 11 (same-s reference)" % field("PredictedSNR_dB"))
summary = sm.Fetch(cmp, idx=1)
check(summary.GetNumberOfRows() == 1 and summary.GetColumnByName("Stages").GetValue(0).endswith("(fp16)"),
      "the summary row names the stages (%s)" % summary.GetColumnByName("Stages").GetValue(0))
print("   ", alg.GetLastSummary())
fp16_snr = field("MeasuredSNR_dB")

# 1a. Where the error comes from: each stage alone in fp64, its gain over
# fp16 measured against the same reference (the Precision Volume's own
# stages; unlit, so no shading stage).
cmp.StageAttribution = 1
cmp.UpdatePipeline()
gains = dict((k, float(v)) for k, v in (item.split("=") for item in alg.GetStageGains().split(",")))
check(sorted(gains) == sorted(["position", "interpolation", "classification", "correction", "compositing"]),
      "the five stages of an unlit scene are attributed (%s)" % alg.GetStageGains())
summary = sm.Fetch(cmp, idx=1)
check(abs(summary.GetColumnByName("PositionAloneInFp64Gain_dB").GetValue(0) - gains["position"]) < 1e-4,
      "the summary table has each gain (position %+.2f dB)" % gains["position"])
check("Where the error comes from" in alg.GetLastSummary() and "keep the positions in fp32" in alg.GetLastSummary(),
      "the summary says where the error comes from, and to keep fp16's positions in fp32")
print("   ", alg.GetLastSummary())
# The position gain is the SNR of an independent render with the position
# stage alone in fp64 (the rest fp16) minus fp16's.
alone_mapper = vtkPrecisionVolumeMapper()
alone_mapper.SetInputData(src.GetClientSideObject().GetOutput())
alone_mapper.GetRenderSettings().SetFormat("fp16")
alone_mapper.GetRenderSettings().SetPositionFormat("fp64")
alone_mapper.GetRenderSettings().SetSamplesPerVoxel(rep.SamplesPerVoxel)
alone_mapper.GetRenderSettings().SetVoxelOpacityUnitDistance(rep.VoxelOpacityUnitDistance)
alone_volume = vtkVolume()
alone_volume.SetMapper(alone_mapper)
alone_volume.SetProperty(actor.GetProperty())
check(alone_mapper.ComputeImage(alone_volume, camera, 150, 120), "the position-in-fp64 render")
alone = vtk_to_numpy(alone_mapper.GetOutputImage().GetPointData().GetScalars())[:, :3]
alone_snr = 10 * math.log10(float(np.sum(reference ** 2)) / float(np.sum((reference - alone) ** 2)))
check(abs(gains["position"] - (alone_snr - measured)) < 1e-4,
      "the position gain %+.4f dB = the independent render's %.4f dB - fp16's %.4f dB"
      % (gains["position"], alone_snr, measured))
# The preset that keeps the positions in fp32 takes the position stage's
# share away: its position gain is below fp16's.
cmp.Format = 8  # fp16-fp32-addressing
cmp.UpdatePipeline()
preset_gains = dict((k, float(v)) for k, v in (item.split("=") for item in alg.GetStageGains().split(",")))
check(alg.GetLastError() == "" and preset_gains["position"] < gains["position"] - 1.0
      and cmp.GetClientSideObject().GetRenderSettings().GetFormat() == "fp16-fp32-addressing",
      "fp16-fp32-addressing: the position stage gains %+.2f dB from fp64 (fp16 everywhere: %+.2f dB)"
      % (preset_gains["position"], gains["position"]))
cmp.Format = 4
cmp.StageAttribution = 0
cmp.UpdatePipeline()
check(alg.GetStageGains() == "" and "Where the error" not in alg.GetLastSummary(), "off: nothing attributed")

# 1b. A Precision Volume drawn through a renderer profile is compared as the
# profile draws it: the comparison takes every render setting, the profile
# included (it took a list of properties without it before).
rep.RendererProfile = "vtk-gpu"
simple.Render(view)
profiled = vtk_to_numpy(mapper.GetOutputImage().GetPointData().GetScalars()).copy()
cmp_profile = paraview_support.compare_with_reference(src, view, longest=None)
cmp_profile.UpdatePipeline()
rendered_profile = arrays(cmp_profile)[1]("Rendered")
check(mapper.GetLastError() == "" and not np.array_equal(profiled, drawn), "the view draws the vtk-gpu profile")
check(np.array_equal(rendered_profile, profiled[:, :3]) and np.all(rendered_profile * 255 % 1 == 0),
      "Rendered has the bits the profiled Precision Volume drew (RGBA8 values), not the idealized fp16 image")
simple.Delete(cmp_profile)
rep.RendererProfile = "idealized (the formats below)"
simple.Render(view)

# A lit scene (the view's light kit, ParaView's default lights) is compared
# as the view draws it: the comparison takes the representation's Shade and
# material and the view's lights (issue 27 item 9), so its Rendered image is
# the lit one the Precision Volume drew, bit for bit.
rep.Shade = 1
rep.Ambient, rep.Specular, rep.SpecularPower = 0.2, 0.3, 20.0
simple.Render(view)
lit_drawn = vtk_to_numpy(mapper.GetOutputImage().GetPointData().GetScalars()).copy()
cmp_lit = paraview_support.compare_with_reference(src, view, longest=None)
cmp_lit.UpdatePipeline()
lit_out, lit_get, lit_field = arrays(cmp_lit)
check(mapper.GetLastError() == "" and not np.array_equal(lit_drawn, drawn), "the view draws the lit scene")
check(cmp_lit.Shade == 1 and cmp_lit.Lighting == "Explicit Lights" and len(cmp_lit.SceneLights) >= 18,
      "the comparison takes Shade and the view's lights (%d lights)" % (len(cmp_lit.SceneLights) // 18))
check(np.array_equal(lit_get("Rendered"), lit_drawn[:, :3]),
      "Rendered has the bits the lit Precision Volume drew (max |diff| %g)"
      % float(np.max(np.abs(lit_get("Rendered") - lit_drawn[:, :3]))))
check(lit_field("MeasuredSNR_dB") != fp16_snr, "the lit scene's SNR is its own (%.2f dB against %.2f unlit)"
      % (lit_field("MeasuredSNR_dB"), fp16_snr))
simple.Delete(cmp_lit)
rep.Shade = 0
# Use Cropping likewise: the planes as ParaView's representation makes
# them from Cropping Origin and Scale.
rep.UseCropping = 1
rep.CroppingOrigin = [-0.2, -0.1, 0.0]
rep.CroppingScale = [0.6, 0.8, 0.7]
simple.Render(view)
cropped_drawn = vtk_to_numpy(mapper.GetOutputImage().GetPointData().GetScalars()).copy()
cmp_crop = paraview_support.compare_with_reference(src, view, longest=None)
cmp_crop.UpdatePipeline()
check(mapper.GetLastError() == "" and not np.array_equal(cropped_drawn, drawn)
      and np.array_equal(arrays(cmp_crop)[1]("Rendered"), cropped_drawn[:, :3]),
      "a cropped view is compared as drawn: Rendered has the cropped Precision Volume's bits")
simple.Delete(cmp_crop)
rep.UseCropping = 0
simple.Render(view)

# 2. Another format reuses the reference; fp32 is closer to it than fp16.
ref_seconds = alg.GetLastReferenceSeconds()
cmp.Format = 2  # fp32
cmp.UpdatePipeline()
out, get, field = arrays(cmp)
check(alg.GetLastReferenceReused(), "changing the format kept the reference")
check(field("MeasuredSNR_dB") > fp16_snr + 20, "fp32 %.1f dB > fp16 %.1f dB + 20" % (field("MeasuredSNR_dB"), fp16_snr))
check(field("Precision") == 24, "fp32 predicts at p = 24")
cmp.SamplesPerVoxel = 3.0
cmp.UpdatePipeline()
check(not alg.GetLastReferenceReused(), "a new s renders a new reference (same-s reference)")

# 3. A converged reference adds the sampling error: lower SNR.
cmp.SamplesPerVoxel = 1.0
cmp.UpdatePipeline()
same_s = arrays(cmp)[2]("MeasuredSNR_dB")
cmp.ReferenceSamplesPerVoxel = 8.0
cmp.UpdatePipeline()
converged = arrays(cmp)[2]("MeasuredSNR_dB")
check(converged < same_s, "against a converged reference (s = 8) %.1f dB < same s %.1f dB" % (converged, same_s))
mean.SetRayLength(28)
check(abs(arrays(cmp)[2]("PredictedSNR_dB") - mean.PredictPS(24, 1.0)) < 1e-12,
      "against a converged reference the whole model predicts, with its sampling term (%.1f dB)"
      % arrays(cmp)[2]("PredictedSNR_dB"))

# 4. A model as JSON predicts instead of the mean model.
model = vtkPrecisionErrorModel()
model.SetParameter("m_m2", model.GetParameter("m_m2") + 7.0)
cmp.ModelJSON = model.ToJSON()
cmp.ReferenceSamplesPerVoxel = 0.0
cmp.UpdatePipeline()
model.SetRayLength(28)
check(abs(arrays(cmp)[2]("PredictedSNR_dB") - model.PredictSameS(24, 0, 1.0)) < 1e-12
      and abs(model.PredictSameS(24, 0, 1.0) - mean.PredictSameS(24, 0, 1.0)) > 1, "ModelJSON's model predicts")

# 5. Abort (ParaView's abort button sets AbortExecute): no output, no error; the next run works.
direct = vtkPrecisionReferenceComparison()
direct.SetInputDataObject(src.GetClientSideObject().GetOutput())
direct.SetTransferFunctionJSON(cmp.TransferFunctionJSON)
direct.SetImageSize(96, 96)
direct.SetNumberOfThreads(1)
events = []


def abort_soon(obj, event):
    events.append(obj.GetProgress())
    if obj.GetProgress() > 0.15:
        obj.SetAbortExecute(1)


tag = direct.AddObserver("ProgressEvent", abort_soon)
direct.Update()
check(direct.GetDifference().GetNumberOfPoints() == 0 and "aborted" in direct.GetLastError(),
      "an aborted comparison outputs nothing and says so (%s)" % direct.GetLastError())
direct.RemoveObserver(tag)
direct.Modified()
direct.Update()
check(direct.GetDifference().GetNumberOfPoints() == 96 * 96 and direct.GetLastError() == "",
      "the next run completes")
check(math.isfinite(direct.GetMeasuredSNR()), "default camera and format: %.1f dB" % direct.GetMeasuredSNR())

# 6. Bad settings: clear errors, never a crash or stale pixels.
for what, setter, needle in [
        ("no transfer function", lambda f: f.SetTransferFunctionJSON(""), "transfer function"),
        ("broken JSON", lambda f: f.SetTransferFunctionJSON("[{"), "transfer function"),
        ("zero image size", lambda f: f.SetImageSize(0, 10), "image size"),
        ("p = 1", lambda f: f.GetRenderSettings().SetPrecision(1), "precision"),
        ("bad model", lambda f: f.SetModelJSON("{}"), "model json"),
        ("s = -1", lambda f: f.GetRenderSettings().SetSamplesPerVoxel(-1), "samples per voxel")]:
    f = vtkPrecisionReferenceComparison()
    f.SetInputDataObject(src.GetClientSideObject().GetOutput())
    f.SetTransferFunctionJSON(cmp.TransferFunctionJSON)
    f.SetImageSize(16, 16)
    setter(f)
    f.GetExecutive().SetGlobalWarningDisplay(0)
    f.Update()
    check(f.GetDifference().GetNumberOfPoints() == 0 and needle in f.GetLastError().lower(),
          "%s: %s" % (what, f.GetLastError()))

# 7. The SceneSettings proxy (declared once, PrecisionDVRSettings.xml) reaches
# the VTK objects of the landscape and the remote fit as it reaches the
# comparison's (above): each property, the lights' 18 numbers included.
light = [2, 0.1, 0.7, 0.6, 0, 0, 0, 0, 0, 0, 1, 0.97, 0.9, 1, 0.97, 0.9, 0.75, 0]
landscape = simple.SNRErrorLandscape(Input=src)
remote = sm._getPyProxy(sm.ProxyManager().SMProxyManager.NewProxy("precision_dvr_helpers", "RemoteFit"))
for proxy in (landscape, remote):
    proxy.Shade = 1
    proxy.Ambient = 0.25
    proxy.Lighting = "Explicit Lights"
    proxy.SceneLights = light + light
    proxy.BlendMode = "Isosurface"
    proxy.IsosurfaceValues = [0.3, 0.6]
    proxy.InterpolationType = "Nearest"
    proxy.Cropping = 1
    proxy.CroppingRegionPlanes = [0, 0.5, 0, 0.5, 0, 0.5]
    proxy.ClippingPlanes = [0, 0, 0, 1, 0, 0]
    proxy.UpdateVTKObjects()
    settings = proxy.GetClientSideObject().GetSceneSettings()
    got = [0.0] * 18
    settings.GetLight(1, got)
    check(settings.GetShade() and settings.GetAmbient() == 0.25 and settings.GetNumberOfLights() == 2
          and got == [float(v) for v in light] and settings.GetBlendMode() == 5 and settings.GetNumberOfIsoValues() == 2
          and settings.GetInterpolationType() == 0 and settings.GetCropping()
          and settings.GetNumberOfClippingPlanes() == 1 and settings.GetValidationError() == "",
          "%s: the scene properties reach its vtkPrecisionSceneSettings (%s)"
          % (proxy.SMProxy.GetXMLName(), settings.GetDescription()))
simple.Delete(landscape)

finish("test_reference_comparison")
