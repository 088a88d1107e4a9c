#!/usr/bin/env python3
"""Close an SE3 plan's loop at 100 Hz against the simulator standing in for the robot: the pose it
measures (with the sensor's own noise) goes to the controller with its time, the decision's command is
held until the next measurement, and the statuses are printed; then a picture of the run.

    PYTHONPATH=build/python python3 examples/closed_loop_3d.py --plan plan.h5 -o closed_loop_3d.png
    PYTHONPATH=build/python python3 examples/closed_loop_3d.py --scene peg_in_hole_3d   # plans first (minutes)

The robot's frames and limits are cmdp.Controller's (docs/runtime.md): here the tool is the grasp
pivot, the base the scene's frame, and the limits a box round the workspace, the plan's own speeds
with a margin, a watchdog of three loop periods and the largest jump a period allows.
"""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import cmdp  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--plan", help="a plan file of an SE3 scene (else one is planned)")
    ap.add_argument("--scene", default="peg_in_hole_3d", help="the scene to plan without --plan")
    ap.add_argument("--samples", type=int, help="contact samples of the plan made (default: the scene's)")
    ap.add_argument("--rate", type=float, default=100.0, help="measurements per second (the plan's dt is the scene's)")
    ap.add_argument("--sensor", type=float, default=0.002, help="the measurement noise's sigma, a fraction of the scale")
    ap.add_argument("--seed", type=int, default=7, help="the robot's noise and start (not the plan's)")
    ap.add_argument("-o", "--output", default="closed_loop_3d.png")
    args = ap.parse_args()

    if args.plan:
        plan = cmdp.Plan.load(args.plan)
    else:
        params = {"samples": args.samples} if args.samples else {}
        plan = cmdp.plan(cmdp.Scene(args.scene), "composite", progress=lambda label, done, total: print(
            f"\r{label:>14}: {done}/{total}", end="", file=sys.stderr), **params)
        print(file=sys.stderr)
    scene = plan.scene
    if scene.space != "se3":
        sys.exit(f"{scene.name} is an {scene.space} scene: examples/closed_loop.py closes SE2 loops")
    units = scene.units
    scale, speed, dt_s = units["scale"], units["speed"], units["dt_s"]
    per = "" if units["length"] == "unitless" else f" {units['length']}/s"
    print(f"{plan}: dt {dt_s:g} s, a unit command {speed:g}{per} and {units['angular_speed']:g} rad/s; "
          f"the loop at {args.rate:g} Hz ({args.rate * dt_s:g} measurements per plan step)")

    # Planner units (the Simulator's) <-> the scene's (the Controller's): lengths times the scale.
    to_scene = np.array([scale] * 3 + [1.0] * 3)
    per_second = np.array([speed] * 3 + [units["angular_speed"]] * 3)  # a unit command, per second
    ws = scene.workspace
    period = 1.0 / args.rate
    limits = {
        "box": [(lo * scale - scale, hi * scale + scale) for lo, hi in zip(ws["lo"][:3], ws["hi"][:3])],
        "max_speed": 1.5 * speed,                       # a unit command moves the pivot at `speed`
        "max_angular_speed": 1.5 * units["angular_speed"] * np.sqrt(3),
        "watchdog": 3 * period,
        "max_jump": 3 * speed * period + 10 * args.sensor * scale,
    }
    controller = cmdp.Controller(plan, limits=limits)

    robot = plan.simulator()
    rng = np.random.default_rng(args.seed)
    sigma = np.array(scene.noise["sigma"])
    pose = robot.start_pose(args.seed, 0)  # planner units
    controller.reset()
    path, statuses = [pose], []
    step, command, noise = 0, np.zeros(6), np.zeros(6)
    last = None
    budget_s = (scene.step_budget + 1) * dt_s
    k = 0
    while k * period <= budget_s:
        t = k * period
        measured = pose * to_scene + np.concatenate([rng.normal(0.0, args.sensor * scale, 3),
                                                     rng.normal(0.0, args.sensor, 3)])
        d = controller.decide(measured, t=t)
        if d["status"] != last or d["step"] != step:
            if d["status"] != "acting" or d["step"] % 5 == 1:
                print(f"t = {t:6.2f} s  step {d['step']:3d}  {d['status']}{(': ' + d['reason']) if d['reason'] else ''}")
            last = d["status"]
        statuses.append(d["status"])
        if d["status"] != "acting":
            break
        if d["step"] != step:  # a new plan step: its command, and the robot's own noise for it
            step = d["step"]
            command = d["command"] / per_second
            noise = rng.normal(0.0, sigma)
        pose = robot.propagate(pose, command, noise=noise, dt=scene.dt * period / dt_s)
        path.append(pose)
        k += 1
    reached = statuses[-1] == "reached"
    print(f"{'reached the goal' if reached else 'stopped: ' + statuses[-1]} after {k} measurements, {step} plan steps")

    path = np.array(path)
    states, values = plan.states, plan.values
    fig = plt.figure(figsize=(12, 5.5))
    for i, (a, b, title) in enumerate(((0, 2, "side (x, z)"), (0, 1, "top (x, y)"))):
        ax = fig.add_subplot(1, 2, i + 1)
        dots = ax.scatter(states[:, a], states[:, b], c=values, s=2, cmap="viridis", alpha=0.5)
        for g in scene.goals:
            ax.add_patch(plt.Rectangle((g["lo"][a], g["lo"][b]), g["hi"][a] - g["lo"][a], g["hi"][b] - g["lo"][b],
                                       fill=False, ec="tab:green", lw=1.5))
        ax.plot(path[:, a], path[:, b], "-", color="tab:red", lw=1.2, label=f"the pivot, {len(path)} measurements")
        ax.plot(path[0, a], path[0, b], "o", color="tab:blue", label="start")
        ax.plot(path[-1, a], path[-1, b], "s", color="tab:red", label=statuses[-1])
        ax.set_xlabel(scene.axes[a])
        ax.set_ylabel(scene.axes[b])
        ax.set_aspect("equal")
        ax.set_title(title)
        ax.legend(loc="upper right", fontsize=8)
    fig.colorbar(dots, ax=fig.axes, shrink=0.8, label="value")
    fig.suptitle(f"{scene.name}: the plan's states by value and one run at {args.rate:g} Hz (planner units)")
    fig.savefig(args.output, dpi=110, bbox_inches="tight")
    print(f"wrote {args.output}")
    return 0 if reached else 1


if __name__ == "__main__":
    sys.exit(main())
