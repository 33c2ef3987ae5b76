#!/usr/bin/env python3
"""The velocity-goal numbers of results/mujoco/README.md that the report does not print.

  velocity_goal_summary.py curve CELL_TRAIN [OTHER_CELL_TRAIN]
      from train/evals.csv: |v - v*| at fixed steps, the mean over 500 k-1 M,
      how many evaluations from 500 k on have an episode that ends early
      (mean_steps below 1000); with OTHER, the step at which OTHER first
      reaches each of this cell's errors at 200 k-500 k.
  velocity_goal_summary.py targets EVALUATION_DIR [BIN_WIDTH]
      from an evaluation's episodes.csv (`uavbench eval --episodes 50`): per
      band of targets v* (BIN_WIDTH m/s, 0.5 unless told), the per-step
      error, the episode's mean velocity less v*, and the episodes that end
      early with their lengths.
  velocity_goal_summary.py training CELL_TRAIN FROM TO [BIN_WIDTH]
      from train/curve.csv: the training episodes that end within
      [FROM, TO) environment steps, per band of targets: how many, how many
      end early (terminated), their mean length and mean velocity.

CELL_TRAIN is a cell's train/ directory, e.g.
results/mujoco/cells/sac/mujoco-ant-velocity/seed-1/train.
"""
import csv
import os
import sys

FULL_EPISODE = 1000
MARKS = [100_000, 200_000, 250_000, 300_000, 400_000, 500_000, 750_000, 1_000_000]


def rows(path, columns):
    """The rows of a CSV file that has every one of `columns`."""
    if not os.path.isfile(path):
        sys.exit(f"velocity_goal_summary.py: {path}: no such file")
    with open(path) as f:
        data = list(csv.DictReader(f))
    if not data:
        sys.exit(f"velocity_goal_summary.py: {path}: no rows")
    missing = [c for c in columns if c not in data[0]]
    if missing:
        sys.exit(f"velocity_goal_summary.py: {path}: no {', '.join(missing)} column "
                 "(not a velocity-goal run)")
    return data


def evals(train_dir):
    data = rows(os.path.join(train_dir, "evals.csv"), ["env_steps", "velocity_error", "mean_steps"])
    return [(int(r["env_steps"]), float(r["velocity_error"]), float(r["mean_steps"])) for r in data]


def first_reaching(series, error):
    return next((step for step, e, _ in series if e <= error), None)


def curve(train_dir, other_dir=None):
    series = evals(train_dir)
    at = {step: e for step, e, _ in series}
    print(f"{train_dir}: {len(series)} evaluations, last at {series[-1][0]}")
    for mark in MARKS:
        if mark in at:
            print(f"  |v - v*| at {mark // 1000:>5} k: {at[mark]:.3f}")
    late = [(e, s) for step, e, s in series if 500_000 <= step <= 1_000_000]
    if late:
        falls = sum(1 for _, s in late if s < FULL_EPISODE)
        print(f"  500 k-1 M: mean |v - v*| {sum(e for e, _ in late) / len(late):.3f}, "
              f"{falls} of {len(late)} evaluations with an episode that ends early")
    if other_dir:
        other = evals(other_dir)
        for mark in (200_000, 300_000, 400_000, 500_000):
            if mark in at:
                step = first_reaching(other, at[mark])
                where = f"at {step // 1000} k" if step is not None else "never"
                print(f"  {other_dir} first reaches {at[mark]:.3f} (this one's at {mark // 1000} k): {where}")


def by_band(data, width):
    """(label, rows) per band of `width` m/s of targets, slowest first."""
    if width <= 0:
        sys.exit(f"velocity_goal_summary.py: band width {width}: must be above 0")
    bands = {}
    for r in data:
        bands.setdefault(int(float(r["goal"]) / width), []).append(r)
    return [(f"{k * width:.2f}-{(k + 1) * width:.2f}", bands[k]) for k in sorted(bands)]


def targets(evaluation_dir, width=0.5):
    data = rows(os.path.join(evaluation_dir, "episodes.csv"),
                ["goal", "steps", "terminated", "mean_velocity", "velocity_error"])
    bands = by_band(data, width)
    print(f"{evaluation_dir}: {len(data)} episodes, "
          f"{sum(int(r['terminated']) for r in data)} end early")
    print("  v* band    n  |v-v*|/step  mean v - v*  early ends (lengths)")
    for band, group in bands:
        error = sum(float(r["velocity_error"]) for r in group) / len(group)
        bias = sum(float(r["mean_velocity"]) - float(r["goal"]) for r in group) / len(group)
        early = sorted(int(r["steps"]) for r in group if int(r["terminated"]))
        lengths = f" ({min(early)}-{max(early)})" if early else ""
        print(f"  {band:>9} {len(group):>3}  {error:10.3f}  {bias:+10.3f}   {len(early):>2}{lengths}")


def training(train_dir, start, stop, width=0.5):
    data = [r for r in rows(os.path.join(train_dir, "curve.csv"),
                            ["env_steps", "goal", "steps", "terminated", "mean_velocity"])
            if start <= int(r["env_steps"]) < stop]
    if not data:
        sys.exit(f"velocity_goal_summary.py: {train_dir}/curve.csv: no episode ends in [{start}, {stop})")
    bands = by_band(data, width)
    print(f"{train_dir}: {len(data)} training episodes ending in [{start}, {stop})")
    print("  v* band    n  early  mean length  mean v")
    for band, group in bands:
        early = sum(int(r["terminated"]) for r in group)
        length = sum(int(r["steps"]) for r in group) / len(group)
        velocity = sum(float(r["mean_velocity"]) for r in group) / len(group)
        print(f"  {band:>9} {len(group):>3}  {early:>5}  {length:11.0f}  {velocity:6.2f}")


def main(argv):
    if argv in (['-h'], ['--help']):
        print(__doc__)
        return
    try:
        if len(argv) in (2, 3) and argv[0] == "curve":
            return curve(*argv[1:])
        if len(argv) in (2, 3) and argv[0] == "targets":
            return targets(argv[1], *(float(a) for a in argv[2:]))
        if len(argv) in (4, 5) and argv[0] == "training":
            return training(argv[1], int(argv[2]), int(argv[3]), *(float(a) for a in argv[4:]))
    except ValueError as e:
        sys.exit(f"velocity_goal_summary.py: {' '.join(argv)}: not a number ({e})")
    sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
