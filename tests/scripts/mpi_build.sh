#!/usr/bin/env bash
# Distributed builds (docs/cluster.md): under `mpirun -np 2` a plan has the transitions_digest, the
# simulator calls and the evaluation of the single-process build with the same seed (full,
# composite and robust composite on SE2, composite on SE3; one and two threads per rank); a worker
# rank killed mid-build leaves rank 0's saved chunks and a resume hint, and resuming with two ranks
# or with one process gives the same digest again.
set -euo pipefail
cmdp=$1
mpirun=${2:-mpirun}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
launch=("$mpirun" --oversubscribe)
[ "$(id -u)" -eq 0 ] && launch+=(--allow-run-as-root)

digest() { "$cmdp" info --json "$1" | sed -n 's/.*"transitions_digest": "\([0-9a-f]*\)".*/\1/p'; }
# What evaluate --json says of the plan and its trials, but timings and provenance
evaluation() {
  "$cmdp" evaluate "$1" --trials 40 --json | /usr/bin/python3 -c '
import json, sys
r = json.load(sys.stdin)
out = {k: r[k] for k in ("evaluation", "solve", "sim_calls", "engine_calls", "num_states", "num_options", "num_transitions")}
out["composite"] = {k: v for k, v in r.get("composite", {}).items() if k != "refine_s"}  # sampling counts
print(json.dumps(out, sort_keys=True))'
}
fail() { echo "$*" >&2; exit 1; }

same_plan() {  # $1 = name, rest = plan arguments
  local name=$1
  shift
  "$cmdp" plan "$@" --threads 1 --quiet -o "$work/$name-one.h5"
  "${launch[@]}" -np 2 "$cmdp" plan "$@" --threads 1 --quiet -o "$work/$name-two.h5"
  "${launch[@]}" -np 2 "$cmdp" plan "$@" --threads 2 --quiet -o "$work/$name-two-x2.h5"
  local one two twox2
  one=$(digest "$work/$name-one.h5")
  two=$(digest "$work/$name-two.h5")
  twox2=$(digest "$work/$name-two-x2.h5")
  [ -n "$one" ] || fail "$name: no digest"
  [ "$one" = "$two" ] || fail "$name: digest $two with 2 ranks, $one with one process"
  [ "$one" = "$twox2" ] || fail "$name: digest $twox2 with 2 ranks of 2 threads, $one with one process"
  "$cmdp" info --json "$work/$name-two.h5" | grep -q '"ranks": 2' || fail "$name: the plan file does not record 2 ranks"
  diff <(evaluation "$work/$name-one.h5") <(evaluation "$work/$name-two.h5") >/dev/null ||
    fail "$name: the evaluations differ"
  echo "$name: 2 ranks give the single-process digest and evaluation"
}

same_plan full --scene peg_in_hole --method full --samples 2000 --sims 4 --seed 5
same_plan composite --scene peg_in_hole --method composite --samples 800 --sims 4 --seed 5 --refine 1 --refine-trials 40
same_plan robust --scene peg_in_hole --method composite --samples 500 --sims 4 --seed 5 --refine 1 --refine-trials 20 \
  --robust shift_x=-0.05,0.05 --robust friction=0.1,2.5
# (The SE3 plan without entry rounds: grown, it is 8454 states and 83 s instead of 314 and 3 s; the
# SE2 composite plan grows, across the ranks too.)
same_plan se3 --scene peg_in_hole_3d --method composite --samples 60 --sims 2 --option-samples 2 --refine 1 \
  --refine-trials 10 --entry-rounds 0 --seed 3

# A worker rank killed mid-build.
args=(plan --scene peg_in_hole --method composite --samples 1500 --sims 6 --seed 3 --chunk-states 16 --quiet)
"$cmdp" "${args[@]}" --threads 2 -o "$work/whole.h5"
reference=$(digest "$work/whole.h5")
plan="$work/killed.h5"
set +e
"${launch[@]}" -np 2 "$cmdp" "${args[@]}" --threads 1 -o "$plan" >"$work/out" 2>"$work/err" &
launcher=$!
set -e
for _ in $(seq 1 3000); do
  [ "$(find "$plan.parts" -name 'chunk-*.h5' 2>/dev/null | wc -l)" -ge 3 ] && break
  sleep 0.01
done
worker=$(pgrep -f -- "-o $plan" | while read -r p; do [ "$(ps -o comm= -p "$p")" = cmdp ] && echo "$p"; done | sort -n | tail -1)
[ -n "$worker" ] || fail "no worker rank to kill"
kill -9 "$worker"
set +e
wait "$launcher"
rc=$?
set -e
[ "$rc" -ne 0 ] || fail "the job whose worker was killed exited 0"
grep -q "resume with: cmdp plan --resume $plan" "$work/err" || { cat "$work/err" >&2; fail "no resume hint from rank 0"; }
saved=$(find "$plan.parts" -name 'chunk-*.h5' | wc -l)
[ "$saved" -ge 3 ] || fail "only $saved chunks saved"
"$cmdp" info "$plan" | grep -q UNFINISHED || fail "the killed build finished"
cp "$plan" "$work/killed-copy.h5"
cp -r "$plan.parts" "$work/killed-copy.h5.parts"
"${launch[@]}" -np 2 "$cmdp" plan --resume "$plan" --threads 1 --quiet
[ "$(digest "$plan")" = "$reference" ] || fail "resumed with 2 ranks: digest $(digest "$plan"), $reference uninterrupted"
"$cmdp" plan --resume "$work/killed-copy.h5" --threads 1 --quiet
[ "$(digest "$work/killed-copy.h5")" = "$reference" ] || fail "resumed as one process: another digest"
"$cmdp" info --json "$plan" | grep -q "\"resumed_chunks\": $saved" || fail "the resumed plan does not count $saved chunks"
echo "killed worker: $saved chunks saved; resumed with 2 ranks and with one process to the same digest"
