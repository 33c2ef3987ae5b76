#!/usr/bin/env bash
# Reference optimum of the NLopt trajectory optimisers (issue 4): every
# algorithm on every scene for 10 seeds at 10 s, scored by replaying the
# returned path. Writes results/planning/nlopt/{runs.csv,summary.csv,
# summary.md,reference_<scene>.csv}.
#
#   scripts/nlopt-reference-results.sh                 # the full table (~15 min)
#   SEEDS=0,1 TIME_LIMIT=3 scripts/nlopt-reference-results.sh   # a quick look
#
# BUILD_DIR (default build-nlopt) is configured and built here; only the
# one program is built.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build-nlopt}
seeds=${SEEDS:-0,1,2,3,4,5,6,7,8,9}
time_limit=${TIME_LIMIT:-10}
scenes=${SCENES:-env1,env2,env2a,env2b}
planners=${PLANNERS:-nlopt-slsqp,nlopt-mma,nlopt-cobyla}
out=${OUT_DIR:-$root/results/planning/nlopt}

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" --target uavbench_nlopt_reference -j2 > /dev/null

paths=$(mktemp -d)
trap 'rm -rf "$paths"' EXIT
mkdir -p "$out"
"$build/bench/planners/nlopt/uavbench_nlopt_reference" --scenes "$scenes" --planners "$planners" \
  --seeds "$seeds" --time-limit "$time_limit" --out "$out/runs.csv" --paths "$paths"
python3 "$root/scripts/nlopt_reference_summary.py" "$out/runs.csv" "$paths" "$out"
