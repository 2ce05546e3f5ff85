"""`pvpython -m precisiondvr.cli ARGS`: the command line without the
bin/precision-dvr launcher (PYTHONPATH=PREFIX/lib/python3.X/site-packages,
in the build tree as in an install)."""
import sys

from . import main

sys.exit(main())
