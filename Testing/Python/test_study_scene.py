"""pvpython: the precision study renders the scene the user sees (issue 27
item 9). A landscape point of a shaded (light kit, headlight), Maximum
Intensity, Isosurface, Nearest, cropped or clipped scene is bit for bit the
image vtkPrecisionVolumeMapper renders with the same settings set on it by
hand (VTK's own API: the volume property, the mapper, a renderer's light
kit), read back from the landscape's render cache; the reference
comparison's rendered image likewise. Every setting enters the landscape's
scene key, so an unlit render in the cache is never handed to a lit
request (and a re-run of the lit one takes everything from the cache).
Small: Marschner-Lobb 24^3, 24 x 24 pixels."""
import glob
import json
import os
import struct
import zlib

import numpy as np

from precisiondvr import render as R
from precisiondvr import transfer_function as TF
from precisiondvr_vtk.PrecisionDVRLandscape import vtkPrecisionReferenceComparison, vtkSNRLandscape
from precisiondvr_vtk.PrecisionDVRRendering import vtkPrecisionSceneSettings, vtkPrecisionVolumeMapper
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkPlane
from vtkmodules.vtkRenderingCore import vtkVolume, vtkVolumeProperty

import harness
from harness import check

SIZE = 24
P, S = 12, 2.0
work, _, image, tf_json = harness.small_scene("study-scene")
lo, hi = image.GetPointData().GetScalars().GetRange(0)
mid = 0.5 * (lo + hi)
preset = TF.PRESETS["transparent"]


def read_cache(folder):
    """{key: values} of every entry of a render cache (Base/IO/RenderCache.cxx's
    format: magic, key length, key, count, packed size, zlib of the byte planes)."""
    entries = {}
    for path in glob.glob(os.path.join(folder, "*")):
        with open(path, "rb") as f:
            data = f.read()
        if len(data) < 16:
            continue
        (n_key,) = struct.unpack_from("<Q", data, 8)
        key = data[16:16 + n_key].decode("utf-8")
        count, packed = struct.unpack_from("<QQ", data, 16 + n_key)
        planes = np.frombuffer(zlib.decompress(data[32 + n_key:32 + n_key + packed]), dtype=np.uint8)
        entries[key] = planes.reshape(8, count).T.copy().view("<f8").ravel()
    return entries


# (name, the landscape's scene settings, the same scene set by hand on a
# mapper and its property with VTK's API)
def by_hand_lit(light_kit, material):
    def setup(mapper, prop, camera):
        prop.ShadeOn()
        prop.SetAmbient(material[0])
        prop.SetDiffuse(material[1])
        prop.SetSpecular(material[2])
        prop.SetSpecularPower(material[3])
        mapper.SetComputeImageLights(R.scene_lights(camera, light_kit))
    return setup


def lit(light_kit, material):
    def settings(s):
        s.SetShade(True)
        s.SetAmbient(material[0])
        s.SetDiffuse(material[1])
        s.SetSpecular(material[2])
        s.SetSpecularPower(material[3])
        s.SetLighting(s.LIGHT_KIT if light_kit else s.HEADLIGHT)
    return settings


def crop_settings(s):
    s.SetCropping(True)
    s.SetCroppingRegionPlanes(-0.5, 0.6, -0.8, 0.4, -0.3, 0.9)
    s.SetCroppingRegionFlags(0x2ebfeba)


def crop_by_hand(mapper, prop, camera):
    mapper.SetCropping(1)
    mapper.SetCroppingRegionPlanes(-0.5, 0.6, -0.8, 0.4, -0.3, 0.9)
    mapper.SetCroppingRegionFlags(0x2ebfeba)


def clip_by_hand(mapper, prop, camera):
    for o, n in (((0.1, 0, 0), (1, 0.3, 0)), ((0, 0, -0.2), (0, 0.2, 1))):
        plane = vtkPlane()
        plane.SetOrigin(o)
        plane.SetNormal(n)
        mapper.AddClippingPlane(plane)


def iso_by_hand(mapper, prop, camera):
    mapper.SetBlendMode(5)
    prop.GetIsoSurfaceValues().SetValue(0, mid)


