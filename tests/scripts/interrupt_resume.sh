#!/usr/bin/env bash
# A plan build stopped by SIGINT (exit 130, resume hint) or by kill -9 resumes to the same
# transitions_digest as an uninterrupted build with the same seed (this one on another thread count);
# the same for an SE3 build (Bullet), whose plan `cmdp resolve` then solves for its own goal to the
# same evaluation, and for a goal given as twelve bounds.
set -euo pipefail
cmdp=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
args=(plan --scene peg_in_hole --method composite --samples 1500 --sims 6 --seed 3 --chunk-states 16 --quiet)

digest() { "$cmdp" info --json "$1" | sed -n 's/.*"transitions_digest": "\([0-9a-f]*\)".*/\1/p'; }
wait_for_chunks() {  # $1 = parts dir, $2 = count
  for _ in $(seq 1 2000); do
    [ "$(find "$1" -name 'chunk-*.h5' 2>/dev/null | wc -l)" -ge "$2" ] && return 0
    sleep 0.01
  done
  echo "no chunks appeared in $1" >&2
  return 1
}

"$cmdp" "${args[@]}" --threads 1 -o "$work/whole.h5"
reference=$(digest "$work/whole.h5")
[ -n "$reference" ] || { echo "no digest" >&2; exit 1; }

for signal in INT TERM KILL; do
  plan="$work/stopped-$signal.h5"
  "$cmdp" "${args[@]}" --threads 2 -o "$plan" 2>"$work/stderr" &
  pid=$!
  wait_for_chunks "$plan.parts" 2
  kill -s "$signal" "$pid"
  set +e
  wait "$pid"
  rc=$?
  set -e
  if [ "$signal" = KILL ]; then
    [ "$rc" -eq 137 ] || { echo "kill -9: exit $rc" >&2; exit 1; }
  else
    [ "$rc" -eq 130 ] || { echo "SIG$signal: exit $rc, expected 130" >&2; cat "$work/stderr" >&2; exit 1; }
    grep -q "resume with: cmdp plan --resume $plan" "$work/stderr" || { echo "no resume hint" >&2; exit 1; }
  fi
  "$cmdp" info "$plan" | grep -q UNFINISHED || { echo "SIG$signal: the plan finished before the signal" >&2; exit 1; }
  set +e
  "$cmdp" "${args[@]}" -o "$plan" 2>"$work/stderr"
  rc=$?
  set -e
  [ "$rc" -eq 2 ] && grep -q "holds an unfinished build" "$work/stderr" ||
    { echo "planning over an unfinished build: exit $rc" >&2; cat "$work/stderr" >&2; exit 1; }
  set +e
  "$cmdp" evaluate "$plan" >/dev/null 2>&1
  rc=$?
  set -e
  [ "$rc" -eq 2 ] || { echo "evaluating an unfinished plan: exit $rc, expected 2" >&2; exit 1; }
  "$cmdp" plan --resume "$plan" --threads 2 --quiet
  got=$(digest "$plan")
  [ "$got" = "$reference" ] || { echo "SIG$signal: digest $got after resume, $reference uninterrupted" >&2; exit 1; }
  [ ! -e "$plan.parts" ] || { echo "chunks left behind" >&2; exit 1; }
  echo "SIG$signal: resumed, digest matches"
done

# SE3: peg_in_hole_3d at a small size, stopped by SIGINT after two chunks.
# (No entry rounds: grown, this tiny plan is 8454 states and 83 s instead of 314 and 3 s; a build
# interrupted in a growing round resumes in tests/io/artifact.cpp.)
se3=(plan --scene peg_in_hole_3d --method composite --samples 60 --sims 2 --option-samples 2 --refine 1
  --refine-trials 10 --entry-rounds 0 --seed 3 --chunk-states 8 --quiet)
"$cmdp" "${se3[@]}" --threads 1 -o "$work/se3-whole.h5"
reference=$(digest "$work/se3-whole.h5")
plan="$work/se3-stopped.h5"
"$cmdp" "${se3[@]}" --threads 2 -o "$plan" 2>"$work/stderr" &
pid=$!
wait_for_chunks "$plan.parts" 2
kill -s INT "$pid"
set +e
wait "$pid"
rc=$?
set -e
[ "$rc" -eq 130 ] || { echo "SE3 SIGINT: exit $rc, expected 130" >&2; cat "$work/stderr" >&2; exit 1; }
"$cmdp" info "$plan" | grep -q UNFINISHED || { echo "SE3: the plan finished before the signal" >&2; exit 1; }
"$cmdp" plan --resume "$plan" --threads 1 --quiet
got=$(digest "$plan")
[ "$got" = "$reference" ] || { echo "SE3: digest $got after resume, $reference uninterrupted" >&2; exit 1; }
echo "SE3 SIGINT: resumed, digest matches"

evaluation() { "$cmdp" evaluate "$1" --trials 20 --json | /usr/bin/python3 -c 'import json, sys; print(json.load(sys.stdin)["evaluation"])'; }
"$cmdp" resolve "$work/se3-whole.h5" --goal inserted -o "$work/se3-resolved.h5" >/dev/null
[ "$(evaluation "$work/se3-whole.h5")" = "$(evaluation "$work/se3-resolved.h5")" ] ||
  { echo "SE3: resolving for the plan's own goal changed its evaluation" >&2; exit 1; }
"$cmdp" resolve "$work/se3-whole.h5" --goal=-0.05,0.05,-0.05,0.05,0.3,0.8,-0.06,0.06,-0.06,0.06,-0.1,0.1 \
  -o "$work/se3-shallow.h5" >/dev/null
"$cmdp" evaluate "$work/se3-shallow.h5" --trials 20 >/dev/null
echo "SE3 resolve: its own goal gives its evaluation; twelve bounds plan and evaluate"
