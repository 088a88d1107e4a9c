#!/usr/bin/env bash
# The README's main job: install what is missing, build, then plan and evaluate on the default
# scene (peg_in_hole): the composite MDP, the full MDP and the waypoint controller, on the same
# 500 noisy trials.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
scene=${1:-peg_in_hole}
mkdir -p out
echo
echo "== $scene: composite MDP (5000 contact-likely states, depth 2 sigma)"
build/cmdp run --scene "$scene" --method composite --samples 5000 --trials 500 --plot "out/${scene}_composite_value.png"
echo
echo "== $scene: full MDP (25000 states)"
build/cmdp run --scene "$scene" --method full --samples 25000 --trials 500 --plot "out/${scene}_full_value.png"
echo
echo "== $scene: waypoint controller"
build/cmdp run --scene "$scene" --method waypoint --trials 500
echo
echo "plots: out/${scene}_composite_value.png, out/${scene}_full_value.png (value of every state, one executed path)"
