#!/usr/bin/env python3
"""The scenes the defaults are judged on (issue 32 item 4): written apart from the built-in ones,
SE2 and SE3, and planned at the defaults only -- no sizes on the command line, no plan block.

  bench/suite.py write DIR [--group clearance]   writes the scenes (DIR/NAME.yaml)
  bench/suite.py run DIR [--group clearance] [--only A,B] [--trials N] [--cmdp PATH]
                                      writes them, plans and evaluates each (composite, then the
                                      waypoint controller), keeps each run's JSON in DIR/NAME.json
                                      (a scene whose JSON is there is not run again) and prints one
                                      markdown table: success with its 95% interval, steps, plan
                                      time, states, and what the sizing chose.

--group clearance: instead of the suite, the success-versus-clearance curve's scenes (issue 31 item
4): peg_in_hole_3d's square peg with 5%, 2%, 1%, 0.5% and 0.25% of its width as play per side (the
hole's true play; `clearance:` says it, so the engine's skins follow it). `run` then also writes
DIR/curve.csv (a row per scene run and controller, x = play_percent) for the picture:
  build/cmdp plot-curves DIR/curve.csv --x play_percent --log-x -o curve.png

Every scene keeps the built-in peg_in_hole's physics, noise and task (friction 0.5, dt 0.1, five
substeps, sigma 0.167, gamma 0.98) and says its shape in its description.
"""
import json
import math
import os
import subprocess
import sys

COMMON = """physics: {friction: 0.5, dt: 0.1, substeps: 5}
noise: {model: gaussian, sigma: 0.167}
"""


def fmt(v):
    return f"{v:.4f}".rstrip("0").rstrip(".") if isinstance(v, float) else str(v)


def pts(points):
    return "[" + ", ".join("[" + ", ".join(fmt(float(c)) for c in p) + "]" for p in points) + "]"


# ---------------------------------------------------------------------------------------------- SE2
# Box2D's skins: a hole 0.005 wider than the peg plus twice the play (as peg_in_hole's 0.555).
def se2_slot(cx, half, depth, chamfer=0.0):
    """A surface at y = 0 with a slot of half-width `half` centred at cx, `depth` deep."""
    bottom = -depth - 0.2
    left = [[-2.6, bottom], [cx - half, bottom], [cx - half, -chamfer], [cx - half - chamfer, 0], [-2.6, 0]]
    right = [[cx + half, bottom], [2.6, bottom], [2.6, 0], [cx + half + chamfer, 0], [cx + half, -chamfer]]
    if chamfer == 0:
        left = [[-2.6, bottom], [cx - half, bottom], [cx - half, 0], [-2.6, 0]]
        right = [[cx + half, bottom], [2.6, bottom], [2.6, 0], [cx + half, 0]]
    floor = [[cx - half, bottom], [cx + half, bottom], [cx + half, -depth], [cx - half, -depth]]
    return [left, right, floor]


def se2_scene(name, description, body, obstacles, goals, start, workspace_y=(-0.1, 2.8), weight=1.0, budget=40):
    lines = [f"name: {name}", f"description: {json.dumps(description)}", "body:"]
    lines += [f"  - {pts(p)}" for p in body]
    lines += ["obstacles:"] + [f"  - {pts(p)}" for p in obstacles]
    lines += ["workspace:", "  x: [-1.7, 1.7]", f"  y: [{fmt(workspace_y[0])}, {fmt(workspace_y[1])}]",
              "  theta: [-0.5, 0.5]", f"  angular_weight: {fmt(weight)}", "goals:"]
    lines += [f"  {g}" for g in goals]
    lines += [f"start: {start}", COMMON.rstrip(), f"task: {{gamma: 0.98, step_budget: {budget}}}"]
    return "\n".join(lines) + "\n"


def rect(x0, y0, x1, y1):
    return [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]


def peg_goal(cx, length, depth, at_least, name="inserted", half=0.1, theta=0.2):
    return f"{name}: {{x: [{fmt(cx - half)}, {fmt(cx + half)}], y: [{fmt(length - depth - 0.1)}, {fmt(length - at_least)}], " \
           f"theta: [-{fmt(theta)}, {fmt(theta)}]}}"


SE2_START = "{name: above_surface, x: [-1.5, 1.5], y: [2.0, 2.6], theta: [-0.3, 0.3]}"


