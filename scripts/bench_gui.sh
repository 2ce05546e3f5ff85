#!/usr/bin/env bash
# Runs scripts/bench_gui.py under pvpython with the build tree (see its --help);
# under xvfb-run when there is no X display.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PRECISIONDVR_BUILD:-$here/build}"
export PYTHONPATH="$build/python${PYTHONPATH:+:$PYTHONPATH}"
if [ -n "${DISPLAY:-}" ]; then
  exec pvpython --no-mpi "$here/scripts/bench_gui.py" "$@"
fi
exec xvfb-run -a -s "-screen 0 1280x1024x24" pvpython --no-mpi "$here/scripts/bench_gui.py" "$@"
