#!/usr/bin/env bash
# Regenerates the pictures in docs/img/ (see docs/pictures.md) from fresh plans of every built-in
# scene. Needs a build (bash scripts/setup.sh); takes about fifteen minutes on 2 cores (the round peg's
# plan alone about eight).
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
# docs/robustness.md: the nominal and the robust plan along the perturbation axes (curves by file name).
cp "$work/peg_in_hole.h5" "$work/nominal.h5"
"$cmdp" plan --scene peg_in_hole --method composite --quiet -o "$work/robust.h5" \
  --robust shift_x=-0.05,0.05 --robust friction=0.1,2.5 --robust sigma=0.167,0.5
for axis in shift_x=-0.1,-0.075,-0.05,-0.025,0,0.025,0.05,0.075,0.1 sigma=0.1,0.167,0.3,0.5,0.8 \
            friction=0.1,0.5,1,1.5,2.5,4; do
  name=${axis%%=*}
  "$cmdp" robustness "$work/nominal.h5" "$work/robust.h5" --sweep "$axis" -o "$work/robustness_$name" >/dev/null
  cp "$work/robustness_$name.png" "$img/robustness_peg_in_hole_${name/shift_x/shift}.png"
done
# SE3 (docs/se3.md): three orthographic views of each 3D scene's composite plan (its plan block's sizes).
for scene in peg_in_hole_3d round_peg_3d; do
  "$cmdp" plan --scene "$scene" --method composite --quiet -o "$work/$scene.h5"
  for kind in value rollout options; do
    "$cmdp" plot "$work/$scene.h5" --kind "$kind" --width 900 --height 820 -o "$img/${scene}_composite_$kind.png"
  done
done
# docs/viewer.md: the 3D pages (cmdp view) of the composite plans above, and their screenshots
# from headless Chromium (iso view, trial 0 at its end; and a state's panel from above).
mkdir -p docs/view
for scene in peg_in_hole peg_in_hole_3d round_peg_3d; do
  "$cmdp" view "$work/$scene.h5" --trials 100 --quiet -o "docs/view/$scene.html"
done
node viewer/test/view_test.mjs --screenshots "$work/shots" docs/view/*.html
for scene in peg_in_hole peg_in_hole_3d round_peg_3d; do
  cp "$work/shots/$scene.png" "$img/view_$scene.png"
  cp "$work/shots/$scene-0-picked.png" "$img/view_${scene}_picked.png"
done
"$cmdp" plot "$work/round_peg_3d.h5" --kind animation --width 700 --height 640 -o "$img/round_peg_3d_composite_rollout.gif"
"$cmdp" plot-sweep docs/data/sweep_peg_in_hole.csv --width 800 --height 560 -o "$img/fig5_peg_in_hole.png"
"$cmdp" plot-sweep docs/data/sweep_peg_in_hole_3d.csv --width 800 --height 560 -o "$img/fig5_peg_in_hole_3d.png"
ls -l "$img"
