#!/usr/bin/env bash
# libFuzzer (clang-14): the scene loader, the scene loader followed by a tiny plan and evaluation,
# the plan-file reader, the command-line parser, the mesh reader and cmdp_act's lines, each for SECONDS (default 60) from the seed
# corpora in fuzz/corpus/ (plus the built-in and the bad scenes), with a fixed libFuzzer seed so that
# a CI run is reproducible (explore further with more SECONDS, or another -seed by hand). A crash,
# hang, leak or sanitizer report fails; its input is left in build-asan/fuzz/crashes/ to be added to
# fuzz/corpus/ with the fix.
# Uses the ASan + UBSan build of scripts/sanitize.sh (build-asan/), building it if needed.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/packages.sh
install_missing clang-14 libclang-rt-14-dev ninja-build
seconds=${1:-60}
# The per-input time limit is wall-clock: on a machine busy with other work raise it (a real hang
# still ends the run).
timeout=${CMDP_FUZZ_TIMEOUT:-20}
CXX=clang++-14 cmake -S . -B build-asan $(generator build-asan) -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS="-O1 -gline-tables-only" \
  -DCMDP_FUZZ=ON -DCMDP_SANITIZE=address,undefined -DCMDP_BUILD_BENCHMARKS=OFF -DCMDP_BUILD_PYTHON=OFF >/dev/null
cmake --build build-asan -j"$(nproc)" --target fuzz_scene fuzz_scene_plan fuzz_plan_file fuzz_cli fuzz_mesh fuzz_act
mkdir -p build-asan/fuzz/crashes
# allocator_may_return_null: a damaged HDF5 header can make the library ask for petabytes; like
# glibc, ASan then returns null and HDF5 reports the file as damaged.
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/scripts/lsan.supp:print_suppressions=0
run() {  # TARGET SEED_DIRS...
  local target=$1
  shift
  local corpus=build-asan/fuzz/corpus/$target
  mkdir -p "$corpus"
  echo "== $target, $seconds s"
  build-asan/"$target" "$corpus" "$@" -max_total_time="$seconds" -seed=1 -timeout="$timeout" -rss_limit_mb=4096 -max_len=65536 \
    -artifact_prefix=build-asan/fuzz/crashes/"$target"- -print_final_stats=1 2>build-asan/"$target".log ||
    { tail -60 build-asan/"$target".log; exit 1; }
  grep -E "stat::number_of_executed_units|stat::average_exec_per_sec|cov:" build-asan/"$target".log | tail -3
}
# Two at a time (two cores); every one must finish clean.
failed=0
run fuzz_scene fuzz/corpus/scene tests/data/bad_scenes scenes & p1=$!
run fuzz_plan_file fuzz/corpus/plan_file & p2=$!
wait "$p1" || failed=1
wait "$p2" || failed=1
# The plan target's seeds leave out round_peg_3d: a plan of its sixteen hulls runs past the per-input
# time limit under ASan (a CI timeout, not a hang); the scene loader's seeds keep it.
plan_seeds=build-asan/fuzz/plan_seeds
rm -rf "$plan_seeds" && mkdir -p "$plan_seeds" && cp scenes/*.yaml "$plan_seeds"/ && rm -f "$plan_seeds"/round_peg_3d.yaml
run fuzz_scene_plan fuzz/corpus/scene "$plan_seeds" & p1=$!
run fuzz_cli fuzz/corpus/cli & p2=$!
wait "$p1" || failed=1
wait "$p2" || failed=1
run fuzz_mesh fuzz/corpus/mesh & p1=$!
run fuzz_act fuzz/corpus/act & p2=$!
wait "$p1" || failed=1
wait "$p2" || failed=1
[ "$failed" -eq 0 ] || { echo "fuzzing: crashes in build-asan/fuzz/crashes/" >&2; exit 1; }
echo "fuzzing: no crashes"
