#!/usr/bin/env bash
# Runs scripts/bench_memory.py (see its --help): the peak resident memory
# of `precision-dvr render` above the process's own baseline, as a multiple
# of the input array (issue 29 item 1; docs/bench.md "Memory (issue 29)"),
# under the one launcher (bin/precision-dvr --run: PYTHONPATH, and an X
# server of its own when there is no X display).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
exec "$here/bin/precision-dvr" --run "$here/scripts/bench_memory.py" "$@"
