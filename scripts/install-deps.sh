#!/usr/bin/env bash
# Installs every Debian 12 package Nauticle needs to build, test and run cases.
# Idempotent: quiet and fast when everything is already there. Needs root (or sudo).
set -euo pipefail

packages=(
  antlr4 libantlr4-runtime-dev uuid-dev default-jre-headless
  libfmt-dev libeigen3-dev libhdf5-dev libpugixml-dev libcli11-dev
  libgtest-dev libgmock-dev cmake ninja-build pkg-config g++ clang clang-format
  libclang-rt-14-dev libomp-dev
  python3-numpy python3-vtk9 python3-h5py python3-matplotlib
)
if [[ "${NAUTICLE_WITH_MPI:-0}" == 1 ]]; then
  packages+=(libopenmpi-dev libhdf5-openmpi-dev hdf5-tools)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep "install ok installed" >/dev/null; then
    missing+=("$p")
  fi
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

sudo=""
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "install-deps: need root to install: ${missing[*]}" >&2; exit 1; }
  sudo=sudo
fi
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
