#!/usr/bin/env bash
# Installs cmdp's Debian 12 packages where missing (as root, with apt-get) and builds cmdp in
# Release into build/. Safe to run again.
#   bash scripts/setup.sh        everything: the tool, the tests, the benchmarks, the Python module
#   bash scripts/setup.sh tool   the README's main job only: the cmdp tool (and its pictures)
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/packages.sh

# What the tool needs: the engines, scenes, plan files, pictures, the command line and MPI.
tool_packages=(cmake g++ make ninja-build pkg-config libbox2d-dev libnanoflann-dev libyaml-cpp-dev libcli11-dev librandom123-dev
  nlohmann-json3-dev libcairo2-dev libhdf5-dev libssl-dev libgif-dev libbullet-dev libopenmpi-dev openmpi-bin)
# What the tests, benchmarks and the Python module need besides.
test_packages=(libeigen3-dev libgtest-dev libbenchmark-dev python3-h5py python3-dev pybind11-dev python3-numpy
  python3-pytest python3-matplotlib)

if [ "${1:-all}" = tool ]; then
  install_missing "${tool_packages[@]}"
  cmake -S . -B build $(generator build) -DCMAKE_BUILD_TYPE=Release -DCMDP_BUILD_TESTS=OFF -DCMDP_BUILD_BENCHMARKS=OFF -DCMDP_BUILD_PYTHON=OFF
  cmake --build build -j"$(nproc)" --target cmdp_cli
else
  install_missing "${tool_packages[@]}" "${test_packages[@]}"
  cmake -S . -B build $(generator build) -DCMAKE_BUILD_TYPE=Release -DCMDP_BUILD_TESTS=ON -DCMDP_BUILD_BENCHMARKS=ON -DCMDP_BUILD_PYTHON=ON
  cmake --build build -j"$(nproc)"
fi
