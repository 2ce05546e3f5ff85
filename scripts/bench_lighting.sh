#!/usr/bin/env bash
# Runs scripts/bench_lighting.py (see its --help): the p-s landscape of a
# scene unlit and shaded, their octave fits and what lighting costs in bits
# (docs/models.md, "A lit scene"), under the one launcher (bin/precision-dvr
# --run: PYTHONPATH, and an X server of its own when there is no X display).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
exec "$here/bin/precision-dvr" --run "$here/scripts/bench_lighting.py" "$@"
