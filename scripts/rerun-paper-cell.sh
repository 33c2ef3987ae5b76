#!/usr/bin/env bash
# Re-runs one committed learner cell of results/paper with this build and
# says whether it came out the same: curve.csv (every column but wall_s),
# evals.csv (the columns both files have), path.csv and run.json's results.
# Shows that a change left runs with the paper's settings as they were
# (issue 14, "Runs without --demonstrations are unchanged").
#
#   scripts/rerun-paper-cell.sh ddpg/env1/seed-1 [BUILD_DIR]
#   scripts/rerun-paper-cell.sh ddpg/env1/seed-1 --compare DIR   # a re-run made before, by hand
#
#   EPISODES=12 scripts/rerun-paper-cell.sh sacher/env2/seed-1 [BUILD_DIR]
#
# With EPISODES=N it trains only the first N episodes and compares only the
# first N rows of curve.csv (seconds instead of the cell's half hour;
# training does not depend on the episode budget, and with N below eval_every
# no evaluation runs). Cells reproduce with the build configuration and CPU
# that made them: -march=native picks the host's vector instructions.
#
# A MuJoCo cell of results/mujoco (AGENT/mujoco-TASK/seed-K) re-runs its
# first STEPS environment steps and compares the first rows of curve.csv
# (every column but wall_s) and of evals.csv (every column); a run counted
# in steps finishes the episode its budget falls in, so its rows are a
# prefix of the cell's:
#
#   STEPS=50000 scripts/rerun-paper-cell.sh sac/mujoco-hopper/seed-1 [BUILD_DIR]
#
# Exit 0 when every file agrees, 1 when one differs (it says which), 2 for
# bad arguments or a re-run that failed. The run takes as long as the cell did (about 25 minutes
# for ddpg on env1).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cell="${1:-}"
build="${2:-$root/build}"
rerun=""
if [[ "${2:-}" == "--compare" ]]; then
  rerun="${3:-}"
  if [[ -z "$rerun" ]]; then
    echo "rerun-paper-cell: --compare needs the directory of a re-run" >&2
    exit 2
  fi
  build="$root/build"
fi
episodes="${EPISODES:-}"
if [[ -n "$episodes" && ! "$episodes" =~ ^[1-9][0-9]*$ ]]; then
  echo "rerun-paper-cell: EPISODES=$episodes: not a whole number of episodes above 0" >&2
  exit 2
fi
steps="${STEPS:-}"
if [[ -n "$steps" && ! "$steps" =~ ^[1-9][0-9]*$ ]]; then
  echo "rerun-paper-cell: STEPS=$steps: not a whole number of steps above 0" >&2
  exit 2
fi
if [[ -n "$steps" && ( -n "$episodes" || -n "$rerun" ) ]]; then
  echo "rerun-paper-cell: STEPS goes with neither EPISODES nor --compare" >&2
  exit 2
fi
if [[ -n "$episodes" && -n "$rerun" ]]; then
  echo "rerun-paper-cell: EPISODES and --compare do not go together" >&2
  exit 2
fi
if [[ -z "$cell" ]]; then
  echo "usage: scripts/rerun-paper-cell.sh AGENT/SCENE/seed-K [BUILD_DIR]" >&2
  exit 2
fi
committed="$root/results/paper/cells/$cell/train"
if [[ "$cell" == */mujoco-* ]]; then
  committed="$root/results/mujoco/cells/$cell/train"
  if [[ -z "$steps" ]]; then
    echo "rerun-paper-cell: $cell: a MuJoCo cell re-runs a prefix of its steps: give STEPS=N" >&2
    exit 2
  fi
elif [[ -n "$steps" ]]; then
  echo "rerun-paper-cell: STEPS is for a MuJoCo cell (AGENT/mujoco-TASK/seed-K); a UAV cell takes EPISODES" >&2
  exit 2
fi
if [[ ! -f "$committed/run.json" ]]; then
  echo "rerun-paper-cell: $committed/run.json: no such learner cell" >&2
  exit 2
fi
if [[ -z "$rerun" && ! -x "$build/uavbench" ]]; then
  echo "rerun-paper-cell: $build/uavbench: not built (cmake --build $build)" >&2
  exit 2
