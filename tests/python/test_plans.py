"""Plans in Python against the CLI: the same digests both ways, arrays, evaluation, resolve,
the controller reproducing cmdp evaluate bit for bit, errors, interruption and resume."""
import math
import warnings

import numpy as np
import pytest

import cmdp
from conftest import SMALL, run_cli


def test_a_python_plan_is_the_clis_plan(tmp_path, composite, composite_file):
    info = run_cli("info", composite_file, "--json")
    assert info["transitions_digest"] == composite.digest
    assert info["num_states"] == len(composite.states)
    cli_file = tmp_path / "cli.h5"
    run_cli("plan", "--scene", "peg_in_hole", "--method", "composite", "--samples", 500, "--sims", 4, "--quiet",
            "-o", cli_file)
    assert cmdp.Plan.load(str(cli_file)).digest == composite.digest
    loaded = cmdp.Plan.load(str(composite_file))
    assert loaded.digest == composite.digest and loaded.file == str(composite_file)
    assert np.array_equal(loaded.values, composite.values)
    assert np.array_equal(loaded.policy, composite.policy)


def test_full_plans_agree_too(tmp_path, scene):
    plan = cmdp.plan(scene, "full", samples=600, samples_per_action=2, threads=2)
    path = tmp_path / "full.h5"
    plan.save(str(path))
    assert run_cli("info", path, "--json")["transitions_digest"] == plan.digest
    assert cmdp.plan(scene, "full", samples=600, samples_per_action=2, threads=1).digest == plan.digest


def test_arrays_have_their_shapes_and_types_and_are_views(composite):
    S = len(composite.states)
    t = composite.transitions
    assert composite.states.shape == (S, 3) and composite.states.dtype == np.float64
    assert composite.actions.shape == (26, 3) and composite.actions.dtype == np.float64
    assert composite.values.shape == (S,) and composite.values.dtype == np.float64
    assert composite.policy.shape == (S,) and composite.policy.dtype == np.int64
    assert composite.goal.shape == (S,) and composite.goal.dtype == np.int32
    dtypes = {"state_rows": np.uint64, "row_action": np.int32, "row_outcomes": np.uint64, "next": np.uint32,
              "prob": np.float32, "tau": np.float32, "option_target": np.uint32}
    assert {k: v.dtype.type for k, v in t.items()} == dtypes
    rows, outcomes = len(t["row_action"]), len(t["next"])
    assert t["state_rows"].shape == (S + 1,) and t["state_rows"][-1] == rows
    assert t["row_outcomes"].shape == (rows + 1,) and t["row_outcomes"][-1] == outcomes
    assert len(t["prob"]) == len(t["tau"]) == outcomes and (t["next"] < S).all()
    sums = np.add.reduceat(t["prob"].astype(np.float64), t["row_outcomes"][:-1].astype(np.int64))
    assert np.allclose(sums, 1.0, atol=1e-5)
    assert (t["row_action"] < 0).any(), "a composite plan has options"
    for big in (composite.states, t["next"], t["prob"]):  # no copies, and not writable
        assert not big.flags.owndata and not big.flags.writeable
    first, second = composite.states, composite.states  # two views of the plan's one array (copies would not share)
    assert first is not second and np.shares_memory(first, second)
    with pytest.raises(ValueError):
        composite.states[0, 0] = 1.0
    pol = composite.policy
    in_goal = composite.goal >= 0
    assert (pol[in_goal] == -1).all()
    chosen = pol[~in_goal & (pol >= 0)]
    assert len(chosen) > 0.9 * (~in_goal).sum()
    owners = np.searchsorted(t["state_rows"], chosen, side="right") - 1
    assert np.array_equal(owners, np.flatnonzero(~in_goal & (pol >= 0)))


def test_evaluate_returns_what_the_cli_prints(composite, composite_file):
    py = cmdp.Plan.load(str(composite_file)).evaluate(trials=60, seed=3, threads=2)
    cli = run_cli("evaluate", composite_file, "--trials", 60, "--seed", 3, "--json")
    for report in (py, cli):
        report["timing"].pop("evaluate_s")  # the one field that differs: the wall time
    assert py == cli
    assert py["evaluation"]["trials"] == 60 and py["evaluation"]["success_rate"] > 0.8
    again = composite.evaluate(trials=60, seed=3, threads=1)
    assert again["evaluation"]["successes"] == py["evaluation"]["successes"]
    assert again["evaluation"]["mean_steps"] == py["evaluation"]["mean_steps"]


