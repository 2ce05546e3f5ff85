"""The client-server recipe of docs/plugin.md works as written (issue 29,
item 6): a pvserver of 2 MPI ranks started exactly as the docs say, under an
X server of its own (`PREFIX/libexec/PrecisionDVR/with-x-server mpiexec -np 2
pvserver`, the plugin found through PV_PLUGIN_PATH), and a pvpython client
that connects and shows the
Wavelet as Precision Volume at p = 24: the server renders it (the volume's
pixels are drawn, not only the outline the client draws when the server
cannot render), and the same scene started without an X server draws
nothing of the volume, which is why the docs insist on one.

  python3 test_client_server.py LAUNCHER            (the driver: ctest runs this)
  LAUNCHER --run test_client_server.py --client PORT PNG   (the client, started by the driver)
"""
import os
import signal
import socket
import subprocess
import sys
import time

SIZE = 200


def client(port, png):
    from paraview import simple
    from precisiondvr import paraview_support
    simple.Connect("localhost", port)
    paraview_support.load_plugin()
    view = simple.CreateRenderView()
    view.ViewSize = [SIZE, SIZE]
    view.OrientationAxesVisibility = 0
    view.Background = [0, 0, 0]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    src = simple.Wavelet()
    rep = paraview_support.show_precision_volume(src, view=view, Precision=24)
    rep.SetScalarBarVisibility(view, False)
    simple.ResetCamera(view)
    simple.Render(view)
    simple.SaveScreenshot(png, view, ImageResolution=[SIZE, SIZE])


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def drawn_share(png):
    """The share of the central half of the image that is not background:
    the volume covers it; the outline the client draws alone does not."""
    import numpy as np
    from harness import read_png_rgb
    rgb = read_png_rgb(png)
    h, w = rgb.shape[:2]
    centre = rgb[h // 4:3 * h // 4, w // 4:3 * w // 4]
    return float(np.mean(centre.max(axis=2) > 20))


def run(launcher, work, with_x):
    """Starts the server (under with-x-server or with no display at all),
    connects the client; returns the client's exit status, the screenshot
    and the server's log."""
    from harness import check
    port = free_port()
    env = dict(os.environ, PV_PLUGIN_PATH=os.path.dirname(plugin_path()),
               OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    env.pop("DISPLAY", None)
    command = ["mpiexec", "-np", "2", "pvserver", "--server-port=%d" % port]
    if with_x:
        from precisiondvr import installation
        command = [installation.WITH_X_SERVER] + command
    log_path = os.path.join(work, "pvserver-%s.log" % ("x" if with_x else "no-x"))
    log = open(log_path, "w")
    server = subprocess.Popen(command, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    try:
        deadline = time.time() + 90
        while time.time() < deadline and "Accepting connection" not in open(log_path, errors="replace").read():
            if server.poll() is not None:
                break
            time.sleep(0.5)
        listening = "Accepting connection" in open(log_path, errors="replace").read()
        check(listening, "pvserver (%s) listens on port %d" % ("with-x-server mpiexec -np 2" if with_x
                                                               else "mpiexec -np 2, no X server", port))
        if not listening:
            print(open(log_path, errors="replace").read())
            return 1, None, ""
        png = os.path.join(work, "client-%s.png" % ("x" if with_x else "no-x"))
        status = subprocess.call([launcher, "--run", os.path.abspath(__file__), "--client", str(port), png],
                                 timeout=300)
        return status, png, open(log_path, errors="replace").read()
    finally:
        try:
            os.killpg(server.pid, signal.SIGTERM)
        except ProcessLookupError:
            pass
        try:
            server.wait(timeout=30)
        except subprocess.TimeoutExpired:
            os.killpg(server.pid, signal.SIGKILL)
        log.close()


def plugin_path():
    # The build's plugin, as paraview_support finds it (pure Python: the
    # driver runs in python3, not pvpython).
    from precisiondvr import installation
    return installation.PLUGIN


def main():
    import shutil
    import tempfile
    from harness import check, finish
    launcher = sys.argv[1]
    for tool in ("Xvfb", "mpiexec", "pvserver"):
        if not shutil.which(tool):
            print("SKIP: %s is not installed (scripts/setup.sh installs it)" % tool)
            sys.exit(77)
    work = tempfile.mkdtemp(prefix="pdvr-client-server-")
    status, png, log = run(launcher, work, with_x=True)
    check(status == 0, "the client connected and rendered (exit status %s)" % status)
    if status == 0:
        share = drawn_share(png)
        check(share > 0.5, "with the server under an X server the volume is drawn: %.0f%% of the centre" % (100 * share))
        check("require remote rendering" not in log, "the server rendered (no 'require remote rendering')")
    status, png, log = run(launcher, work, with_x=False)
    if status == 0:
        share = drawn_share(png)
        # The outline's lines alone cover about 5%.
        check(share < 0.25, "without an X server nothing of the volume is drawn (%.0f%% of the centre): "
                            "why docs/plugin.md starts the server with an X server" % (100 * share))
        check("require remote rendering" in log, "and the server says why: 'require remote rendering'")
    else:
        check(False, "the client against a server without X exited with %s" % status)
    from harness import _failures
    if not _failures:
        shutil.rmtree(work, ignore_errors=True)
    finish("client_server")


if __name__ == "__main__":
    if len(sys.argv) >= 4 and sys.argv[1] == "--client":
        client(int(sys.argv[2]), sys.argv[3])
    else:
        main()
