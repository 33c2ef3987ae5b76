#!/usr/bin/env python3
"""How a flight ends and how it passes the cylinders (issue 14's diagnostics).

  landing_lines.py landing SCENE_YAML PATH_CSV...
      one line per path.csv: where its last state is against the landing
      square's centre line, e (the goal's distance from the line of flight)
      and w (the square's half-width across it), and the centring share
      1 - e / w of reward_terms::landing_centring.
  landing_lines.py passes SCENE_YAML TRACKING_CSV...
      one line per eval tracking.csv: how near its reference path passes
      each cylinder it comes within 1.5 m of (surface distance) and the goal.

SCENE_YAML is the output of `uavbench scene show NAME`.
"""
import csv
import math
import re
import sys


def read_scene(path):
    text = open(path).read()
    goal = re.search(r"^goal: \{x: ([^,]+), y: ([^}]+)\}", text, re.M)
    landing = re.search(r"^landing: \{lx: ([^,]+), ly: ([^}]+)\}", text, re.M)
    obstacles = [tuple(float(v) for v in m.groups())
                 for m in re.finditer(r"- \{x: ([^,]+), y: ([^,]+), radius: ([^}]+)\}", text)]
    if not goal or not landing:
        sys.exit(f"landing_lines.py: {path}: no goal or landing line (expected `uavbench scene show` output)")
    return (float(goal[1]), float(goal[2])), (float(landing[1]), float(landing[2])), obstacles


def landing(scene, paths):
    (gx, gy), (lx, ly), _ = scene
    for p in paths:
        last = list(csv.DictReader(open(p)))[-1]
        x, y, psi = float(last["x"]) - gx, float(last["y"]) - gy, float(last["psi"])
        e = abs(-math.sin(psi) * x + math.cos(psi) * y)
        w = lx * abs(math.sin(psi)) + ly * abs(math.cos(psi))
        inside = abs(x) <= lx and abs(y) <= ly
        print(f"{p}: {'in the square' if inside else 'outside the square'}, "
              f"e {100 * e:.1f} cm, w {100 * w:.1f} cm, share {max(0.0, 1 - e / w):.2f}")


def passes(scene, trackings):
    (gx, gy), _, obstacles = scene
    for p in trackings:
        points = [(float(r["x_ref"]), float(r["y_ref"])) for r in csv.DictReader(open(p))]
        near = []
        for ox, oy, radius in obstacles:
            d = min(math.hypot(x - ox, y - oy) for x, y in points) - radius
            if d < 1.5:
                near.append(f"({ox:g}, {oy:g}) {d:.2f} m")
        to_goal = min(math.hypot(x - gx, y - gy) for x, y in points)
        print(f"{p}: nearest the goal {to_goal:.2f} m; cylinders {', '.join(near)}")


if __name__ == "__main__":
    if len(sys.argv) < 4 or sys.argv[1] not in ("landing", "passes"):
        sys.exit(__doc__)
    scene = read_scene(sys.argv[2])
    (landing if sys.argv[1] == "landing" else passes)(scene, sys.argv[3:])
