#!/usr/bin/env python3
"""Clean landings of a training run, window by window, from its curve.csv:
the episodes flown from the scene's start (on a randomised scene, a query
drawn for the episode) apart from those started on a demonstration or an
exploring start. A Markdown table, one row per window.

    scripts/curve-clean-landings.py TRAIN_DIR [WINDOW]
"""
import csv
import sys


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__.strip())
    train_dir = sys.argv[1]
    window = int(sys.argv[2]) if len(sys.argv) == 3 else 250
    try:
        rows = list(csv.DictReader(open(f"{train_dir}/curve.csv")))
    except OSError as error:
        sys.exit(f"curve-clean-landings: {error}")
    clean = lambda r: r["success"] == "1" and r["collided"] == "0"
    print("| episodes | clean from the start | clean from a demonstration |")
    print("| --- | --- | --- |")
    for first in range(0, len(rows), window):
        chunk = rows[first:first + window]
        start = [r for r in chunk if r.get("random_start", "0") == "0"]
        demo = [r for r in chunk if r.get("random_start", "0") == "1"]
        share = lambda part: f"{sum(map(clean, part))} / {len(part)}" + (
            f" ({100 * sum(map(clean, part)) / len(part):.0f}%)" if part else "")
        print(f"| {first + 1}-{first + len(chunk)} | {share(start)} | {share(demo)} |")


if __name__ == "__main__":
    main()
