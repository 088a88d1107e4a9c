#!/usr/bin/env bash
# Success against clearance for the square peg (issue 31 item 4): peg_in_hole_3d's 0.5-wide peg
# into holes with PLAY per side (a fraction of the width: 5%, 2%, 1.6%, 1%, 0.5% by default), the goal
# 2.5 x PLAY wide in x and y, planned at the scene's block (500 samples, M = 4, 4 refinement rounds;
# growth where the goal is entered as by default) and evaluated with TRIALS trials beside the
# waypoint controller. One CSV line per clearance on stdout; the scenes and JSON in OUT.
# Usage: bench/clearance_curve.sh [TRIALS] [OUT] [FRACTION ...]. Needs a built tree (build/cmdp).
set -euo pipefail
cd "$(dirname "$0")/.."
trials=${1:-200}
out=${2:-/tmp/clearance_curve}
shift $(( $# < 2 ? $# : 2 ))
fractions=("$@")
[ ${#fractions[@]} -gt 0 ] || fractions=(0.05 0.02 0.016 0.01 0.005)
mkdir -p "$out"
echo "play_per_side,play_fraction,states,entry_states,plan_s,successes,trials,success,ci_lo,ci_hi,mean_steps,waypoint_success"
for f in "${fractions[@]}"; do
  scene="$out/square_$f.yaml"
  python3 - "$f" > "$scene" <<'PY'
import sys
f = float(sys.argv[1]); p = 0.5 * f; h = 0.25 + p; g = 2.5 * p
print(f"""name: square_{f}
description: peg_in_hole_3d's square peg with {p:g} of play per side ({100 * f:g}% of its width)
space: se3
body:
  - box: {{min: [-0.25, -0.25, -1.0], max: [0.25, 0.25, 0.0]}}
obstacles:
  - box: {{min: [{h}, -2.6, -1.2], max: [2.6, 2.6, 0.0]}}
  - box: {{min: [-2.6, -2.6, -1.2], max: [{-h}, 2.6, 0.0]}}
  - box: {{min: [{-h}, {h}, -1.2], max: [{h}, 2.6, 0.0]}}
  - box: {{min: [{-h}, -2.6, -1.2], max: [{h}, {-h}, 0.0]}}
  - box: {{min: [{-h}, {-h}, -1.2], max: [{h}, {h}, -1.0]}}
workspace: {{x: [-1.7, 1.7], y: [-1.7, 1.7], z: [-0.1, 2.8], rx: [-0.5, 0.5], ry: [-0.5, 0.5], rz: [-0.5, 0.5], angular_weight: 1.0}}
goals:
  inserted: {{x: [{-g}, {g}], y: [{-g}, {g}], z: [-0.1, 0.8], rx: [-0.06, 0.06], ry: [-0.06, 0.06], rz: [-0.1, 0.1]}}
start: {{name: above_surface, x: [-1.5, 1.5], y: [-1.5, 1.5], z: [2.0, 2.6], rx: [-0.3, 0.3], ry: [-0.3, 0.3], rz: [-0.3, 0.3]}}
physics: {{friction: 0.5, dt: 0.1, substeps: 5}}
noise: {{model: gaussian, sigma: 0.167}}
task: {{gamma: 0.98, step_budget: 40}}
plan: {{composite: {{samples: 500, samples_per_action: 4, refine_rounds: 4}}}}""")
PY
  build/cmdp run --scene "$scene" --method composite --trials "$trials" --json --quiet > "$out/square_$f.json"
  build/cmdp run --scene "$scene" --method waypoint --trials "$trials" --json --quiet > "$out/square_${f}_waypoint.json"
  python3 - "$f" "$out/square_$f.json" "$out/square_${f}_waypoint.json" <<'PY'
import json, sys
f = float(sys.argv[1]); d = json.load(open(sys.argv[2])); w = json.load(open(sys.argv[3]))
e = d['evaluation']; entry = sum(d.get('composite', {}).get('entry_states', []))
print(f"{0.5 * f:g},{f:g},{d['num_states']},{entry},{d['timing']['plan_s']:.1f},{e['successes']},{e['trials']},"
      f"{e['success_rate']:.4f},{e['success_ci95'][0]:.4f},{e['success_ci95'][1]:.4f},{e['mean_steps']},"
      f"{w['evaluation']['success_rate']:.4f}")
PY
done
