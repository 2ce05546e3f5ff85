#!/usr/bin/env bash
# Runs scripts/bench_gui.py (see its --help) under pvpython with the build's
# package, through the one launcher (bin/precision-dvr --run: PYTHONPATH,
# and an X server of its own when there is no X display).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
exec "$here/bin/precision-dvr" --run "$here/scripts/bench_gui.py" "$@"
