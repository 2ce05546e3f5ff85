"""The ranks of paraview-icet-N's real image, run by every rank of
`mpiexec -np N pvbatch --symmetric icet_ranks.py FOLDER` (the audit engine,
vtkPrecisionAudit, starts it: Audit/PrecisionIceT.cxx). FOLDER holds
volume.vti and scene.json (the transfer functions' nodes, camera, size,
unit distance); each rank shows the scene as ParaView's stock "Volume"
representation ('GPU Based') and writes rank-R.json (its piece's extent,
bounds and scalar range; rank 0 also the OpenGL strings and whether the
last two renders agree); rank 0 writes IceT's composited image as
image.rgba (premultiplied RGBA8, rows from the bottom, width x height x 4
bytes). A script file of its own, not Python held in a string: pvbatch
runs it as it is."""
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
        frames[-1].astype(np.uint8).tofile(os.path.join(folder, "image.rgba"))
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
