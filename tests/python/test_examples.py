"""The examples run (small) and write their pictures."""
import os
import subprocess
import sys

EXAMPLES = os.path.join(os.path.dirname(__file__), "..", "..", "examples")


def run(script, *args):
    r = subprocess.run([sys.executable, os.path.join(EXAMPLES, script), *map(str, args)], capture_output=True,
                       text=True, env=os.environ)
    assert r.returncode == 0, r.stdout + r.stderr
    return r.stdout


def test_closed_loop_reaches_the_goal_and_draws(tmp_path):
    out = tmp_path / "loop.png"
    text = run("closed_loop.py", "--samples", 800, "-o", out)
    assert "reached the goal" in text and out.stat().st_size > 10000


def test_robustness_curve_evaluates_each_sigma(tmp_path, composite_file):
    out = tmp_path / "sigma.png"
    text = run("robustness_curve.py", composite_file, "--trials", 20, "--sigmas", "0.1,0.8", "-o", out)
    assert text.count("%") >= 4 and out.stat().st_size > 10000