def test_a_python_loop_with_the_controller_reproduces_evaluate(composite):
    """The loop a robot runs, with the simulator standing in for it: the same poses, bit for bit."""
    seed, trials = 5, 30
    sim = composite.simulator()
    controller = cmdp.Controller(composite)
    scene = composite.scene
    successes, steps = 0, []
    for trial in range(trials):
        pose = sim.start_pose(seed, trial)
        controller.reset(pose)
        noise = sim.trial_noise(seed, trial)
        path = [pose]
        for step in range(1, scene.step_budget + 1):
            u = controller.act(pose)
            pose = sim.propagate(pose, u, noise.sample(step, pose, u))
            path.append(pose)
            if scene.goal_index(pose) >= 0:
                successes += 1
                steps.append(step)
                break
        expected = composite.rollout(trial, seed=seed)
        assert np.array_equal(np.array(path), expected["path"]), f"trial {trial} differs"
    report = composite.evaluate(trials=trials, seed=seed)["evaluation"]
    assert successes == report["successes"]
    assert np.mean(steps) == pytest.approx(report["mean_steps"], rel=0, abs=1e-12)
    assert controller.searches > 0


def test_resolve_solves_for_another_goal_in_place(scene):
    plan = cmdp.plan(scene, "composite", goal_rows=True, **SMALL)
    before = plan.values
    out = plan.resolve("-0.1,0.1,-0.1,0.3,-0.2,0.2")
    assert out["goal_states"] > 0 and out["solve"]["status"] == "converged"
    assert plan.scene.goals[0]["name"] == "custom"
    assert not np.array_equal(before, plan.values)
    with pytest.raises(ValueError, match="neither a goal region"):
        plan.resolve("nowhere")


def test_errors_raise_value_error_with_the_clis_messages(tmp_path, scene, composite):
    not_a_plan = tmp_path / "scene.h5"
    not_a_plan.write_text("hello")
    cli = run_cli("info", not_a_plan, check=False)
    assert cli.returncode == 2
    with pytest.raises(ValueError) as e:
        cmdp.Plan.load(str(not_a_plan))
    assert str(e.value) == cli.stderr.strip()
    with pytest.raises(ValueError, match="unknown parameter 'smaples'"):
        cmdp.plan(scene, "composite", smaples=100)
    with pytest.raises(ValueError, match="samples"):
        cmdp.plan(scene, "composite", samples=-4)
    with pytest.raises(ValueError, match="depth shapes composite plans only"):
        cmdp.plan(scene, "full", depth=1.0)
    with pytest.raises(ValueError, match="method must be full, composite or sarsa"):
        cmdp.plan(scene, "waypoint")
    with pytest.raises(ValueError, match="does not exist"):
        composite.save(str(tmp_path / "no" / "such" / "dir.h5"))
    with pytest.raises(ValueError, match="--trials must be at least 1"):
        composite.evaluate(trials=0)
    with pytest.raises(ValueError, match="pose"):
        cmdp.Controller(composite).act([1.0, 2.0])


def test_a_robust_plan_records_its_spread(scene):
    plan = cmdp.plan(scene, "composite", robust={"shift_x": (-0.02, 0.02)}, **SMALL)
    assert plan.scene.robust == {"shift_x": [-0.02, 0.02]}
    assert plan.report()["robust"] == {"shift_x": [-0.02, 0.02]}
    with pytest.raises(ValueError, match="robust"):
        cmdp.plan(scene, "composite", robust={"shift_x": (0.1, -0.1)}, **SMALL)


def test_a_localizing_plan_records_its_block_and_evaluate_can_change_it(tmp_path, scene, composite):
    plan = cmdp.plan(scene, "composite", localize={"shift_x": (-0.05, 0.05), "step": 0.005}, **SMALL)
    expected = {"shift_x": [-0.05, 0.05], "step": 0.005, "candidates": 21}
    assert plan.scene.localize == expected and plan.report()["localize"] == expected
    assert scene.localize == {} and composite.scene.localize == {}
    path = tmp_path / "localized.h5"
    plan.save(str(path))
    assert run_cli("info", path, "--json")["localize"] == expected
    assert cmdp.Plan.load(str(path)).scene.localize == expected
    # The same trials with and without it: the block is the executor's, not the plan's transitions.
    kept = plan.evaluate(trials=20, perturb={"shift": (0.05, 0)})
    dropped = plan.evaluate(trials=20, perturb={"shift": (0.05, 0)}, localize={})
    assert "localize" in kept and "localize" not in dropped
    added = composite.evaluate(trials=20, perturb={"shift": (0.05, 0)}, localize={"shift_x": (-0.05, 0.05)})
    assert added["localize"]["candidates"] == 21
    with pytest.raises(ValueError, match="localize: error: expects KEY=LO,HI"):
        cmdp.plan(scene, "composite", localize={"friction": (0.1, 1.0)}, **SMALL)
    with pytest.raises(ValueError, match="candidate fixtures"):
        composite.evaluate(trials=2, localize={"shift_x": (-1, 1), "step": 1e-4})


