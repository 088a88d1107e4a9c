#!/usr/bin/env bash
# The defaults' suite (bench/suite.py, issue 32): every scene it writes loads, has no plan block,
# and its task can be done (the waypoint controller reaches the goal in some of 20 trials).
set -euo pipefail
cmdp=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 "$(dirname "$0")/../../bench/suite.py" write "$work" > "$work/list"
[ "$(wc -l < "$work/list")" -ge 12 ] || { echo "fewer than 12 scenes" >&2; exit 1; }
while read -r scene; do
  if grep -q '^plan:' "$scene"; then echo "$scene has a plan block" >&2; exit 1; fi
  reached=$("$cmdp" run --scene "$scene" --method waypoint --trials 20 --quiet --json |
            sed -n 's/.*"successes": \([0-9]*\).*/\1/p' | head -1)
  [ "${reached:-0}" -gt 0 ] || { echo "$scene: the waypoint controller never reached the goal" >&2; exit 1; }
done < "$work/list"
echo "$(wc -l < "$work/list") scenes"
