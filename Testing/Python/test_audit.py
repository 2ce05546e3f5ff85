"""precision-dvr audit end to end (pvpython, software OpenGL under Xvfb): the
audit engine (vtkPrecisionAudit, through precisiondvr.audit) on the real
GPU ray caster against the exact reference and the simulation of its
profile, on a double and an 8-bit volume; the files it writes; the
attribution's bookkeeping; recommendations checked by the real renderer;
the fixed-point mapper (whose real render must not change what the
simulation sees), lit too (Shade by the headlight and the light kit: the
same 1 dB target, the lighting recorded, the attribution of the stages its
shaded loop has; Shade under a profile that does not compute it refused
before any render); and bad input (unknown renderer, no OpenGL, an earlier
audit in the way)."""
import json
import os
import subprocess
import sys
import tempfile

from precisiondvr import audit as A
from precisiondvr import render as R
from precisiondvr import transfer_function as TF
from precisiondvr_vtk.PrecisionDVRFilters import vtkMarschnerLobbSource
from vtkmodules.vtkImagingCore import vtkImageShiftScale

from harness import check, finish

# The launcher of the build this package belongs to.
from precisiondvr.installation import COMMAND_LINE as CLI  # noqa: E402
work = tempfile.mkdtemp(prefix="pdvr-test-audit-")


def marschner_lobb(uint8):
    src = vtkMarschnerLobbSource()
    src.SetResolution(24)
    src.Update()
    if not uint8:
        return src.GetOutput()
    lo, hi = src.GetOutput().GetPointData().GetScalars().GetRange()
    cast = vtkImageShiftScale()
    cast.SetInputData(src.GetOutput())
    cast.SetShift(-lo)
    cast.SetScale(255.0 / (hi - lo))
    cast.SetOutputScalarTypeToUnsignedChar()
    cast.ClampOverflowOn()
    cast.Update()
    return cast.GetOutput()


def audit(label, image, renderer, s=2.0, jitter=False, shade=False, light_kit=False, blend_mode=0, iso_values=None):
    tf_text, normalized = TF.json_of(TF.load("transparent"))
    out = os.path.join(work, label)
    record = A.run(image, tf_text, normalized, R.default_camera(image), [64, 64], renderer, out, {"data": label},
                   s=s, unit_distance=A.paraview_unit_distance(image), jitter=jitter, log=lambda m: print("   ", m),
                   shade=shade, light_kit=light_kit, blend_mode=blend_mode, iso_values=iso_values)
    return record, out


for label, uint8 in (("double", False), ("uint8", True)):
    rec, out = audit(label, marschner_lobb(uint8), "vtk-gpu")
    print("%s: real %.2f dB, simulated %.2f dB, %.2f%% of pixels identical"
          % (label, rec["real_snr_db"], rec["simulated_snr_db"], 100 * rec["pixels_identical"]))
    check(abs(rec["difference_db"]) <= 1.0, "%s: simulated SNR within 1 dB of the real one (%+.2f)"
          % (label, rec["difference_db"]))
    check(rec["pixels_identical"] >= 0.98, "%s: the simulation gives the real pixels (%.4f identical)"
          % (label, rec["pixels_identical"]))
    for name in ("audit.json", "real.vti", "reference.vti", "simulated.vti", "error-real.png",
                 "error-simulated.png", "real-vs-simulated.png"):
        check(os.path.isfile(os.path.join(out, name)), "%s: wrote %s" % (label, name))
    with open(os.path.join(out, "audit.json")) as f:
        saved = json.load(f)
    check(saved["real_snr_db"] == rec["real_snr_db"] and saved["renderer"] == "vtk-gpu",
          "%s: audit.json holds the figures" % label)
    stages = [s["stage"] for s in rec["attribution"]]
    check(stages == ["table width", "texture quantization", "sampling s", "arithmetic", "output"],
          "%s: attribution stages in order (%s)" % (label, ", ".join(stages)))
    total = rec["simulated_snr_db"] + sum(s["gain_db"] for s in rec["attribution"])
    check(abs(total - rec["attribution"][-1]["snr_db"]) < 1e-9, "%s: the gains add up" % label)
    check(rec["attribution"][-1]["snr_db"] > rec["simulated_snr_db"] + 10.0,
          "%s: every stage exact comes close to the reference (%.1f dB)" % (label, rec["attribution"][-1]["snr_db"]))
    gains = [r["predicted_gain_db"] for r in rec["recommendations"]]
    check(gains == sorted(gains, reverse=True), "%s: recommendations best first" % label)
    for r in rec["recommendations"]:
        if "real_gain_db" in r:
            check(abs(r["real_gain_db"] - r["predicted_gain_db"]) <= 1.0,
                  "%s: '%s' predicted %+.2f dB, real %+.2f dB" % (label, r["change"], r["predicted_gain_db"],
                                                                 r["real_gain_db"]))
    storage = "unorm8" if uint8 else "fp32"
    check("storage=%s" % storage in rec["simulation"]["description"], "%s: %s texture" % (label, storage))
    if uint8:
        alone = {s["stage"]: s["gain_alone_db"] for s in rec["attribution"]}
        check(alone["texture quantization"] > 0.5,
              "uint8: llvmpipe's 8-bit filter costs SNR (%.2f dB alone)" % alone["texture quantization"])


