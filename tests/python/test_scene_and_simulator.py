"""Scenes and the simulator on numpy arrays: shapes, physics, batches, the GIL, errors."""
import math
import threading
import time

import numpy as np
import pytest

import cmdp
from conftest import run_cli

FREE = [0.0, 2.5, 0.0]  # above the hole, far from every obstacle


def test_builtin_scenes_load_with_their_parts(scene):
    assert {"peg_in_hole", "narrow_corridor", "block_opening"} <= set(cmdp.builtin_scenes())
    assert scene.axes == ["x", "y", "theta"] and scene.twist_axes == ["vx", "vy", "omega"]
    assert scene.dim == 3 and scene.space == "se2"
    assert [g["name"] for g in scene.goals] == ["inserted"]
    goal = scene.goals[0]
    assert goal["lo"].shape == (3,) and np.all(goal["lo"] <= goal["hi"])
    assert all(p.ndim == 2 and p.shape[1] == 2 for p in scene.body + scene.obstacles)
    assert scene.noise == {"model": "gaussian", "sigma": [0.167, 0.167, 0.167]}
    assert scene.goal_index(0.5 * (goal["lo"] + goal["hi"])) == 0
    assert scene.goal_index(FREE) == -1 and not scene.collides(FREE)


def test_a_bad_scene_raises_value_error_with_the_clis_message(tmp_path):
    bad = "tests/data/bad_scenes/dt_zero.yaml"
    cli = run_cli("simulate", "--scene", bad, "--pose", "0,0,0", "--command", "1,0,0", check=False)
    assert cli.returncode == 2
    with pytest.raises(ValueError) as e:
        cmdp.Scene(bad)
    assert str(e.value) == cli.stderr.strip()
    assert str(e.value).startswith(bad + ":14: error:")
    with pytest.raises(ValueError, match=r"^my scene:\d+: error:"):
        cmdp.Scene.from_yaml("name: x\nbody: [1, 2\n", source="my scene")
    with pytest.raises(ValueError, match="no_such_scene"):
        cmdp.Scene("no_such_scene")


def test_a_free_step_moves_by_command_times_dt(scene):
    sim = cmdp.Simulator(scene)
    out = sim.propagate(FREE, [1.0, 0.0, 0.0])
    assert out.dtype == np.float64 and out.shape == (3,)
    assert out == pytest.approx([FREE[0] + scene.dt, FREE[1], 0.0], abs=1e-12)
    noisy = sim.propagate(FREE, [1.0, 0.0, 0.0], noise=[0.0, 0.5, 0.0], dt=0.2)
    assert noisy == pytest.approx([0.2, 2.6, 0.0], abs=1e-12)


def test_pressing_into_the_floor_does_not_penetrate(scene):
    sim = cmdp.Simulator(scene)
    pose = np.array([0.8, 2.5, 0.0])
    while sim.clearance(pose) > 0.0:  # straight down onto the fixture's top face
        pose = sim.propagate(pose, [0.0, -1.0, 0.0])
    for _ in range(5):
        pose = sim.propagate(pose, [0.0, -1.0, 0.0])
        assert sim.is_valid(pose)
    assert sim.clearance(pose) > -0.01


def test_batches_equal_single_calls_bit_for_bit(scene):
    sim = cmdp.Simulator(scene)
    rng = np.random.default_rng(0)
    ws = scene.workspace
    poses = rng.uniform(ws["lo"], ws["hi"], size=(300, 3))
    commands = rng.normal(size=(300, 3))
    commands /= np.linalg.norm(commands, axis=1, keepdims=True)
    valid = sim.is_valid_batch(poses)
    assert valid.dtype == np.bool_ and valid.shape == (300,)
    assert 0 < valid.sum() < 300
    assert list(valid) == [sim.is_valid(p) for p in poses]
    clear = sim.clearance_batch(poses, threads=2)
    assert clear.dtype == np.float64 and list(clear) == [sim.clearance(p) for p in poses]
    free = poses[valid]
    one = sim.propagate_batch(free, commands[valid], threads=1)
    two = sim.propagate_batch(free, commands[valid], threads=2)
    assert one.shape == free.shape and np.array_equal(one, two)
    assert np.array_equal(one, np.array([sim.propagate(p, u) for p, u in zip(free, commands[valid])]))
    shared = sim.propagate_batch(free, [0.0, -1.0, 0.0])  # one command for every pose
    assert np.array_equal(shared[0], sim.propagate(free[0], [0.0, -1.0, 0.0]))
    fixed, ok, its = sim.coerce_batch(poses[~valid][:20])
    assert fixed.shape == (20, 3) and ok.dtype == np.bool_ and its.dtype == np.int32
    for p, f, k, n in zip(poses[~valid][:20], fixed, ok, its):
        single = sim.coerce(p)
        assert np.array_equal(single[0], f) and single[1] == k and single[2] == n
        if k:
            assert sim.is_valid(f)


def test_batches_release_the_gil(scene):
    """While one thread runs a long batch, another Python thread keeps running."""
    sim = cmdp.Simulator(scene, analytic_free_space=False)  # every step in Box2D: a slow batch
    poses = np.tile([0.8, 1.05, 0.0], (20000, 1))
    ticks, running = [0], threading.Event()

    def count():
        running.wait()
        while running.is_set():
            ticks[0] += 1
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    start = time.perf_counter()
    running.set()
    before = ticks[0]
    sim.propagate_batch(poses, [0.0, -1.0, 0.0], threads=1)
    during = ticks[0] - before
    running.clear()
    counter.join()
    seconds = time.perf_counter() - start
    assert seconds > 0.05, "the batch was too quick to tell"
    assert during >= 10, f"the other thread ran {during} times in {seconds:.2f} s"