def test_interrupted_builds_keep_their_chunks_and_resume_to_the_same_plan(tmp_path, scene, composite):
    path = tmp_path / "interrupted.h5"
    seen = []

    def stop_midway(label, done, total):
        seen.append((label, done, total))
        if label == "transitions" and done > 0:
            raise KeyboardInterrupt

    options = dict(SMALL, chunk_states=32)
    with pytest.raises(cmdp.Interrupted, match=r"resume with: cmdp plan --resume .* \(from Python: cmdp.resume\("):
        cmdp.plan(scene, "composite", output=str(path), progress=stop_midway, threads=1, **options)
    assert any(label == "sampling" for label, _, _ in seen)
    assert run_cli("info", path, "--json")["complete"] is False
    resumed = cmdp.resume(str(path), threads=2)
    assert resumed.digest == cmdp.plan(scene, "composite", **options).digest
    assert run_cli("info", path, "--json")["transitions_digest"] == resumed.digest


def test_a_progress_callback_that_raises_stops_the_plan(scene):
    def fail(label, done, total):
        raise RuntimeError("enough")

    with pytest.raises(RuntimeError, match="enough"):
        cmdp.plan(scene, "composite", progress=fail, **SMALL)


def test_the_engine_is_chosen_by_name(scene, composite):
    a = composite.evaluate(trials=20)
    b = composite.evaluate(trials=20, engine="box2d")
    assert a["engine"] == "box2d" and "evaluation_engine" not in a and "evaluation_engine" not in b
    assert a["evaluation"]["successes"] == b["evaluation"]["successes"]
    with pytest.raises(ValueError, match="engine 'bullet' simulates se3 scenes"):
        composite.evaluate(trials=5, engine="bullet")
    with pytest.raises(ValueError, match="'ode' is no engine of cmdp's"):
        cmdp.plan(scene, "composite", samples=100, engine="ode")
    with pytest.raises(ValueError, match="engine 'box2d\\+box2d' names box2d twice"):
        cmdp.plan(scene, "composite", samples=100, engine="box2d+box2d")
    assert cmdp.plan(scene, "full", samples=300, samples_per_action=2, engine="box2d").digest == \
        cmdp.plan(scene, "full", samples=300, samples_per_action=2).digest


def test_describe_is_what_cmdp_info_prints_key_by_key(tmp_path, composite_file):
    info = run_cli("info", composite_file, "--json")
    described = cmdp.Plan.load(str(composite_file)).describe()
    assert list(described) == list(info)
    for key in info:
        assert described[key] == info[key], key
    # A biased noise model's bias is described (it was missing from cmdp info once).
    scene = cmdp.Scene.from_yaml(cmdp.Scene("peg_in_hole").text.replace(
        "noise: {model: gaussian, sigma: 0.167}", "noise: {model: biased_gaussian, sigma: 0.167, bias: 0.05}"))
    assert scene.noise["bias"] == [0.05, 0.05, 0.05]
    plan = cmdp.plan(scene, "full", samples=200, samples_per_action=2, output=str(tmp_path / "biased.h5"))
    assert run_cli("info", tmp_path / "biased.h5", "--json")["noise"] == plan.describe()["noise"] == scene.noise


def test_a_plan_without_a_way_into_the_goal_warns(tmp_path):
    lidded = cmdp.Scene("tests/data/lidded_hole.yaml")
    with pytest.warns(cmdp.PlanWarning, match="states in the start region has a way into the goal"):
        plan = cmdp.plan(lidded, "full", samples=1500)
    assert len(plan.warnings) == 1 and plan.warnings[0] in plan.report()["warnings"]
    assert plan.describe()["reach"]["start_reaching"] == 0
    plan.save(str(tmp_path / "lidded.h5"))
    for again in (cmdp.Plan.load, cmdp.resume):  # once each, as cmdp info prints it
        with warnings.catch_warnings(record=True) as seen:
            warnings.simplefilter("always")
            again(str(tmp_path / "lidded.h5"))
        assert [str(w.message) for w in seen if w.category is cmdp.PlanWarning] == plan.warnings
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a sound plan warns of nothing
        assert cmdp.plan(cmdp.Scene("peg_in_hole"), "full", samples=1500).warnings == []


