#!/usr/bin/env bash
# Old build against new, alternating, in one session (these machines are shared and noisy): the
# plan time (cmdp plan's own plan_s) of the default composite and full MDPs on a scene, ROUNDS runs
# each, then the medians, their ratio, and whether the two builds' transitions_digests agree.
# usage: bench/plan_ab.sh OLD_CMDP NEW_CMDP [ROUNDS] [SCENE] [THREADS]
set -euo pipefail
old=$1 new=$2 rounds=${3:-5} scene=${4:-peg_in_hole} threads=${5:-1}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
plan_s() { "$1" plan --scene "$scene" --method "$2" --threads "$threads" --quiet -o "$dir/$3.h5" &&
  "$1" info "$dir/$3.h5" --json | python3 -c 'import json,sys; d=json.load(sys.stdin); print(d["provenance"]["timing"]["plan_s"], d["transitions_digest"])'; }
for method in composite full; do
  : > "$dir/old.txt"; : > "$dir/new.txt"
  for ((i = 0; i < rounds; i++)); do
    plan_s "$old" "$method" old >> "$dir/old.txt"
    plan_s "$new" "$method" new >> "$dir/new.txt"
  done
  python3 - "$method" "$dir/old.txt" "$dir/new.txt" <<'PY'
import statistics, sys
method, old, new = sys.argv[1], [l.split() for l in open(sys.argv[2])], [l.split() for l in open(sys.argv[3])]
mo, mn = statistics.median(float(t) for t, _ in old), statistics.median(float(t) for t, _ in new)
same = len({d for _, d in old} | {d for _, d in new}) == 1
print(f"{method:9s} old {mo:6.2f} s  new {mn:6.2f} s  new/old {mn / mo:.3f}  ({len(old)} runs each; "
      f"old {' '.join(t for t, _ in old)}; new {' '.join(t for t, _ in new)}) digests {'identical' if same else 'DIFFER'}")
PY
done
