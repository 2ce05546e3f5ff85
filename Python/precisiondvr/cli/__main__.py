"""`pvpython -m precisiondvr.cli ARGS`: the command line without the
bin/precision-dvr wrapper (PYTHONPATH=<build>/python)."""
import sys

from . import main

sys.exit(main())
