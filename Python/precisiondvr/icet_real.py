"""The real paraview-icet-N: `mpiexec -np N pvbatch --symmetric` shows the
scene as ParaView's stock "Volume" representation ('GPU Based') and rank 0
reads back IceT's composited image (premultiplied RGBA8). What it is
compared with is icet.simulate_icet."""
import json
import os
import shutil
import subprocess
import tempfile
import time

import numpy as np

from . import real_renderers
from . import render as R
from .icet import split_extent, still_sample_distance


# Run by every rank (`pvbatch --symmetric script.py folder`).
PVBATCH_SCRIPT = r'''
import json, os, sys, traceback
import numpy as np
from paraview import simple
from vtkmodules.vtkParallelCore import vtkMultiProcessController
from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
from vtkmodules.util.numpy_support import vtk_to_numpy

folder = sys.argv[1]
with open(os.path.join(folder, "scene.json")) as f:
    sc = json.load(f)
ctrl = vtkMultiProcessController.GetGlobalController()
rank, ranks = ctrl.GetLocalProcessId(), ctrl.GetNumberOfProcesses()


def main():
    w, h = sc["size"]

    reader = simple.XMLImageDataReader(FileName=[os.path.join(folder, "volume.vti")])
    reader.PointArrayStatus = [sc["array"]]
    view = simple.CreateView("RenderView")
    view.ViewSize = [w, h]
    view.OrientationAxesVisibility = 0
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    if hasattr(view, "BackgroundColorMode"):
        view.BackgroundColorMode = "Single Color"
    view.Background = [0.0, 0.0, 0.0]
    view.UseFXAA = 0
    view.UseToneMapping = 0
    rep = simple.Show(reader, view)
    rep.SetRepresentationType("Volume")
    simple.ColorBy(rep, ("POINTS", sc["array"]))
    rep.VolumeRenderingMode = "GPU Based"
    rep.Shade = 0
    lut = simple.GetColorTransferFunction(sc["array"])
    lut.AutomaticRescaleRangeMode = "Never"
    lut.ColorSpace = "RGB"
    lut.UseLogScale = 0
    lut.Discretize = 0
    lut.RGBPoints = [v for node in sc["colour"] for v in node[:4]]
    pwf = simple.GetOpacityTransferFunction(sc["array"])
    pwf.Points = [v for node in sc["opacity"] for v in node[:4]]
    rep.ScalarOpacityUnitDistance = sc["unit_distance"]
    rep.SetScalarBarVisibility(view, False)
    cam = sc["camera"]
    view.CameraPosition = cam["position"]
    view.CameraFocalPoint = cam["focal_point"]
    view.CameraViewUp = cam["view_up"]
    view.CameraViewAngle = cam["view_angle"]
    view.CameraParallelProjection = 0

    actor = rep.GetClientSideObject().GetActiveRepresentation().GetActor()
    win = view.GetRenderWindow()

    def grab():
        w2i = vtkWindowToImageFilter()
        w2i.SetInput(win)
        w2i.SetShouldRerender(0)
        w2i.SetInputBufferTypeToRGBA()
        w2i.ReadFrontBufferOff()
        w2i.Update()
        return vtk_to_numpy(w2i.GetOutput().GetPointData().GetScalars()).reshape(h, w, 4).copy()

    frames = []
    for i in range(3):
        simple.Render(view)
        if rank == 0:
            frames.append(grab())
    piece = actor.GetMapper().GetInputDataObject(0, 0)
    info = {"rank": rank, "ranks": ranks}
    if piece is not None and piece.IsA("vtkImageData"):
        sc_arr = piece.GetPointData().GetScalars()
        info.update(extent=list(piece.GetExtent()), bounds=list(piece.GetBounds()),
                    scalar_range=list(sc_arr.GetRange(0)) if sc_arr is not None else None)
    if rank == 0:
        caps = win.ReportCapabilities() or ""
        for line in caps.splitlines():
            if ":" in line:
                key, value = line.split(":", 1)
                if key.strip() in ("OpenGL renderer string", "OpenGL version string"):
                    info[key.strip()] = value.strip()
        info["stable"] = bool(np.array_equal(frames[-1], frames[-2]))
        info["first_frame_differs"] = bool(not np.array_equal(frames[0], frames[-1]))
        np.save(os.path.join(folder, "image.npy"), frames[-1])
    if sc.get("screenshot"):
        simple.SaveScreenshot(os.path.join(folder, "black.png"), view, ImageResolution=[w, h],
                              TransparentBackground=0)
    with open(os.path.join(folder, "rank-%d.json" % rank), "w") as f:
        json.dump(info, f)
    sys.stdout.flush()


try:
    main()
except BaseException:
    # A rank that fails must leave: ParaView would carry on into
    # MPI_Finalize and the others wait for it in a collective for ever;
    # mpiexec ends the whole job when one rank exits non-zero.
    sys.stderr.write("rank %d of %d failed:\n" % (rank, ranks))
    traceback.print_exc()
    sys.stderr.flush()
    os._exit(3)
# mpiexec counts a rank that exits without MPI_Finalize as failed; exit
# without teardown (Mesa GLX can fail while ParaView destroys windows).
ctrl.Barrier()
ctrl.Finalize(0)
os._exit(0)
'''


