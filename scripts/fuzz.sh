#!/usr/bin/env bash
# Runs every libFuzzer harness of fuzz/ for a bounded time (issue 15).
#
#   scripts/fuzz.sh [SECONDS_PER_HARNESS] [HARNESS...]     (default 60 s, all)
#
# Builds build-fuzz/ with clang (-fsanitize=fuzzer,address,undefined), seeds
# each run with the committed corpus fuzz/corpus/NAME and keeps what the
# fuzzer adds in build-fuzz/corpus/NAME (not committed: it is regrown). A
# crash is written to fuzz/findings/NAME/ and the script exits 1: mend the
# reader, move the input to fuzz/regressions/NAME/ (ctest replays it in
# every build) and commit both.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
all=(scene suite vehicle path settings checkpoint)
if [ "$#" -gt 0 ]; then harnesses=("$@"); else harnesses=("${all[@]}"); fi

bash scripts/install-deps.sh
build=build-fuzz
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 -DUAVBENCH_FUZZ=ON \
    -DUAVBENCH_BUILD_BENCH=OFF >/dev/null
fi
targets=()
for h in "${harnesses[@]}"; do targets+=("${h}_fuzzer"); done
cmake --build "$build" -j "$(nproc)" --target "${targets[@]}" >/dev/null

status=0
for h in "${harnesses[@]}"; do
  mkdir -p "$build/corpus/$h" "fuzz/findings/$h"
  echo "fuzz: $h for ${seconds} s" >&2
  if ! "$build/fuzz/${h}_fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -max_len=65536 \
       -artifact_prefix="fuzz/findings/$h/" -print_final_stats=1 \
       "$build/corpus/$h" "fuzz/corpus/$h" > "$build/fuzz-$h.log" 2>&1; then
    echo "fuzz: $h FOUND A CRASH: see $build/fuzz-$h.log and fuzz/findings/$h/" >&2
    status=1
  fi
  grep -E "^stat::number_of_executed_units|^stat::new_units_added" "$build/fuzz-$h.log" | sed "s/^/fuzz: $h /" >&2 || true
  rmdir "fuzz/findings/$h" 2>/dev/null || true
done
rmdir fuzz/findings 2>/dev/null || true
exit $status
