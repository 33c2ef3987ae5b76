#!/usr/bin/env bash
# Trains the learning grid of issue 3 into results/learning/runs/:
#   {sac, ddpg, sacher} x {env1, env2} x seeds {1, 2, 3}, 2000 episodes each,
# two runs at a time with one math thread each (both cores of the machine).
# Resumable: a finished run (run.json "status": "complete") is skipped, a
# stopped one (Ctrl-C/SIGTERM save a checkpoint) continues with --resume.
# Then regenerates the tables (scripts/learning-tables.py).
#
# Usage: scripts/run-learning.sh [BUILD_DIR]      (default: build)
# Environment: UAVBENCH=path/to/uavbench (instead of BUILD_DIR/uavbench) JOBS=2 EPISODES=2000 AGENTS="sacher sac ddpg" SCENES="env1 env2"
#              SEEDS="1 2 3" OUT=results/learning/runs
set -euo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
cli="${UAVBENCH:-$build/uavbench}"
[ -x "$cli" ] || { echo "run-learning: no $cli; build the uavbench target first" >&2; exit 2; }
jobs="${JOBS:-2}"
episodes="${EPISODES:-2000}"
agents="${AGENTS:-sacher sac ddpg}"
scenes="${SCENES:-env1 env2}"
seeds="${SEEDS:-1 2 3}"
out="${OUT:-$root/results/learning/runs}"
mkdir -p "$out"

# One cell: agent scene seed. A lock keeps two invocations off one run.
run_cell() {
  local agent="$1" scene="$2" seed="$3"
  local dir="$out/$agent-$scene-s$seed"
  mkdir -p "$dir"
  exec 9>"$dir.lock"
  if ! flock -n 9; then echo "run-learning: $dir is being trained elsewhere, skipped" >&2; return 0; fi
  if [ -f "$dir/run.json" ] && grep -q '"status": "complete"' "$dir/run.json"; then
    echo "run-learning: $agent $scene seed $seed already complete" >&2; return 0
  fi
  local status=0
  if [ -f "$dir/training_state.bin" ]; then
    echo "run-learning: resuming $agent $scene seed $seed" >&2
    "$cli" train --resume "$dir" --episodes "$episodes" --threads 1 >>"$dir/train.log" 2>&1 || status=$?
  else
    # Started but killed before its first checkpoint: nothing to resume.
    rm -f "$dir/run.json" "$dir/curve.csv" "$dir/evals.csv" "$dir/best.bin"
    echo "run-learning: starting $agent $scene seed $seed" >&2
    "$cli" train --agent "$agent" --scene "$scene" --episodes "$episodes" --seed "$seed" --threads 1 \
      --out "$dir" >>"$dir/train.log" 2>&1 || status=$?
  fi
  echo "run-learning: $agent $scene seed $seed exited with $status" >&2
}
export -f run_cell
export cli out episodes

# Seed-major order: every agent x scene gets its first seed before any second.
for seed in $seeds; do
  for agent in $agents; do
    for scene in $scenes; do
      echo "$agent $scene $seed"
    done
  done
done | xargs -P "$jobs" -L 1 bash -c 'run_cell "$0" "$1" "$2"'

python3 "$root/scripts/learning-tables.py" "$out" "$root/results/learning"