MATERIAL = (0.2, 0.7, 0.3, 20.0)
CASES = [
    ("shade, light kit", lit(True, MATERIAL), by_hand_lit(True, MATERIAL)),
    ("shade, headlight", lit(False, MATERIAL), by_hand_lit(False, MATERIAL)),
    ("shade, light kit, VTK's material", lit(True, (0.1, 0.7, 0.2, 10.0)), by_hand_lit(True, (0.1, 0.7, 0.2, 10.0))),
    ("maximum intensity", lambda s: s.SetBlendMode(1), lambda m, p, c: m.SetBlendMode(1)),
    ("isosurface", lambda s: (s.SetBlendMode(5), s.AddIsoValue(mid)), iso_by_hand),
    ("nearest", lambda s: s.SetInterpolationType(0), lambda m, p, c: p.SetInterpolationTypeToNearest()),
    ("cropped", crop_settings, crop_by_hand),
    ("clipped", lambda s: (s.AddClippingPlane(0.1, 0, 0, 1, 0.3, 0), s.AddClippingPlane(0, 0, -0.2, 0, 0.2, 1)),
     clip_by_hand),
]


def landscape(cache, configure=None):
    f = vtkSNRLandscape()
    f.SetInputDataObject(0, image)
    f.SetTransferFunctionJSON(tf_json)
    f.SetNormalizedTransferFunction(True)
    f.SetSweepKind(vtkSNRLandscape.SWEEP_PS)
    f.SetPrecisionRange(P, P)
    f.SetSamplesPerVoxelRange(S, S)
    f.SetImageSize(SIZE, SIZE)
    f.SetCacheDirectory(cache)
    if configure:
        configure(f.GetSceneSettings())
    f.Update()
    return f


def by_hand(setup, settings_from, p, s):
    """The mapper's own render of the scene, configured by hand."""
    opacity, grey = TF.build(preset, (lo, hi), grey=True)
    prop = vtkVolumeProperty()
    prop.SetScalarOpacity(opacity)
    prop.SetColor(grey)
    prop.SetInterpolationTypeToLinear()
    mapper = vtkPrecisionVolumeMapper()
    mapper.SetInputData(image)
    mapper.GetRenderSettings().DeepCopy(settings_from)
    mapper.GetRenderSettings().SetPrecision(p)
    mapper.GetRenderSettings().SetSamplesPerVoxel(s)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    camera = R.default_camera(image)
    if setup:
        setup(mapper, prop, camera)
    ok = mapper.ComputeImage(volume, camera, SIZE, SIZE)
    rgba = vtk_to_numpy(mapper.GetOutputImage().GetPointData().GetScalars()).copy()
    return ok, mapper.GetLastError(), rgba[:, :3].ravel()


plain_cache = os.path.join(work, "plain")
plain = landscape(plain_cache)
check(plain.GetLastError() == "" and plain.GetSceneSettings().IsPlain(), "the plain landscape runs")
ok, err, plain_image = by_hand(None, plain.GetRenderSettings(), P, S)
entries = read_cache(plain_cache)
plain_entry = [v for k, v in entries.items() if k.startswith(plain.GetLastSceneKey() + "|p=%d|" % P)]
check(ok and len(plain_entry) == 1 and np.array_equal(plain_entry[0], plain_image),
      "plain scene: the landscape's point is the mapper's own image, bit for bit")
keys = {plain.GetLastSceneKey(): "plain"}
for name, configure, setup in CASES:
    cache = os.path.join(work, name.replace(" ", "_").replace(",", "").replace("'", ""))
    f = landscape(cache, configure)
    check(f.GetLastError() == "", "%s: the landscape runs (%s)" % (name, f.GetLastError()))
    ok, err, mine = by_hand(setup, f.GetRenderSettings(), P, S)
    found = [v for k, v in read_cache(cache).items() if k.startswith(f.GetLastSceneKey() + "|p=%d|" % P)]
    check(ok and len(found) == 1 and np.array_equal(found[0], mine) and not np.array_equal(mine, plain_image),
          "%s: the landscape's point is the mapper's own image of the scene set by hand, bit for bit, and "
          "not the plain scene's (%s)" % (name, err))
    key = f.GetLastSceneKey()
    check(key not in keys and key.startswith(plain.GetLastSceneKey()),
          "%s: its scene key is its own (the plain key and the scene's text: %s)"
          % (name, key[len(plain.GetLastSceneKey()):][:90]))
    keys[key] = name

# A cached unlit render is never handed to a lit request: one cache, the
# plain landscape first, then the lit one renders everything anew, then
# takes everything from the cache.
shared = os.path.join(work, "shared")
first = landscape(shared)
lit_run = landscape(shared, lit(True, MATERIAL))
check(first.GetLastImagesRendered() == 2 and lit_run.GetLastCacheHits() == 0 and lit_run.GetLastImagesRendered() == 2,
      "one cache: the lit landscape after the unlit one renders its point and reference anew (%d hits)"
      % lit_run.GetLastCacheHits())