# Rays jittered as ParaView's Volume representation jitters them: the
# simulation takes VTK's blue noise as measured from the renderer.
rec, out = audit("jitter", marschner_lobb(True), "vtk-gpu", jitter=True)
check(rec["real"]["jitter"] and abs(rec["difference_db"]) <= 1.0 and rec["pixels_identical"] >= 0.98,
      "jittered: real %.2f dB, simulated %.2f dB, %.2f%% of pixels identical"
      % (rec["real_snr_db"], rec["simulated_snr_db"], 100 * rec["pixels_identical"]))
try:
    audit("jitter-fixed", marschner_lobb(False), "vtk-fixed-point", jitter=True)
    check(False, "jitter with the fixed-point mapper is refused")
except A.AuditError as e:
    check("no ray jitter" in str(e), "jitter with the fixed-point mapper is refused (%s)" % e)

# VTK's fixed-point ray caster: its emulation gives the real 8-bit pixels, and
# each of its stages can be made exact.
for label, uint8 in (("fixed-point-double", False), ("fixed-point-uint8", True)):
    rec, out = audit(label, marschner_lobb(uint8), "vtk-fixed-point")
    check(abs(rec["difference_db"]) <= 1.0 and rec["pixels_identical"] >= 0.98,
          "%s: real %.2f dB, simulated %.2f dB, %.2f%% of pixels identical"
          % (label, rec["real_snr_db"], rec["simulated_snr_db"], 100 * rec["pixels_identical"]))
    stages = [s["stage"] for s in rec["attribution"]]
    check(len(stages) == 5 and stages[0] == "table" and stages[-1] == "output",
          "%s: the fixed-point stages (%s)" % (label, ", ".join(stages)))
    total = rec["simulated_snr_db"] + sum(s["gain_db"] for s in rec["attribution"])
    # What the stages leave is the mapper's geometry (its clipped rays, the
    # pixels next to the outline it never casts), kept on purpose.
    check(abs(total - rec["attribution"][-1]["snr_db"]) < 1e-9
          and rec["attribution"][-1]["snr_db"] > rec["simulated_snr_db"] + 10.0,
          "%s: the gains add up, every stage exact at %.1f dB" % (label, rec["attribution"][-1]["snr_db"]))

# Lit: the fixed-point mapper's Shade (its encoded normals and shading
# tables) simulated within the same 1 dB, by the headlight and the light kit.
lit_images = {}
for label, kit in (("fixed-point-lit-headlight", False), ("fixed-point-lit-light-kit", True)):
    rec, out = audit(label, marschner_lobb(True), "vtk-fixed-point", shade=True, light_kit=kit)
    check(abs(rec["difference_db"]) <= 1.0 and rec["pixels_identical"] >= 0.98,
          "%s: real %.2f dB, simulated %.2f dB, %.2f%% of pixels identical"
          % (label, rec["real_snr_db"], rec["simulated_snr_db"], 100 * rec["pixels_identical"]))
    check(rec["lighting"] == {"shade": True, "lights": "light kit" if kit else "headlight", "ambient": 0.1,
                              "diffuse": 0.7, "specular": 0.2, "specular_power": 10},
          "%s: the lighting recorded, VTK's default material (%s)" % (label, rec["lighting"]))
    stages = [s["stage"] for s in rec["attribution"]]
    check(stages == ["sampling s", "output"], "%s: the shaded loop's stages (%s)" % (label, ", ".join(stages)))
    lit_images[kit] = rec["real_snr_db"], rec["simulated_snr_db"]
