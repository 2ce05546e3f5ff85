"""The command line's entry script: bin/precision-dvr runs
`pvpython --no-mpi PREFIX/libexec/PrecisionDVR/precision_dvr_main.py ARGS`
(or pvbatch under mpiexec). A file of its own rather than `-m`, so that a
process list names what runs (the GUI tests look for it)."""
import sys

from precisiondvr.cli import main

sys.exit(main())
