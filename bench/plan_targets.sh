#!/usr/bin/env bash
# Plan-level figures for docs/benchmarks.md: the full MDP at 25000 samples with and without the
# analytic free-space path, and the waypoint controller, on the same 500 trials. Needs a built tree.
set -euo pipefail
cd "$(dirname "$0")/.."
scene=${1:-peg_in_hole}
read -r -d '' SUMMARY <<'PY' || true
import json, sys
d = json.load(sys.stdin); t = d['timing']; e = d['evaluation']
print('%-9s engine_only=%-5s states=%d sim_calls=%d engine_calls=%d plan=%.1fs (sampling %.1f, transitions %.1f, solve %.2f) '
      'success=%.1f%% [%.1f, %.1f] mean_steps=%s' % (d['method'], d['engine_only'], d['num_states'], d['sim_calls'],
      d['engine_calls'], t['plan_s'], t['sampling_s'], t['transitions_s'], t['solve_s'], 100 * e['success_rate'],
      100 * e['success_ci95'][0], 100 * e['success_ci95'][1], e['mean_steps']))
PY
summary() { python3 -c "$SUMMARY"; }
build/cmdp run --scene "$scene" --method waypoint --trials 500 --json --quiet | summary
build/cmdp run --scene "$scene" --method full --samples 25000 --trials 500 --json --quiet | summary
build/cmdp run --scene "$scene" --method full --samples 25000 --trials 500 --json --quiet --engine-only | summary
