#!/usr/bin/env bash
# The test command: installs the dependencies, builds, runs every test.
#   scripts/test.sh                         # Release build in build/
#   UAVBENCH_BUILD_DIR=build-asan scripts/test.sh -DUAVBENCH_SANITIZE=ON
# then, in Release builds, every fuzz harness for 15 s (scripts/fuzz.sh;
# UAVBENCH_FUZZ_SECONDS sets the time, 0 skips them).
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"
bash scripts/build.sh "$@"
# Sanitizer builds: leaks inside third-party libraries are theirs, not ours
# (tests/lsan.supp says which); without a sanitizer this does nothing.
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
cd "${UAVBENCH_BUILD_DIR:-build}"
# A test's time limit. Sanitized code runs several times slower: the smoke
# suite alone took 15 minutes under them on the 2 loaded cores here.
timeout=600
if grep -q '^UAVBENCH_SANITIZE:BOOL=ON' CMakeCache.txt; then timeout=2400; fi
ctest --output-on-failure -j "$(nproc)" --timeout "$timeout"
# The fuzzers, for a bounded time each (clang and libFuzzer; scripts/fuzz.sh
# says more). Release runs only: a sanitizer build already replays the
# corpora above. UAVBENCH_FUZZ_SECONDS=0 skips them.
if ! grep -q '^UAVBENCH_SANITIZE:BOOL=ON' CMakeCache.txt && [ "${UAVBENCH_FUZZ_SECONDS:-15}" != 0 ]; then
  bash "$root/scripts/fuzz.sh" "${UAVBENCH_FUZZ_SECONDS:-15}"
fi
