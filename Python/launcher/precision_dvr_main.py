"""Entry point for pvpython: `pvpython bin/precision_dvr_main.py ARGS`."""
import sys

from precisiondvr.cli import main

sys.exit(main())
