#!/usr/bin/env bash
# The test command: installs the dependencies, builds, runs every test.
#   scripts/test.sh                         # Release build in build/
#   UAVBENCH_BUILD_DIR=build-asan scripts/test.sh -DUAVBENCH_SANITIZE=ON
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh "$@"
cd "${UAVBENCH_BUILD_DIR:-build}"
ctest --output-on-failure -j "$(nproc)" --timeout 600
