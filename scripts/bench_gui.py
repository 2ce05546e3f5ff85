"""Benchmark of the Precision Volume as the ParaView GUI drives it; not a test.

For each data set (Marschner-Lobb 256^3 from the plugin's source, and the
walnut CT from ../shared/data, skipped with a message when absent) it shows
the volume in an 876x740 render view through paraview.simple, with
ParaView's default colour map and opacity, and measures in this run:

  - the stock "Volume" representation's still frame (the baseline);
  - the Precision Volume's still frame at p = 24, fp16 and fp64;
  - interactive frames (view.SMProxy.InteractiveRender() after each camera
    step, as a mouse drag does; ParaView then asks 5 frames per second) and
    the image sample distance the mapper chose for them;
  - a repeat render with nothing changed (and whether it cast);
  - the preparation after a change of p or of the format (the mapper's
    LastPrepareSeconds);
  - with the bare mapper (ComputeImage, same camera, size and threads),
    what the samples of a p = 24 frame cost with ParaView's colour map,
    with the same nodes as linear RGB, with one grey channel, and with the
    voxel opacity unit distance (correction exponent 1/s, a square root at
    s = 2) instead of ParaView's ScalarOpacityUnitDistance (a pow).

A still frame is the wall time of simple.Render(view) after a camera step
of 1 degree (alternating, so the view stays put), the best of --repeat
(fewer once a configuration has taken --budget seconds; the count is shown);
CPU is the process's CPU time over the same call (all threads). Ratios are
against figures measured in the same run. The targets of issue 13 are
printed as PASS / MISS; they are information, not a test: the exit status
is 0 unless something failed to run.

  scripts/bench_gui.sh [--data ml256 walnut] [--repeat 3] [--budget 20] [--steps 10]
                       [--cause-format custom] [--cause-repeat 1] [--no-causes] [--json FILE]
"""
import argparse
import json
import os
import sys
import time

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--data", nargs="+", default=["ml256", "walnut"],
                help="mlN (the plugin's Marschner-Lobb source at N^3) or a catalogue name / file")
ap.add_argument("--repeat", type=int, default=3, help="still frames per configuration; the fastest counts")
ap.add_argument("--budget", type=float, default=20.0,
                help="seconds per configuration after which no further repeat starts (a frame that slow "
                     "varies little; keeps the run to minutes)")
ap.add_argument("--cause-format", default="custom",
                help="format of the cost decomposition (custom: p = 24; or fp16, fp64, ...)")
ap.add_argument("--cause-repeat", type=int, default=1, help="casts per variant of the cost decomposition")
ap.add_argument("--steps", type=int, default=10, help="camera steps of the interactive drag")
ap.add_argument("--no-causes", action="store_true", help="leave out the bare-mapper cost decomposition")
ap.add_argument("--json", help="also write the figures to this JSON file")
args = ap.parse_args()
args.repeat = max(args.repeat, 1)

from paraview import simple  # noqa: E402  (after the options: --help needs no plugin)
from precisiondvr import data, paraview_support  # noqa: E402

paraview_support.load_plugin()
import precisiondvr_vtk.PrecisionDVRRendering  # noqa: F401,E402
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction  # noqa: E402
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkVolume,  # noqa: E402
                                         vtkVolumeProperty)

W, H = 876, 740
TARGETS = [  # key, text, test on the figures
    ("still", "still frame at p = 24 no slower than the stock Volume",
     lambda f: (f["still_p24"], f["still_p24"] <= f["stock_still"])),
    # Not the stock's sampling: VTK's still frame samples at half the mean
    # spacing on these volumes (docs/plugin.md), s = 2; s = 1 is half of it.
    ("still_s1", "the same at s = 1 (half the stock Volume's samples) no slower than it",
     lambda f: (f["p24_s1"]["wall"], f["p24_s1"]["wall"] <= f["stock_still"])),
    ("interactive", "interactive frames >= 10 per second",
     lambda f: (f["interactive_fps"], f["interactive_fps"] >= 10.0)),
    ("repeat", "repeat render <= 10% of a still frame",
     lambda f: (f["repeat"] / f["still_p24"], f["repeat"] <= 0.10 * f["still_p24"])),
    ("prepare", "preparation after a change of p <= 25% of a still frame",
     lambda f: (f["prepare_max"] / f["still_p24"], f["prepare_max"] <= 0.25 * f["still_p24"])),
]


