#!/usr/bin/env bash
# Installs the Debian 12 packages voxray builds with, and only those that are missing.
# Idempotent: a second run installs nothing. Needs root (or sudo) when something is missing.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config ccache
  libembree-dev libopenimageio-dev python3-imath libopencolorio-dev openimageio-tools
  libglm-dev libtbb-dev libtinyobjloader-dev libhwy-dev libtomlplusplus-dev libcli11-dev
  nlohmann-json3-dev zlib1g-dev libnifti2-dev lib3mf-dev libgdcm-dev libgdcm-tools
  libopenvdb-dev libboost-dev python3-openvdb
  libgtest-dev libgmock-dev libbenchmark-dev
  libopenmpi-dev openmpi-bin
  clang
  chromium
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y --no-install-recommends "${missing[@]}"
