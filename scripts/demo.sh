#!/usr/bin/env bash
# The README's main job: install what is missing, build, then plan and evaluate on the default
# scene (peg_in_hole): the full MDP against the waypoint controller, on the same 500 trials.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
scene=${1:-peg_in_hole}
echo
echo "== $scene: full MDP (25000 sampled states), 500 evaluation trials"
build/cmdp run --scene "$scene" --method full --samples 25000 --trials 500
echo
echo "== $scene: waypoint controller, the same 500 trials"
build/cmdp run --scene "$scene" --method waypoint --trials 500