def se2_scenes():
    out = {}
    play = 0.025
    # A wide, short rectangular peg: 0.8 x 0.6, 3% of its width per side.
    w, L = 0.8, 0.6
    out["se2_rect_wide"] = se2_scene(
        "se2_rect_wide", "a 0.8 wide, 0.6 long peg grasped at its top into a 0.855 wide, 0.6 deep hole",
        [rect(-w / 2, -L, w / 2, 0)], se2_slot(0, w / 2 + play + 0.0025, 0.6), [peg_goal(0, L, 0.6, 0.2)],
        SE2_START, weight=L)
    # The square peg at 1% of its width per side (0.005).
    w, L = 0.5, 1.0
    out["se2_tight_1pct"] = se2_scene(
        "se2_tight_1pct", "a 0.5 x 1.0 peg into a hole with 0.005 of play per side (1% of its width)",
        [rect(-w / 2, -L, w / 2, 0)], se2_slot(0, w / 2 + 0.005 + 0.0025, 1.0), [peg_goal(0, L, 1.0, 0.2)], SE2_START)
    # A chamfered mouth (0.1 x 0.1 at 45 degrees).
    out["se2_chamfer"] = se2_scene(
        "se2_chamfer", "peg_in_hole's peg and hole with a 0.1 chamfer at 45 degrees on both edges of the mouth",
        [rect(-w / 2, -L, w / 2, 0)], se2_slot(0, w / 2 + play + 0.0025, 1.0, chamfer=0.1),
        [peg_goal(0, L, 1.0, 0.2)], SE2_START)
    # A deep hole: a 1.6 long peg at least 0.7 into a 1.5 deep hole.
    L, D = 1.6, 1.5
    out["se2_deep"] = se2_scene(
        "se2_deep", "a 0.5 x 1.6 peg at least 0.7 into a 0.555 wide, 1.5 deep hole",
        [rect(-w / 2, -L, w / 2, 0)], se2_slot(0, w / 2 + play + 0.0025, D), [peg_goal(0, L, D, 0.7)],
        "{name: above_surface, x: [-1.5, 1.5], y: [2.6, 3.2], theta: [-0.3, 0.3]}", workspace_y=(-0.1, 3.4),
        weight=L, budget=60)
    # The hole off the origin, the start region beside it (over the other side of the surface).
    L = 1.0
    out["se2_hole_beside_start"] = se2_scene(
        "se2_hole_beside_start", "peg_in_hole's hole at x = 1.0, the start region over x in [-1.5, -0.3]",
        [rect(-w / 2, -L, w / 2, 0)], se2_slot(1.0, w / 2 + play + 0.0025, 1.0), [peg_goal(1.0, L, 1.0, 0.2)],
        "{name: beside, x: [-1.5, -0.3], y: [2.0, 2.6], theta: [-0.3, 0.3]}")
    # Two holes: either will do.
    h = w / 2 + play + 0.0025
    two = [rect(-2.6, -1.2, -0.8 - h, 0), rect(-0.8 + h, -1.2, 0.8 - h, 0), rect(0.8 + h, -1.2, 2.6, 0),
           rect(-0.8 - h, -1.2, -0.8 + h, -1.0), rect(0.8 - h, -1.2, 0.8 + h, -1.0)]
    out["se2_two_holes"] = se2_scene(
        "se2_two_holes", "peg_in_hole's peg and two of its holes, at x = -0.8 and 0.8: either is the goal",
        [rect(-w / 2, -L, w / 2, 0)], two, [peg_goal(-0.8, L, 1.0, 0.2, "left"), peg_goal(0.8, L, 1.0, 0.2, "right")],
        SE2_START)
    # A T-shaped part: a 0.5 x 0.8 stem under a 1.0 x 0.2 head; the head stops on the surface.
    out["se2_t_peg"] = se2_scene(
        "se2_t_peg", "a T: a 0.5 wide, 0.8 long stem under a 1.0 x 0.2 head, the stem into peg_in_hole's hole",
        [rect(-0.25, -1.0, 0.25, -0.2), rect(-0.5, -0.2, 0.5, 0)], se2_slot(0, w / 2 + play + 0.0025, 1.0),
        ["inserted: {x: [-0.1, 0.1], y: [0.15, 0.6], theta: [-0.2, 0.2]}"], SE2_START)
    # Grasped off its axis: the pivot 0.2 to the left of the peg's centre line.
    out["se2_offaxis_grasp"] = se2_scene(
        "se2_offaxis_grasp", "peg_in_hole's peg grasped 0.2 left of its centre line (the pivot at its top)",
        [rect(-0.05, -L, 0.45, 0)], se2_slot(0, w / 2 + play + 0.0025, 1.0), [peg_goal(-0.2, L, 1.0, 0.2)],
        SE2_START)
    # Horizontal insertion into a wall: the peg points along -x, the hole goes into the wall at x < 0.
    hh = w / 2 + play + 0.0025
    wall = [rect(-1.2, hh, 0, 2.6), rect(-1.2, -2.6, 0, -hh), rect(-1.2, -hh, -1.0, hh)]
    out["se2_wall"] = se2_scene(
        "se2_wall", "peg_in_hole turned on its side: a 1.0 x 0.5 peg pointing along -x into a hole in a wall",
        [rect(-L, -w / 2, 0, w / 2)], wall, ["inserted: {x: [-0.1, 0.8], y: [-0.1, 0.1], theta: [-0.2, 0.2]}"],
        "{name: before_the_wall, x: [2.0, 2.6], y: [-1.5, 1.5], theta: [-0.3, 0.3]}", workspace_y=(-1.7, 1.7))
    # (the wall's workspace: x from -0.1 to 2.8 -- set below)
    out["se2_wall"] = out["se2_wall"].replace("  x: [-1.7, 1.7]", "  x: [-0.1, 2.8]")
    return out


