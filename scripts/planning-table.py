#!/usr/bin/env python3
"""Planner comparison tables: results/planning/<scene>.{csv,md} and README.md.

Runs `uavbench plan-bench` once per scene (every planner of the list, seeds
0..N-1, one time limit), keeps the OMPL benchmark log and the per-run CSV it
writes, and summarises each planner: success rate (collision-free landings),
return (mean +- std and median over the successful runs), min clearance,
planning time, time to the first solution, and for the Dubins planners the
deviation of the flown path from the geometric one.

    scripts/planning-table.py --uavbench build/uavbench --out results/planning \
        [--scenes env1,env2,env2a,env2b] [--planners all] [--seeds 10] [--time-limit 10] [--jobs 2]

--summarise-only rebuilds the tables from the runs CSVs already in --out.
--rerun TAG reruns some planners (--planners a,b) into <scene>-runs-TAG.csv and
<scene>-TAG.log; their rows then replace those planners' rows in the tables.
Only the Python standard library is used.
"""
import argparse
import concurrent.futures
import csv
import datetime
import math
import os
import statistics
import subprocess
import sys


def run_scene(args, scene):
    suffix = f"-{args.rerun}" if args.rerun else ""
    log = os.path.join(args.out, f"{scene}{suffix}.log")
    runs = os.path.join(args.out, f"{scene}-runs{suffix}.csv")
    command = [args.uavbench, "plan-bench", "--scene", scene, "--planners", args.planners, "--runs", str(args.seeds),
               "--time-limit", str(args.time_limit), "--out", log, "--csv", runs]
    for setting in args.set:
        command += ["--set", setting]
    print(" ".join(command), flush=True)
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    return scene


def number(text):
    return float(text) if text not in ("", "nan", "inf", None) else None


def fmt(value, digits=2):
    return "–" if value is None else f"{value:.{digits}f}"


def summarise(rows):
    """One line per planner, from the run rows of one scene."""
    by_planner = {}
    for row in rows:
        by_planner.setdefault(row["planner"], []).append(row)
    summary = []
    for planner, runs in by_planner.items():
        good = [r for r in runs if r["success"] == "1" and r["collided"] == "0"]
        returns = [number(r["return"]) for r in good]
        clearances = [number(r["min_clearance"]) for r in good if number(r["min_clearance"]) is not None]
        times = [number(r["planning_time_s"]) for r in runs]
        firsts = [number(r["time_to_first_solution_s"]) for r in runs if number(r["time_to_first_solution_s"]) is not None]
        deviations = [number(r["tracking_max_deviation_m"]) for r in good if number(r["tracking_max_deviation_m"]) is not None]
        summary.append({
            "planner": planner,
            "runs": len(runs),
            "successes": len(good),
            "success_rate": len(good) / len(runs),
            "return_mean": statistics.mean(returns) if returns else None,
            "return_std": statistics.stdev(returns) if len(returns) > 1 else (0.0 if returns else None),
            "return_median": statistics.median(returns) if returns else None,
            "return_best": max(returns) if returns else None,
            "min_clearance_median": statistics.median(clearances) if clearances else None,
            "planning_time_median_s": statistics.median(times),
            "first_solution_median_s": statistics.median(firsts) if firsts else None,
            "tracking_max_deviation_median_m": statistics.median(deviations) if deviations else None,
            "statuses": ", ".join(f"{s} {sum(r['status'] == s for r in runs)}"
                                  for s in ("exact", "approximate", "timeout", "invalid_problem")
                                  if any(r["status"] == s for r in runs)),
        })
    return summary


