#!/usr/bin/env bash
# The README's main job: install what is missing, build, then plan and evaluate on the default
# scene (peg_in_hole): the composite MDP, the full MDP and the waypoint controller, on the same
# 500 noisy trials; plan files and pictures go to out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh tool
scene=${1:-peg_in_hole}
mkdir -p out
echo
echo "== $scene: composite MDP (5000 contact-likely states, depth 2 sigma)"
build/cmdp plan --scene "$scene" --method composite --samples 5000 -o "out/${scene}_composite.h5"
build/cmdp evaluate "out/${scene}_composite.h5" --trials 500
build/cmdp plot "out/${scene}_composite.h5" --kind value -o "out/${scene}_composite_value.png"
build/cmdp plot "out/${scene}_composite.h5" --kind rollout -o "out/${scene}_composite_rollout.png"
echo
echo "== $scene: full MDP (25000 states)"
build/cmdp run --scene "$scene" --method full --samples 25000 --trials 500 \
  --plot "out/${scene}_full_value.png" --rollout-plot "out/${scene}_full_rollout.png"
echo
echo "== $scene: waypoint controller"
build/cmdp run --scene "$scene" --method waypoint --trials 500 --rollout-plot "out/${scene}_waypoint_rollout.png"
echo
echo "pictures in out/: ${scene}_composite_value.png and ${scene}_full_value.png (every state coloured by its"
echo "value, one executed path), ${scene}_{composite,full,waypoint}_rollout.png (the body along evaluation trial 0)"
echo "plan file: out/${scene}_composite.h5 (cmdp info / evaluate / resolve / plot)"
