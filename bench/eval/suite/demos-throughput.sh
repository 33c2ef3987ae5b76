#!/usr/bin/env bash
# How fast `uavbench demos` builds a library (issue 45): library answers per
# minute with --jobs 1 and --jobs 2 for the same COUNT entries of
# env2-random, TEACHER (default: the long run's chained teacher), RUNS
# times each, alternating so that both see the same load. Prints a
# Markdown table of medians. The teachers stop by the clock, so run it on
# an otherwise idle machine: a planner given 2 s finds less on a busy core.
#
#   bench/eval/suite/demos-throughput.sh [COUNT] [RUNS] [TEACHER] [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/../../.." && pwd)"
count="${1:-10}"
runs="${2:-1}"
teacher="${3:-ompl-sst:2+nlopt-slsqp:3}"
build="$(cd "${4:-$root/build}" && pwd)"
uavbench="$build/uavbench"
work="$(mktemp -d /tmp/uavbench-demos-bench.XXXXXX)"
trap 'rm -rf "$work"' EXIT

calc() { awk "BEGIN {printf \"%.${2}f\", $1}"; }
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
# Entries per minute and clean share of one run, from its JSON line.
rate() {
  "$uavbench" demos --scene env2-random --teacher "$teacher" --count "$count" --seed 1 --jobs "$1" --quiet --out "$2" |
    python3 -c 'import json, sys; r = json.load(sys.stdin); print(60 * r["entries"] / r["wall_s"], r["clean"] / r["entries"])'
}

: > "$work/one"; : > "$work/two"
for i in $(seq "$runs"); do
  echo "run $i of $runs" >&2
  rate 1 "$work/one-$i" >> "$work/one"
  rate 2 "$work/two-$i" >> "$work/two"
done
col() { cut -d' ' -f"$1" < "$work/$2" | median; }
one=$(col 1 one); two=$(col 1 two)
clean_one=$(col 2 one); clean_two=$(col 2 two)
cat <<TABLE
# demos throughput

\`bench/eval/suite/demos-throughput.sh $count $runs $teacher\` on $(nproc) cores ($(lscpu | sed -n 's/^Model name: *//p')), $(date -u +%Y-%m-%d),
$count entries of env2-random (seed 1), medians of $runs runs; load average when it ended: $(cut -d' ' -f1 /proc/loadavg).

| jobs | entries per minute | answers per second | clean share |
| --- | --- | --- | --- |
| 1 | $(calc "$one" 2) | $(calc "$one / 60" 3) | $(calc "$clean_one" 3) |
| 2 | $(calc "$two" 2) | $(calc "$two / 60" 3) | $(calc "$clean_two" 3) |
| ratio (2 / 1) | $(calc "$two / $one" 3) | | |
TABLE
