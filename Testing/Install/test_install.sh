#!/usr/bin/env bash
# Install.relocated: `cmake --install` gives a PrecisionDVR that works with
# the source and build trees out of reach.
#
#   test_install.sh SOURCE_DIR BUILD_DIR
#
# 1. Installs BUILD_DIR to a staging prefix under a fresh temporary folder
#    (outside both trees), then moves the prefix elsewhere: an install that
#    recorded its own prefix would break there.
# 2. No installed file (text or binary) holds the source tree's, the build
#    tree's or the staging prefix's path.
# 3. In a new mount namespace (unshare; as root, else with a user namespace)
#    an empty read-only tmpfs is mounted over each tree, and the test checks
#    that they are gone; with a minimal environment (env -i: no PYTHONPATH,
#    no PRECISIONDVR_BUILD, a fresh HOME), from the moved prefix only:
#    - pvpython loads the plugin through PV_PLUGIN_PATH, the package and
#      the plugin find the installation relative to themselves, and a
#      Precision Volume renders in a render view (check_installed_plugin.py);
#    - the pvpython regression test (Testing/Python/test_regression.py: the
#      float image and the screenshot against Testing/Data/Baseline) passes;
#    - bin/precision-dvr runs (through a link too) and audits a renderer;
#    - the downstream project Testing/Install/Downstream builds with
#      find_package(PrecisionDVR) and its regression-image test passes
#      against PrecisionDVR's own mapper baseline.
# Copies of these scripts, the baselines and the downstream project go to
# the temporary folder first: nothing is read from the trees once hidden.
set -euo pipefail

fail() {
  echo "FAIL $*"
  exit 1
}

