#!/usr/bin/env bash
# Builds the libFuzzer target of the rounding kernels against MPFR (clang,
# with ASan and UBSan) and runs it for a bounded time (default 60 s; first
# argument) on the corpus kept in Testing/Fuzz/corpus/kernels, copied to a
# scratch folder so that a run never changes the repository. Prints
# libFuzzer's figures; exits non-zero on any mismatch or sanitizer finding.
# `scripts/fuzz.sh 600 --update-corpus` merges what a run found back into
# the kept corpus (minimized).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
build="${PRECISIONDVR_FUZZ_BUILD:-$here/build/fuzz}"
mkdir -p "$build"
command -v clang++ > /dev/null || { echo "fuzz: clang++ is missing (scripts/setup.sh installs clang)"; exit 1; }
clang++ -std=c++17 -O1 -g -fno-omit-frame-pointer -ffp-contract=off -fno-fast-math \
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -I"$here/Base" "$here/Testing/Fuzz/FuzzRoundingKernels.cxx" \
  "$here/Base/FastArithmetic.cxx" "$here/Base/MpfrArithmetic.cxx" "$here/Base/NumberFormat.cxx" \
  -lmpfr -lgmp -o "$build/FuzzRoundingKernels"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cp -r "$here/Testing/Fuzz/corpus/kernels/." "$work/"
ASAN_OPTIONS=detect_leaks=1 "$build/FuzzRoundingKernels" -max_total_time="$seconds" -print_final_stats=1 \
  -max_len=64 "$work" 2>&1 | grep -E "^#|stat::|MISMATCH|ERROR|SUMMARY|Done" | tail -25
status=${PIPESTATUS[0]}
if [ "$status" -ne 0 ]; then
  echo "fuzz: the run failed (exit $status)"
  exit "$status"
fi
if [ "${2:-}" = "--update-corpus" ]; then
  mkdir -p "$work.min"
  "$build/FuzzRoundingKernels" -merge=1 "$work.min" "$here/Testing/Fuzz/corpus/kernels" "$work" > /dev/null 2>&1
  cp -n "$work.min/"* "$here/Testing/Fuzz/corpus/kernels/" 2>/dev/null || true
  rm -rf "$work.min"
  echo "fuzz: corpus now $(ls "$here/Testing/Fuzz/corpus/kernels" | wc -l) inputs"
fi