# ---------------------------------------------------------------------------------------------- SE3
SE3_WORKSPACE = """workspace:
  x: [-1.7, 1.7]
  y: [-1.7, 1.7]
  z: [-0.1, {ztop}]
  rx: [-0.5, 0.5]
  ry: [-0.5, 0.5]
  rz: [-0.5, 0.5]
  angular_weight: {weight}
"""


def box(lo, hi):
    return f"box: {{min: {pts([lo])[1:-1]}, max: {pts([hi])[1:-1]}}}"


def se3_plate(cx, cy, hx, hy, depth):
    """A plate at z in [-depth - 0.2, 0] with a rectangular hole (half sizes hx, hy) at (cx, cy)."""
    b = -depth - 0.2
    return [box([cx + hx, -2.6, b], [2.6, 2.6, 0]), box([-2.6, -2.6, b], [cx - hx, 2.6, 0]),
            box([cx - hx, cy + hy, b], [cx + hx, 2.6, 0]), box([cx - hx, -2.6, b], [cx + hx, cy - hy, 0]),
            box([cx - hx, cy - hy, b], [cx + hx, cy + hy, -depth])]


def se3_scene(name, description, body, obstacles, goal, start, ztop=2.8, weight=1.0, budget=40, workspace=None):
    lines = [f"name: {name}", f"description: {json.dumps(description)}", "space: se3", "body:"]
    lines += [f"  - {b}" for b in body] + ["obstacles:"] + [f"  - {o}" for o in obstacles]
    lines.append((workspace or SE3_WORKSPACE.format(ztop=fmt(ztop), weight=fmt(weight))).rstrip())
    lines += ["goals:", f"  inserted: {goal}", f"start: {start}", COMMON.rstrip(),
              f"task: {{gamma: 0.98, step_budget: {budget}}}"]
    return "\n".join(lines) + "\n"


SE3_START = "{name: above_surface, x: [-1.5, 1.5], y: [-1.5, 1.5], z: [2.0, 2.6], rx: [-0.3, 0.3], ry: [-0.3, 0.3], rz: [-0.3, 0.3]}"


def se3_goal(cx=0.0, cy=0.0, z=(-0.1, 0.8), rz=0.1):
    return f"{{x: [{fmt(cx - 0.05)}, {fmt(cx + 0.05)}], y: [{fmt(cy - 0.05)}, {fmt(cy + 0.05)}], " \
           f"z: [{fmt(z[0])}, {fmt(z[1])}], rx: [-0.06, 0.06], ry: [-0.06, 0.06], rz: [-{fmt(rz)}, {fmt(rz)}]}}"


