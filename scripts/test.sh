#!/usr/bin/env bash
# Sets up (scripts/setup.sh) and runs the whole test suite with ctest.
# Extra arguments go to ctest (e.g. -L base for the numerics only).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PRECISIONDVR_BUILD:-$here/build}"
bash "$here/scripts/setup.sh"
cd "$build"
ctest --output-on-failure "$@"
