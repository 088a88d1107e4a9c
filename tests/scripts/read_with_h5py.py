"""Reads a cmdp plan file with h5py only (no cmdp code) and checks its shapes and row sums.

Run by Debian's /usr/bin/python3 with python3-h5py; exits 77 (skipped) if h5py is missing.
"""
import sys

try:
    import h5py
    import numpy as np
except ImportError as e:  # pragma: no cover
    print(f"SKIP: python3-h5py is not installed ({e}); apt-get install python3-h5py")
    sys.exit(77)

path = sys.argv[1]
with h5py.File(path, "r") as f:
    assert f.attrs["format"].decode() == "cmdp-plan", f.attrs["format"]
    assert int(f.attrs["format_version"]) == 8
    # Planned at the defaults: rounds sized by the plan's own rollouts, the last round's on /sizing.
    assert int(f["parameters"].attrs["refine_rounds"]) == -1
    assert f["sizing"].attrs["stopped"].decode(), f["sizing"].attrs["stopped"]
    trials = f["sizing/trials"][...]  # each round's rollouts: 200, or 381 where a perfect 200 went on
    assert trials.shape == f["refine_successes"].shape and set(trials.tolist()) <= {200, 381}, trials
    assert (f["refine_successes"][...] <= trials).all()
    assert f["engine"].attrs["name"].decode() == "box2d", f["engine"].attrs["name"]
    assert float(f["engine"].attrs["analytic_free_space"]) == 1.0
    assert int(f.attrs["complete"]) == 1
    states = f["states"][...]
    S = states.shape[0]
    assert states.shape == (S, 3), states.shape
    assert f["goal"].shape == (S,)
    A = f["actions"].shape[0]
    assert f["actions"].shape == (A, 3)
    t = f["transitions"]
    state_rows, row_outcomes = t["state_rows"][...], t["row_outcomes"][...]
    R = t["row_action"].shape[0]
    assert state_rows.shape == (S + 1,) and state_rows[0] == 0 and state_rows[-1] == R
    assert row_outcomes.shape == (R + 1,) and row_outcomes[0] == 0
    K = row_outcomes[-1]
    prob, nxt = t["prob"][...], t["next"][...]
    assert prob.shape == (K,) and nxt.shape == (K,) and t["tau"].shape == (K,)
    assert nxt.max() < S
    sums = np.add.reduceat(prob.astype(np.float64), row_outcomes[:-1].astype(np.int64))
    assert np.allclose(sums, 1.0, atol=1e-5), (sums.min(), sums.max())
    value = f["solution/value"][...]
    assert value.shape == (S,) and value.min() >= 0.0 and value.max() <= 1.0 + 1e-9
    assert f["scene/text"][()].decode().startswith("#") or len(f["scene/text"][()]) > 0
    print(f"{path}: {S} states, {A} actions, {R} rows, {K} outcomes; every row sums to 1")
