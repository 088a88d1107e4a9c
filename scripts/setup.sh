#!/usr/bin/env bash
# Installs cmdp's Debian 12 packages where missing (as root, with apt-get) and builds cmdp in
# Release into build/. Sourced by the README's two commands; safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/packages.sh

packages=(cmake g++ make libbox2d-dev libeigen3-dev libnanoflann-dev libyaml-cpp-dev libcli11-dev
  librandom123-dev libgtest-dev libbenchmark-dev nlohmann-json3-dev libcairo2-dev libhdf5-dev libssl-dev
  libgif-dev pkg-config libbullet-dev libopenmpi-dev openmpi-bin python3-h5py python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib)
install_missing "${packages[@]}"

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCMDP_BUILD_PYTHON=ON
cmake --build build -j"$(nproc)"
