#!/usr/bin/env bash
# Installs the Debian 12 packages this project builds and tests with.
# Idempotent: packages already present are left alone; runs apt only when something is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build git
  paraview-dev python3-paraview          # ParaView 5.11 and its VTK 9.2 (conflicts with libvtk9-dev)
  qtbase5-dev qttools5-dev libqt5svg5-dev qtxmlpatterns5-dev-tools libqt5x11extras5-dev
  # find_package(ParaView) loads the find-packages of all of ParaView's VTK modules: these are
  # the ones configure fails without (checked on a Debian 12 machine with only the above).
  libopenmpi-dev libdouble-conversion-dev liblz4-dev libutfcpp-dev libexpat1-dev libfreetype-dev
  libgl2ps-dev libglew-dev libhdf5-mpi-dev libjpeg-dev libnetcdf-dev libpng-dev libtiff-dev
  libxml2-dev zlib1g-dev libtheora-dev libx11-dev libxt-dev libgl-dev libglu1-mesa-dev liblzma-dev
  libembree-dev libopenmesh-dev libeigen3-dev libtbb-dev
  libxxhash-dev                          # the mesh checksum of the hierarchy (header-only)
  libgtest-dev googletest
  xvfb xauth
  python3-numpy python3-matplotlib       # the Python tests, fcr.metrics, the charts (paraview itself depends on matplotlib)
  python3-venv libxtst6                  # Install.* tests (a venv of Debian's python3); grab_property_panels.py (XTest)
  clang libclang-rt-14-dev               # the libFuzzer target (Testing/Fuzz)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-dependencies: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "install-dependencies: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
