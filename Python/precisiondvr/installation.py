"""Where the parts of this PrecisionDVR are, found from this package's own
folder. The build tree and an install (`cmake --install build --prefix
PREFIX`) share one layout, so only paths relative to the prefix are recorded
(in the generated `_layout`), never an absolute build or source path: a
prefix moved elsewhere keeps working.

  PREFIX/bin/precision-dvr                       the launcher (command line)
  PREFIX/libexec/PrecisionDVR/with-x-server      runs a command with an X server of its own
  PREFIX/lib/python3.X/site-packages/precisiondvr  this package
  PREFIX/lib/PrecisionDVR/PrecisionDVR/PrecisionDVR.so  the ParaView plugin
  PREFIX/share/PrecisionDVR/data                 the real volumes' default
                                                 folder (PRECISIONDVR_DATA wins)
"""
import os

from . import _layout
from . import _revision

PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))
PREFIX = os.path.normpath(os.path.join(PACKAGE_DIR, "..", _layout.PREFIX_FROM_PACKAGES))

PLUGIN = os.path.join(PREFIX, _layout.PLUGIN)
COMMAND_LINE = os.path.join(PREFIX, _layout.COMMAND_LINE)
# Runs a command with an X server of its own (the launcher's, beside it in
# libexec: Python/launcher/with-x-server), e.g. a pvserver that must render.
WITH_X_SERVER = os.path.join(PREFIX, "libexec", "PrecisionDVR", "with-x-server")
DATA_DEFAULT = os.path.join(PREFIX, _layout.DATA)
# Files shipped inside the package (the descriptor model of Data/).
RESOURCES = os.path.join(PACKAGE_DIR, "resources")

VERSION = _layout.VERSION
# The git commit the package was built from ("" outside a git checkout).
REVISION = _revision.REVISION


def code_version():
    """The project version plus the commit it was built from, if known."""
    return VERSION + ("+" + REVISION if REVISION else "")
