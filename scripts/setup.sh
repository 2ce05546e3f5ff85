#!/usr/bin/env bash
# Installs what PrecisionDVR needs on Debian 12 (only the packages that are
# missing; non-interactive, safe to re-run) and builds it into ./build.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PRECISIONDVR_BUILD:-$here/build}"

# ParaView 5.11 (with its bundled VTK 9.2), MPFR/GMP, Qt 5.15, the build tools
# and Xvfb, with openbox and xdotool (GUI tests with real input events);
# OpenSSL (SHA-256 of the render-cache keys), the locale sources
# (Base.TestLocale builds a comma-decimal locale with localedef); plus the -dev packages ParaView's CMake package looks for when a
# plugin calls find_package(ParaView).
packages=(
  paraview paraview-dev python3-paraview
  libmpfr-dev libgmp-dev
  qtbase5-dev libqt5svg5-dev qttools5-dev libqt5x11extras5-dev libqt5opengl5-dev
  qtxmlpatterns5-dev-tools libqt5xmlpatterns5-dev qtmultimedia5-dev libqt5webkit5-dev
  cmake ninja-build g++ pkg-config git xvfb xauth x11-apps openbox xdotool imagemagick valgrind clang libclang-rt-14-dev
  python3-dev python3-numpy python3-matplotlib python3-scipy python3-mpi4py openmpi-bin libopenmpi-dev
  libhdf5-dev libnetcdf-dev libgdal-dev libboost-dev libeigen3-dev libexpat1-dev
  libfreetype-dev libavcodec-dev libavformat-dev libavutil-dev libswscale-dev libgl2ps-dev
  libglew-dev libjpeg-dev liblz4-dev liblzma-dev libpng-dev libtiff-dev libtheora-dev
  libogg-dev libxml2-dev libdouble-conversion-dev libutfcpp-dev libx11-dev libgl-dev
  zlib1g-dev libjsoncpp-dev libxt-dev libprotobuf-dev libpugixml-dev libcgns-dev
  libproj-dev libsqlite3-dev libfmt-dev nlohmann-json3-dev
  libssl-dev locales
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

mkdir -p "$build"
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release > "$build/configure.log" 2>&1 || {
  cat "$build/configure.log"; exit 1; }
ninja -C "$build"
echo "setup: built into $build"
