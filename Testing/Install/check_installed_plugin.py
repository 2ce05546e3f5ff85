"""Install.relocated, under pvpython with the source and build trees hidden
(test_install.sh): the installed plugin loads through PV_PLUGIN_PATH, the
installed package and the plugin find the installation relative to
themselves, and a Precision Volume renders in a render view.

  PV_PLUGIN_PATH=PREFIX/lib/PrecisionDVR/PrecisionDVR
  PYTHONPATH=PREFIX/lib/python3.X/site-packages:<harness>
  pvpython --no-mpi check_installed_plugin.py PREFIX SHOT_DIR
"""
import ctypes
import os
import sys

import numpy as np
from paraview import simple

from harness import check, finish, plain_view, read_png_rgb

prefix = os.path.realpath(sys.argv[1])
shots = sys.argv[2]
packages = os.path.dirname(os.path.dirname(os.path.realpath(__import__("precisiondvr").__file__)))
check(packages.startswith(prefix + os.sep), "precisiondvr is imported from the install (%s)" % packages)

# PV_PLUGIN_PATH alone loads the plugin: its sources exist without LoadPlugin.
check(hasattr(simple, "MarschnerLobb"), "PV_PLUGIN_PATH loads the installed plugin (its Marschner-Lobb source exists)")

# The package's own lookup.
from precisiondvr import installation as I  # noqa: E402
check(I.PREFIX == prefix, "the package finds its prefix: %s" % I.PREFIX)
check(os.path.isfile(I.PLUGIN) and I.PLUGIN.startswith(prefix + os.sep), "... the plugin: %s" % I.PLUGIN)
check(os.access(I.COMMAND_LINE, os.X_OK) and I.COMMAND_LINE.startswith(prefix + os.sep),
      "... the command line: %s" % I.COMMAND_LINE)
check(I.DATA_DEFAULT == os.path.join(prefix, "share", "PrecisionDVR", "data"),
      "... the data folder's default: %s" % I.DATA_DEFAULT)
check(I.code_version().startswith(I.VERSION), "the code version without a checkout: %s" % I.code_version())
with open("/proc/self/maps") as f:
    loaded = f.read()
check(I.PLUGIN in loaded, "the plugin loaded in this process is the installed one")

# The plugin's own lookup (what the GUI uses to find the installed tools).
lookup = ctypes.CDLL(I.PLUGIN).PrecisionDVRInstallationPath
lookup.restype = ctypes.c_char_p
lookup.argtypes = [ctypes.c_char_p]
for part, expected in (("prefix", prefix), ("plugin", I.PLUGIN), ("command-line", I.COMMAND_LINE),
                       ("python", packages), ("data", I.DATA_DEFAULT)):
    got = lookup(part.encode())
    check(got is not None and got.decode() == expected, "the plugin's %s: %s" % (part, got))
check(lookup(b"source-dir") is None, "the plugin's lookup refuses an unknown part")

# A Precision Volume in a render view: the representation is the plugin's,
# its mapper draws, and p changes the pixels.
from precisiondvr import paraview_support  # noqa: E402
src = simple.MarschnerLobb(Resolution=32)
view = plain_view([160, 160])
rep = paraview_support.show_precision_volume(src, view, Precision=8, SamplesPerVoxel=2.0)
rep.SetScalarBarVisibility(view, False)
check(rep.Representation == "Precision Volume", "the representation is 'Precision Volume'")
view.CameraPosition = [2.0, 2.0, 4.0]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
simple.Render(view)
import precisiondvr_vtk.PrecisionDVRRendering  # noqa: E402,F401 (wraps the mapper class)
mapper = rep.GetClientSideObject().GetActiveRepresentation().GetActor().GetMapper()
check(mapper.GetClassName() == "vtkPrecisionVolumeMapper" and mapper.GetLastError() == "",
      "the view draws with vtkPrecisionVolumeMapper (%s %s)" % (mapper.GetClassName(), mapper.GetLastError()))


def screenshot(name):
    path = os.path.join(shots, name)
    simple.SaveScreenshot(path, view, ImageResolution=[160, 160])
    return read_png_rgb(path)


p8 = screenshot("installed_p8.png")
lit = np.count_nonzero(p8.max(axis=2) > 8) / float(p8.shape[0] * p8.shape[1])
corners = [p8[0, 0], p8[0, -1], p8[-1, 0], p8[-1, -1]]
check(0.05 < lit < 0.95 and all(c.max() == 0 for c in corners),
      "p = 8: the volume covers %.0f%% of the view, the corners are background" % (100 * lit))
rep.Precision = 4
simple.Render(view)
p4 = screenshot("installed_p4.png")
changed = np.count_nonzero(np.abs(p4 - p8).max(axis=2) > 0) / float(p8.shape[0] * p8.shape[1])
check(mapper.GetRenderSettings().GetPrecision() == 4 and changed > 0.01, "p = 4 changes %.1f%% of the pixels" % (100 * changed))
finish("check_installed_plugin")