# The checks, run with the trees hidden: test_install.sh --checks WORK.
if [ "${1:-}" = "--checks" ]; then
  work="$2"
  prefix="$work/prefix"
  # The installed X server helper (the launcher's), for every check that
  # renders.
  xvfb=("$prefix/libexec/PrecisionDVR/with-x-server")
  [ -x "${xvfb[0]}" ] || fail "no executable ${xvfb[0]} in the install"
  packages=("$prefix"/lib/python3*/site-packages)
  [ ${#packages[@]} -eq 1 ] && [ -d "${packages[0]}/precisiondvr" ] ||
    fail "no single site-packages folder with precisiondvr under $prefix/lib"
  packages="${packages[0]}"
  cd "$work"

  echo "== the plugin through PV_PLUGIN_PATH, the installation's lookups, a Precision Volume"
  PV_PLUGIN_PATH="$prefix/lib/PrecisionDVR/PrecisionDVR" PYTHONPATH="$packages:$work/test" \
    "${xvfb[@]}" pvpython --no-mpi "$work/test/check_installed_plugin.py" "$prefix" "$work/shots" ||
    fail "the installed plugin (check_installed_plugin.py)"

  echo "== the pvpython regression test from the install"
  PYTHONPATH="$packages:$work/test" "${xvfb[@]}" pvpython --no-mpi "$work/test/test_regression.py" \
    "$work/test/baseline" || fail "the regression images from the install (test_regression.py)"

  echo "== precision-dvr from the install"
  mkdir -p "$work/links"
  ln -s "$prefix/bin/precision-dvr" "$work/links/precision-dvr"
  "$work/links/precision-dvr" data > "$work/data.txt" 2>&1 || { cat "$work/data.txt"; fail "precision-dvr data"; }
  grep -q "^marschner-lobb " "$work/data.txt" && grep -qF "$prefix/share/PrecisionDVR/data" "$work/data.txt" ||
    { cat "$work/data.txt"; fail "precision-dvr data (through a link) lists the built-in data and PREFIX/share/PrecisionDVR/data"; }
  echo "ok   precision-dvr data, through a link: the catalogue, its folder under the prefix"
  "$prefix/bin/precision-dvr" audit --renderer vtk-gpu --data marschner-lobb --size 48 --out "$work/audit" ||
    fail "precision-dvr audit from the install"
  python3 - "$work/audit/audit.json" <<'PY' || fail "the audit's record"
import json, sys
r = json.load(open(sys.argv[1]))
ok = r["renderer"] == "vtk-gpu" and abs(r["difference_db"]) <= 1.0 and r["pixels_identical"] >= 0.98
print("%s precision-dvr audit: real %.2f dB, simulated %.2f dB, %.2f%% of pixels identical, version %s"
      % ("ok  " if ok else "FAIL", r["real_snr_db"], r["simulated_snr_db"], 100 * r["pixels_identical"],
         r["code_version"]))
sys.exit(0 if ok else 1)
PY

  echo "== the downstream project with find_package(PrecisionDVR)"
  cmake -S "$work/downstream" -B "$work/downstream-build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_PREFIX_PATH="$prefix" > "$work/downstream-configure.log" 2>&1 ||
    { cat "$work/downstream-configure.log"; fail "configuring the downstream project"; }
  ninja -C "$work/downstream-build" -j2 > "$work/downstream-build.log" 2>&1 ||
    { tail -40 "$work/downstream-build.log"; fail "building the downstream project"; }
  (cd "$work/downstream-build" && "${xvfb[@]}" ctest --output-on-failure) > "$work/downstream-test.log" 2>&1 ||
    { cat "$work/downstream-test.log"; fail "the downstream project's regression-image test"; }
  grep -q "100% tests passed, 0 tests failed out of 1$" "$work/downstream-test.log" &&
    grep -q "Downstream::VolumesCxx-TestMarschnerLobbVolume .*Passed" "$work/downstream-test.log" ||
    { cat "$work/downstream-test.log"; fail "the downstream project did not run its one regression-image test"; }
  echo "ok   the downstream project's regression-image test passes against the installed mapper"
  exit 0
fi

# The trees hidden, as root of a new mount namespace:
# test_install.sh --hidden SOURCE_DIR BUILD_DIR WORK.
if [ "${1:-}" = "--hidden" ]; then
  source_dir="$2"
  build_dir="$3"
  work="$4"
  # The build tree first: inside the source tree it is gone once that is hidden.
  for tree in "$build_dir" "$source_dir"; do
    if [ -d "$tree" ]; then
      mount -t tmpfs -o size=64k,mode=0555 precisiondvr-hidden "$tree" || fail "could not hide $tree"
    fi
  done
  for marker in "$source_dir/CMakeLists.txt" "$source_dir/Base" "$build_dir/CMakeCache.txt" "$build_dir/bin"; do
    [ ! -e "$marker" ] || fail "$marker is still reachable"
  done
  echo "ok   the source tree ($source_dir) and the build tree ($build_dir) are hidden"
  mkdir -p "$work/home" "$work/tmp" "$work/shots"
  exec env -i PATH="/usr/local/bin:/usr/bin:/bin:/usr/sbin:/sbin" HOME="$work/home" TMPDIR="$work/tmp" \
    LANG=C.UTF-8 bash "$work/test/test_install.sh" --checks "$work"
fi

[ $# -eq 2 ] || { echo "usage: test_install.sh SOURCE_DIR BUILD_DIR"; exit 2; }
source_dir="$(readlink -f "$1")"
build_dir="$(readlink -f "$2")"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
command -v unshare > /dev/null || fail "unshare is missing (Debian: util-linux)"
work="$(mktemp -d "${TMPDIR:-/tmp}/pdvr-install-XXXXXX")"
work="$(readlink -f "$work")"
trap 'rm -rf "$work"' EXIT
for tree in "$source_dir" "$build_dir"; do
  case "$work/" in "$tree"/*) fail "the temporary folder $work is inside $tree: set TMPDIR elsewhere" ;; esac
done

staging="$work/staging"
cmake --install "$build_dir" --prefix "$staging" > "$work/install.log" 2>&1 || { cat "$work/install.log"; fail "cmake --install"; }
echo "ok   cmake --install $build_dir --prefix $staging"
hits="$(grep -rlaF -e "$source_dir" -e "$build_dir" -e "$staging" "$staging" || true)"
if [ -n "$hits" ]; then
  echo "FAIL installed files hold the path of the source tree, the build tree or the prefix:"
  while read -r f; do
    echo "  ${f#"$staging"/}: $(grep -aoF -e "$source_dir" -e "$build_dir" -e "$staging" "$f" | sort -u | head -3 | tr '\n' ' ')"
  done <<< "$hits"
  exit 1
fi
echo "ok   no installed file holds the path of the source tree, the build tree or the prefix"
mv "$staging" "$work/prefix"

mkdir -p "$work/test/baseline"
cp "$here/test_install.sh" "$here/check_installed_plugin.py" "$here/../Python/harness.py" \
  "$here/../Python/test_regression.py" "$work/test/"
cp "$here/../Data/Baseline/marschner_lobb_p8_q8_s2_64.vti" "$here/../Data/Baseline/precision_volume_p8.png" \
  "$work/test/baseline/"
cp -r "$here/Downstream" "$work/downstream"
mkdir -p "$work/downstream/Volumes/Testing/Data/Baseline"
cp "$here/../Data/Baseline/TestPrecisionVolumeMapper.png" \
  "$work/downstream/Volumes/Testing/Data/Baseline/TestMarschnerLobbVolume.png"

namespace=(unshare --mount --propagation private)
[ "$(id -u)" = 0 ] || namespace=(unshare --mount --propagation private --map-root-user)
"${namespace[@]}" bash "$work/test/test_install.sh" --hidden "$source_dir" "$build_dir" "$work"