def flush(*text):
    print(*text)
    sys.stdout.flush()


def timed(call):
    """Wall and process CPU seconds of call()."""
    t0, c0 = time.perf_counter(), time.process_time()
    call()
    return time.perf_counter() - t0, time.process_time() - c0


def make_source(name):
    """A pipeline source for `name`, or None (with the reason) when its data are absent."""
    if name.startswith("ml") and name[2:].isdigit():
        return simple.MarschnerLobb(Resolution=int(name[2:])), "Marschner-Lobb %s^3" % name[2:], None
    try:
        image = data.load(name)
    except (data.DataError, OSError) as e:
        return None, name, str(e)
    src = simple.TrivialProducer()
    src.GetClientSideObject().SetOutput(image)
    return src, name, None


class Scene:
    """One data set shown in an 876x740 render view, as the GUI shows it."""

    def __init__(self, src):
        src.UpdatePipeline()
        self.view = simple.CreateRenderView()
        self.view.ViewSize = [W, H]
        self.rep = paraview_support.show_precision_volume(src, self.view)
        simple.ResetCamera(self.view)
        self.camera = self.view.GetRenderer().GetActiveCamera()
        self.step = 1.0

    def mapper(self):
        return self.rep.GetClientSideObject().GetActiveRepresentation().GetActor().GetMapper()

    def actor(self):
        return self.rep.GetClientSideObject().GetActiveRepresentation().GetActor()

    def render(self):
        return timed(lambda: simple.Render(self.view))

    def still_frames(self, n):
        """Best (wall, cpu) of n still renders, each after a camera step."""
        best = None
        for _ in range(n):
            self.camera.Azimuth(self.step)
            self.step = -self.step
            f = self.render()
            best = f if best is None or f[0] < best[0] else best
        return best

    def interactive_drag(self, steps):
        """Seconds per interactive frame over a drag of `steps` camera steps."""
        frames = []
        for _ in range(steps):
            self.camera.Azimuth(2.0)
            frames.append(timed(self.view.SMProxy.InteractiveRender))
        self.camera.Azimuth(-2.0 * steps)
        return frames


def ours_stats(m, casts_before):
    return {"render_s": m.GetLastRenderSeconds(), "prepare_s": m.GetLastPrepareSeconds(),
            "from_cache": bool(m.GetLastPreparedFromCache()), "casts": m.GetNumberOfCasts() - casts_before,
            "threads": m.GetLastThreads(), "lanes": m.GetLastLanes(), "samples": m.GetLastSamples(),
            "interactive": bool(m.GetLastInteractive()), "isd": m.GetLastImageSampleDistance()}


def bench_ours_still(scene, label, **props):
    """Best of --repeat still frames after setting props; the first of them
    follows the change and prepares (its preparation is reported)."""
    m = scene.mapper()
    best, first, spent, n = None, None, 0.0, 0
    c = m.GetNumberOfCasts()
    for i in range(args.repeat):
        if spent > args.budget:
            break
        if i == 0:
            for k, v in props.items():
                setattr(scene.rep, k, v)
        f = scene.still_frames(1)
        if i == 0:
            first = ours_stats(m, c)
            first["wall"] = f[0]
        best = f if best is None or f[0] < best[0] else best
        spent, n = spent + f[0], n + 1
    st = ours_stats(m, c)
    flush("  %-22s first %.3f s (prepare %.3f s, from cache %s), still best of %d: wall %.3f s cpu %.2f s | "
          "casts %d, threads %d, lanes '%s', %d samples"
          % (label, first["wall"], first["prepare_s"], "yes" if first["from_cache"] else "no", n,
             best[0], best[1], st["casts"], st["threads"], st["lanes"], st["samples"]))
    return {"wall": best[0], "cpu": best[1], "frames": n, "first": first, "stats": st}


