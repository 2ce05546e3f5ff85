"""The precision-dvr command line, end to end through its launcher (pvpython
with an X server of its own when there is no display)."""
import json
import shutil
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(__file__))
from harness import check, finish  # noqa: E402

cli = sys.argv[1]


def run(*args):
    p = subprocess.run([cli] + list(args), capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout, p.stderr


with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "ml")
    rc, so, se = run("render", "--data", "marschner-lobb", "--p", "8", "--q", "8", "--s", "2",
                     "--camera", "1,1,2", "--size", "40", "--out", out, "--reference-p", "53")
    check(rc == 0, "render exits 0 (%s)" % se.strip()[-300:])
    check(all(os.path.isfile(out + e) for e in (".png", ".vti", ".json")), "render writes PNG, VTI and JSON")
    rec = json.load(open(out + ".json"))
    check(rec["mapper"]["Precision"] == 8 and rec["mapper"]["Quantization"] == 8, "JSON records p and q")
    check("code_version" in rec and rec["render_seconds"] >= 0, "JSON records code version and time")
    check(0 < rec["fidelity_vs_p53"]["snr_db"] < 60, "JSON records the SNR vs p=53 (%s)" % rec["fidelity_vs_p53"])
    before = os.path.getmtime(out + ".vti")
    rc, so, se = run("render", "--size", "40", "--out", out)
    check(rc == 2 and "--overwrite" in se and os.path.getmtime(out + ".vti") == before,
          "an existing result is not overwritten without --overwrite")
    rc, so, se = run("compare", out + ".vti", out + ".vti")
    check(rc == 0 and json.loads(so)["snr_db"] == "inf", "compare of identical images gives inf")

    # The scene beyond the transfer function (issue 27): each option changes
    # the image and is recorded; bad combinations are named.
    plain = os.path.join(tmp, "plain")
    rc, so, se = run("render", "--size", "24", "--out", plain)
    check(rc == 0, "plain render (%s)" % se.strip()[-200:])
    variants = [("shade", ["--shade", "--light-kit", "--specular", "0.5"]),
                ("maximum", ["--blend", "maximum"]),
                ("isosurface", ["--blend", "isosurface", "--iso-values", "0.4,0.7"]),
                ("nearest", ["--interpolation", "nearest"]),
                ("crop", ["--crop=-0.5,0.5,-0.5,0.5,-0.5,0.5", "--crop-flags", "0x2ebfeba"]),
                ("clip", ["--clip", "0,0,0,1,0.2,0", "--clip", "0,0,0,0,0,1"])]
    for name, options in variants:
        path = os.path.join(tmp, name)
        rc, so, se = run("render", "--size", "24", "--out", path, *options)
        rec = json.load(open(path + ".json")) if rc == 0 else {}
        rc2, so2, se2 = run("compare", plain + ".vti", path + ".vti") if rc == 0 else (1, "{}", "")
        changed = rc2 == 0 and not json.loads(so2)["identical"]
        check(rc == 0 and changed and rec["scene"]["blend"] in ("composite", "maximum", "isosurface"),
              "render %s: another image than the plain scene's, recorded (%s)" % (" ".join(options),
                                                                                  se.strip()[-200:]))
    check(rec.get("scene", {}).get("clip") == [[0, 0, 0, 1, 0.2, 0], [0, 0, 0, 0, 0, 1]],
          "the JSON records the clipping planes (%s)" % rec.get("scene", {}).get("clip"))
    for options, words in ((["--specular", "0.5"], "add --shade"), (["--blend", "isosurface"], "--iso-values"),
                           (["--clip", "0,0,0,0,0,0"], "normal"), (["--crop", "1,2,3"], "cropping planes"),
                           (["--blend", "maximum", "--profile", "vtk-fixed-point"], "plain scene"),
                           (["--shade", "--ambient", "0.3", "--profile", "vtk-fixed-point"], "default material")):
        rc, so, se = run("render", "--size", "16", "--out", os.path.join(tmp, "bad"), *options)
        check(rc == 2 and words in se and not os.path.exists(os.path.join(tmp, "bad.json")),
              "render %s: a clear error naming it, nothing written (%s)" % (" ".join(options), se.strip()[-160:]))
    # The vtk-fixed-point profile lights as its mapper does (docs/audit.md).
    unlit_profile, lit_profile = os.path.join(tmp, "profile-unlit"), os.path.join(tmp, "profile-lit")
    rc1, _, se1 = run("render", "--size", "24", "--profile", "vtk-fixed-point", "--out", unlit_profile)
    rc2, _, se2 = run("render", "--size", "24", "--profile", "vtk-fixed-point", "--shade", "--light-kit",
                      "--out", lit_profile)
    rc3, so3, _ = run("compare", unlit_profile + ".vti", lit_profile + ".vti") if rc1 == rc2 == 0 else (1, "{}", "")
    check(rc3 == 0 and not json.loads(so3)["identical"],
          "render --profile vtk-fixed-point --shade --light-kit: a lit image (%s)" % (se1 + se2).strip()[-200:])

    # Both profiles light (VTK's default material), as their mappers do.
    for name in ("vtk-gpu", "vtk-fixed-point"):
        path = os.path.join(tmp, "lit-" + name)
        rc, so, se = run("render", "--size", "16", "--shade", "--light-kit", "--profile", name, "--out", path)
        check(rc == 0 and os.path.isfile(path + ".png"), "render --shade --light-kit --profile %s (%s)"
              % (name, se.strip()[-160:]))
    # A pipeline preset: the stages it sets are printed (not --p's 24), the
    # positions stay in fp32; a stage takes formats, not presets.
    rc, so, se = run("render", "--size", "24", "--format", "fp16-fp32-addressing", "--out", os.path.join(tmp, "preset"))
    check(rc == 0 and "position 24 (fp32), interpolation 11 (fp16)" in so,
          "render --format fp16-fp32-addressing: positions in fp32, the rest fp16 (%s)" % (so + se).strip()[-200:])
    rc, so, se = run("render", "--size", "16", "--position-format", "fp16-fp32-addressing", "--out",
                     os.path.join(tmp, "bad"))
    check(rc == 2 and "PositionFormat" in se and not os.path.exists(os.path.join(tmp, "bad.json")),
          "a preset as a stage's format: a clear error naming it (%s)" % se.strip()[-160:])
    sheet = os.path.join(tmp, "presets")
    rc, so, se = run("formats", "--size", "24", "--names", "fp16", "fp16-fp32-addressing", "--out", sheet)
    check(rc == 0 and "fp16-fp32-addressing SNR" in so and os.path.isfile(os.path.join(sheet, "formats.png")),
          "formats --names takes a preset beside the formats (%s)" % (so + se).strip()[-200:])

    locked = os.path.join(tmp, "locked")
    os.mkdir(locked)
    os.chmod(locked, 0o500)
    if os.geteuid() != 0:  # root writes anywhere; the check is meaningful for users
        rc, so, se = run("render", "--size", "16", "--out", os.path.join(locked, "x"))
        check(rc == 2 and "not writable" in se and not os.listdir(locked), "unwritable folder: clear error, no files")
    rc, so, se = run("render", "--size", "16", "--out", os.path.join(tmp, "missing", "x"))
    check(rc == 2 and "does not exist" in se, "missing output folder: clear error")

    rc, so, se = run("render", "--data", os.path.join(tmp, "nope.vti"), "--out", os.path.join(tmp, "y"))
    check(rc == 2 and "does not exist" in se, "missing data file: clear error (%s)" % se.strip()[-200:])
    bad = os.path.join(tmp, "bad.json")
    with open(bad, "w") as f:
        f.write('[{"RGBPoints": [0, 0, 0]}]')
    rc, so, se = run("render", "--tf", bad, "--out", os.path.join(tmp, "z"))
    check(rc == 2 and "RGBPoints" in se, "malformed TF JSON: clear error")
    rc, so, se = run("render", "--q", "60", "--out", os.path.join(tmp, "z"))
    check(rc == 2 and "q=60" in se, "q out of range: clear error")
    rc, so, se = run("render", "--format", "fp17", "--out", os.path.join(tmp, "z"))
    check(rc == 2 and "fp17" in se and "fp16" in se, "unknown format: clear error listing the known ones")
    # A renderer profile instead of the idealized pipeline; bad settings named.
    prof = os.path.join(tmp, "prof")
    rc, so, se = run("render", "--data", "marschner-lobb", "--size", "24", "--profile", "vtk-gpu",
                     "--profile-settings", "table=4096,output=float", "--out", prof)
    rec = json.load(open(prof + ".json")) if rc == 0 else {}
    check(rc == 0 and "table=4096" in rec["mapper"]["profile"]["description"]
          and "output=float" in rec["mapper"]["profile"]["description"],
          "render --profile vtk-gpu records the resolved profile (%s)" % se.strip()[-200:])
    rc, so, se = run("render", "--size", "16", "--profile", "vtk-gpu", "--profile-settings", "table=1",
                     "--out", os.path.join(tmp, "p2"))
    check(rc == 2 and "table '1'" in se and not os.path.exists(os.path.join(tmp, "p2.json")),
          "a bad profile setting: clear error, nothing written")
    rc, so, se = run("render", "--size", "16", "--profile", "ospray", "--out", os.path.join(tmp, "p3"))
    check(rc == 2 and "unknown renderer profile 'ospray'" in se, "an unknown profile: clear error")
    lp = os.path.join(tmp, "lp")
    rc, so, se = run("landscape", "--profile", "vtk-gpu", "--kind", "ps", "--p-range", "8:24:8", "--s-range", "1:2",
                     "--size", "16", "--out", lp, "--no-cache")
    rec = json.load(open(os.path.join(lp, "landscape.json"))) if rc == 0 else {}
    check(rc == 0 and rec["filter"]["RendererProfile"] == "vtk-gpu",
          "landscape --profile vtk-gpu sweeps the profile (%s)" % se.strip()[-200:])
    rc, so, se = run("landscape", "--profile", "vtk-gpu", "--kind", "pq", "--size", "16",
                     "--out", os.path.join(tmp, "lp2"), "--no-cache")
    check(rc == 2 and "only p-s sweeps take a profile" in se, "a p-q landscape with a profile is refused")
    # A named format per stage, against MPFR; the JSON says which was used.
    half = os.path.join(tmp, "half")
    rc, so, se = run("render", "--data", "marschner-lobb", "--format", "fp32", "--interpolation-format", "fp16",
                     "--size", "24", "--out", half, "--reference-p", "53")
    rec = json.load(open(half + ".json")) if rc == 0 else {}
    check(rc == 0 and rec["mapper"].get("Format") == "fp32" and rec["mapper"].get("InterpolationFormat") == "fp16",
          "render with --format fp32 --interpolation-format fp16 records both (%s)" % se.strip()[-200:])
    mp = os.path.join(tmp, "half-mpfr")
    rc, so, se = run("render", "--data", "marschner-lobb", "--format", "fp32", "--interpolation-format", "fp16",
                     "--size", "24", "--backend", "mpfr", "--out", mp)
    rc2, so, se = run("compare", half + ".vti", mp + ".vti")
    check(rc == 0 and rc2 == 0 and json.loads(so)["snr_db"] == "inf", "the MPFR back-end gives the same image")
    fm = os.path.join(tmp, "formats")
    rc, so, se = run("formats", "--names", "fp16", "fp32", "--size", "24", "--out", fm, "--reference-p", "53")
    rows = json.load(open(os.path.join(fm, "formats.json")))["rows"] if rc == 0 else []
    check(rc == 0 and [r["format"] for r in rows] == ["fp16", "fp32"] and rows[0]["snr_db"] < rows[1]["snr_db"]
          and os.path.isfile(os.path.join(fm, "formats.png")),
          "formats writes a contact sheet; fp16 has a lower SNR than fp32 (%s)" % se.strip()[-200:])
    check(not any(n.startswith("z") or n.startswith(".pdvr-") for n in os.listdir(tmp)),
          "failed runs leave no partial files")
    rc, so, se = run("data")
    check(rc == 0 and "hydrogen-atom" in so, "data lists the catalogue")

    demo = os.path.join(tmp, "demo")
    rc, so, se = run("demo", "--out", demo, "--size", "32", "--p-min", "4", "--p-max", "6")
    check(rc == 0 and os.path.isfile(os.path.join(demo, "demo.png")), "demo writes a contact sheet")
    rows = json.load(open(os.path.join(demo, "demo.json")))["rows"]
    check([r["p"] for r in rows] == [4, 5, 6], "demo rows for p = 4..6")
    check(all(isinstance(r["snr_db"], float) for r in rows), "demo SNRs are finite numbers")

    # Landscapes: the files, the cache, the refusal to overwrite, bad ranges.
    ls = os.path.join(tmp, "landscape")
    cache = os.path.join(tmp, "cache")
    args = ["landscape", "--kind", "ps", "--p-range", "3:12", "--s-range", "1:2", "--size", "20",
            "--cache", cache, "--out", ls]
    rc, so, se = run(*args)
    names = ("landscape.png", "snr_vs_p.png", "landscape.vti", "landscape.csv", "features.json", "landscape.json")
    check(rc == 0 and all(os.path.isfile(os.path.join(ls, n)) for n in names),
          "landscape writes PNGs, VTI, CSV, features and record (%s)" % se.strip()[-300:])
    rec = json.load(open(os.path.join(ls, "landscape.json"))) if rc == 0 else {}
    check(rec.get("points") == 20 and rec.get("images_rendered") == 22, "20 points, 22 renders (%s)"
          % {k: rec.get(k) for k in ("points", "images_rendered")})
    csv = open(os.path.join(ls, "landscape.csv")).read().splitlines() if rc == 0 else []
    check(len(csv) == 21 and csv[0].startswith("p,q,s,SNR_dB"), "CSV: header and 20 rows")
    check("landscape:" in se, "progress lines on stderr")
    before = os.path.getmtime(os.path.join(ls, "landscape.vti")) if rc == 0 else 0
    rc, so, se = run(*args)
    check(rc == 2 and "--overwrite" in se and os.path.getmtime(os.path.join(ls, "landscape.vti")) == before,
          "an existing landscape is kept without --overwrite")
    rc, so, se = run(*(args + ["--overwrite", "--quiet"]))
    rec = json.load(open(os.path.join(ls, "landscape.json"))) if rc == 0 else {}
    check(rc == 0 and rec.get("images_rendered") == 0 and rec.get("cache_hits") == 20,
          "re-run with the cache renders nothing (%s)" % so.strip()[-200:])
    # The study follows the scene (issue 27 item 9): a lit landscape is
    # another landscape, recorded as lit, and not taken from the unlit
    # one's cache entries.
    lit = os.path.join(tmp, "landscape-lit")
    rc, so, se = run(*(args[:-1] + [lit, "--shade", "--light-kit", "--quiet"]))
    rec = json.load(open(os.path.join(lit, "landscape.json"))) if rc == 0 else {}
    lit_csv = open(os.path.join(lit, "landscape.csv")).read().splitlines() if rc == 0 else []
    snr = lambda lines: [row.split(",")[3] for row in lines[1:]]
    check(rc == 0 and rec.get("cache_hits") == 0 and rec.get("images_rendered") == 22
          and rec["scene"]["shade"] and rec["scene"]["light_kit"] and "shade (light kit" in so,
          "landscape --shade --light-kit: rendered anew beside the unlit landscape's cache, recorded as lit "
          "(%s)" % (se.strip()[-200:] or {k: rec.get(k) for k in ("cache_hits", "images_rendered")}))
    check(len(lit_csv) == 21 and snr(lit_csv) != snr(csv), "the lit landscape's SNRs differ from the unlit ones")
    rc, so, se = run("landscape", "--kind", "ps", "--p-range", "8:12:4", "--s-range", "1:1", "--size", "12",
                     "--blend", "maximum", "--no-cache", "--quiet", "--out", os.path.join(tmp, "landscape-mip"))
    check(rc == 0 and "blend maximum" in so, "landscape --blend maximum runs (%s)" % se.strip()[-200:])
    rc, so, se = run("landscape", "--kind", "ps", "--p-range", "8:12:4", "--s-range", "1:1", "--size", "12",
                     "--shade", "--profile", "vtk-gpu", "--no-cache", "--quiet", "--out", os.path.join(tmp, "lp-lit"))
    check(rc == 0, "landscape --shade --profile vtk-gpu: the lit profile swept (%s)" % se.strip()[-200:])
    compared = {}
    for name, options in (("plain", []), ("lit", ["--shade", "--light-kit"])):
        rc, so, se = run("compare", "--size", "16", "--format", "fp16", *options)
        compared[name] = json.loads(so) if rc == 0 else {}
        check(rc == 0 and isinstance(compared[name].get("measured_snr_db"), float),
              "compare %s (the scene against p = 100) measures an SNR (%s)" % (" ".join(options) or "(plain)",
                                                                             se.strip()[-200:]))
    check(compared["plain"].get("measured_snr_db") != compared["lit"].get("measured_snr_db")
          and compared["lit"].get("scene", {}).get("shade") is True,
          "compare --shade measures the lit scene: another SNR (%s / %s dB)" % (
              compared["plain"].get("measured_snr_db"), compared["lit"].get("measured_snr_db")))
    rc, so, se = run("compare", out + ".vti", out + ".vti", "--shade")
    check(rc == 2 and "compared as they are" in se, "compare of two images with --shade: refused by name")
    rc, so, se = run("fit", "--fit", "mean", "--shade", "--out", os.path.join(tmp, "m.json"))
    check(rc == 2 and "--fit mean" in se and "--shade" in se,
          "fit --fit mean --shade: refused by name, the mean is over unlit training scenes (%s)" % se.strip()[-160:])
    # The full p-q-s volume: a 3-D landscape, panels per s, no 2-D features.
    lqs = os.path.join(tmp, "pqs")
    rc, so, se = run("landscape", "--kind", "pqs", "--p-range", "4:8:2", "--q-range", "6:10:4", "--s-range", "1:2",
                     "--size", "12", "--cache", cache, "--quiet", "--out", lqs)
    rec = json.load(open(os.path.join(lqs, "landscape.json"))) if rc == 0 else {}
    feats = json.load(open(os.path.join(lqs, "features.json"))) if rc == 0 else {}
    check(rc == 0 and rec.get("points") == 3 * 2 * 2 and os.path.isfile(os.path.join(lqs, "landscape.png"))
          and feats.get("kind") == "p-q-s", "p-q-s landscape: 12 points, panels, features note (%s)" % se.strip()[-300:])
    # The same on 2 MPI ranks (mpiexec pvbatch --symmetric): rank 0 writes, the
    # numbers equal the serial run's.
    lmpi = os.path.join(tmp, "mpi")
    rc, so, se = run("--ranks", "2", "landscape", "--kind", "ps", "--p-range", "3:12", "--s-range", "1:2",
                     "--size", "20", "--no-cache", "--quiet", "--out", lmpi)
    rec = json.load(open(os.path.join(lmpi, "landscape.json"))) if rc == 0 else {}
    serial_csv = open(os.path.join(ls, "landscape.csv")).read().splitlines()
    mpi_csv = open(os.path.join(lmpi, "landscape.csv")).read().splitlines() if rc == 0 else []
    column = serial_csv[0].split(",").index("SNR_raw_dB")
    check(rc == 0 and rec.get("mpi_ranks") == 2 and rec.get("images_rendered") == 22 and
          [r.split(",")[column] for r in mpi_csv] == [r.split(",")[column] for r in serial_csv],
          "--ranks 2: the landscape equals the serial one, no reference twice (%s)" % (se.strip()[-300:]))
    rc, so, se = run("landscape", "--p-range", "9:3", "--out", os.path.join(tmp, "bad"))
    check(rc == 2 and "9:3" in se, "reversed p range: clear error")
    rc, so, se = run("landscape", "--s-range", "0:2", "--out", os.path.join(tmp, "bad"))
    check(rc == 2 and "0:2" in se, "s range from 0: clear error")
    rc, so, se = run("landscape", "--data", "hydrogen-atom", "--kind", "ps", "--q", "12", "--size", "8",
                     "--p-range", "3:4", "--s-range", "1:1", "--no-cache", "--out", os.path.join(tmp, "bad"))
    check(rc == 2 and ("exceeds the data's own resolution" in se or "does not exist" in se),
          "fixed q above the data's bits: clear error (%s)" % se.strip()[-200:])
    check(not os.path.exists(os.path.join(tmp, "bad", "landscape.json")), "failed landscapes leave no record")
    band = os.path.join(tmp, "banding")
    rc, so, se = run("banding", "--precisions", "6", "8", "--size", "24", "--out", band)
    rows = json.load(open(os.path.join(band, "banding.json")))["rows"] if rc == 0 else []
    check(rc == 0 and [r["p"] for r in rows] == [6, 8] and os.path.isfile(os.path.join(band, "banding.png")),
          "banding writes the series with difference images")

    # Models: an instance fit, the advisor on it, and the mean over training
    # features (two synthetic scenarios in the filter's features.json format).
    model = os.path.join(tmp, "model.json")
    rc, so, se = run("fit", "--fit", "instance", "--size", "12", "--cache", cache, "--out", model)
    doc = json.load(open(model)) if rc == 0 else {}
    check(rc == 0 and doc.get("kind") == "instance" and 0 < doc.get("images_used", 0) <= 15,
          "fit writes an instance model (%s)" % (so.strip()[-200:] or se.strip()[-300:]))
    rc, so, se = run("fit", "--fit", "instance", "--size", "12", "--cache", cache, "--out", model)
    check(rc == 2 and "--overwrite" in se, "fit keeps an existing model without --overwrite")
    adv = os.path.join(tmp, "advice")
    rc, so, se = run("advise", "--model", model, "--size", "12", "--target-snr", "30", "--rates", "1", "4",
                     "--formats", "fp16", "fp32", "--out", adv)
    advice = json.load(open(os.path.join(adv, "advice.json"))) if rc == 0 else {}
    check(rc == 0 and len(advice.get("candidates", [])) == 4 and os.path.isfile(os.path.join(adv, "advice.png")),
          "advise writes 4 candidates and the Pareto plot (%s)" % se.strip()[-300:])
    check("cheapest" in so or "no candidate" in so, "advise names the cheapest candidate")
    # Without a fit: the scene's descriptor mean model (no images), with its
    # validated margin; and a hybrid fit whose V comes from the descriptors.
    adv_d = os.path.join(tmp, "advice-descriptor")
    rc, so, se = run("advise", "--fit", "descriptor", "--size", "12", "--target-snr", "30", "--rates", "1",
                     "--formats", "fp32", "--out", adv_d)
    advice = json.load(open(os.path.join(adv_d, "advice.json"))) if rc == 0 else {}
    check(rc == 0 and advice.get("model", {}).get("kind") == "descriptor" and advice.get("uncertainty_db") == 3.66
          and "descriptors" in advice, "advise --fit descriptor: no images, the descriptor model's 3.66 dB margin (%s)"
          % (se.strip()[-300:] or advice.get("uncertainty_db")))
    hybrid = os.path.join(tmp, "hybrid.json")
    rc, so, se = run("fit", "--fit", "hybrid", "--size", "12", "--cache", cache, "--out", hybrid)
    side = json.load(open(os.path.join(tmp, "hybrid.fit.json"))) if rc == 0 else {}
    doc = json.load(open(hybrid)) if rc == 0 else {}
    check(rc == 0 and doc.get("kind") == "hybrid" and doc.get("form") == "octave" and "v_from_descriptors" in side,
          "a hybrid fit takes its V from the scene's descriptors by default (%s)" % se.strip()[-300:])
    training = os.path.join(tmp, "training")
    for i, (k1, k3) in enumerate(((6.0, -0.1), (7.0, -0.2))):
        for kind, feats in (("pq-same", {"III": {"valid": True, "coefficients": [k1, -1.0]}}),
                            ("ps-converged", {"VI": {"valid": True, "coefficients": [k3, 3.0, 30.0]},
                                              "k2_of_sl": {"valid": True, "coefficients": [1e-3, 5.0]},
                                              "m2_of_sl": {"valid": True, "coefficients": [-1e-2, -20.0]}})):
            os.makedirs(os.path.join(training, "s%d-%s" % (i, kind)))
            json.dump(feats, open(os.path.join(training, "s%d-%s" % (i, kind), "features.json"), "w"))
    mean = os.path.join(tmp, "mean.json")
    rc, so, se = run("fit", "--fit", "mean", "--form", "paper", "--training", training, "--out", mean)
    doc = json.load(open(mean)) if rc == 0 else {"parameters": {}}
    check(rc == 0 and abs(doc["parameters"].get("k1", 0) - 6.5) < 1e-12 and abs(doc["parameters"].get("k3", 0) + 0.15) < 1e-12,
          "mean model averages the training scenarios (k1 6.5, k3 -0.15): %s" % doc["parameters"])
    check("| k1 | 6.5 |" in so, "fit --fit mean prints our Table 3")
    # The octave form's mean model: one parameter set fitted to every
    # training landscape; two scenes (l = 40 and 128) rendered by a known
    # octave model come back as that model.
    from precisiondvr import models as M
    truth = M.new_model({"c0": 0.3, "m2": 11.0, "k2": 2.5, "k5": 0.25, "k3": -0.1, "k4": 7.5, "m3": 30.0,
                         "k1": 6.1, "m1": 2.0}, form="octave")
    octave_training = os.path.join(tmp, "octave-training")
    for i, l in enumerate((40, 128)):
        truth.SetRayLength(l)
        for kind in ("ps-converged", "pq-same"):
            d = os.path.join(octave_training, "o%d-%s" % (i, kind))
            os.makedirs(d)
            json.dump({"ray_length": l}, open(os.path.join(d, "features.json"), "w"))
            with open(os.path.join(d, "landscape.csv"), "w") as f:
                f.write("p,q,s,SNR_dB\n")
                for p in range(2, 41):
                    if kind == "ps-converged":
                        for s_ in range(1, 21):
                            f.write("%d,0,%d,%r\n" % (p, s_, truth.PredictPS(p, s_)))
                    else:
                        for q in range(2, 25):
                            v = truth.PredictSameS(p, 0 if q == 24 else q, 2.0)
                            f.write("%d,%d,2,%r\n" % (p, q, v))
    mean_octave = os.path.join(tmp, "mean-octave.json")
    rc, so, se = run("fit", "--fit", "mean", "--form", "octave", "--training", octave_training, "--out", mean_octave)
    doc = json.load(open(mean_octave)) if rc == 0 else {"parameters": {}}
    got = doc.get("parameters", {})
    check(rc == 0 and doc.get("form") == "octave" and abs(got.get("m3", 0) - 30.0) < 0.3
          and abs(got.get("c0", 9) - 0.3) < 0.3 and abs(got.get("k1", 0) - 6.1) < 0.1,
          "the octave mean model recovers the scenes' model (%s; %s)" % (got, se.strip()[-300:]))
    # The descriptor mean model (issue 15 item 2): five scenes of the
    # Marschner-Lobb volume under five transfer functions, whose landscapes
    # a known octave model renders with its plateau m3 and start c0 linear
    # in the scenes' descriptors; trained, it predicts an unseen scene's.
    from precisiondvr import data as datasets
    from precisiondvr import descriptors as D
    from precisiondvr import transfer_function as TF
    ml = datasets.load("marschner-lobb")
    dtraining = os.path.join(tmp, "descriptor-training")
    tfs = ["transparent", "iso", "colour"] + [os.path.join(os.environ.get("PDVR_SOURCE_DIR", os.path.dirname(
        os.path.dirname(os.path.dirname(os.path.abspath(__file__))))), "Data", "TrainingTransferFunctions", n + ".json")
        for n in ("iso-low", "ramp", "transparent-dense")]
    truths = {}
    for tf_name in tfs:
        preset = TF.load(tf_name)
        preset.pop("_absolute", None)
        desc = D.scene_descriptors(ml, json.dumps(preset), True)
        truth = {"c0": 0.2 + 0.1 * desc["log2_depth"], "m2": 10.0, "k2": 0.0558, "k5": 0.453, "k3": -0.14,
                 "k4": 7.3, "m3": 20.0 + 3.0 * desc["sharpness"], "k1": 5.5, "m1": 18.4}
        m = M.new_model(truth, form="octave")
        m.SetRayLength(40)
        name = os.path.basename(tf_name).replace(".json", "")
        truths[name] = truth
        d = os.path.join(dtraining, "ml-%s-ps-converged" % name)
        os.makedirs(d)
        json.dump({"scene": {"data": "marschner-lobb", "tf": tf_name, "tf_normalized": True}},
                  open(os.path.join(d, "landscape.json"), "w"))
        json.dump({"ray_length": 40}, open(os.path.join(d, "features.json"), "w"))
        with open(os.path.join(d, "landscape.csv"), "w") as f:
            f.write("p,q,s,SNR_dB\n")
            for p in range(2, 41):
                for s_ in range(1, 21):
                    f.write("%d,0,%d,%r\n" % (p, s_, m.PredictPS(p, s_)))
    iso_d = D.scene_descriptors(ml, json.dumps(TF.PRESETS["iso"]), True)
    tr_d = D.scene_descriptors(ml, json.dumps(TF.PRESETS["transparent"]), True)
    check(0 < iso_d["tf_width"] < tr_d["tf_width"] <= 1 and 0 <= iso_d["coverage"] <= 1 and iso_d["data_bits"] == 24,
          "descriptors: the iso function is narrower than the transparent one (%.3f < %.3f), the double data "
          "counts as 24 bits" % (iso_d["tf_width"], tr_d["tf_width"]))
    held_out = "transparent-dense"
    shutil.move(os.path.join(dtraining, "ml-%s-ps-converged" % held_out), os.path.join(tmp, "held-out"))
    dmodel = os.path.join(tmp, "descriptor-model.json")
    base = os.path.join(tmp, "dbase.json")
    M.new_model({k: v for k, v in truths["iso"].items() if k not in ("c0", "m3")}, form="octave").Save(base)
    rc, so, se = run("fit", "--fit", "descriptors", "--training", dtraining, "--base", base, "--out", dmodel)
    check(rc == 0 and os.path.exists(dmodel) and "scene left out" in so,
          "fit --fit descriptors trains and prints its leave-one-out errors (%s)" % (so[-400:] + se[-300:]))
    applied = os.path.join(tmp, "applied.json")
    rc, so, se = run("fit", "--fit", "mean", "--descriptors", dmodel, "--data", "marschner-lobb", "--tf",
                     tfs[-1], "--tf-normalized", "--out", applied)
    got = json.load(open(applied)).get("parameters", {}) if rc == 0 else {}
    want = truths[held_out]
    check(rc == 0 and json.load(open(applied)).get("kind") == "descriptor"
          and abs(got.get("m3", 0) - want["m3"]) < 1.0 and abs(got.get("c0", 9) - want["c0"]) < 0.3,
          "the descriptor model predicts the held-out scene's m3 %.2f and c0 %.2f (got %s; %s)"
          % (want["m3"], want["c0"], got, se[-300:]))
    rc, so, se = run("fit", "--fit", "mean", "--descriptors", os.path.join(tmp, "nothing.json"), "--data",
                     "marschner-lobb", "--out", applied + "2")
    check(rc == 2 and "descriptor model" in se, "a missing descriptor model: clear error (%s)" % se.strip()[-200:])
    rc, so, se = run("fit", "--fit", "mean", "--training", os.path.join(tmp, "demo"), "--out", mean + "2")
    check(rc == 2 and "no training landscapes" in se, "mean fit without training landscapes: clear error")

    # predict: the fitted model over a grid, as CSV (issue 15 item 4).
    pred = os.path.join(tmp, "pred.csv")
    rc, so, se = run("predict", "--model", model, "--kind", "ps", "--p-range", "4:12", "--s-range", "1:4",
                     "--out", pred)
    lines = open(pred).read().splitlines() if rc == 0 else []
    rows = [l.split(",") for l in lines[1:]]
    check(rc == 0 and lines[:1] == ["p,q,s,predicted_snr_db"] and len(rows) == 9 * 4
          and all(r[1] == "" and float(r[3]) >= 0 for r in rows),
          "predict --kind ps writes 36 rows p, q (empty), s, SNR (%s)" % (se.strip()[-300:] or lines[:3]))
    images_used = json.load(open(model))["images_used"] if os.path.exists(model) else -1
    check("%d images" % images_used in so, "predict names the images its model's fit rendered (%s)" % so.strip())
    rc, so, se = run("predict", "--model", model, "--kind", "pqs", "--p-range", "4:8:2", "--q-range", "6:8",
                     "--s-range", "0.5:1:0.5", "--out", pred)
    rows = [l.split(",") for l in open(pred).read().splitlines()[1:]] if rc == 0 else []
    check(rc == 0 and len(rows) == 3 * 3 * 2 and [r[:3] for r in rows[:2]] == [["4", "6", "0.5"], ["6", "6", "0.5"]],
          "predict --kind pqs sweeps p fastest, then q, then s (%s)" % (rows[:2] or se.strip()[-200:]))
    for bad, message in ((["--kind", "pq", "--p-range", "4:8"], "needs q values"),
                         (["--kind", "ps", "--p-range", "8:4", "--s-range", "1:2"], "A <= B"),
                         (["--kind", "ps", "--p-range", "4:x", "--s-range", "1:2"], "expected A:B"),
                         (["--kind", "ps", "--p-range", "1:8", "--s-range", "1:2"], "2..4096"),
                         (["--kind", "ps", "--p-range", "4:8", "--s-range", "0:2"], "positive"),
                         (["--kind", "ps", "--p-range", "4:8", "--s-range", "1:2", "--q-range", "4:8"], "does not apply")):
        rc, so, se = run("predict", "--model", model, *bad, "--out", pred)
        check(rc == 2 and message in se, "predict %s: clear error (%s)" % (" ".join(bad), se.strip()[-200:]))
    rc, so, se = run("predict", "--model", os.path.join(tmp, "absent.json"), "--p-range", "4:8", "--s-range", "1:2")
    check(rc == 2 and "does not exist" in se, "predict with a missing model file: clear error")
finish("test_cli")
