#!/usr/bin/env bash
# celray setup: installs what is missing (Debian 12 packages), builds, and then either renders the
# default scene (no argument) or runs the whole test suite (`test`).
#
#   ./setup.sh          install + build + render scenes/default.json to out/default.png (+ raster comparison)
#   ./setup.sh test     install + build + run every test (unit, sanitizers, fuzzers)
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libembree-dev libopenimageio-dev libspng-dev libglm-dev libopenmesh-dev libtbb-dev
  nlohmann-json3-dev libcli11-dev libgtest-dev libtinyobjloader-dev libtinygltf-dev
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri
  clang libclang-rt-14-dev
  assimp-testmodels gnuplot-nox chromium
  pybind11-dev python3-pybind11 python3-numpy python3-dev
  blender
  slurm-wlm munge
)

install_missing() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "setup: installing ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
}

build() {
  local dir=$1; shift
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
  cmake --build "$dir" --parallel "$(nproc)"
}

install_missing

case "${1:-render}" in
  render)
    build build
    mkdir -p out
    ./build/tracer/cli/celray render scenes/default.json -o out/default.png --verbose
    echo "setup: wrote out/default.png"
    ./build/tracer/cli/celray compare scenes/default.json -o out/compare
    echo "setup: wrote out/compare/report.html (raster vs trace)"
    ;;
  test)
    build build
    ctest --test-dir build --output-on-failure --timeout 600 -j "$(nproc)"
    tests/run_extra_checks.sh
    ;;
  *)
    echo "usage: $0 [render|test]" >&2
    exit 2
    ;;
esac
