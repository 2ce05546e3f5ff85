#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, with ASan and UBSan; Testing/Fuzz/CMakeLists.txt
# builds them and the Base rooms they link) and runs each for
# a bounded time (default 40 s each; first argument) on its corpus kept in
# Testing/Fuzz/corpus/<name>, copied to a scratch folder so that a run never
# changes the repository:
#   kernels  the rounding kernels against MPFR (FuzzRoundingKernels.cxx)
#   json     the colour-map and error-model JSON readers (FuzzJsonReaders.cxx)
#   headers  the volume-file header checks and raw-volume layouts (FuzzVolumeHeaders.cxx)
#   rootpow  RootPow, the pow above 53 bits, against mpfr_pow (FuzzRootPow.cxx)
#   lanepow  the vector integrator's pow at p bits against mpfr_pow (FuzzLanePow.cxx)
# Prints libFuzzer's figures; exits non-zero on any mismatch, broken
# invariant or sanitizer finding. `scripts/fuzz.sh 600 --update-corpus`
# merges what a run found back into the kept corpora (minimized).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-40}"
build="${PRECISIONDVR_FUZZ_BUILD:-$here/build/fuzz}"
mkdir -p "$build"
command -v clang++ > /dev/null || { echo "fuzz: clang++ is missing (scripts/setup.sh installs clang)"; exit 1; }
# The targets and the Base rooms they link, from Testing/Fuzz/CMakeLists.txt.
cmake -S "$here/Testing/Fuzz" -B "$build" -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  > "$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
ninja -C "$build" > "$build/build.log" 2>&1 || { tail -50 "$build/build.log"; exit 1; }
status=0
for target in kernels:FuzzRoundingKernels:64 json:FuzzJsonReaders:4096 headers:FuzzVolumeHeaders:4096 rootpow:FuzzRootPow:32 lanepow:FuzzLanePow:24; do
  IFS=: read -r name binary maxlen <<< "$target"
  work="$(mktemp -d)"
  cp -r "$here/Testing/Fuzz/corpus/$name/." "$work/"
  echo "== $name ($binary, ${seconds} s)"
  set +e
  ASAN_OPTIONS=detect_leaks=1 "$build/$binary" -max_total_time="$seconds" -print_final_stats=1 \
    -max_len="$maxlen" -timeout=10 "$work" > "$work.log" 2>&1
  rc=$?
  set -e
  grep -E "^#|stat::|MISMATCH|INVARIANT|ERROR|SUMMARY|Done" "$work.log" | tail -12
  if [ "$rc" -ne 0 ]; then
    echo "fuzz: $name failed (exit $rc)"
    status=$rc
  elif [ "${2:-}" = "--update-corpus" ]; then
    mkdir -p "$work.min"
    "$build/$binary" -merge=1 -max_len="$maxlen" "$work.min" "$here/Testing/Fuzz/corpus/$name" "$work" > /dev/null 2>&1
    cp -n "$work.min/"* "$here/Testing/Fuzz/corpus/$name/" 2>/dev/null || true
    rm -rf "$work.min"
    echo "fuzz: $name corpus now $(ls "$here/Testing/Fuzz/corpus/$name" | wc -l) inputs"
  fi
  rm -rf "$work" "$work.log"
done
exit "$status"