def test_a_plan_whose_own_rollouts_fail_warns():
    """The deep hole with 30 contact samples and no entry states: its rollouts fail, and it says so."""
    deep = cmdp.Scene("tests/data/deep_hole.yaml")
    with pytest.warns(cmdp.PlanWarning, match="reached the goal in only"):
        plan = cmdp.plan(deep, "composite", samples=30, entry_rounds=0)
    report = plan.report()
    assert 2 * report["composite"]["refine_successes"][-1] < report["composite"]["refine_trials"][-1]
    assert report["composite"]["entry_states"] == []
    assert plan.warnings == report["warnings"] == plan.describe()["warnings"]
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # grown where the goal is entered, it succeeds and warns of nothing
        grown = cmdp.plan(deep, "composite", samples=30)
    assert grown.report()["composite"]["entry_states"] and grown.warnings == []


def test_plans_size_themselves_and_say_how(composite, composite_file):
    """Composite plans' rounds are sized by their own rollouts: what was chosen and why, the final plan's
    estimate with its interval, the same from the plan, its file, its report and cmdp info."""
    z = composite.sizing
    assert composite.parameters["refine_rounds"] == "auto"
    assert z["rounds"] >= 1 and z["target"] == 0.99 and z["samples"] == 500
    assert z["trials_per_round"] == composite.report()["composite"]["refine_trials"] and z["trials"] in (200, 381)
    assert z["stopped"] != "reached the target" or z["trials"] == 381  # a perfect 200 goes on to 381
    assert z["stopped"] in ("reached the target", "success stopped rising", "round limit", "nothing left to add")
    assert z["ci"][0] <= z["estimate"] <= z["ci"][1]
    assert z["successes"] == composite.report()["composite"]["refine_successes"][-1]  # the last round's
    assert composite.report()["composite"]["sizing"] == z == cmdp.Plan.load(str(composite_file)).sizing
    assert run_cli("info", composite_file, "--json")["sizing"] == z
    fixed = cmdp.plan(cmdp.Scene("peg_in_hole"), "composite", refine_rounds=1, **SMALL)
    assert fixed.sizing is None and fixed.parameters["refine_rounds"] == 1
    capped = cmdp.plan(cmdp.Scene("peg_in_hole"), "composite", refine_rounds="auto", plan_budget=1, **SMALL)
    assert capped.sizing["stopped"] == "engine-call budget spent" and capped.sizing["rounds"] == 1
    assert capped.sizing["trials_per_round"] in ([200], [381])
    with pytest.raises(ValueError, match="auto or a whole number from 0 to 20"):
        cmdp.plan(cmdp.Scene("peg_in_hole"), "composite", refine_rounds="often")


def test_decisions_say_whether_to_go_on(composite):
    """A decision, not just a twist (cmdp_act's lines): each status, a zero command for all but acting."""
    controller = cmdp.Controller(composite, step_budget=2)
    first = controller.decide([0.3, 2.3, 0.1])
    assert first["status"] == "acting" and first["reason"] == "" and np.any(first["command"])
    assert controller.decide([0.3, 2.2, 0.1])["status"] == "acting"
    spent = controller.decide([0.3, 2.1, 0.1])
    assert spent["status"] == "budget_spent" and not np.any(spent["command"])
    controller.reset()
    reached = controller.decide([0.0, 0.5, 0.0])
    assert reached == {"command": reached["command"], "status": "reached", "reason": "in goal region 'inserted'",
                       "step": 0}
    outside = controller.decide([5.0, 1.0, 0.0])
    assert outside["status"] == "outside" and "x = 5 is outside" in outside["reason"]
    controller.stop()
    assert controller.decide([0.3, 2.3, 0.1])["status"] == "stopped"
    with pytest.raises(ValueError, match="step budget must not be negative"):
        cmdp.Controller(composite, step_budget=-1)


