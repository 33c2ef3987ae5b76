#!/usr/bin/env python3
"""For each learner cell of a suite scene: how hard its final path turns
against what the hexarotor's tilt cap holds, beside the tracked vehicle's
tilt-limited share of control ticks. A steady turn at speed v1 needs
tan(tilt) = v1 psi_dot / g, so the default 60 degree cap holds
psi_dot <= g tan(60 deg) / v1.

Usage: scripts/turn-rates.py SUITE_DIR SCENE V1
  e.g. scripts/turn-rates.py results/paper env2a 8
"""
import csv
import json
import math
import pathlib
import sys

if len(sys.argv) != 4:
    sys.exit(__doc__)
root, scene, v1 = pathlib.Path(sys.argv[1]), sys.argv[2], float(sys.argv[3])
held = 9.81 * math.tan(math.radians(60.0)) / v1
print(f"{scene}: the 60 deg tilt cap holds turns up to {held:.2f} rad/s at {v1:g} m/s")
print("cell,max_abs_psi_dot,share_of_steps_above_cap,tilt_limited_share_of_ticks")
for cell in sorted(root.glob(f"cells/*/{scene}/seed-*/cell.json")):
    path, summary = cell.parent / "train" / "path.csv", cell.parent / "eval" / "summary.json"
    if not path.exists() or not summary.exists():
        continue
    rates = [abs(float(row["psi_dot"])) for row in csv.DictReader(path.open())]
    tilt = json.loads(summary.read_text()).get("track_tilt_limited_fraction", float("nan"))
    above = sum(rate > held for rate in rates) / len(rates)
    print(f"{cell.parent.relative_to(root / 'cells')},{max(rates):.2f},{above:.2f},{tilt:.2f}")
