#!/usr/bin/env bash
# One-step set-up on a fresh Debian machine: install the Debian packages the build and the
# tests need, configure and build in Release, then (unless --no-run) run the main job on the
# built-in UH-60A case.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake pkg-config
  libeigen3-dev coinor-libipopt-dev libsuitesparse-dev catch2 libfmt-dev
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
  libcolpack-dev libadolc-dev libboost-system-dev libbenchmark-dev python3
  openmpi-bin libopenmpi-dev python3-matplotlib libmatio-dev libsundials-dev
  pybind11-dev python3-dev python3-numpy python3-scipy python3-pytest
)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi

JOBS=$(nproc 2>/dev/null || echo 2)
# ROTORAD_WERROR=1 (.ci/run): compiler warnings fail the build; always passed, so that a later
# set-up without it does not inherit CI's setting from the CMake cache
WERROR=$([ "${ROTORAD_WERROR:-0}" = "1" ] && echo ON || echo OFF)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DROTORAD_NATIVE=ON -DROTORAD_WERROR="$WERROR"  # native for this machine's source build
cmake --build build -j "$JOBS"

if [ "${1:-}" != "--no-run" ]; then
  ./build/rotorad info uh60a
  ./build/rotorad eval uh60a --at-rest
  ./build/rotorad trim uh60a --speed 100
  ./build/rotorad linearize uh60a --speed 100 --reduce body8
fi
