#!/usr/bin/env bash
# Installs the Debian packages ruda needs (skipped when all are present) and builds into build/.
#   tools/setup.sh               every package and every target: the suites, fuzz targets and the
#                                Python module too (tools/test.sh)
#   tools/setup.sh --quickstart  what build/ruda is built with (DART and MPI included), and only
#                                build/ruda and the DART module it loads (tools/quickstart.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
quickstart=0
case "${1:-}" in
  "") ;;
  --quickstart) quickstart=1 ;;
  *) echo "usage: tools/setup.sh [--quickstart]" >&2; exit 2 ;;
esac
# ccache: paths relative to the checkout, so clones in other folders share cached objects
export CCACHE_BASEDIR="$PWD"
# the sanitizer builds carry debug info, whose compile folder ccache would otherwise hash: without
# this, every clone recompiles them (measured: the ASan build took 650 s on a warm cache)
export CCACHE_NOHASHDIR=1

# what each package is for is in docs/builds.md ("Dependencies"). The binary's first:
PACKAGES=(
  cmake g++ make ccache
  libmujoco-dev libmujoco-samples libqhull-dev libopengl-dev
  libeigen3-dev nlohmann-json3-dev libconcurrentqueue-dev libcli11-dev
  libosmesa6-dev liblodepng-dev ffmpeg
  libdart-dev libdart-external-ikfast-dev libdart-collision-ode-dev libdart-collision-bullet-dev
  gnuplot-nox python3
  libopenmpi-dev openmpi-bin
)
# then what the tests, sanitizer and fuzz builds, the Slurm and browser tests and the Python
# module need
TEST_PACKAGES=(
  libgtest-dev
  clang libomp-dev libclang-rt-dev clang-format
  slurm-wlm munge
  chromium python3-websocket
  pybind11-dev python3-dev python3-numpy python3-pandas python3-pytest
)
[ "$quickstart" -eq 1 ] || PACKAGES+=("${TEST_PACKAGES[@]}")

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

if [ "$quickstart" -eq 1 ]; then
  # the suites are configured only where GoogleTest is installed; tools/test.sh turns them on
  testing=OFF
  dpkg-query -W -f='${Status}' libgtest-dev 2>/dev/null | grep -q "install ok installed" && testing=ON
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=$testing >/dev/null
  targets=(ruda)
  cmake --build build --target help | grep -q '^\.\.\. ruda_dart$' && targets+=(ruda_dart)
  cmake --build build -j"$(nproc)" --target "${targets[@]}"
else
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON >/dev/null
  cmake --build build -j"$(nproc)"
fi