def se3_scenes():
    out = {}
    skin = 0.002  # Bullet's 0.001 per shape, as peg_in_hole_3d's 0.277 for a 0.25 half-width and 0.025 of play
    # A rectangular peg 0.6 x 0.3 x 1.0 with 0.025 of play (4% of its width per side).
    out["se3_rect"] = se3_scene(
        "se3_rect", "a 0.6 x 0.3 x 1.0 rectangular peg grasped at its top into a hole with 0.025 of play per side",
        [box([-0.3, -0.15, -1.0], [0.3, 0.15, 0])], se3_plate(0, 0, 0.3 + 0.025 + skin, 0.15 + 0.025 + skin, 1.0),
        se3_goal(), SE3_START)
    # The square peg at 2% of its width per side (0.01).
    out["se3_tight_2pct"] = se3_scene(
        "se3_tight_2pct", "peg_in_hole_3d's 0.5 x 0.5 x 1.0 peg into a hole with 0.01 of play per side (2%)",
        [box([-0.25, -0.25, -1.0], [0.25, 0.25, 0])], se3_plate(0, 0, 0.25 + 0.01 + skin, 0.25 + 0.01 + skin, 1.0),
        se3_goal(), SE3_START)
    # The hole off the origin, at (0.9, -0.6); the start region over the other corner of the plate.
    out["se3_hole_beside_start"] = se3_scene(
        "se3_hole_beside_start", "peg_in_hole_3d with its hole at (0.9, -0.6) and the start region over x < -0.3, y > 0.3",
        [box([-0.25, -0.25, -1.0], [0.25, 0.25, 0])], se3_plate(0.9, -0.6, 0.277, 0.277, 1.0), se3_goal(0.9, -0.6),
        "{name: beside, x: [-1.5, -0.3], y: [0.3, 1.5], z: [2.0, 2.6], rx: [-0.3, 0.3], ry: [-0.3, 0.3], rz: [-0.3, 0.3]}")
    # A hexagonal peg (radius 0.28) into a hexagonal hole with 0.025 of play across its flats: the plate
    # as six convex pieces, one per edge of the hole, as round_peg_3d's.
    r = 0.28
    apothem = r * math.cos(math.pi / 6) + 0.025 + skin
    R = apothem / math.cos(math.pi / 6)
    far = 3.7
    pieces = []
    for i in range(6):
        a0, a1 = i * math.pi / 3, (i + 1) * math.pi / 3
        ring = [(R * math.cos(a0), R * math.sin(a0)), (R * math.cos(a1), R * math.sin(a1)),
                (far * math.cos(a0), far * math.sin(a0)), (far * math.cos(a1), far * math.sin(a1))]
        pieces.append("hull: " + pts([[x, y, z] for (x, y) in ring for z in (-1.2, 0.0)]))
    pieces.append(box([-0.35, -0.35, -1.2], [0.35, 0.35, -1.0]))
    out["se3_hex"] = se3_scene(
        "se3_hex", "a hexagonal peg (radius 0.28, 1.0 long) into a hexagonal hole with 0.025 of play across its flats",
        ["prism: {sides: 6, radius: 0.28, z: [-1.0, 0.0]}"], pieces, se3_goal(), SE3_START)
    # Horizontal insertion into a wall: the peg points along -x.
    h = 0.277
    wall = [box([-1.2, h, -2.6], [0, 2.6, 2.6]), box([-1.2, -2.6, -2.6], [0, -h, 2.6]),
            box([-1.2, -h, h], [0, h, 2.6]), box([-1.2, -h, -2.6], [0, h, -h]), box([-1.2, -h, -h], [-1.0, h, h])]
    ws = """workspace:
  x: [-0.1, 2.8]
  y: [-1.7, 1.7]
  z: [-1.7, 1.7]
  rx: [-0.5, 0.5]
  ry: [-0.5, 0.5]
  rz: [-0.5, 0.5]
  angular_weight: 1
"""
    out["se3_wall"] = se3_scene(
        "se3_wall", "peg_in_hole_3d on its side: the peg points along -x into a square hole in a wall",
        [box([-1.0, -0.25, -0.25], [0, 0.25, 0.25])], wall,
        "{x: [-0.1, 0.8], y: [-0.05, 0.05], z: [-0.05, 0.05], rx: [-0.1, 0.1], ry: [-0.06, 0.06], rz: [-0.06, 0.06]}",
        "{name: before_the_wall, x: [2.0, 2.6], y: [-1.5, 1.5], z: [-1.5, 1.5], rx: [-0.3, 0.3], ry: [-0.3, 0.3], rz: [-0.3, 0.3]}",
        workspace=ws)
    return out


