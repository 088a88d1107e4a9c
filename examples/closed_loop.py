#!/usr/bin/env python3
"""Plan a built-in scene, then close the loop at the plan's dt against the simulator standing in for
the robot (with its own noise, drawn here by numpy), and plot the value function with the path.

    PYTHONPATH=build/python python3 examples/closed_loop.py --scene peg_in_hole -o closed_loop.png
"""
import argparse
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402

import cmdp  # noqa: E402


def body_at(scene, pose):
    """The body's polygons placed at pose (x, y, theta)."""
    c, s = np.cos(pose[2]), np.sin(pose[2])
    turn = np.array([[c, -s], [s, c]])
    return [poly @ turn.T + pose[:2] for poly in scene.body]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scene", default="peg_in_hole", help="a built-in scene or a scene file")
    ap.add_argument("--method", default="composite", choices=["full", "composite"])
    ap.add_argument("--samples", type=int, help="sampled states (default: the method's)")
    ap.add_argument("--seed", type=int, default=7, help="the robot's noise and start (not the plan's)")
    ap.add_argument("--realtime", action="store_true", help="pace the loop at the plan's dt")
    ap.add_argument("-o", "--output", default="closed_loop.png")
    args = ap.parse_args()

    scene = cmdp.Scene(args.scene)
    params = {"samples": args.samples} if args.samples else {}
    plan = cmdp.plan(scene, args.method, progress=lambda label, done, total: print(
        f"\r{label:>14}: {done}/{total}", end="", file=sys.stderr), **params)
    print(f"\n{plan}: planned in {plan.report()['timing']['plan_s']:.1f} s", file=sys.stderr)

    robot = plan.simulator()  # the same physics; the noise is the robot's own
    sigma = np.array(scene.noise["sigma"])
    rng = np.random.default_rng(args.seed)
    controller = cmdp.Controller(plan)
    pose = robot.start_pose(args.seed, 0)
    controller.reset(pose)
    path, latencies = [pose], []
    reached = False
    tick = time.perf_counter()
    for step in range(1, scene.step_budget + 1):
        t0 = time.perf_counter()
        u = controller.act(pose)  # measured pose in, command out
        latencies.append(time.perf_counter() - t0)
        pose = robot.propagate(pose, u, noise=rng.normal(0.0, sigma))  # the robot moves for dt
        path.append(pose)
        if scene.goal_index(pose) >= 0:
            reached = True
            break
        if args.realtime:
            tick += scene.dt
            time.sleep(max(0.0, tick - time.perf_counter()))
    path = np.array(path)
    lat = np.array(latencies) * 1e3
    print(f"{'reached the goal' if reached else 'did not reach the goal'} in {len(path) - 1} steps; "
          f"act() took {np.median(lat):.3f} ms median, {lat.max():.3f} ms at most")

    fig, ax = plt.subplots(figsize=(7, 7))
    states, values, goal = plan.states, plan.values, plan.goal >= 0
    dots = ax.scatter(states[~goal, 0], states[~goal, 1], c=values[~goal], s=3, cmap="viridis")
    ax.scatter(states[goal, 0], states[goal, 1], s=3, color="tab:green", label="goal states")
    fig.colorbar(dots, ax=ax, shrink=0.8, label="value")
    for poly in scene.obstacles:
        ax.add_patch(Polygon(poly, closed=True, color="0.55"))
    for g in scene.goals:
        ax.add_patch(plt.Rectangle(g["lo"][:2], *(g["hi"] - g["lo"])[:2], fill=False, ec="tab:green", lw=1.5))
    for pose_i, colour in ((path[0], "tab:blue"), (path[-1], "tab:red")):
        for poly in body_at(scene, pose_i):
            ax.add_patch(Polygon(poly, closed=True, fill=False, ec=colour, lw=1.5))
    ax.plot(path[:, 0], path[:, 1], "-", color="tab:red", lw=1.2, label=f"closed loop, {len(path) - 1} steps")
    ws = scene.workspace  # the pivot's; the body reaches below it
    corners = np.vstack([ws["lo"][:2], ws["hi"][:2]] + [p for q in path for p in body_at(scene, q)])
    margin = 0.1
    ax.set_xlim(corners[:, 0].min() - margin, corners[:, 0].max() + margin)
    ax.set_ylim(corners[:, 1].min() - margin, corners[:, 1].max() + margin)
    ax.set_aspect("equal")
    ax.set_title(f"{scene.name}, {plan.method}: value and one closed-loop run")
    ax.legend(loc="upper right")
    fig.savefig(args.output, dpi=120, bbox_inches="tight")
    print(f"wrote {args.output}")
    return 0 if reached else 1


if __name__ == "__main__":
    sys.exit(main())
