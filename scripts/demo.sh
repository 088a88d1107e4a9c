#!/usr/bin/env bash
# The README's main job: install what is missing, build, and run cmdp on the default scene.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
scene=${1:-peg_in_hole}
echo
echo "== the built-in scenes"
build/cmdp scenes
echo
echo "== $scene: the peg pushed down onto the hole's edge, then slid along it (sigma = 0.167)"
build/cmdp simulate --scene "$scene" --pose 0.12,1.5,0.05 --command 0,-1,0 --steps 8 --seed 1
