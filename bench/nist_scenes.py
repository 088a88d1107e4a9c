#!/usr/bin/env python3
"""The NIST Assembly Task Board's pegs as SE3 scenes in metres (issue 31 item 3): 8, 12 and 16 mm round
pegs into 8.1, 12.2 and 16.5 mm holes (0.05, 0.1 and 0.25 mm of play per side), a 12 mm square peg and a
10 x 4 mm connector-like rectangular peg with 0.1 mm per side (the connector's turn about its axis to
find: it starts turned up to 17 degrees); each peg two of its widths long, the start within +-10 mm of
the hole's axis and 3 degrees of tilt, the paper's relative noise.

    python3 bench/nist_scenes.py OUT_DIR      # writes OUT_DIR/nist_{round_8,round_12,round_16,square_12,connector_10x4}.yaml
    build/cmdp run --scene OUT_DIR/nist_round_16.yaml --method composite --trials 200

Figures: docs/se3.md, "Metric scenes".
"""
import math
import os
import sys

def scene(name, D, H, desc):
    """The scene's YAML text: a peg of diameter D into a hole of diameter H (metres)."""
    # metres; peg: 16-gon prism of circumradius D/2, length L = 2 D, grasped at its top face
    L = 2 * D; r = D / 2; a = H / 2             # hole apothem = H/2: a cylinder of D has (H-D)/2 of play
    p = (H - D) / 2
    n = 16; Rh = a / math.cos(math.pi / n); Rout = 0.040
    depth = L; floor = 0.2 * L
    lines = []
    for k in range(n):
        t0 = (k - 0.5) * 2 * math.pi / n; t1 = (k + 0.5) * 2 * math.pi / n
        pts = []
        for t in (t0, t1):
            for R in (Rh, Rout / math.cos(math.pi / n)):
                for z in (-depth - floor, 0.0):
                    pts.append(f"[{R*math.cos(t):.7f}, {R*math.sin(t):.7f}, {z:.5f}]")
        lines.append("  - hull: [" + ", ".join(pts) + "]")
    f = a + 0.001
    lines.append(f"  - box: {{min: [{-f:.5f}, {-f:.5f}, {-depth-floor:.5f}], max: [{f:.5f}, {f:.5f}, {-depth:.5f}]}}   # floor of the hole")
    return f"""# NIST Assembly Task Board round peg (issue 31 item 3), in metres: a {D*1000:g} mm peg (a 16-sided prism of
# circumradius {r*1000:g} mm, {L*1000:g} mm long, grasped at the centre of its top face) into a {H*1000:g} mm hole
# {depth*1000:g} mm deep: {p*1000:g} mm of play per side ({100*p/D:.2g}% of the diameter). The plate is sixteen convex
# sectors round the hole's 16-gon (apothem {a*1000:g} mm) and a floor. The start: the tip 5-15 mm above the plate,
# within +-10 mm of the hole's axis in x and y, tilted up to 3 degrees (IndustReal's plug offsets).
""" + head(name, desc, p, f"prism: {{sides: 16, radius: {r:g}, z: [{-L:g}, 0.0]}}") + "\n".join(lines) + "\n" + tail(L, D, 0.3, 0.3)


def head(name, desc, p, body):
    """The scene's text from its name to its obstacles' key: one body solid, the play p per side."""
    return f"""# Moved at one peg length per second (a unit command), planned every 0.1 s; the paper's relative noise.
name: {name}
description: "{desc}"
space: se3
units: m
clearance: {p:g}
body:
  - {body}
obstacles:
"""