def prepare_after_change(scene, label, props):
    """The mapper's preparation in the render after a change of p or format."""
    m = scene.mapper()
    for k, v in props.items():
        setattr(scene.rep, k, v)
    c = m.GetNumberOfCasts()
    wall, cpu = scene.render()
    st = ours_stats(m, c)
    flush("  %-30s render %.3f s, prepare %.3f s (from cache %s), casts %d, lanes '%s'"
          % (label, wall, st["prepare_s"], "yes" if st["from_cache"] else "no", st["casts"], st["lanes"]))
    return dict(st, label=label, wall=wall, cpu=cpu)


def volume_with(actor, colour):
    """A vtkVolume with the representation's property, colour replaced when given."""
    vp = vtkVolumeProperty()
    vp.DeepCopy(actor.GetProperty())
    if colour is not None:
        vp.SetColor(0, colour)
    v = vtkVolume()
    v.SetProperty(vp)
    v.SetUserMatrix(actor.GetMatrix())
    return v


def cost_decomposition(scene):
    """Bare-mapper cost of a frame's samples (--cause-format) under colour/correction variants."""
    actor, m = scene.actor(), scene.mapper()
    prop = actor.GetProperty()
    ctf = prop.GetRGBTransferFunction(0)
    lo, hi = m.GetInput().GetPointData().GetScalars().GetRange(0)
    linear = vtkColorTransferFunction()
    linear.SetColorSpaceToRGB()
    node = [0.0] * 6
    for i in range(ctf.GetSize()):
        ctf.GetNodeValue(i, node)
        linear.AddRGBPoint(node[0], node[1], node[2], node[3])
    grey = vtkPiecewiseFunction()
    grey.AddPoint(lo, 0.0)
    grey.AddPoint(hi, 1.0)
    variants = [("ParaView colour map (RGB, tabulated), pow", None, False),
                ("same %d nodes as linear RGB, pow" % ctf.GetSize(), linear, False),
                ("grey (1 channel, 2 nodes), pow", grey, False),
                ("ParaView colour map, voxel unit distance (sqrt)", None, True),
                ("grey, voxel unit distance (sqrt)", grey, True)]
    voxel_before = m.GetRenderSettings().GetVoxelOpacityUnitDistance()
    rows = []
    shown = "p = 24" if args.cause_format == "custom" else args.cause_format
    flush("  bare mapper (ComputeImage %dx%d, %s, ScalarOpacityUnitDistance %g, s = %g), best of %d:"
          % (W, H, shown, prop.GetScalarOpacityUnitDistance(0), m.GetRenderSettings().GetSamplesPerVoxel(), args.cause_repeat))
    m.GetRenderSettings().SetFormat(args.cause_format)
    try:
        for label, colour, voxel in variants:
            m.GetRenderSettings().SetVoxelOpacityUnitDistance(voxel)
            vol = volume_with(actor, colour)
            best = None
            for _ in range(max(args.cause_repeat, 1)):
                m.Modified()  # cast again; the preparation is shared (same format)
                ok = []
                f = timed(lambda: ok.append(m.ComputeImage(vol, scene.camera, W, H)))
                if not ok[0]:
                    raise SystemExit("ComputeImage failed: %s" % m.GetLastError())
                best = f if best is None or f[0] < best[0] else best
            s = m.GetLastSamples()
            rows.append({"label": label, "wall": best[0], "cpu": best[1], "samples": s,
                         "cpu_ns_per_sample": 1e9 * best[1] / max(s, 1), "lanes": m.GetLastLanes()})
            flush("    %-50s wall %.3f s cpu %.2f s, %d samples, %.1f cpu-ns/sample"
                  % (label, best[0], best[1], s, rows[-1]["cpu_ns_per_sample"]))
    finally:
        m.GetRenderSettings().SetVoxelOpacityUnitDistance(voxel_before)
        m.GetRenderSettings().SetFormat("custom")
    return rows


