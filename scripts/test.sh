#!/usr/bin/env bash
# The test command: installs the dependencies, builds, runs every test.
#   scripts/test.sh                         # Release build in build/
#   UAVBENCH_BUILD_DIR=build-asan scripts/test.sh -DUAVBENCH_SANITIZE=ON
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh "$@"
# Sanitizer builds: leaks inside third-party libraries are theirs, not ours
# (tests/lsan.supp says which); without a sanitizer this does nothing.
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
cd "${UAVBENCH_BUILD_DIR:-build}"
ctest --output-on-failure -j "$(nproc)" --timeout 600
