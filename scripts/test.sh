#!/usr/bin/env bash
# Sets up (scripts/setup.sh) and runs the whole test suite with ctest.
# Extra arguments go to ctest instead of the default "-LE long" (which leaves
# out the long randomized differential runs): -L base for the numerics only,
# -L long for the long runs.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PRECISIONDVR_BUILD:-$here/build}"
bash "$here/scripts/setup.sh"
cd "$build"
if [ $# -eq 0 ]; then
  set -- -LE long
fi
ctest --output-on-failure "$@"
