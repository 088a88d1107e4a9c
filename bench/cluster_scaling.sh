#!/usr/bin/env bash
# One rank against two (one thread each) on this machine, alternating, with a control: two
# single-process plans at once, which measures what this machine gives two processes at that
# moment (a shared VM rarely gives 2.0). Prints per round the wall times, the speed-up of two ranks,
# the machine's two-process capacity, and the breakdown of the one-rank plan into what the ranks
# share (sampling, rows, rollouts) and what every rank repeats (KD-tree, assignment, value
# iteration). docs/benchmarks.md "Distributed builds" has the figures.
#
#   bash bench/cluster_scaling.sh ROUNDS PLAN_ARGS...
#   bash bench/cluster_scaling.sh 3 --scene peg_in_hole --method composite --seed 3
set -euo pipefail
cmdp=${CMDP:-build/cmdp}
rounds=$1
shift
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
launch=(mpirun --oversubscribe -np 2)
[ "$(id -u)" -eq 0 ] && launch+=(--allow-run-as-root)

wall() {  # seconds of "$@"
  local t0 t1
  t0=$(date +%s.%N)
  "$@" >/dev/null
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc -l
}
breakdown() {
  "$cmdp" info --json "$1" | /usr/bin/python3 -c '
import json, sys
r = json.load(sys.stdin)
t = r["provenance"]["timing"]
shared = t["sampling_s"] + t.get("rows_s", 0) + t.get("rollouts_s", 0)
print("plan %.2f s: shared %.2f (sampling %.2f, rows %.2f, rollouts %.2f), repeated on every rank %.2f (%.1f%%); digest %s"
      % (t["plan_s"], shared, t["sampling_s"], t.get("rows_s", 0), t.get("rollouts_s", 0), t["plan_s"] - shared,
         100 * (t["plan_s"] - shared) / t["plan_s"], r["transitions_digest"][:12]))'
}

for round in $(seq 1 "$rounds"); do
  one=$(wall "$cmdp" plan "$@" --threads 1 --quiet -o "$work/one.h5")
  two=$(wall "${launch[@]}" "$cmdp" plan "$@" --threads 1 --quiet -o "$work/two.h5")
  pair=$(wall bash -c "'$cmdp' plan $* --threads 1 --quiet -o '$work/a.h5' & '$cmdp' plan $* --threads 1 --quiet -o '$work/b.h5'; wait")
  printf 'round %d: 1 rank %.2f s, 2 ranks %.2f s, speed-up %.2fx; two processes at once %.2f s (capacity %.2fx)\n' \
    "$round" "$one" "$two" "$(echo "$one / $two" | bc -l)" "$pair" "$(echo "2 * $one / $pair" | bc -l)"
  [ "$round" -eq 1 ] && { echo "  1 rank:  $(breakdown "$work/one.h5")"; echo "  2 ranks: $(breakdown "$work/two.h5")"; }
done
"${launch[@]}" "$cmdp" plan "$@" --threads 1 -o "$work/two.h5" | grep '^cluster:'
