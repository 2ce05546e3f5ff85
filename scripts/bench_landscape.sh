#!/usr/bin/env bash
# Runs scripts/bench_landscape.py under pvpython with the build tree (see its --help).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PRECISIONDVR_BUILD:-$here/build}"
export PYTHONPATH="$build/python${PYTHONPATH:+:$PYTHONPATH}"
exec xvfb-run -a -s "-screen 0 1280x1024x24" pvpython --no-mpi "$here/scripts/bench_landscape.py" "$@"