check(lit_images[False] != lit_images[True], "the light kit's audit is not the headlight's")
# Blend modes: the real mapper, its simulation and the reference blend
# alike (Maximum Intensity on both mappers, lit by the light kit on the GPU
# mapper, which lights no MIP; Isosurface on the GPU mapper), within the
# same 1 dB; a mode the fixed-point mapper does not render, and any but
# Composite under IceT, are refused before any render.
lo, hi = marschner_lobb(True).GetPointData().GetScalars().GetRange()
for label, renderer, shade, blend, iso in (("gpu-mip", "vtk-gpu", False, 1, None),
                                           ("gpu-mip-lit", "vtk-gpu", True, 1, None),
                                           ("fixed-point-mip", "vtk-fixed-point", False, 1, None),
                                           ("gpu-iso", "vtk-gpu", False, 5, [lo + 0.4 * (hi - lo), lo + 0.7 * (hi - lo)])):
    rec, out = audit(label, marschner_lobb(True), renderer, shade=shade, light_kit=shade, blend_mode=blend,
                     iso_values=iso)
    check(abs(rec["difference_db"]) <= 1.0 and rec["pixels_identical"] >= 0.98,
          "%s: real %.2f dB, simulated %.2f dB, %.2f%% of pixels identical"
          % (label, rec["real_snr_db"], rec["simulated_snr_db"], 100 * rec["pixels_identical"]))
    check(rec["blend"]["mode"] == ("maximum" if blend == 1 else "isosurface")
          and (blend != 5 or rec["blend"]["iso_values"] == iso),
          "%s: the blend mode recorded (%s)" % (label, rec["blend"]))
    stages = [s["stage"] for s in rec["attribution"]]
    check("shading" not in stages, "%s: no shading stage (unlit, or a mode the mapper does not light): %s" % (label, ", ".join(stages)))
    if label == "gpu-mip":
        mip_real = rec["real_snr_db"]
    if label == "gpu-mip-lit":
        check(rec["real_snr_db"] == mip_real, "the GPU mapper lights no MIP: the lit MIP audit is the unlit one")
for label, renderer, blend, words in (("fixed-point-iso", "vtk-fixed-point", 5, "fixed-point ray caster does not render"),
                                      ("icet-mip", "paraview-icet-2", 1, "composites the ranks' Composite")):
    try:
        audit(label, marschner_lobb(True), renderer, blend_mode=blend, iso_values=[0.5 * (lo + hi)])
        check(False, "%s is refused" % label)
    except A.AuditError as e:
        check(str(e).startswith("Blend Mode") and words in str(e) and not os.path.exists(os.path.join(work, label)),
              "%s: refused before any render (%s)" % (label, e))
try:
    audit("gpu-iso-none", marschner_lobb(True), "vtk-gpu", blend_mode=5)
    check(False, "Isosurface without iso-values is refused")
except A.AuditError as e:
    check("iso-value" in str(e), "Isosurface without iso-values: refused by name (%s)" % e)

# The IceT profiles' ranks render the unlit scene: refused before any render.
try:
    audit("icet-lit", marschner_lobb(True), "paraview-icet-2", shade=True)
    check(False, "Shade under paraview-icet-2 is refused")
except A.AuditError as e:
    check(str(e).startswith("Shade:") and "paraview-icet-2" in str(e) and not os.path.exists(os.path.join(work, "icet-lit")),
          "Shade under paraview-icet-2 is refused before any render (%s)" % e)


def cli(*args, env=None):
    e = dict(os.environ)
    e.update(env or {})
    return subprocess.run([CLI] + list(args), capture_output=True, text=True, timeout=600, env=e)


p = cli("audit", "--renderer", "ospray", "--out", os.path.join(work, "x"))
check(p.returncode == 2 and "unknown renderer 'ospray'" in p.stderr, "an unknown renderer is refused by name")
p = cli("audit", "--renderer", "vtk-gpu", "--size", "16", "--out", os.path.join(work, "nogl"),
        env={"MESA_GL_VERSION_OVERRIDE": "2.1", "MESA_GLSL_VERSION_OVERRIDE": "120"})
check(p.returncode == 2 and "no usable OpenGL" in p.stderr, "no OpenGL 3.2: a clear error (%s)"
      % p.stderr.strip().splitlines()[-1:])
check(not os.path.exists(os.path.join(work, "nogl", "audit.json")), "no OpenGL: nothing written")
p = cli("audit", "--renderer", "vtk-gpu", "--out", os.path.join(work, "double"))
check(p.returncode == 2 and "--overwrite" in p.stderr, "an earlier audit is kept without --overwrite")
# The scene's options are render's; what the audit does not render is
# refused before any render, and a blend mode reaches the audit.
for args, words in ((["--interpolation", "nearest"], "trilinear"), (["--crop=-1,0,-1,0,-1,0"], "--crop"),
                    (["--blend", "isosurface"], "--iso-values"), (["--specular", "0.5"], "add --shade")):
    p = cli("audit", "--renderer", "vtk-gpu", "--size", "16", "--out", os.path.join(work, "bad-scene"), *args)
    check(p.returncode == 2 and words in p.stderr and not os.path.exists(os.path.join(work, "bad-scene", "audit.json")),
          "audit %s: refused by name, nothing written (%s)" % (" ".join(args), p.stderr.strip().splitlines()[-1:]))
p = cli("audit", "--renderer", "vtk-fixed-point", "--size", "16", "--blend", "maximum", "--s", "1",
        "--out", os.path.join(work, "cli-mip"))
record = json.load(open(os.path.join(work, "cli-mip", "audit.json"))) if p.returncode == 0 else {}
check(p.returncode == 0 and record.get("blend", {}).get("mode") == "maximum" and abs(record["difference_db"]) <= 1.0,
      "audit --blend maximum: the blend mode reaches the audit (%s)" % (p.stderr.strip().splitlines()[-1:]))
finish("test_audit")