def _scene_json(scene, array, screenshot):
    op, col = [], []
    for i in range(scene.opacity.GetSize()):
        v = [0.0] * 4
        scene.opacity.GetNodeValue(i, v)
        op.append(v)
    for i in range(scene.colour.GetSize()):
        v = [0.0] * 6
        scene.colour.GetNodeValue(i, v)
        col.append(v)
    for v in op + col:
        if v[-2] != 0.5 or v[-1] != 0.0:
            raise R.RenderError("ParaView's RGBPoints and opacity Points carry no node midpoint/sharpness "
                                "other than 0.5/0: this transfer function cannot be given to ParaView")
    if hasattr(scene.colour, "GetColorSpace") and scene.colour.GetColorSpace() != 0:
        raise R.RenderError("the colour function is not in RGB colour space; ParaView is set to RGB here")
    c = scene.camera
    return {"array": array, "opacity": op, "colour": col, "size": list(scene.size),
            "unit_distance": scene.unit_distance, "screenshot": bool(screenshot),
            "camera": {"position": list(c.GetPosition()), "focal_point": list(c.GetFocalPoint()),
                       "view_up": list(c.GetViewUp()), "view_angle": c.GetViewAngle()}}


def _tail(text, lines=12):
    """The end of the ranks' output without stack-frame lines; VTK's error
    lines and Python tracebacks first if any."""
    import re
    kept = [l for l in text.splitlines() if l.strip() and not re.match(r"^\s*\d+\s+0x[0-9a-f]", l)]
    errors = [l for l in kept if "ERR|" in l or "Error" in l or "Traceback" in l]
    tail = kept[-lines:]
    return "\n".join([l for l in errors[:6] if l not in tail] + tail)


def _failed_rank(text):
    import re
    m = (re.search(r"rank (\d+) of \d+ failed", text) or re.search(r"process rank (\d+)", text))
    m = m or re.search(r"\[pvbatch\.(\d+)\s*\][^\n]*ERR\|", text)
    return int(m.group(1)) if m else None


def _write_inputs(scene, folder, screenshot):
    """The volume (its scalars named), scene.json and the ranks' script."""
    from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
    image = scene.image.NewInstance()
    image.ShallowCopy(scene.image)
    scalars = image.GetPointData().GetScalars()
    if scalars is None:
        raise R.RenderError("the volume has no point scalars")
    array = scalars.GetName() or "scalars"
    if not scalars.GetName():
        scalars = scalars.NewInstance()
        scalars.ShallowCopy(image.GetPointData().GetScalars())
        scalars.SetName(array)
        image.GetPointData().SetScalars(scalars)
    w = vtkXMLImageDataWriter()
    w.SetFileName(os.path.join(folder, "volume.vti"))
    w.SetInputData(image)
    w.SetDataModeToAppended()
    w.EncodeAppendedDataOff()
    if not w.Write():
        raise R.RenderError("could not write the volume to %s" % folder)
    with open(os.path.join(folder, "scene.json"), "w") as f:
        json.dump(_scene_json(scene, array, screenshot), f)
    with open(os.path.join(folder, "pvbatch_icet.py"), "w") as f:
        f.write(PVBATCH_SCRIPT)


