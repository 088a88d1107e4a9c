#!/usr/bin/env bash
# Sanitizer builds (docs/architecture.md "Tests"), both with clang-14:
# - build-asan/: AddressSanitizer + UndefinedBehaviorSanitizer (and libFuzzer's coverage, so that
#   scripts/fuzz.sh fuzzes the same build): every test but the slow ones (ctest -LE slow) and the
#   end-to-end plans that take over 4 s in the Release build (a sixth of the tests' time there, and
#   five times that here: their code is the small plans', run by the tests kept and the plan below),
#   and a small end-to-end plan and evaluation from the command line;
# - build-tsan/: ThreadSanitizer: the threaded transition builds, sampling and evaluations, the
#   localizing executor's worker thread, the robot loop.
# Any report fails (the sanitizers stop at the first). Run after scripts/setup.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/packages.sh
install_missing clang-14 libclang-rt-14-dev ninja-build
jobs=$(nproc)

echo "== AddressSanitizer + UndefinedBehaviorSanitizer (build-asan)"
CXX=clang++-14 cmake -S . -B build-asan $(generator build-asan) -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS="-O1 -gline-tables-only" \
  -DCMDP_FUZZ=ON -DCMDP_SANITIZE=address,undefined -DCMDP_BUILD_BENCHMARKS=OFF -DCMDP_BUILD_PYTHON=OFF -DCMDP_MPI=OFF >/dev/null
cmake --build build-asan -j"$jobs"
export ASAN_OPTIONS=abort_on_error=1:detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/scripts/lsan.supp:print_suppressions=0
heavy='^(Viewer\.PagesInChromium|EntryStates\..*|Artifact\.BuildInterrupted.*|Artifact\.DigestIsTheSameForOneAndTwoThreads'
heavy+='|Artifact\.InterruptedAndResumedBuildHasTheSameDigest|World\.RobustPlansAreDeterministicAndStoredWhole'
heavy+='|LocalizingExecutor\.FindsAMovedHoleByTouch|Scale\.ACopyScaledByKPlansToTheSameSuccess|Sizing\.TheLastRoundMeasuresTheFinalPlan'
heavy+='|Cli\.PlanOverASpreadOfWorlds|Se3Pipeline\.RobustPlansDrawTheirWorldsDeterministically'
heavy+='|Refinement\.AddsUncoveredContactPosesAfterTheSampledStates)$'
ctest --test-dir build-asan -LE slow -E "$heavy" -j"$jobs" --output-on-failure
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
build-asan/cmdp plan --scene peg_in_hole --method composite --samples 300 --sims 2 --quiet -o "$work/p.h5"
build-asan/cmdp evaluate "$work/p.h5" --trials 20 --quiet >/dev/null
build-asan/cmdp run --scene narrow_corridor --method full --samples 300 --trials 10 --quiet >/dev/null

echo "== ThreadSanitizer (build-tsan)"
CXX=clang++-14 cmake -S . -B build-tsan $(generator build-tsan) -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS="-O1 -gline-tables-only" \
  -DCMDP_SANITIZE=thread -DCMDP_BUILD_BENCHMARKS=OFF -DCMDP_BUILD_PYTHON=OFF -DCMDP_MPI=OFF >/dev/null
# Only the test programs that hold the tests below.
cmake --build build-tsan -j"$jobs" --target cmdp_tests_space cmdp_tests_engines cmdp_tests_mdp cmdp_tests_policy cmdp_tests_io cmdp_tests_golden
export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1
ctest --test-dir build-tsan -j"$jobs" --output-on-failure -R 'ForOneAndTwoThreads|AnyThreadCount|GoldenDigest\.OneThread|^Sampler\.|^ContactSampler\.|Artifact\.InterruptedAndResumedBuildHasTheSameDigest|EngineProperties\.CallsAreBitIdentical|RunningAheadGivesTheSameCommands|RobotLoop\.'
echo "sanitizers: no reports"
