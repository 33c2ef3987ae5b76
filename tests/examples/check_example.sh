#!/usr/bin/env bash
# check_example.sh EXAMPLE SOURCE BUILD STAGE COMPILER [LAUNCHER]
# Builds one of examples/ against the uavbench installed in STAGE and runs
# what its README shows: the new method listed, one run of it whose outputs
# exist and make sense, and a suite whose report has it; for the new
# environment, SAC trained on it through `train`, and resumed. Fails at the first
# step that does not hold, saying which.
set -euo pipefail
example=$1 source=$2 build=$3 stage=$4 compiler=$5 launcher=${6:-}

fail() { echo "check_example: $example: $*" >&2; exit 1; }
step() { echo "== $*"; }

rm -rf "$build"
mkdir -p "$build"
step "configure against $stage"
cmake -S "$source" -B "$build/build" -DCMAKE_PREFIX_PATH="$stage" -DCMAKE_CXX_COMPILER="$compiler" \
  ${launcher:+-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher"} > "$build/configure.log" 2>&1 \
  || { cat "$build/configure.log"; fail "configure failed"; }
grep -q "uavbench_DIR:PATH=$stage/" "$build/build/CMakeCache.txt" || fail "found a uavbench outside $stage"
# Our -march=native stays in our own targets: the package passes Eigen's
# alignment on as numbers instead (cmake/UavbenchEigenAlignment.cmake).
if grep -rq -e "-march" "$stage"/lib*/cmake/uavbench/; then fail "the installed package passes on -march flags"; fi
grep -rq "EIGEN_MAX_STATIC_ALIGN_BYTES=" "$stage"/lib*/cmake/uavbench/ || fail "the installed package does not pass on Eigen's alignment"
step "build"
cmake --build "$build/build" > "$build/build.log" 2>&1 || { cat "$build/build.log"; fail "build failed"; }
if grep -q "warning" "$build/build.log"; then cat "$build/build.log"; fail "the build has warnings"; fi
out=$build/out

case $example in
  custom-planner)
    program=$build/build/uavbench-bang-bang
    method=bang-bang
    step "listed by 'planners'"
    "$program" planners > "$build/planners.txt"
    grep -q "^bang-bang  " "$build/planners.txt" || fail "'planners' does not list bang-bang"
    grep -q "^ompl-sst  " "$build/planners.txt" || fail "'planners' lost the built-in planners"
    "$program" planners --settings | grep -q "torque_fraction = 1" || fail "bang-bang's settings are not listed"
    step "plan on a start that has to turn"
    "$program" plan --planner bang-bang --scene "$source/env1-turned.yaml" --time-limit 1 --seed 1 \
      --out "$out/plan" > "$build/plan.json" || fail "plan exited $? (0: landed without a collision)"
    grep -q '"clean":true' "$build/plan.json" || fail "plan's replay does not land: $(cat "$build/plan.json")"
    grep -q '"status": "exact"' "$out/plan/run.json" || fail "run.json: no exact solution"
    rows=$(wc -l < "$out/plan/path.csv")
    [ "$rows" -gt 100 ] || fail "path.csv has $rows lines; a flight of env1 has about 150"
    ;;
  custom-agent)
    program=$build/build/uavbench-linear-dpg
    method=linear-dpg
    step "listed by 'train --list-settings'"
    "$program" train --agent linear-dpg --list-settings > "$build/settings.txt"
    grep -q "^# linear-dpg: " "$build/settings.txt" || fail "'train --list-settings' does not know linear-dpg"
    grep -q "^actor_learning_rate: " "$build/settings.txt" || fail "linear-dpg's settings are not listed"
    step "train a few episodes, with updates"
    "$program" train --agent linear-dpg --scene env1 --episodes 3 --seed 1 --set warmup_steps=100 --quiet \
      --out "$out/train" > "$build/train.log" 2>&1 || { cat "$build/train.log"; fail "train failed"; }
    for file in policy.bin curve.csv run.json path.csv; do
      [ -s "$out/train/$file" ] || fail "train left no $file"
    done
    episodes=$(($(wc -l < "$out/train/curve.csv") - 1))
    [ "$episodes" -eq 3 ] || fail "curve.csv has $episodes episodes, not 3"
    step "eval the trained policy (loaded by name from policy.bin)"
    "$program" eval --policy "$out/train" --scene env1 --out "$out/eval" > "$build/eval.log" 2>&1 \
      || { cat "$build/eval.log"; fail "eval failed"; }
    [ -s "$out/eval/summary.json" ] || fail "eval left no summary.json"
    ;;
  custom-environment)
    program=$build/build/uavbench-point-mass
    step "listed by 'train --list-settings' with the step loop's settings"
    "$program" train --agent sac --scene point-mass:reach --list-settings > "$build/settings.txt"
    grep -q "^eval_every_steps: " "$build/settings.txt" || fail "point-mass:reach does not train in steps"
    step "refuse an unknown task and an episode budget, in one line each"
    if "$program" train --agent sac --scene point-mass:nowhere --steps 10 --seed 1 --out "$out/bad" 2> "$build/bad.err"; then
      fail "an unknown point-mass task trained"
    fi
    grep -q "no such point-mass task" "$build/bad.err" || fail "unknown task: $(cat "$build/bad.err")"
    [ ! -e "$out/bad" ] || fail "a refused run left $out/bad behind"
    if "$program" train --agent sac --scene point-mass:reach --episodes 3 --seed 1 --out "$out/bad" 2> "$build/bad.err"; then
      fail "point-mass:reach trained for --episodes"
    fi
    step "train SAC for 6000 steps: it learns to come to rest"
    "$program" train --agent sac --scene point-mass:reach --steps 6000 --seed 1 --quiet --set warmup_steps=1000 \
      --set eval_every_steps=1000 --set eval_episodes=5 --set max_episode_steps=200 --set hidden_units=64 \
      --out "$out/train" > "$build/train.log" 2>&1 || { cat "$build/train.log"; fail "train failed"; }
    for file in policy.bin best.bin curve.csv evals.csv run.json training_state.bin; do
      [ -s "$out/train/$file" ] || fail "train left no $file"
    done
    head -1 "$out/train/curve.csv" | grep -qx "episode,steps,env_steps,return,terminated,wall_s" \
      || fail "curve.csv columns: $(head -1 "$out/train/curve.csv")"
    episodes=$(($(wc -l < "$out/train/curve.csv") - 1))
    [ "$episodes" -eq 30 ] || fail "curve.csv has $episodes episodes of 200 steps, not 30"
    evaluations=$(($(wc -l < "$out/train/evals.csv") - 1))
    [ "$evaluations" -eq 6 ] || fail "evals.csv has $evaluations evaluations, not 6 (one per 1000 steps)"
    # Doing nothing scores about -67 from these starts (-x0² for 200 steps);
    # the untrained policy, evaluated at step 1000, far worse (-1680 when
    # measured); one that brings the mass to rest, better than -25 (-15.2).
    python3 - "$out/train/evals.csv" <<'PY' || fail "SAC did not learn point-mass:reach (evals.csv above)"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print(" ".join(f"{r['env_steps']}:{float(r['mean_return']):.1f}" for r in rows))
sys.exit(0 if float(rows[-1]["mean_return"]) > -25 and float(rows[-1]["mean_return"]) > float(rows[0]["mean_return"]) + 20 else 1)
PY
    step "resume to 7000 steps"
    "$program" train --resume "$out/train" --steps 7000 --quiet > "$build/resume.log" 2>&1 \
      || { cat "$build/resume.log"; fail "resume failed"; }
    evaluations=$(($(wc -l < "$out/train/evals.csv") - 1))
    [ "$evaluations" -eq 7 ] || fail "the resumed run has $evaluations evaluations, not 7"
    echo "check_example: $example: all checks hold"
    exit 0
    ;;
  *) fail "unknown example" ;;
esac

step "a suite with $method, run by the program itself"
"$program" suite "$source/suite.yaml" --out "$out/suite" --jobs 1 > "$build/suite.log" 2>&1 \
  || { cat "$build/suite.log"; fail "suite failed"; }
ls "$out"/suite/cells/"$method"/*/seed-1/cell.json > /dev/null 2>&1 || fail "no finished $method cell"
grep -q "| $method " "$out/suite/report.md" || fail "report.md has no row for $method"
echo "check_example: $example: all checks hold"