def _run_ranks(mpiexec, pvbatch, ranks, folder, timeout):
    """mpiexec -np N pvbatch --symmetric on the folder; each rank's report,
    or an error naming the rank that failed."""
    env = dict(os.environ)
    env.setdefault("OMPI_MCA_rmaps_base_oversubscribe", "1")
    if os.geteuid() == 0:
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    cmd = [mpiexec, "-np", str(int(ranks)), "--oversubscribe", pvbatch, "--symmetric",
           os.path.join(folder, "pvbatch_icet.py"), folder]
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=env)
    except subprocess.TimeoutExpired:
        raise R.RenderError("mpiexec -np %d pvbatch did not finish in %d s" % (ranks, timeout))
    infos = []
    for r in range(ranks):
        path = os.path.join(folder, "rank-%d.json" % r)
        if not os.path.isfile(path):
            out = p.stderr + p.stdout
            bad = _failed_rank(out)
            raise R.RenderError("mpiexec -np %d pvbatch: rank %d failed (exit code %d); the output ends:\n%s"
                                % (ranks, r if bad is None else bad, p.returncode, _tail(out)))
        with open(path) as f:
            infos.append(json.load(f))
    if p.returncode != 0:
        raise R.RenderError("mpiexec -np %d pvbatch failed (exit code %d):\n%s"
                            % (ranks, p.returncode, _tail(p.stderr + p.stdout)))
    if not infos[0].get("stable", False):
        raise R.RenderError("pvbatch: the last two renders of the same scene differ (an unstable renderer)")
    return infos, " ".join(cmd[:4] + ["pvbatch", "--symmetric", "<script>", "<folder>"])


def _record(scene, ranks, infos, extents, command, seconds):
    spacing = scene.image.GetSpacing()
    record = {"renderer": "paraview-icet-%d" % ranks, "ranks": ranks,
              "opengl_renderer": infos[0].get("OpenGL renderer string", "unknown"),
              "opengl_version": infos[0].get("OpenGL version string", "unknown"),
              "first_frame_differs": infos[0].get("first_frame_differs"),
              "pieces": [{"rank": i["rank"], "extent": i.get("extent"), "bounds": i.get("bounds"),
                          "scalar_range": i.get("scalar_range"),
                          # Not readable from ParaView's mapper: VTK's still-render rule
                          # for the extent the rank reports.
                          "sample_distance": still_sample_distance(spacing, i["extent"])
                          if i.get("extent") else None} for i in infos],
              "expected_extents": extents, "jitter": True, "seconds": seconds, "command": command}
    record["extents_as_expected"] = [i.get("extent") for i in infos] == extents
    return record


def _screenshot_agrees(folder, raw):
    """Whether rank 0's black-background screenshot has the read-back RGB."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    rd = vtkPNGReader()
    rd.SetFileName(os.path.join(folder, "black.png"))
    rd.Update()
    d = rd.GetOutput().GetDimensions()
    png = vtk_to_numpy(rd.GetOutput().GetPointData().GetScalars()).reshape(d[1], d[0], -1)
    return bool(np.array_equal(png[..., :3], raw[..., :3]))


def render_real_icet(scene, ranks, timeout=600, screenshot=False, keep=None):
    """The composited image of `ranks` ranks of ParaView's stock Volume
    representation ('GPU Based') on this scene, read back from rank 0's
    window (premultiplied RGBA8 as k / 255, rows from the bottom), and a
    record (ranks, piece extents, the still-render sample distances of the
    pieces, OpenGL strings). Runs `mpiexec -np N pvbatch --symmetric`, which
    needs an X server (xvfb-run) like every renderer here."""
    if int(ranks) != ranks or ranks < 1:
        raise R.RenderError("the number of ranks must be a whole number >= 1 (got %r)" % (ranks,))
    mpiexec, pvbatch = shutil.which("mpiexec"), shutil.which("pvbatch")
    if not mpiexec:
        raise R.RenderError("mpiexec is not on PATH: paraview-icet-N needs MPI (Debian: openmpi-bin)")
    if not pvbatch:
        raise R.RenderError("pvbatch is not on PATH: paraview-icet-N needs ParaView's pvbatch "
                            "(Debian: paraview)")
    extents = split_extent(list(scene.image.GetExtent()), ranks)
    real_renderers.hold_display()
    folder = keep or tempfile.mkdtemp(prefix="pdvr-icet-")
    t0 = time.time()
    try:
        _write_inputs(scene, folder, screenshot)
        infos, command = _run_ranks(mpiexec, pvbatch, ranks, folder, timeout)
        raw = np.load(os.path.join(folder, "image.npy"))
        record = _record(scene, ranks, infos, extents, command, time.time() - t0)
        if screenshot:
            record["screenshot_rgb_equal"] = _screenshot_agrees(folder, raw)
        return raw.astype(np.float64) / 255.0, record
    finally:
        if keep is None:
            shutil.rmtree(folder, ignore_errors=True)
