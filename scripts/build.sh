#!/usr/bin/env bash
# Installs the dependencies and builds uavbench into ${UAVBENCH_BUILD_DIR:-build}.
# Extra arguments go to CMake's configure step, e.g. -DUAVBENCH_SANITIZE=ON.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
build_dir="${UAVBENCH_BUILD_DIR:-build}"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$build_dir" -j "$(nproc)"
