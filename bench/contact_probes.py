#!/usr/bin/env python3
"""Bullet's contact at a scene's own clearance (issue 31 item 5): three noise-free probes of the peg in
its hole, every step through the engine (`cmdp simulate --engine-only --sigma 0`), in the scene's units.

  floor  the peg 2 mm (an eighth of its length) above the hole's floor, pressed straight down;
  wall   the peg's tip three eighths of its length into the hole, pushed sideways (+x) into the wall;
  slide  the same, pressed into the wall at 45 degrees, downwards (Coulomb: it slides down the wall at
         sin 45 - mu cos 45 = 0.354 of the command at mu 0.5).

For each: the deepest penetration of the true shapes over four steps (the engine's clearance plus both
skins of c / 20, negated) as a share of the clearance c, and for `slide` the speed down the wall as a
share of Coulomb's.

    python3 bench/contact_probes.py SCENE.yaml [...] [--cmdp build/cmdp]
"""
import json
import math
import subprocess
import sys


def simulate(cmdp, scene, pose, command, steps=4):
    r = subprocess.run([cmdp, "simulate", "--scene", scene, "--engine-only", "--sigma", "0", "--json",
                        "--pose", ",".join(map(str, pose)), "--command", ",".join(map(str, command)),
                        "--steps", str(steps)], capture_output=True, text=True, check=True)
    return json.loads(r.stdout)


def main(argv):
    cmdp = "build/cmdp"
    if "--cmdp" in argv:
        cmdp = argv[argv.index("--cmdp") + 1]
        del argv[argv.index("--cmdp"):argv.index("--cmdp") + 2]
    print("| scene | clearance c | floor: penetration / c | wall: penetration / c | slide: penetration / c | slide: speed / Coulomb's |")
    print("|---|---|---|---|---|---|")
    for scene in argv[1:]:
        units = simulate(cmdp, scene, (0, 0, 0, 0, 0, 0), (0, 0, -1, 0, 0, 0), 0)["units"]
        c, L = units["clearance"], units["speed"] * 1.0  # one peg length per second in these scenes
        step = units["speed"] * units["dt_s"]
        # Both skins: c / 20 each where c is under 0.02 of the scale (bullet_def_for), else 0.001 each.
        skins = c / 10 if c < 0.02 * units["scale"] else 0.002 * units["scale"]
        rows = []
        for name, z, cmd in (("floor", L / 8, (0, 0, -1)), ("wall", 5 * L / 8, (1, 0, 0)),
                             ("slide", 5 * L / 8, (math.sqrt(0.5), 0, -math.sqrt(0.5)))):
            s = simulate(cmdp, scene, (0, 0, z, 0, 0, 0), (*cmd, 0, 0, 0))["steps"]
            pen = max(0.0, max(-(p["clearance"] + skins) for p in s[1:]))
            rows.append(f"{100 * pen / c:.1f}%")
            if name == "slide":
                speed = (s[2]["z"] - s[4]["z"]) / 2 / step
                coulomb = math.sin(math.pi / 4) - 0.5 * math.cos(math.pi / 4)
                rows.append(f"{speed / coulomb:.4f}")
        print(f"| {scene.rsplit('/', 1)[-1].removesuffix('.yaml')} | {c * 1000:g} mm | " + " | ".join(rows) + " |")


if __name__ == "__main__":
    main(sys.argv)
