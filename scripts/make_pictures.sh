#!/usr/bin/env bash
# Regenerates the pictures in docs/img/ (see docs/pictures.md) from fresh plans of every built-in
# scene. Needs a build (bash scripts/setup.sh); takes about two minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
cmdp=build/cmdp
img=docs/img
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$img"
size=(--width 800 --height 600)
for scene in peg_in_hole narrow_corridor block_opening; do
  "$cmdp" plan --scene "$scene" --method composite --quiet -o "$work/$scene.h5"
  for kind in value rollout options; do
    "$cmdp" plot "$work/$scene.h5" --kind "$kind" "${size[@]}" -o "$img/${scene}_composite_$kind.png"
  done
done
"$cmdp" plot "$work/peg_in_hole.h5" --kind value --projection xtheta "${size[@]}" -o "$img/peg_in_hole_composite_value_xtheta.png"
"$cmdp" plot "$work/peg_in_hole.h5" --kind animation --width 600 --height 450 -o "$img/peg_in_hole_composite_rollout.gif"
"$cmdp" plan --scene peg_in_hole --method full --quiet -o "$work/peg_full.h5"
"$cmdp" plot "$work/peg_full.h5" --kind value "${size[@]}" -o "$img/peg_in_hole_full_value.png"
"$cmdp" plot "$work/peg_full.h5" --kind options "${size[@]}" -o "$img/peg_in_hole_full_options.png"
"$cmdp" plot-sweep docs/data/sweep_peg_in_hole.csv --width 800 --height 560 -o "$img/fig5_peg_in_hole.png"
ls -l "$img"
