#!/usr/bin/env bash
# How much a demonstration library costs the training loop (issue 45):
# environment steps and gradient steps per second of `uavbench train` on
# env2-random for EPISODES episodes, without demonstrations and with
# `library:LIBRARY` (its clean entries replayed and stored with HER before
# the first episode, a quarter of every minibatch drawn from them), RUNS
# times each, alternating so that both see the same load. Prints a Markdown
# table of medians and the ratio. Setting up the library (reading, replays,
# HER) is timed apart, as the seconds before the first episode.
#
#   bench/rl/library-training-throughput.sh [EPISODES] [RUNS] [LIBRARY] [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
episodes="${1:-100}"
runs="${2:-3}"
library="${3:-$root/results/libraries/env2-random-sst-nlopt:1600}"
build="$(cd "${4:-$root/build}" && pwd)"
uavbench="$build/uavbench"
work="$(mktemp -d /tmp/uavbench-library-bench.XXXXXX)"
trap 'rm -rf "$work"' EXIT

calc() { awk "BEGIN {printf \"%.${2}f\", $1}"; }
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
# "env steps/s, updates/s, set-up s" of one run, from its run.json and the
# wall time of the whole command.
rate() {
  local out="$work/$1-$2"
  shift 2
  local start end
  start=$(date +%s.%N)
  "$uavbench" train --agent sacher --scene env2-random --episodes "$episodes" --seed 1 --quiet --out "$out" "$@" > /dev/null
  end=$(date +%s.%N)
  python3 - "$out/run.json" "$start" "$end" <<'PY'
import json, sys
t = json.load(open(sys.argv[1]))["timings"]
whole = float(sys.argv[3]) - float(sys.argv[2])
print(t["env_steps"] / t["wall_s"], t["updates"] / t["wall_s"], max(0.0, whole - t["wall_s"]))
PY
}

: > "$work/without"; : > "$work/with"
for i in $(seq "$runs"); do
  echo "run $i of $runs" >&2
  rate without "$i" >> "$work/without"
  rate with "$i" --demonstrations "library:$library" >> "$work/with"
done
col() { cut -d' ' -f"$1" < "$work/$2" | median; }
steps_without=$(col 1 without); steps_with=$(col 1 with)
updates_without=$(col 2 without); updates_with=$(col 2 with)
setup_without=$(col 3 without); setup_with=$(col 3 with)
cat <<TABLE
# Training with a demonstration library

\`bench/rl/library-training-throughput.sh $episodes $runs\` on $(nproc) cores ($(lscpu | sed -n 's/^Model name: *//p')), $(date -u +%Y-%m-%d),
SACHER (its defaults) on env2-random, seed 1, $episodes episodes, medians of $runs runs; library \`$library\`.

| run | env steps per second | gradient steps per second | seconds before the first episode |
| --- | --- | --- | --- |
| without demonstrations | $(calc "$steps_without" 1) | $(calc "$updates_without" 1) | $(calc "$setup_without" 2) |
| with the library | $(calc "$steps_with" 1) | $(calc "$updates_with" 1) | $(calc "$setup_with" 2) |
| ratio (with / without) | $(calc "$steps_with / $steps_without" 3) | $(calc "$updates_with / $updates_without" 3) | |
TABLE
