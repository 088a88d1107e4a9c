#!/usr/bin/env bash
# Installs cmdp's Debian 12 packages where missing (as root, with apt-get) and builds cmdp in
# Release into build/. Safe to run again.
#   bash scripts/setup.sh        everything: the tool, the tests, the benchmarks, the Python module,
#                                the 3D viewer (three.js from npm) and Chromium to test its pages
#   bash scripts/setup.sh tool   the README's main job only: the cmdp tool (and its pictures)
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/packages.sh

# What the tool needs: the engines, scenes, plan files, pictures, the command line and MPI.
tool_packages=(cmake g++ make ninja-build pkg-config libbox2d-dev libnanoflann-dev libyaml-cpp-dev libcli11-dev librandom123-dev
  nlohmann-json3-dev libcairo2-dev libhdf5-dev libssl-dev libgif-dev libbullet-dev libmujoco-dev libdart-dev libopenmpi-dev openmpi-bin)
# What the tests, benchmarks and the Python module need besides.
test_packages=(libeigen3-dev libgtest-dev libbenchmark-dev python3-h5py python3-dev pybind11-dev python3-numpy
  python3-pytest python3-matplotlib chromium)

# cmdp view's script: three.js, esbuild and playwright-core (its tests) from the npm registry at the
# versions viewer/package-lock.json pins, into viewer/node_modules (again only when the lock changed).
install_viewer() {
  command -v npm > /dev/null || install_missing nodejs npm
  if ! cmp -s viewer/package-lock.json viewer/node_modules/.cmdp-installed-lock; then
    (cd viewer && npm ci --no-audit --no-fund --loglevel=error)
    cp viewer/package-lock.json viewer/node_modules/.cmdp-installed-lock
  fi
}

if [ "${1:-all}" = tool ]; then
  install_missing "${tool_packages[@]}"
  cmake -S . -B build $(generator build) -DCMAKE_BUILD_TYPE=Release -DCMDP_BUILD_TESTS=OFF -DCMDP_BUILD_BENCHMARKS=OFF -DCMDP_BUILD_PYTHON=OFF
  cmake --build build -j"$(nproc)" --target cmdp_cli
else
  install_missing "${tool_packages[@]}" "${test_packages[@]}"
  install_viewer
  cmake -S . -B build $(generator build) -DCMAKE_BUILD_TYPE=Release -DCMDP_BUILD_TESTS=ON -DCMDP_BUILD_BENCHMARKS=ON -DCMDP_BUILD_PYTHON=ON
  cmake --build build -j"$(nproc)"
fi
