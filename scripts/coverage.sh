#!/usr/bin/env bash
# Line and branch coverage of the input readers (the scene loader, the plan-file reader, the
# parameter and command-line parsers) on the fuzz corpus: the checked-in seeds, the built-in and
# bad scenes, and what scripts/fuzz.sh has added in build-asan/fuzz/corpus/ (run it first, for as
# long as you like). Builds the fuzz targets with clang's source-based coverage into build-cov/,
# replays every corpus input once (-runs=0) and prints llvm-cov's report for those files.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/packages.sh
install_missing clang-14 libclang-rt-14-dev llvm-14 ninja-build
flags="-O1 -fprofile-instr-generate -fcoverage-mapping"
CXX=clang++-14 cmake -S . -B build-cov $(generator build-cov) -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fprofile-instr-generate" -DCMDP_FUZZ=ON -DCMDP_BUILD_BENCHMARKS=OFF -DCMDP_BUILD_PYTHON=OFF >/dev/null
targets="fuzz_scene fuzz_scene_plan fuzz_plan_file fuzz_cli"
cmake --build build-cov -j"$(nproc)" --target $targets >/dev/null
rm -rf build-cov/profiles && mkdir -p build-cov/profiles
seeds() {  # TARGET: its seed directories, as scripts/fuzz.sh gives them
  case $1 in
    fuzz_scene) echo fuzz/corpus/scene tests/data/bad_scenes scenes ;;
    fuzz_scene_plan) echo fuzz/corpus/scene scenes ;;
    fuzz_plan_file) echo fuzz/corpus/plan_file ;;
    fuzz_cli) echo fuzz/corpus/cli ;;
  esac
}
objects=()
for t in $targets; do
  dirs=$(seeds "$t")
  [ -d build-asan/fuzz/corpus/$t ] && dirs="$dirs build-asan/fuzz/corpus/$t"
  n=$(find $dirs -type f | wc -l)
  echo "== $t: $n corpus inputs ($dirs)"
  # Inputs that the fuzzer kept are replayed one by one in this process; nothing is written.
  LLVM_PROFILE_FILE=build-cov/profiles/$t.profraw build-cov/$t -runs=0 $dirs >build-cov/$t.log 2>&1 ||
    { tail -20 build-cov/$t.log; exit 1; }
  objects+=(-object "build-cov/$t")
done
llvm-profdata-14 merge -sparse build-cov/profiles/*.profraw -o build-cov/readers.profdata
files="src/scene/scene.cpp src/scene/reader.hpp src/scene/planar_parts.cpp src/scene/solid_parts.cpp src/scene/plan_block.cpp src/io/plan_reader.cpp src/io/hdf5_file.cpp src/parameters.cpp apps/parameter_flags.cpp apps/cli.cpp"
# shellcheck disable=SC2086
llvm-cov-14 report "${objects[@]:1}" -instr-profile=build-cov/readers.profdata -show-branch-summary $files
# hdf5_file.cpp also holds the writing half of the HDF5 wrapper, which no fuzz target runs: the
# reading path, function by function (lines and branches covered).
echo
echo "The plan-file reading path (lines, branches):"
llvm-cov-14 report "${objects[@]:1}" -instr-profile=build-cov/readers.profdata -show-functions \
  src/io/plan_reader.cpp src/io/hdf5_file.cpp | c++filt |
  awk 'match($0, /(read_plan_file|read_goals|read_parameters|read_engine|check_solution|unflatten<cmdp::[A-Za-z]+>|File::(open|shape|check_size|read_raw|read_text|get_[a-z]+|has|exists|attribute_names|open_attribute))\(/) &&
       !/operator\(\)/ { printf "  %-32s lines %8s  branches %8s\n", substr($0, RSTART, RLENGTH - 1), $(NF-3), $NF }'
