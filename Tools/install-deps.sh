#!/usr/bin/env bash
# Installs the Debian 12 packages BrickVertex needs. Idempotent: when every package is
# already installed it only runs one dpkg-query and exits (well under a second).
set -euo pipefail

PACKAGES=(
  # build
  cmake ninja-build g++ pkg-config
  # VTK 9.2 as bundled with ParaView 5.11 (headers, CMake config, Python, pvbatch/pvpython)
  paraview paraview-dev python3-paraview libglew-dev
  # MPI-parallel pvbatch
  openmpi-bin libopenmpi-dev
  # viewer and image I/O
  libglfw3-dev libopenimageio-dev openimageio-tools python3-openimageio
  # virtual display and the software OpenGL driver
  xvfb xauth libgl1-mesa-dri mesa-utils
  # benchmarks: plots and SSIM
  python3-numpy python3-matplotlib python3-skimage
  # ./run fuzz: property-based scene generation and shrinking
  python3-hypothesis
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "brickvertex: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "brickvertex: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  SUDO=sudo
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
