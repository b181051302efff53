#!/usr/bin/env bash
# Installs the Debian packages the project needs (only those missing, so a second run is fast),
# then configures and builds into build/. Called by tools/demo.sh and tools/test.sh.
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${DAVIL_BUILD_DIR:-$here/build}"

packages=(
  build-essential cmake pkg-config python3
  liblcm-dev liblcm-bin liblcm-java default-jdk-headless libjchart2d-java
  libmujoco-dev libmujoco-samples libeigen3-dev liborocos-kdl-dev liburdfdom-dev libnlopt-cxx-dev
  libgtest-dev libbenchmark-dev xvfb xauth libglfw3-dev libpng-dev ffmpeg iproute2 libgl1-mesa-dri python3-matplotlib parallel rt-tests
  clang-14 libfuzzer-14-dev libclang-rt-14-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$build" -j"$(nproc)"
