#!/usr/bin/env bash
# Installs cmdp's Debian 12 packages where missing (as root, with apt-get) and builds cmdp in
# Release into build/. Sourced by the README's two commands; safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake g++ make libbox2d-dev libeigen3-dev libnanoflann-dev libyaml-cpp-dev libcli11-dev
  librandom123-dev libgtest-dev libbenchmark-dev nlohmann-json3-dev libcairo2-dev libhdf5-dev libssl-dev
  libgif-dev pkg-config python3-h5py)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "cmdp needs these Debian packages; run as root or install them: ${missing[*]}" >&2
    exit 1
  fi
  echo "installing: ${missing[*]}"
  apt-get update -q
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