def bench(name):
    src, label, absent = make_source(name)
    if src is None:
        flush("\n%s: SKIPPED, data absent (%s)" % (label, absent))
        return None
    scene = Scene(src)
    ext = src.GetDataInformation().GetExtent()
    flush("\n%s (extent %s), %dx%d view, loadavg %s" % (label, ext, W, H, "%.2f %.2f %.2f" % os.getloadavg()))
    f = {"data": label}

    # Baseline: the stock Volume on the same view.
    scene.rep.SetRepresentationType("Volume")
    first = scene.render()
    best = scene.still_frames(args.repeat)
    sm = scene.mapper()
    mode = (", render mode %d" % sm.GetLastUsedRenderMode()) if hasattr(sm, "GetLastUsedRenderMode") else ""
    stock_drag = scene.interactive_drag(args.steps)
    f.update(stock_first=first[0], stock_still=best[0], stock_still_cpu=best[1],
             stock_interactive=sum(w for w, _ in stock_drag) / len(stock_drag), stock_mapper=sm.GetClassName())
    flush("  %-22s first %.3f s, still best of %d: wall %.3f s cpu %.2f s | %s%s; "
          "interactive %.3f s/frame" % ("stock Volume", first[0], args.repeat, best[0], best[1], sm.GetClassName(),
                                        mode, f["stock_interactive"]))

    scene.rep.SetRepresentationType("Precision Volume")
    f["p24"] = bench_ours_still(scene, "Precision Volume p=24", Format="custom", Precision=24)
    f["fp16"] = bench_ours_still(scene, "Precision Volume fp16", Format="fp16")
    f["fp64"] = bench_ours_still(scene, "Precision Volume fp64", Format="fp64")
    f["still_p24"] = f["p24"]["wall"]
    # Format changes: the first frames above, and back to p = 24 here.
    f["prepare"] = [dict(f["fp16"]["first"], label="Format custom (p = 24) -> fp16"),
                    dict(f["fp64"]["first"], label="Format fp16 -> fp64"),
                    prepare_after_change(scene, "Format fp64 -> custom (p = 24)", {"Format": "custom"})]
    # The stock Volume's GPU mapper samples once per cell (its
    # AutoAdjustSampleDistances: the smallest world spacing); ours defaults
    # to the paper's s = 2.
    f["p24_s1"] = bench_ours_still(scene, "Precision Volume p=24, s=1", Format="custom", Precision=24,
                                   SamplesPerVoxel=1.0)
    scene.rep.SamplesPerVoxel = 2.0

    m = scene.mapper()
    c = m.GetNumberOfCasts()
    drag = []
    for wall, cpu in scene.interactive_drag(args.steps):
        drag.append({"wall": wall, "cpu": cpu, "interactive": bool(m.GetLastInteractive()),
                     "isd": m.GetLastImageSampleDistance()})
    drag_casts = m.GetNumberOfCasts() - c
    total = sum(d["wall"] for d in drag)
    f["interactive"] = drag
    f["interactive_seconds"] = total / len(drag)
    f["interactive_fps"] = len(drag) / total
    c = m.GetNumberOfCasts()
    after = scene.render()
    after_stats = ours_stats(m, c)
    isds = sorted(set(d["isd"] for d in drag))
    flush("  interactive drag of %d steps: %.3f s/frame (%.1f frames/s; first %.3f, worst %.3f), casts %d, "
          "interactive %s, image sample distance %s; the still frame after it: %.3f s, distance %d"
          % (len(drag), f["interactive_seconds"], f["interactive_fps"], drag[0]["wall"],
             max(d["wall"] for d in drag), drag_casts, all(d["interactive"] for d in drag),
             "/".join(str(i) for i in isds), after[0], after_stats["isd"]))
    f["interactive_isd"] = isds
    f["interactive_casts"] = drag_casts

    c = m.GetNumberOfCasts()
    repeats = [scene.render() for _ in range(args.repeat)]
    f["repeat"] = min(w for w, _ in repeats)
    f["repeat_casts"] = m.GetNumberOfCasts() - c
    flush("  repeat Render(), nothing changed, best of %d: %.4f s, casts %d"
          % (args.repeat, f["repeat"], f["repeat_casts"]))

    f["prepare"] += [prepare_after_change(scene, "Precision 24 -> 23", {"Precision": 23}),
                     prepare_after_change(scene, "Precision 23 -> 24", {"Precision": 24})]
    f["prepare_max"] = max(r["prepare_s"] for r in f["prepare"] if r["label"].startswith("Precision"))
    f["causes"] = None if args.no_causes else cost_decomposition(scene)
    for view in [scene.view]:
        simple.Delete(scene.rep)
        simple.Delete(view)
    simple.Delete(src)
    return f


