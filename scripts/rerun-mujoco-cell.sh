#!/usr/bin/env bash
# Re-runs the first STEPS environment steps of one committed MuJoCo cell of
# results/mujoco with this build and says whether they came out the same:
# the first rows of curve.csv (every column but wall_s) and of evals.csv
# (every column) against the committed cell's. What rerun-paper-cell.sh
# does for the UAV cells; a run counted in steps finishes the episode in
# which its budget falls, so the rows it writes are a prefix of the cell's.
#
#   scripts/rerun-mujoco-cell.sh sac/mujoco-hopper/seed-1 50000 [BUILD_DIR]
#
# Exit 0 when both files agree, 1 when one differs (it says which), 2 for
# bad arguments or a re-run that failed. Cells reproduce with the build
# configuration and CPU that made them (-march=native).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cell="${1:-}"
steps="${2:-}"
build="${3:-$root/build}"
if [[ -z "$cell" || ! "$steps" =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: scripts/rerun-mujoco-cell.sh AGENT/mujoco-TASK/seed-K STEPS [BUILD_DIR]" >&2
  exit 2
fi
committed="$root/results/mujoco/cells/$cell/train"
if [[ ! -f "$committed/run.json" ]]; then
  echo "rerun-mujoco-cell: $committed/run.json: no such MuJoCo cell" >&2
  exit 2
fi
if [[ ! -x "$build/uavbench" ]]; then
  echo "rerun-mujoco-cell: $build/uavbench: not built (cmake --build $build)" >&2
  exit 2
fi
# The run as its run.json records it: agent, scene, seed and every setting.
mapfile -t args < <(python3 -c '
import json, sys
run = json.load(open(sys.argv[1]))
words = ["train", "--agent", run["agent"], "--scene", str(run["scene"]), "--seed", str(run["seed"]),
         "--steps", sys.argv[2], "--threads", str(run.get("threads", 1))]
for key, value in sorted(run.get("config", {}).items()):
    words += ["--set", f"{key}={value}"]
print("\n".join(words))' "$committed/run.json" "$steps" || echo "error")
if [[ "${#args[@]}" -lt 2 || "${args[0]}" != "train" ]]; then
  echo "rerun-mujoco-cell: $committed/run.json: cannot re-run it (above)" >&2
  exit 2
fi
work="$(mktemp -d)"
trap 'status=$?; if [[ $status -eq 0 ]]; then rm -rf "$work"; else echo "rerun-mujoco-cell: the re-run is kept in $work" >&2; fi' EXIT
echo "rerun-mujoco-cell: uavbench ${args[*]} --out <temporary>" >&2
if ! "$build/uavbench" "${args[@]}" --out "$work/train" --quiet; then
  echo "rerun-mujoco-cell: the re-run failed (its log is above)" >&2
  exit 2
fi
python3 - "$committed" "$work/train" <<'PY'
import csv, sys
committed, rerun = sys.argv[1:]
def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))
ok = True
for name in ("curve.csv", "evals.csv"):
    a, b = rows(f"{committed}/{name}"), rows(f"{rerun}/{name}")
    columns = [c for c in (b[0] if b else {}) if c != "wall_s"]
    first = next((i for i, (x, y) in enumerate(zip(a, b)) if any(x[c] != y[c] for c in columns)), None)
    same = first is None and len(b) <= len(a)
    verdict = "same" if same else (f"DIFFERENT from row {first + 1} on" if first is not None else "DIFFERENT (the re-run is longer)")
    print(f"{name}: first {len(b)} rows of {len(a)}, columns {', '.join(columns)}: {verdict}")
    ok &= same
sys.exit(0 if ok else 1)
PY
