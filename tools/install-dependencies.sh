#!/usr/bin/env bash
# Install everything floe needs from Debian's packages. A no-op (no apt call)
# when every package is already installed.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libdeal.ii-dev          # deal.II 9.4 with Trilinos, p4est, HDF5, gmsh, MPI
  libarpack2-dev          # ARPACK: the structure's natural modes (libdeal.ii-dev pulls it too)
  libeigen3-dev libhdf5-dev libhdf5-openmpi-dev
  libfftw3-dev            # FFTW: the plate added mass's grid products
  libboost-dev            # Boost.Math (t and F distributions: floe replicas), Boost.PropertyTree (JSON); libdeal.ii-dev pulls it too
  gmsh libgmsh-dev
  libgtest-dev googletest
  python3 python3-numpy python3-matplotlib python3-h5py   # plots (tools/)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "floe: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
