"""The examples run (small) and write their pictures."""
import os
import subprocess
import sys

from conftest import run_cli

EXAMPLES = os.path.join(os.path.dirname(__file__), "..", "..", "examples")


def run(script, *args, codes=(0,)):
    r = subprocess.run([sys.executable, os.path.join(EXAMPLES, script), *map(str, args)], capture_output=True,
                       text=True, env=os.environ)
    assert r.returncode in codes, r.stdout + r.stderr
    return r.stdout


def test_closed_loop_reaches_the_goal_and_draws(tmp_path):
    out = tmp_path / "loop.png"
    text = run("closed_loop.py", "--samples", 800, "-o", out)
    assert "reached the goal" in text and out.stat().st_size > 10000


def test_robustness_curve_evaluates_each_sigma(tmp_path, composite_file):
    out = tmp_path / "sigma.png"
    text = run("robustness_curve.py", composite_file, "--trials", 20, "--sigmas", "0.1,0.8", "-o", out)
    assert text.count("%") >= 4 and out.stat().st_size > 10000


def test_closed_loop_3d_decides_at_100_hz_and_draws(tmp_path):
    """A tiny SE3 plan (it need not reach the goal: the full-size one takes minutes to plan): ten
    measurements per plan step, each plan step's status said, the run drawn."""
    plan = tmp_path / "tiny3d.h5"
    run_cli("plan", "--scene", "peg_in_hole_3d", "--method", "composite", "--samples", 60, "--refine", 0,
            "--entry-rounds", 0, "-o", plan, "--quiet")
    out = tmp_path / "loop3d.png"
    text = run("closed_loop_3d.py", "--plan", plan, "-o", out, codes=(0, 1))
    assert "(10 measurements per plan step)" in text and "step   1  acting" in text, text
    assert ("reached the goal" in text or "stopped: " in text) and out.stat().st_size > 10000