def write_tables(args, scene, summary):
    fields = list(summary[0].keys())
    with open(os.path.join(args.out, f"{scene}.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=fields)
        writer.writeheader()
        for line in summary:
            writer.writerow({k: ("" if v is None else v) for k, v in line.items()})
    lines = [f"## {scene}", "",
             "| planner | success | return mean ± std | return median | best return | min clearance (median) "
             "| planning time median [s] | first solution median [s] | flown vs Dubins max dev. (median) [m] | statuses |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for s in summary:
        ret = "–" if s["return_mean"] is None else f"{s['return_mean']:.2f} ± {s['return_std']:.2f}"
        lines.append(f"| {s['planner']} | {s['successes']}/{s['runs']} | {ret} | {fmt(s['return_median'])} "
                     f"| {fmt(s['return_best'])} | {fmt(s['min_clearance_median'], 3)} | {fmt(s['planning_time_median_s'])} "
                     f"| {fmt(s['first_solution_median_s'])} | {fmt(s['tracking_max_deviation_median_m'], 3)} "
                     f"| {s['statuses']} |")
    text = "\n".join(lines) + "\n"
    with open(os.path.join(args.out, f"{scene}.md"), "w") as f:
        f.write(text)
    return text


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--uavbench", default="build/uavbench", help="the uavbench executable")
    parser.add_argument("--out", default="results/planning", help="output directory")
    parser.add_argument("--scenes", default="env1,env2,env2a,env2b")
    parser.add_argument("--planners", default="all", help="comma-separated names, or 'all' (every registered planner)")
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--time-limit", type=float, default=10.0)
    parser.add_argument("--jobs", type=int, default=1, help="scenes run in parallel")
    parser.add_argument("--set", action="append", default=[], help="key=value or planner:key=value (repeatable)")
    parser.add_argument("--summarise-only", action="store_true")
    parser.add_argument("--note", action="append", default=[], help="a paragraph added to README.md (repeatable)")
    parser.add_argument("--rerun", default="", help="tag: write <scene>-runs-<tag>.csv / <scene>-<tag>.log; their rows "
                        "replace those planners' rows of <scene>-runs.csv in the tables")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    scenes = [s for s in args.scenes.split(",") if s]

    if not args.summarise_only:
        with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
            for scene in pool.map(lambda s: run_scene(args, s), scenes):
                print(f"{scene} done", flush=True)

    sections = []
    reruns = {}  # tag -> planners whose rows a rerun replaced
    for scene in scenes:
        with open(os.path.join(args.out, f"{scene}-runs.csv")) as f:
            rows = list(csv.DictReader(f))
        # A rerun of some planners (<scene>-runs-<tag>.csv, from --rerun) replaces their rows.
        for name in sorted(os.listdir(args.out)):
            if name.startswith(f"{scene}-runs-") and name.endswith(".csv"):
                with open(os.path.join(args.out, name)) as f:
                    rerun = list(csv.DictReader(f))
                replaced = {r["planner"] for r in rerun}
                # In place, so that the tables keep the registry's planner order.
                order = list(dict.fromkeys(r["planner"] for r in rows))
                rows = [r for r in rows if r["planner"] not in replaced] + rerun
                rows.sort(key=lambda r: order.index(r["planner"]) if r["planner"] in order else len(order))
                reruns.setdefault(name[len(f"{scene}-runs-"):-len(".csv")], set()).update(replaced)
        sections.append(write_tables(args, scene, summarise(rows)))

    header = [
        "# Planner comparison", "",
        f"Generated by `scripts/planning-table.py` on {datetime.datetime.utcnow():%Y-%m-%d %H:%M} UTC: "
        f"`uavbench plan-bench` per scene, seeds 0..{args.seeds - 1}, time limit {args.time_limit:g} s per run, "
        f"planners `{args.planners}`" + (f", settings {' '.join(args.set)}" if args.set else "") + "."
        + "".join(f" Rows of {', '.join(sorted(p))} come from the re-run `{tag}` (`<scene>-runs-{tag}.csv`)."
                  for tag, p in sorted(reruns.items())), "",
        "Every path is re-scored by replaying its torques in the scene (return, success, collisions, FCL min "
        "clearance). *Success* counts collision-free landings. Return statistics and min clearance are over the "
        "successful runs. Anytime planners (ompl-sst and all dubins-*) use the whole time limit, so their "
        "planning time is the limit; *first solution* is when their first landing path was found "
        "(for the Dubins planners: the first geometric solution). The last column is the largest xy distance of "
        "the flown path from the geometric Dubins path. Raw runs: `<scene>-runs.csv`; OMPL benchmark logs "
        "(for `ompl_benchmark_statistics.py` / Planner Arena): `<scene>.log`.", "",
        "Times are wall-clock on a shared 2-core machine that was running other builds and trainings at the "
        "same time: read them as upper bounds.", ""] + [line for note in args.note for line in (note, "")]
    # Findings about these runs live in NOTES.md beside them, kept across regenerations.
    notes = os.path.join(args.out, "NOTES.md")
    if os.path.exists(notes):
        with open(notes) as f:
            header += [f.read().strip(), ""]
    with open(os.path.join(args.out, "README.md"), "w") as f:
        f.write("\n".join(header) + "\n" + "\n".join(sections))
    print(f"wrote {args.out}/README.md")


if __name__ == "__main__":
    sys.exit(main())
