#!/usr/bin/env bash
# cmdp view (issue 35): pages for an SE2 plan, an SE3 plan and two plans side by side, checked in
# headless Chromium (viewer/test/view_test.mjs: no console error, the fixture, the regions, the
# states and a rollout drawn, a click on a state opens its panel); bad input exits 2 naming it.
#   view.sh CMDP VIEWER_DIR
set -euo pipefail
cmdp=$1
viewer=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$cmdp" plan --scene peg_in_hole --method composite --samples 300 --refine 0 -o composite.h5 --quiet > /dev/null
"$cmdp" plan --scene peg_in_hole --method full --samples 1500 --sims 2 -o full.h5 --quiet > /dev/null
"$cmdp" plan --scene peg_in_hole_3d --method composite --samples 40 --sims 1 --refine 0 -o se3.h5 --quiet > /dev/null
"$cmdp" view composite.h5 -o se2.html --trials 12 --quiet
"$cmdp" view se3.h5 -o se3.html --trials 6 --quiet
"$cmdp" view composite.h5 full.h5 -o side_by_side.html --trials 6 --quiet
"$cmdp" view composite.h5 -o failures.html --trials 12 --rollouts failures --perturb friction=0.2 --quiet |
  grep -q "rollouts kept of 12" || { echo "--rollouts failures: no summary" >&2; exit 1; }

# Bad input: exit 2 and a message that names what is wrong.
expect_error() {
  local want=$1; shift
  set +e
  "$cmdp" "$@" > out.txt 2> err.txt
  local rc=$?
  set -e
  [ $rc -eq 2 ] || { echo "cmdp $*: exit $rc, not 2" >&2; cat err.txt >&2; exit 1; }
  grep -q -- "$want" err.txt || { echo "cmdp $*: no '$want' in:" >&2; cat err.txt >&2; exit 1; }
}
expect_error "missing.h5" view missing.h5 -o x.html
expect_error "no_such_dir/x.html" view composite.h5 -o no_such_dir/x.html --trials 0
expect_error "rollouts" view composite.h5 -o x.html --rollouts some
expect_error "perturb" view composite.h5 -o x.html --perturb nonsense=1
[ ! -e x.html ] || { echo "a failed view left x.html" >&2; exit 1; }

node "$viewer/test/view_test.mjs" se2.html se3.html side_by_side.html failures.html

# The committed pages of the built-in plans (docs/view, docs/viewer.md) still open and pass.
node "$viewer/test/view_test.mjs" "$viewer"/../docs/view/*.html
