#!/usr/bin/env python3
"""Tables of the learning grid (results/learning/): one Markdown table per
scene and one CSV over all, mean ± std over the seeds of each agent.

Usage: scripts/learning-tables.py RUNS_DIR OUT_DIR

RUNS_DIR holds one directory per run, <agent>-<scene>-s<seed>, as written by
`uavbench train` (run.json, curve.csv, evals.csv). Only complete runs enter
the statistics; runs still going are listed with their progress.
"""
import csv
import json
import math
import os
import re
import sys

# The paper's successful training episodes out of 2000 (Section IV) and
# SACHER's final return, for comparison.
PAPER_SUCCESSES = {("sacher", "env1"): 667, ("sacher", "env2"): 568, ("sac", "env1"): 32,
                   ("sac", "env2"): 33, ("ddpg", "env1"): 15, ("ddpg", "env2"): 13}
PAPER_RETURN = {("sacher", "env1"): -29, ("sacher", "env2"): -31}
AGENT_ORDER = ["sacher", "sac", "ddpg", "ddpg-her"]


def mean_std(values):
    if not values:
        return float("nan"), float("nan")
    mean = sum(values) / len(values)
    if len(values) < 2:
        return mean, 0.0
    return mean, math.sqrt(sum((v - mean) ** 2 for v in values) / (len(values) - 1))


def fmt(values, digits=1):
    mean, std = mean_std(values)
    if math.isnan(mean):
        return "–"
    return f"{mean:.{digits}f} ± {std:.{digits}f}"


def read_run(path):
    with open(os.path.join(path, "run.json")) as f:
        run = json.load(f)
    curve = list(csv.DictReader(open(os.path.join(path, "curve.csv")))) if os.path.exists(
        os.path.join(path, "curve.csv")) else []
    evals = list(csv.DictReader(open(os.path.join(path, "evals.csv")))) if os.path.exists(
        os.path.join(path, "evals.csv")) else []
    first_landing = next((int(e["episode"]) for e in evals if e["success"] == "1"), None)
    return {
        "status": run["status"],
        "episodes_done": max(run["episodes_done"], len(curve)),
        "episodes": run["episodes"],
        "successes": sum(int(r["success"]) for r in curve),
        "final_return": run.get("results", {}).get("final_return"),
        "final_success": run.get("results", {}).get("final_success"),
        "last10": sum(int(e["success"]) for e in evals[-10:]),
        "wall_h": run["timings"]["wall_s"] / 3600.0,
        "update_ms": run["timings"]["update_ms_mean"],
        "first_eval_landing": first_landing,
        "blocks": [sum(int(r["success"]) for r in curve[i:i + 100]) for i in range(0, len(curve), 100)],
    }


def main():
    runs_dir, out_dir = sys.argv[1], sys.argv[2]
    cells = {}
    for name in sorted(os.listdir(runs_dir)):
        m = re.fullmatch(r"(.+)-(env[^-]*)-s(\d+)", name)
        path = os.path.join(runs_dir, name)
        if not m or not os.path.isdir(path) or not os.path.exists(os.path.join(path, "run.json")):
            continue
        agent, scene, seed = m.group(1), m.group(2), int(m.group(3))
        cells.setdefault((agent, scene), {})[seed] = read_run(path)

    rows = []
    scenes = sorted({scene for _, scene in cells})
    for scene in scenes:
        lines = [f"# Learning on {scene}", "",
                 "Mean ± std over the complete seeds; 2000 training episodes per run (Table II settings). "
                 "Regenerate with `scripts/learning-tables.py results/learning/runs results/learning`.", "",
                 "| agent | seeds | training successes | paper | final det. return | final det. success | "
                 "last 10 evals landing | first eval landing (episode) | wall time (h) | update (ms) |",
                 "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
        agents = sorted((a for a, s in cells if s == scene),
                        key=lambda a: AGENT_ORDER.index(a) if a in AGENT_ORDER else 99)
        progress = []
        for agent in agents:
            seeds = cells[(agent, scene)]
            done = {s: r for s, r in seeds.items() if r["status"] == "complete"}
            for s, r in sorted(seeds.items()):
                if r["status"] != "complete":
                    progress.append(f"- {agent} seed {s}: {r['status']} at episode {r['episodes_done']}/"
                                    f"{r['episodes']}, {r['successes']} successes so far, "
                                    f"successes per 100 episodes {r['blocks']}")
            if not done:
                continue
            runs = list(done.values())
            first = [r["first_eval_landing"] for r in runs if r["first_eval_landing"] is not None]
            paper = PAPER_SUCCESSES.get((agent, scene), "–")
            lines.append(
                f"| {agent} | {','.join(str(s) for s in sorted(done))} | {fmt([r['successes'] for r in runs])} | "
                f"{paper} | {fmt([r['final_return'] for r in runs], 2)} | "
                f"{sum(1 for r in runs if r['final_success'])}/{len(runs)} | {fmt([r['last10'] for r in runs])} | "
                f"{fmt(first, 0) if first else 'never'} | {fmt([r['wall_h'] for r in runs], 2)} | "
                f"{fmt([r['update_ms'] for r in runs], 2)} |")
            for s, r in sorted(done.items()):
                rows.append({"agent": agent, "scene": scene, "seed": s, "training_successes": r["successes"],
                             "final_return": r["final_return"], "final_success": int(bool(r["final_success"])),
                             "last10_evals_landing": r["last10"], "first_eval_landing": r["first_eval_landing"],
                             "wall_h": round(r["wall_h"], 4), "update_ms": round(r["update_ms"], 3),
                             "successes_per_100": " ".join(map(str, r["blocks"]))})
        if (("sacher", scene) in PAPER_RETURN):
            lines += ["", f"Paper: SACHER's final return ≈ {PAPER_RETURN[('sacher', scene)]} on {scene}."]
        if progress:
            lines += ["", "Runs not complete when this table was made:", ""] + progress
        with open(os.path.join(out_dir, f"learning-{scene}.md"), "w") as f:
            f.write("\n".join(lines) + "\n")

    fields = ["agent", "scene", "seed", "training_successes", "final_return", "final_success",
              "last10_evals_landing", "first_eval_landing", "wall_h", "update_ms", "successes_per_100"]
    with open(os.path.join(out_dir, "learning.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=fields)
        writer.writeheader()
        writer.writerows(rows)


if __name__ == "__main__":
    main()