def tail(L, D, turn, rz):
    """Workspace, goal, start, physics, noise, task and plan block of a peg L long and D wide whose start
    is turned up to `turn` about its axis, in a workspace turned up to `rz`."""
    xy = 0.013; zs = (L + 0.005, L + 0.015)
    g = 0.25 * D
    return f"""workspace:
  x: [{-xy}, {xy}]
  y: [{-xy}, {xy}]
  z: [{-0.1*L:.5f}, {L+0.02:.5f}]
  rx: [-0.25, 0.25]
  ry: [-0.25, 0.25]
  rz: [{-rz:g}, {rz:g}]
  angular_weight: {L:g}   # the tip is one peg length from the pivot
goals:
  # The tip at least a fifth of the peg's length into the hole (only an inserted peg is that low).
  inserted: {{x: [{-g:g}, {g:g}], y: [{-g:g}, {g:g}], z: [{-0.1*L:.5f}, {0.8*L:.5f}], rx: [-0.1, 0.1], ry: [-0.1, 0.1], rz: [-0.3, 0.3]}}
start: {{name: above_hole, x: [-0.010, 0.010], y: [-0.010, 0.010], z: [{zs[0]:.5f}, {zs[1]:.5f}], rx: [-0.052, 0.052], ry: [-0.052, 0.052], rz: [{-turn:g}, {turn:g}]}}
physics: {{friction: 0.5, dt: 0.1, speed: {L:g}, substeps: 5}}
noise: {{model: gaussian, sigma: 0.167}}
task: {{gamma: 0.98, step_budget: 40}}
plan: {{composite: {{samples: 500, samples_per_action: 4, refine_rounds: 4}}}}
"""


def box_scene(name, wx, wy, p, desc, turn):
    """A wx x wy rectangular peg (metres) into a hole with p of play per side, the plate four boxes and a floor."""
    D = max(wx, wy); L = 2 * D; hx = wx / 2 + p; hy = wy / 2 + p
    depth = L; floor = 0.2 * L; R = 0.040
    b = lambda lo, hi: "  - box: {min: [" + ", ".join(f"{v:.6f}" for v in lo) + "], max: [" + ", ".join(f"{v:.6f}" for v in hi) + "]}"
    bottom = -depth - floor
    plate = [b((hx, -R, bottom), (R, R, 0)), b((-R, -R, bottom), (-hx, R, 0)),
             b((-hx, hy, bottom), (hx, R, 0)), b((-hx, -R, bottom), (hx, -hy, 0)),
             b((-hx, -hy, bottom), (hx, hy, -depth)) + "   # floor of the hole"]
    return f"""# NIST Assembly Task Board style {wx*1000:g} x {wy*1000:g} mm peg (issue 31 item 3), in metres: {L*1000:g} mm long,
# grasped at the centre of its top face, into a {2*hx*1000:g} x {2*hy*1000:g} mm hole {depth*1000:g} mm deep: {p*1000:g} mm of
# play per side ({100*p/min(wx, wy):.2g}% of its smaller side). The start: the tip 5-15 mm above the plate, within
# +-10 mm of the hole's axis in x and y, tilted up to 3 degrees and turned about its axis up to {math.degrees(turn):.0f} degrees.
""" + head(name, desc, p, f"box: {{min: [{-wx/2:g}, {-wy/2:g}, {-L:g}], max: [{wx/2:g}, {wy/2:g}, 0.0]}}") + "\n".join(plate) + "\n" + tail(L, D, turn, turn + 0.1)


out = sys.argv[1] if len(sys.argv) > 1 else "."
os.makedirs(out, exist_ok=True)
for name, D, H in (("nist_round_8", 0.008, 0.0081), ("nist_round_12", 0.012, 0.0122), ("nist_round_16", 0.016, 0.0165)):
    open(os.path.join(out, f"{name}.yaml"), "w").write(scene(name, D, H, f"NIST task board: a {D*1000:g} mm round peg into a {H*1000:g} mm hole ({(H-D)/2*1000:g} mm per side), in metres"))
open(os.path.join(out, "nist_square_12.yaml"), "w").write(
    box_scene("nist_square_12", 0.012, 0.012, 0.0001, "a 12 mm square peg into a 12.2 mm square hole (0.1 mm per side), in metres", 0.3))
open(os.path.join(out, "nist_connector_10x4.yaml"), "w").write(
    box_scene("nist_connector_10x4", 0.010, 0.004, 0.0001,
              "a 10 x 4 mm connector-like peg into a 10.2 x 4.2 mm slot (0.1 mm per side), turned up to 17 degrees at the start, in metres", 0.3))
