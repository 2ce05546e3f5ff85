#!/usr/bin/env bash
# Builds the VTK-free numerics and their C++ tests with AddressSanitizer and
# UndefinedBehaviorSanitizer and runs them; then runs the MPFR paths under
# valgrind's memcheck (every MPFR number must be cleared, error paths
# included). Exits non-zero on any finding. Needs cmake, ninja, MPFR and
# valgrind (scripts/setup.sh installs them).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PRECISIONDVR_SANITIZE_BUILD:-$here/build/sanitize}"
mkdir -p "$build"
cmake -S "$here/Testing/Sanitizers" -B "$build" -G Ninja > "$build/configure.log" 2>&1 || {
  cat "$build/configure.log"; exit 1; }
ninja -C "$build" > "$build/build.log" 2>&1 || { tail -50 "$build/build.log"; exit 1; }
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export LSAN_OPTIONS="suppressions=$here/Testing/Sanitizers/lsan.supp"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
(cd "$build" && ctest --output-on-failure)
# valgrind on an unsanitized build of the same tests would double the build;
# the sanitized binaries cannot run under valgrind, so use the main build's.
main="${PRECISIONDVR_BUILD:-$here/build}/bin"
if command -v valgrind > /dev/null && [ -x "$main/TestMpfrRounding" ]; then
  for t in "TestMpfrRounding" "TestBackendsAgree 60 7" "TestVectorIntegrator" "TestFastArithmetic 200 3" "TestRootPow 30"; do
    echo "valgrind $t"
    valgrind --quiet --leak-check=full --show-leak-kinds=definite,indirect --errors-for-leak-kinds=definite,indirect \
      --error-exitcode=3 $main/$t > /dev/null
  done
  echo "valgrind: no errors, no leaks"
fi