fi
if [[ -z "$rerun" ]]; then
  # The run as its run.json records it: agent, scene, seed, episodes and
  # every setting of its config (a suite's --set never reaches the recorded
  # command line, and a run resumed by hand records only --resume DIR).
  mapfile -t args < <(python3 -c '
import json, sys
run = json.load(open(sys.argv[1]))
if run.get("demonstrations"):
    sys.exit("it learned from demonstrations; this script re-runs cells without them")
budget = ["--steps", sys.argv[3]] if sys.argv[3] else ["--episodes", sys.argv[2] or str(run["episodes"])]
words = ["train", "--agent", run["agent"], "--scene", str(run["scene"]), "--seed", str(run["seed"]),
         *budget, "--threads", str(run.get("threads", 1))]
for key, value in sorted(run.get("config", {}).items()):
    words += ["--set", f"{key}={value}"]
print("\n".join(words))' "$committed/run.json" "$episodes" "$steps" || echo "error")
  if [[ "${#args[@]}" -lt 2 || "${args[0]}" != "train" ]]; then
    echo "rerun-paper-cell: $committed/run.json: cannot re-run it (above)" >&2
    exit 2
  fi
  work="$(mktemp -d)"
  trap 'status=$?; if [[ $status -eq 0 ]]; then rm -rf "$work"; else echo "rerun-paper-cell: the re-run is kept in $work" >&2; fi' EXIT
  echo "rerun-paper-cell: uavbench ${args[*]} --out <temporary>" >&2
  if ! "$build/uavbench" "${args[@]}" --out "$work/train" --quiet; then
    echo "rerun-paper-cell: the re-run failed (its log is above)" >&2
    exit 2
  fi
  rerun="$work/train"
fi
if [[ ! -f "$rerun/run.json" ]]; then
  echo "rerun-paper-cell: $rerun/run.json: no run there" >&2
  exit 2
fi
python3 - "$committed" "$rerun" "$episodes" "$steps" <<'EOF'
import csv, json, sys
committed, rerun, prefix, steps = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))
def compare(name, keep, limit=None):
    # With a limit, only the committed file's first `limit` rows are the reference.
    a, b = rows(f"{committed}/{name}")[:limit], rows(f"{rerun}/{name}")
    columns = [c for c in a[0] if c in b[0] and keep(c)]
    first = next((i for i, (x, y) in enumerate(zip(a, b)) if any(x[c] != y[c] for c in columns)), None)
    same = len(a) == len(b) and first is None
    scope = f"{len(a)} rows" if limit is None else f"first {len(a)} rows"
    verdict = ("same" if same else
               f"DIFFERENT from episode {a[first]['episode']} on" if first is not None and "episode" in a[first] else
               f"DIFFERENT (the re-run has {len(b)} rows)" if len(a) != len(b) else "DIFFERENT")
    print(f"{name}: {scope}, columns {', '.join(columns)}: {verdict}")
    return same
if prefix:
    sys.exit(0 if compare("curve.csv", lambda c: c != "wall_s", int(prefix)) else 1)
if steps:  # a MuJoCo cell: the re-run's rows are the prefix
    ok = compare("curve.csv", lambda c: c != "wall_s", len(rows(f"{rerun}/curve.csv")))
    evaluations = len(rows(f"{rerun}/evals.csv"))
    if evaluations:  # none below eval_every_steps
        ok &= compare("evals.csv", lambda c: True, evaluations)
    sys.exit(0 if ok else 1)
ok = compare("curve.csv", lambda c: c != "wall_s")
ok &= compare("evals.csv", lambda c: True)
path_same = open(f"{committed}/path.csv").read() == open(f"{rerun}/path.csv").read()
print(f"path.csv: {'same' if path_same else 'DIFFERENT'}")
results = [json.load(open(f"{d}/run.json"))["results"] for d in (committed, rerun)]
results_same = results[0] == results[1]
print(f"run.json results: {'same' if results_same else 'DIFFERENT'}")
sys.exit(0 if ok and path_same and results_same else 1)
EOF
