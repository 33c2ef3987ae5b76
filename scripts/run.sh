#!/usr/bin/env bash
# The main job: installs the dependencies, builds, then runs the smoke
# comparison (suites/smoke.yaml: every learner and two planners on the
# paper's four scenes at a tiny budget, train/plan -> replay -> hexarotor
# tracking) and writes its report. The full comparison is
#   build/uavbench suite suites/paper.yaml --out results/paper --jobs 2
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
cli="${UAVBENCH_BUILD_DIR:-build}/uavbench"
out="${UAVBENCH_SMOKE_OUT:-out/smoke}"
rm -rf "$out"
"$cli" suite suites/smoke.yaml --out "$out" --jobs "$(nproc)"
echo "open $out/report.md for the tables and figures"
