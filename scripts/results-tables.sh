#!/usr/bin/env bash
# Regenerates every committed report and table in results/ from the cells
# committed beside it, without recomputing any cell. Run at a clean
# checkout, `git status` afterwards shows nothing: the committed files are
# what these commands make. How each suite's cells were made is in its
# README (results/*/README.md) and suite.json.
#
# Usage: scripts/results-tables.sh [UAVBENCH]      (default: build/uavbench)
set -euo pipefail
cd "$(dirname "$0")/.."
cli="${1:-build/uavbench}"
[ -x "$cli" ] || { echo "results-tables: no $cli; build the uavbench target first" >&2; exit 2; }
bash scripts/paper-tables.sh "$cli"           # results/paper, results/learning
"$cli" report results/planners
"$cli" report results/policy-average
"$cli" report results/planning
"$cli" report results/planning/pdst-60s
python3 scripts/hexarotor-table.py "$cli" > results/hexarotor/table.md.tmp
mv results/hexarotor/table.md.tmp results/hexarotor/table.md
