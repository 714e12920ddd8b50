#!/usr/bin/env bash
# Installs the Debian 12 packages sar needs (only the missing ones; silent when all are present),
# then configures and builds the Release preset. Idempotent: run it as often as you like.
set -euo pipefail
cd "$(dirname "$0")/.."

# Build tools, libraries (-dev) and the run-time pieces: Mesa's llvmpipe behind GLVND's libGL /
# libEGL for headless rendering, Xvfb + xdotool (+ xauth for xvfb-run) for the windowed GUI tests,
# DejaVu Sans for the text of the report figures (app/report), clang with its libFuzzer runtime
# (libclang-rt-14-dev) for the fuzz targets of scripts/check_sanitizers.sh, clang-format for the
# format check of the test suite (Build.SourcesAreFormatted), Open MPI (libopenmpi-dev to build,
# openmpi-bin for mpirun) for sweeps across ranks and their test.
packages=(
  g++ cmake make pkg-config clang libclang-rt-14-dev clang-format
  libsimbody-dev libeigen3-dev libopencv-dev libapriltag-dev libyaml-cpp-dev libpng-dev zlib1g-dev
  libgl-dev libegl-dev libopengl-dev libglfw3-dev libimgui-dev libstb-dev
  libcli11-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev libopenmpi-dev openmpi-bin
  libgl1 libegl1 libegl-mesa0 libgl1-mesa-dri
  fonts-dejavu-core
  xvfb xauth xdotool
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [ "$status" = "install ok installed" ] || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${#missing[@]} missing Debian packages: ${missing[*]}"
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "error: run as root (or install sudo) to install packages" >&2; exit 2; }
    sudo_cmd=(sudo)
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

jobs=${SAR_JOBS:-$(nproc)}
if [ ! -f build/CMakeCache.txt ]; then
  cmake --preset release >/dev/null
fi
cmake --build --preset release -j "$jobs"