def test_two_python_threads_batch_at_once(scene):
    """Two threads' batches give what one thread's give (each batch has simulators of its own)."""
    sim = cmdp.Simulator(scene, analytic_free_space=False)
    rng = np.random.default_rng(1)
    poses = np.column_stack([rng.uniform(-1, 1, 4000), rng.uniform(1.0, 1.2, 4000), np.zeros(4000)])
    poses = poses[sim.is_valid_batch(poses)]
    serial = [sim.propagate_batch(poses, [0.0, -1.0, 0.0]) for _ in range(2)]
    results = [None, None]

    def work(i):
        results[i] = sim.propagate_batch(poses, [0.0, -1.0, 0.0])

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(np.array_equal(r, serial[0]) for r in results + serial)


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda s: s.propagate([0, 0], [1, 0, 0]), r"pose \(x, y, theta\) must be 3 numbers"),
        (lambda s: s.propagate([0, 0, 0], [1, 0, 0, 0]), r"command \(vx, vy, omega\) must be 3 numbers"),
        (lambda s: s.propagate([0, math.nan, 0], [1, 0, 0]), "must be finite"),
        (lambda s: s.propagate([0.5, 0.05, 1e200], [0, -1, 0]), "theta must be a finite number within"),
        (lambda s: s.clearance_batch(np.array([[0, 1, 0], [2e3, 0, 0]])), r"poses\[1\]: x must be"),
        (lambda s: s.propagate([0, 0.9, 0], [1e30, 0, 0]), "beyond"),
        (lambda s: s.propagate([0, 0, 0], "abc"), "must be numbers"),
        (lambda s: s.propagate([0, 0, 0], [1, 0, 0], dt=0), "dt must be a positive number"),
        (lambda s: s.propagate_batch(np.zeros((4, 2)), [1, 0, 0]), r"shape \(N, 3\)"),
        (lambda s: s.propagate_batch(np.zeros((4, 3)), np.zeros((5, 3))), "must have 4 rows"),
        (lambda s: s.coerce([0, 0, 0], max_iterations=-1), "must not be negative"),
    ],
)
def test_bad_arguments_raise_value_error(scene, call, message):
    with pytest.raises(ValueError, match=message):
        call(cmdp.Simulator(scene))


def test_a_perturbed_simulator_has_the_changed_world(scene):
    moved = cmdp.Simulator(scene, perturb={"shift": (0.05, 0.0), "friction": 2.0})
    assert moved.scene.friction == 2.0
    assert moved.scene.goals[0]["lo"][0] == pytest.approx(scene.goals[0]["lo"][0] + 0.05)
    with pytest.raises(ValueError, match="^perturb: error: unknown key 'no_such_key'"):
        cmdp.Simulator(scene, perturb={"no_such_key": 1})


def test_an_se3_scene_simulates_six_axes():
    scene = cmdp.Scene("peg_in_hole_3d")
    assert scene.space == "se3" and scene.dim == 6 and scene.axes == ["x", "y", "z", "rx", "ry", "rz"]
    assert scene.body == [] and scene.body_solids[0].shape == (8, 3) and len(scene.obstacle_solids) == 5
    assert not scene.collides([0.0, 0.0, 2.0, 0, 0, 0]) and not scene.collides([0.0, 0.0, 0.5, 0, 0, 0])  # in the hole
    assert scene.collides([1.0, 0.0, 0.5, 0, 0, 0]) and scene.collides([0.0, 0.0, 0.5, 0.3, 0, 0])  # plate; tilted
    sim = cmdp.Simulator(scene)
    above = [0.0, 0.0, 2.0, 0.0, 0.0, 0.1]
    out = sim.propagate(above, [0, 0, -1, 0, 0, 0])
    assert out.shape == (6,) and out == pytest.approx([0, 0, 1.9, 0, 0, 0.1], abs=1e-12)
    assert sim.clearance([0.0, 0.0, 2.0, 0, 0, 0]) == pytest.approx(1.0 - 0.002, abs=1e-3)  # GJK: within 4e-4
    with pytest.raises(ValueError, match="rx must be a finite number within"):
        sim.propagate([0, 0, 2, 2.0, 0, 0], [0, 0, -1, 0, 0, 0])


def test_a_scene_in_metres_says_its_units(tmp_path):
    """peg_in_hole drawn in metres at a hundredth of its size and moved at 0.01 m/s: scale 0.01 (the
    body's largest side), the same planner dt, a unit rotation command at 1 rad/s."""
    import yaml

    d = yaml.safe_load(open("scenes/peg_in_hole.yaml"))
    k = 0.01
    d["units"] = "m"
    d["body"] = [[[x * k, y * k] for x, y in p] for p in d["body"]]
    d["obstacles"] = [[[x * k, y * k] for x, y in p] for p in d["obstacles"]]
    for region in [d["workspace"], d["start"], *d["goals"].values()]:
        region["x"] = [v * k for v in region["x"]]
        region["y"] = [v * k for v in region["y"]]
    d["workspace"]["angular_weight"] *= k
    d["physics"]["speed"] = k
    path = tmp_path / "peg_in_metres.yaml"
    path.write_text(yaml.safe_dump(d))
    s = cmdp.Scene(str(path))
    assert s.units["length"] == "m" and s.units["scale_from"] == "body"
    assert s.units["scale"] == pytest.approx(0.01)
    assert s.units["speed"] == pytest.approx(0.01) and s.units["angular_speed"] == pytest.approx(1.0)
    assert s.units["dt_s"] == pytest.approx(0.1) and s.dt == pytest.approx(0.1)
    # Scene arrays are planner units: the same numbers as the original's.
    original = cmdp.Scene("peg_in_hole")
    assert np.allclose(s.goals[0]["lo"], original.goals[0]["lo"], atol=1e-12)
