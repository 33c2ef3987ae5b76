#!/usr/bin/env bash
# Installs the Debian 12 packages uavbench builds and runs with.
# Idempotent and quiet when everything is already present.
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libeigen3-dev          # networks, dynamics, linear algebra
  libopenblas-dev        # optional BLAS backend behind Eigen (UAVBENCH_USE_OPENBLAS)
  libfcl-dev libccd-dev  # collision world (cylinders vs sphere, broadphase)
  libompl-dev            # sampling-based planners
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libboost-program-options-dev
  libode-dev             # libompl-dev links against these but does not pull them in
  libnlopt-cxx-dev       # trajectory optimisation
  libmujoco-dev libmujoco2.2.2  # mujoco/: the locomotion tasks' physics (our models are built in)
  libqhull-dev           # libmujoco-dev's CMake package names its headers but does not pull them in
  libyaml-cpp-dev        # scene and suite files
  nlohmann-json3-dev     # run.json, summary.json
  libcli11-dev           # command line
  libgtest-dev libgmock-dev googletest  # tests
  libbenchmark-dev       # bench/
  gnuplot-nox            # report figures
  slurmctld slurmd slurm-client munge  # scripts/slurm-local.sh: the Slurm backend's tests run a real Slurm
  clang-14 libclang-rt-14-dev  # scripts/fuzz.sh: libFuzzer harnesses (fuzz/)
  pybind11-dev python3-pybind11 python3-dev  # python/: the uavbench module (docs/python.md)
  python3-numpy python3-pytest  # the module's arrays and its tests (python/tests)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq >/dev/null
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