again = landscape(shared, lit(True, MATERIAL))
check(again.GetLastImagesRendered() == 0 and again.GetLastCacheHits() == 1,
      "a re-run of the lit landscape takes its point from the cache")
snr = lambda f: vtk_to_numpy(f.GetLandscape().GetPointData().GetArray("SNR_dB"))[0]
check(snr(again) == snr(lit_run) and snr(lit_run) != snr(first),
      "the cached lit SNR is the lit one (%.3f dB), not the unlit one (%.3f dB)" % (snr(lit_run), snr(first)))

# The lights enter the key as placed for the camera: another camera moves
# the light kit, so its key differs; the headlight does not.
s = vtkPrecisionSceneSettings()
lit(True, MATERIAL)(s)
cam_a, cam_b = R.default_camera(image, (1, 1, 2)), R.default_camera(image, (2, -1, 1))
check(s.GetKeyText(cam_a) != s.GetKeyText(cam_b), "the light kit's key follows the camera")
check(s.GetKeyText(None) != "" and vtkPrecisionSceneSettings().GetKeyText(None) == "",
      "the plain scene's key text is empty, a lit one's is not")
# A copied view headlight follows the camera: where the view's camera last
# put it is no part of the scene (a fit's key would change with every move).
from vtkmodules.vtkRenderingCore import vtkLight
copies = []
for position in ((1, 2, 3), (-4, 0, 5)):
    head = vtkLight()
    head.SetLightTypeToHeadlight()
    head.SetPosition(position)
    copy = vtkPrecisionSceneSettings()
    copy.SetShade(True)
    copy.SetLighting(copy.EXPLICIT)
    copy.AddLightCopy(head)
    copies.append(copy.GetKeyText(None))
check(copies[0] == copies[1], "a copied headlight's key does not depend on where the view's camera put it")
bad = vtkPrecisionSceneSettings()
bad.SetBlendMode(5)
f = vtkSNRLandscape()
f.SetInputDataObject(0, image)
f.SetTransferFunctionJSON(tf_json)
f.SetNormalizedTransferFunction(True)
f.SetPrecisionRange(P, P)
f.SetSamplesPerVoxelRange(S, S)
f.SetImageSize(8, 8)
f.GetSceneSettings().DeepCopy(bad)
f.Update()
check("isosurface blend needs iso-values" in f.GetLastError(),
      "an isosurface landscape without iso-values is refused by name (%s)" % f.GetLastError())
bad.SetBlendMode(9)
check("blend mode 9" in bad.GetValidationError(), "a blend mode out of range is named, not clamped")

# The reference comparison renders the scene too: its Rendered image is the
# mapper's own, bit for bit.
data_units = dict(preset)
for key in ("RGBPoints", "Points"):
    values = [float(v) for v in data_units[key]]
    for i in range(0, len(values), 4):
        values[i] = lo + values[i] * (hi - lo)
    data_units[key] = values
data_units["_absolute"] = True
for name, configure, setup in CASES[:1] + CASES[3:4]:
    c = vtkPrecisionReferenceComparison()
    c.SetInputDataObject(0, image)
    c.SetTransferFunctionJSON(json.dumps([{k: v for k, v in data_units.items() if k != "_absolute"}]))
    c.SetGrayscale(True)
    c.SetImageSize(SIZE, SIZE)
    c.GetRenderSettings().SetPrecision(P)
    c.GetRenderSettings().SetSamplesPerVoxel(S)
    configure(c.GetSceneSettings())
    c.Update()
    rendered = vtk_to_numpy(c.GetDifference().GetPointData().GetArray("Rendered")).ravel()
    opacity, grey = TF.build(data_units, (lo, hi), grey=True)
    prop = vtkVolumeProperty()
    prop.SetScalarOpacity(opacity)
    prop.SetColor(grey)
    prop.SetInterpolationTypeToLinear()
    mapper = vtkPrecisionVolumeMapper()
    mapper.SetInputData(image)
    mapper.GetRenderSettings().DeepCopy(c.GetRenderSettings())
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    camera = R.default_camera(image)
    setup(mapper, prop, camera)
    ok = mapper.ComputeImage(volume, camera, SIZE, SIZE)
    mine = vtk_to_numpy(mapper.GetOutputImage().GetPointData().GetScalars())[:, :3].ravel()
    check(c.GetLastError() == "" and ok and np.array_equal(rendered, mine),
          "comparison, %s: its rendered image is the mapper's own, bit for bit (%s)" % (name, c.GetLastError()))

harness.finish("study_scene")