def print_tables(figures):
    flush("\n| data | frame | wall s | CPU s | / stock Volume | / still p = 24 | notes |")
    flush("|---|---|---|---|---|---|---|")
    for f in figures:
        d, stock, still = f["data"], f["stock_still"], f["still_p24"]
        flush("| %s | stock Volume still | %.3f | %.2f | 1.00x | %.2fx | %s |"
              % (d, stock, f["stock_still_cpu"], stock / still, f["stock_mapper"]))
        for key, text in (("p24", "p = 24 still"), ("fp16", "fp16 still"), ("fp64", "fp64 still"),
                          ("p24_s1", "p = 24 still, s = 1")):
            r = f[key]
            flush("| %s | %s | %.3f | %.2f | %.2fx | %.2fx | %s, %d threads, best of %d |"
                  % (d, text, r["wall"], r["cpu"], r["wall"] / stock, r["wall"] / still, r["stats"]["lanes"],
                     r["stats"]["threads"], r["frames"]))
        flush("| %s | interactive (%d steps) | %.3f | %.2f | %.2fx | %.2fx | %.1f frames/s, image sample "
              "distance %s; stock Volume %.3f s/frame |"
              % (d, len(f["interactive"]), f["interactive_seconds"],
                 sum(x["cpu"] for x in f["interactive"]) / len(f["interactive"]), f["interactive_seconds"] / stock,
                 f["interactive_seconds"] / still, f["interactive_fps"],
                 "/".join(str(i) for i in f["interactive_isd"]), f["stock_interactive"]))
        flush("| %s | repeat render | %.4f | | %.3fx | %.3fx | casts %d |"
              % (d, f["repeat"], f["repeat"] / stock, f["repeat"] / still, f["repeat_casts"]))
        for r in f["prepare"]:
            flush("| %s | preparation, %s | %.3f | | %.2fx | %.2fx | from cache %s; that frame %.3f s |"
                  % (d, r["label"], r["prepare_s"], r["prepare_s"] / stock, r["prepare_s"] / still,
                     "yes" if r["from_cache"] else "no", r["wall"]))
    flush("\n| data | target | measured | |")
    flush("|---|---|---|---|")
    for f in figures:
        for key, text, test in TARGETS:
            value, ok = test(f)
            if key in ("still", "still_s1"):
                shown = "%.3f s vs %.3f s" % (value, f["stock_still"])
            elif key == "interactive":
                shown = "%.1f frames/s (stock Volume %.1f)" % (value, 1.0 / f["stock_interactive"])
            else:
                shown = "%.1f%%" % (100 * value)
            f.setdefault("targets", {})[key] = ok
            flush("| %s | %s | %s | %s |" % (f["data"], text, shown, "PASS" if ok else "MISS"))
    if any(f["causes"] for f in figures):
        flush("\n| data | %s frame, bare mapper | wall s | CPU s | cpu-ns/sample | / ParaView map |"
              % ("p = 24" if args.cause_format == "custom" else args.cause_format))
        flush("|---|---|---|---|---|---|")
        for f in figures:
            if not f["causes"]:
                continue
            base = f["causes"][0]["cpu"]
            for r in f["causes"]:
                flush("| %s | %s | %.3f | %.2f | %.1f | %.2fx |"
                      % (f["data"], r["label"], r["wall"], r["cpu"], r["cpu_ns_per_sample"], r["cpu"] / base))


flush("bench_gui: %dx%d view, best of %d still frames, %d interactive steps, %d cores, loadavg %s"
      % (W, H, args.repeat, args.steps, os.cpu_count(), "%.2f %.2f %.2f" % os.getloadavg()))
figures = [f for f in (bench(name) for name in args.data) if f is not None]
print_tables(figures)
flush("\nloadavg at the end %s" % ("%.2f %.2f %.2f" % os.getloadavg()))
if args.json:
    with open(args.json, "w") as out:
        json.dump(figures, out, indent=1)
