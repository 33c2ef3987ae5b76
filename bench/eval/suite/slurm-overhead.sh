#!/usr/bin/env bash
# What the Slurm backend costs (issue 16): suites/smoke.yaml (20 cells) on
# the single-node Slurm of scripts/slurm-local.sh against the local backend
# with --jobs 2, RUNS times each, alternating so that both see the same load;
# and the submission alone (`--detach`, then scancel) per cell. Prints a
# Markdown table of medians; run as root (slurmd).
#
#   bench/eval/suite/slurm-overhead.sh [RUNS] [BUILD_DIR] > results/bench/slurm-overhead.md
set -euo pipefail
root="$(cd "$(dirname "$0")/../../.." && pwd)"
runs="${1:-3}"
build="$(cd "${2:-$root/build}" && pwd)"
uavbench="$build/uavbench"
work="$(mktemp -d /tmp/uavbench-slurm-bench.XXXXXX)"
export SLURM_LOCAL_PORT="${SLURM_LOCAL_PORT:-17817}"
eval "$(bash "$root/scripts/slurm-local.sh" start "$work/slurm")"
trap 'bash "$root/scripts/slurm-local.sh" stop "$work/slurm"; rm -rf "$work"' EXIT

seconds() { local start end; start=$(date +%s.%N); "$@" > /dev/null 2>&1; end=$(date +%s.%N); calc "$end - $start" 3; echo; }
calc() { awk "BEGIN {printf \"%.${2}f\", $1}"; }
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

cells=20
: > "$work/local"; : > "$work/slurm-times"; : > "$work/submit"
for i in $(seq "$runs"); do
  echo "run $i of $runs" >&2
  seconds "$uavbench" suite "$root/suites/smoke.yaml" --out "$work/local-$i" --jobs 2 --quiet --no-report >> "$work/local"
  seconds "$uavbench" suite "$root/suites/smoke.yaml" --out "$work/slurm-$i" --backend slurm --quiet --no-report \
    --poll-every 0.5 >> "$work/slurm-times"
  seconds "$uavbench" suite "$root/suites/smoke.yaml" --out "$work/detach-$i" --backend slurm --quiet --detach >> "$work/submit"
  scancel --name=uavbench-smoke || true
  while squeue -h --name=uavbench-smoke | grep -q .; do sleep 0.5; done
done

local_s=$(median < "$work/local")
slurm_s=$(median < "$work/slurm-times")
submit_s=$(median < "$work/submit")
cat <<EOF
# The Slurm backend's overhead

\`bench/eval/suite/slurm-overhead.sh $runs\` on $(nproc) cores ($(lscpu | sed -n 's/^Model name: *//p')), $(date -u +%Y-%m-%d),
the single-node Slurm of \`scripts/slurm-local.sh\` (2 CPUs, one per task), medians of $runs runs:

| | wall time | per cell |
| --- | --- | --- |
| \`suites/smoke.yaml\`, local backend, \`--jobs 2\` | $(calc "$local_s" 1) s | $(calc "$local_s / $cells" 2) s |
| the same on Slurm (\`--poll-every 0.5\`) | $(calc "$slurm_s" 1) s | $(calc "$slurm_s / $cells" 2) s |
| Slurm / local | $(calc "$slurm_s / $local_s" 2) | |
| submission alone (\`--detach\`: checks, batch script, \`sbatch\`) | $(calc "$submit_s" 2) s | $(calc "$submit_s / $cells" 3) s |

Every run: $(paste -sd' ' "$work/local") s local, $(paste -sd' ' "$work/slurm-times") s Slurm, $(paste -sd' ' "$work/submit") s submitting.
EOF
