#!/usr/bin/env bash
# The main job: installs the dependencies, builds, then flies the paper's
# scenes with zero torque (the straight path of its Fig. 2) and prints each
# summary.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
cli="${UAVBENCH_BUILD_DIR:-build}/uavbench"
"$cli" scenes
for scene in $("$cli" scenes | cut -f1); do
  "$cli" rollout --scene "$scene"
done
