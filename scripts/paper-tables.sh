#!/usr/bin/env bash
# Regenerates the committed tables and figures of the paper suite from its
# cells, without recomputing any cell:
#   results/paper/report.md     every method on every scene (issue 5)
#   results/learning/report.md  the learners on env1 and env2 (issue 3)
# The cells themselves come from
#   build/uavbench suite suites/paper.yaml --out results/paper --jobs 2 [--resume]
#
# Usage: scripts/paper-tables.sh [UAVBENCH]      (default: build/uavbench)
set -euo pipefail
cd "$(dirname "$0")/.."
cli="${1:-build/uavbench}"
[ -x "$cli" ] || { echo "paper-tables: no $cli; build the uavbench target first" >&2; exit 2; }
"$cli" report results/paper
"$cli" report results/paper --out results/learning --scenes env1,env2 --methods sac,ddpg,sacher