def test_the_robots_frames_and_limits(composite):
    """The tool measured in the robot's base frame, its twist out; a broken limit or a NaN is a fault."""
    plain = cmdp.Controller(composite)
    shifted = cmdp.Controller(composite, scene_in_base=[1.0, -2.0, 0.0])  # the scene 1 along x, -2 along y
    a = plain.decide([0.3, 2.3, 0.1])
    b = shifted.decide([1.3, 0.3, 0.1])
    assert b["status"] == "acting" and np.allclose(a["command"], b["command"], atol=1e-12)
    limited = cmdp.Controller(composite, limits={"max_speed": 0.5, "box": [(-1, 1), (0, 3)]})
    slow = limited.decide([0.3, 2.3, 0.1])
    assert slow["status"] == "fault" and slow["reason"].startswith("the command's speed") and not np.any(slow["command"])
    limited.reset()
    assert "outside the safety box" in limited.decide([1.5, 2.3, 0.1])["reason"]
    limited.reset()
    nan = limited.decide([0.3, math.nan, 0.1])
    assert nan["status"] == "fault" and nan["reason"] == "the measured pose is not finite: y = nan"
    with pytest.raises(ValueError, match="limits has no 'speed'"):
        cmdp.Controller(composite, limits={"speed": 1})
    with pytest.raises(ValueError, match="max_jump must be a finite number, 0 or more"):
        cmdp.Controller(composite, limits={"max_jump": -1})
    with pytest.raises(ValueError, match="twist_in must be 'base' or 'tool'"):
        cmdp.Controller(composite, twist_in="wrist")


def test_a_loop_at_ten_times_the_plans_rate_holds_each_step(composite):
    """Decisions with their time: a new plan step once dt (0.1 s) has passed, the command held until then."""
    controller = cmdp.Controller(composite)
    first = controller.decide([0.3, 2.3, 0.1], t=0.0)
    held = controller.decide([0.3, 2.29, 0.1], t=0.05)
    assert first["step"] == held["step"] == 1 and np.array_equal(first["command"], held["command"])
    assert controller.decide([0.3, 2.28, 0.1], t=0.1)["step"] == 2
    back = controller.decide([0.3, 2.28, 0.1], t=0.01)  # a fault, latched until reset()
    assert back["status"] == "fault" and "must not decrease" in back["reason"]
    assert controller.decide([0.3, 2.28, 0.1], t=0.2)["status"] == "fault"
    controller.reset()
    assert controller.decide([0.3, 2.28, 0.1], t=0.01)["status"] == "acting"


def page_data(path):
    """The JSON a cmdp view page carries (its arrays still base64)."""
    import json
    text = path.read_text()
    start = text.index('<script id="cmdp-data" type="application/json">') + len('<script id="cmdp-data" type="application/json">')
    return json.loads(text[start:text.index("</script>", start)])


def test_a_plan_writes_its_3d_page(tmp_path, composite, composite_file):
    import base64
    if not cmdp.viewer_built():
        pytest.fail("this cmdp was built without its viewer (viewer/node_modules: bash scripts/setup.sh)")
    path = tmp_path / "plan.html"
    page = composite.view(str(path), trials=6, seed=3, threads=2)
    ev = composite.evaluate(trials=6, seed=3, threads=2)["evaluation"]
    assert page["file"] == str(path) and page["bytes"] == path.stat().st_size
    assert page["plans"][0]["states"] == len(composite.states)
    assert page["plans"][0]["rollouts"] == page["plans"][0]["trials"] == 6
    assert page["plans"][0]["successes"] == ev["successes"]
    data = page_data(path)["plans"][0]
    f32 = lambda field: np.frombuffer(base64.b64decode(field["b64"]), dtype=np.float32)
    S = len(composite.states)
    assert data["states"]["count"] == S and data["space"] == "se2"
    assert np.array_equal(f32(data["states"]["pose"]).reshape(S, 3), composite.states.astype(np.float32))
    assert np.array_equal(f32(data["states"]["value"]), composite.values.astype(np.float32))
    trial = composite.rollout(trial=2, seed=3)
    assert np.array_equal(composite.rollout(trial=2, seed=3, engine="box2d")["path"], trial["path"])  # its own engine
    with pytest.raises(ValueError, match="engine 'bullet' simulates se3 scenes"):
        composite.rollout(trial=2, engine="bullet")
    rolled = f32(data["rollouts"][2]["path"]).reshape(-1, 3)
    assert np.array_equal(rolled, trial["path"].astype(np.float32)) and data["rollouts"][2]["success"] == trial["success"]
    both = composite.view(str(tmp_path / "both.html"), trials=0, beside=[cmdp.Plan.load(str(composite_file))])
    assert len(both["plans"]) == 2 and page_data(tmp_path / "both.html")["plans"][1]["label"].startswith(composite_file.name + ": peg_in_hole")
    with pytest.raises(ValueError, match="--rollouts must be all, failures or successes, got 'some'"):
        composite.view(str(tmp_path / "x.html"), rollouts="some")
    assert not (tmp_path / "x.html").exists()
