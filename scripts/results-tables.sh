#!/usr/bin/env bash
# Regenerates every committed report and table in results/ from the cells
# committed beside it, without recomputing any cell. Run in a fresh clone,
# `git status` afterwards shows nothing: the committed files are what these
# commands make from the tracked files alone (ctest
# results.CommittedReportsReadOnlyTrackedFiles checks that no committed
# figure plots a file git does not track). How each suite's cells were made
# is in its README (results/*/README.md) and suite.json; each report's
# command is also its first line ("Made by ...").
#
# Not regenerated here, because they are not made from cells: results/bench
# (benchmarks), results/planning/nlopt (scripts/nlopt-reference-results.sh
# plans again), results/obstacles/diagnostics (scripts/obstacles-diagnostics.sh
# flies its policies again), results/mujoco-pilots (training runs, no report),
# results/env2-exploration (cells only).
#
# Usage: scripts/results-tables.sh [UAVBENCH]      (default: build/uavbench)
set -euo pipefail
cd "$(dirname "$0")/.."
cli="${1:-build/uavbench}"
[ -x "$cli" ] || { echo "results-tables: no $cli; build the uavbench target first" >&2; exit 2; }
case "$cli" in /*) ;; *) cli="$PWD/$cli" ;; esac
bash scripts/paper-tables.sh "$cli"           # results/paper, results/learning
"$cli" report results/planners
"$cli" report results/policy-average
"$cli" report results/planning
"$cli" report results/planning/pdst-60s
"$cli" report results/obstacles --with results/paper:sacher,sac
"$cli" report results/obstacles-pilots --with results/obstacles:sacher+nlopt-slsqp
"$cli" report results/generalisation
"$cli" report results/mujoco
python3 scripts/hexarotor-table.py "$cli" > results/hexarotor/table.md.tmp
mv results/hexarotor/table.md.tmp results/hexarotor/table.md