CLEARANCE_SHARES = {"se3_square_" + label: share for label, share in
                    (("5pct", 0.05), ("2pct", 0.02), ("1pct", 0.01), ("0.5pct", 0.005), ("0.25pct", 0.0025))}


def clearance_scenes():
    out = {}
    for name, share in CLEARANCE_SHARES.items():
        play = 0.5 * share
        out[name] = se3_scene(
            name, f"peg_in_hole_3d's 0.5 x 0.5 x 1.0 peg into a hole with {fmt(play)} of play per side ({share:.2%})",
            [box([-0.25, -0.25, -1.0], [0.25, 0.25, 0])], se3_plate(0, 0, 0.25 + play, 0.25 + play, 1.0),
            se3_goal(), SE3_START).replace("task:", f"clearance: {fmt(play)}\ntask:")
    return out


def all_scenes(group="suite"):
    return clearance_scenes() if group == "clearance" else {**se2_scenes(), **se3_scenes()}


def write(directory, group="suite"):
    os.makedirs(directory, exist_ok=True)
    paths = {}
    for name, text in all_scenes(group).items():
        path = os.path.join(directory, name + ".yaml")
        with open(path, "w") as f:
            f.write(f"# bench/suite.py: {name} (planned at the defaults: no plan block)\n" + text)
        paths[name] = path
    return paths


def run_json(cmdp, args):
    r = subprocess.run([cmdp, *args, "--json", "--quiet"], capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"cmdp {' '.join(args)} exited {r.returncode}: {r.stderr}")
    return json.loads(r.stdout)


def pct(ev):
    lo, hi = ev["success_ci95"]
    return f"{100 * ev['success_rate']:.1f}% ({100 * lo:.1f}-{100 * hi:.1f})"


def main(argv):
    if len(argv) < 3 or argv[1] not in ("write", "run"):
        raise SystemExit(__doc__)
    directory = argv[2]
    opts = dict(zip(argv[3::2], argv[4::2]))
    paths = write(directory, opts.get("--group", "suite"))
    if argv[1] == "write":
        print("\n".join(paths.values()))
        return
    cmdp = opts.get("--cmdp", "build/cmdp")
    trials = opts.get("--trials", "500")
    only = opts["--only"].split(",") if "--only" in opts else list(paths)
    rows, curve = [], []
    for name in only:
        out = os.path.join(directory, name + ".json")
        if not os.path.exists(out):
            plan = run_json(cmdp, ["run", "--scene", paths[name], "--method", "composite", "--trials", trials])
            wp = run_json(cmdp, ["run", "--scene", paths[name], "--method", "waypoint", "--trials", trials])
            with open(out + ".tmp", "w") as f:
                json.dump({"composite": plan, "waypoint": wp}, f)
            os.replace(out + ".tmp", out)
        with open(out) as f:
            j = json.load(f)
        c, ev = j["composite"], j["composite"]["evaluation"]
        z = c["composite"].get("sizing", {})
        sizing = (f"{z['rounds']} round{'s' if z['rounds'] != 1 else ''}, {z['stopped']}; own estimate "
                  f"{z['successes']}/{z['trials']}" if z else "-")
        rows.append(f"| {name} | {pct(ev)} | {ev['mean_steps'] if ev['mean_steps'] is not None else float('nan'):.2f} | "
                    f"{c['timing']['plan_s']:.1f} s | {c['num_states']} | {sizing} | {pct(j['waypoint']['evaluation'])} |"
                    + (" warned |" if c["warnings"] else " |"))
        print(rows[-1], flush=True)
        share = CLEARANCE_SHARES.get(name)
        if share is not None:
            for label, e in (("composite (defaults)", ev), ("waypoint controller", j["waypoint"]["evaluation"])):
                curve.append(f"\"{label}\",{100 * share:g},{e['trials']},{e['successes']},{e['success_rate']},"
                             f"{e['success_ci95'][0]:.6f},{e['success_ci95'][1]:.6f}")
    if curve:
        with open(os.path.join(directory, "curve.csv"), "w") as f:
            f.write("controller,play_percent,trials,successes,success_rate,ci_lo,ci_hi\n" + "\n".join(curve) + "\n")
    print("\n| scene | composite (95% CI) | steps | plan | states | sizing | waypoint (95% CI) | |")
    print("|---|---|---|---|---|---|---|---|")
    print("\n".join(rows))


if __name__ == "__main__":
    main(sys.argv)
