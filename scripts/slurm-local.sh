#!/usr/bin/env bash
# A single-node Slurm on this machine, for the Slurm backend's tests and for
# trying `uavbench suite --backend slurm` without a cluster (issue 16).
#
#   scripts/slurm-local.sh start [DIR]   # prints the SLURM_CONF line to export
#   scripts/slurm-local.sh stop  [DIR]
#   scripts/slurm-local.sh status [DIR]
#
# DIR (default /tmp/uavbench-slurm) holds everything: a munge key of its
# own, munged's socket, slurm.conf, the daemons' state, spool and logs. Run as
# root (slurmd starts the jobs as their users). Nothing outside DIR is
# touched: the system's munge and Slurm, if any, keep running, since this
# one listens on ports of its own (SLURM_LOCAL_PORT, default 16817, and the
# next one). The partition `local` has this node's CPUs and memory.
# With SLURM_LOCAL_OWNER=PID it stops by itself once process PID has ended.
set -euo pipefail

action="${1:-}"
dir="${2:-${SLURM_LOCAL_DIR:-/tmp/uavbench-slurm}}"
port="${SLURM_LOCAL_PORT:-16817}"

die() { echo "slurm-local: $*" >&2; exit 1; }

# Whether the daemon of pid file $1 is running.
pidfile_alive() {
  local pid
  pid="$(cat "$1" 2>/dev/null || true)"
  [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null
}

stop_pidfile() {
  local pidfile="$1"
  [ -f "$pidfile" ] || return 0
  local pid
  pid="$(cat "$pidfile" 2>/dev/null || true)"
  if pidfile_alive "$pidfile"; then
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  fi
  rm -f "$pidfile"
}

# A job outlives slurmd: its slurmstepd is a daemon of its own. Cancel the
# jobs while the controller still answers, then kill the session of any step
# of this DIR that is left (slurmd starts each step in DIR/log).
stop_jobs() {
  if [ -f "$dir/slurm.conf" ] && pidfile_alive "$dir/slurmctld.pid"; then
    local -x SLURM_CONF="$dir/slurm.conf"
    local jobs
    jobs="$(squeue -h -o %A 2>/dev/null || true)"
    if [ -n "$jobs" ]; then
      # shellcheck disable=SC2086  # one argument per job id
      scancel --quiet $jobs 2>/dev/null || true
      for _ in $(seq 50); do
        [ -z "$(squeue -h -t RUNNING,COMPLETING -o %A 2>/dev/null || true)" ] && break
        sleep 0.2
      done
    fi
  fi
  [ -d "$dir/log" ] || return 0
  local log proc sid
  log="$(cd "$dir/log" && pwd -P)"
  for proc in /proc/[0-9]*; do
    [ "$(cat "$proc/comm" 2>/dev/null)" = slurmstepd ] || continue
    [ "$(readlink "$proc/cwd" 2>/dev/null)" = "$log" ] || continue
    sid="$(ps -o sid= -p "${proc#/proc/}" 2>/dev/null | tr -d ' ')"
    [ -n "$sid" ] && pkill -KILL -s "$sid" 2>/dev/null || true
  done
}

stop() {
  stop_jobs
  stop_pidfile "$dir/slurmd.pid"
  stop_pidfile "$dir/slurmctld.pid"
  stop_pidfile "$dir/munged.pid"
}

start() {
  [ "$(id -u)" -eq 0 ] || die "start needs root (slurmd runs jobs as their users)"
  for tool in munged slurmctld slurmd sinfo; do
    command -v "$tool" >/dev/null || die "$tool not found; run scripts/install-deps.sh"
  done
  stop
  mkdir -p "$dir"/{state,spool,log}
  chmod 0755 "$dir"
  dir="$(cd "$dir" && pwd)"
  local host cpus mem
  host="$(hostname -s)"
  cpus="$(nproc)"
  mem="$(awk '/MemTotal/ {print int($2 / 1024 * 0.9)}' /proc/meminfo)"

  # munge: a key of its own, 1 KiB of randomness, readable by root only.
  if [ ! -s "$dir/munge.key" ]; then
    (umask 077 && head -c 1024 /dev/urandom > "$dir/munge.key")
  fi
  # The daemons get no terminal and no pipe of the caller's: a caller that
  # reads this script's output would otherwise wait for them to exit.
  munged --force --key-file="$dir/munge.key" --socket="$dir/munge.socket" --pid-file="$dir/munged.pid" \
    --log-file="$dir/log/munged.log" --seed-file="$dir/munged.seed" </dev/null >/dev/null 2>&1 \
    || die "munged did not start; see $dir/log/munged.log"

  cat > "$dir/slurm.conf" <<EOF
# Written by scripts/slurm-local.sh: one node, this machine.
ClusterName=uavbench-local
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
# Finished jobs stay visible to scontrol for ten minutes: the suite reads
# why a task ended (TIMEOUT, CANCELLED, OUT_OF_MEMORY) from there.
MinJobAge=600
KillWait=10
SlurmctldTimeout=30
SlurmdTimeout=30
MaxArraySize=10001
DefMemPerCPU=$((mem / cpus))
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF="$dir/slurm.conf"
  slurmctld -f "$SLURM_CONF" -i </dev/null >/dev/null 2>&1 || die "slurmctld did not start; see $dir/log/slurmctld.log"
  slurmd -f "$SLURM_CONF" </dev/null >/dev/null 2>&1 || die "slurmd did not start; see $dir/log/slurmd.log"
  # SLURM_LOCAL_OWNER=PID: this Slurm stops when that process ends, however
  # it ends (a test killed by its time limit leaves no daemons behind).
  if [ -n "${SLURM_LOCAL_OWNER:-}" ]; then
    setsid bash -c 'while kill -0 "$1" 2>/dev/null; do sleep 1; done; exec bash "$2" stop "$3"' \
      watch "$SLURM_LOCAL_OWNER" "$(realpath "$0")" "$dir" </dev/null >/dev/null 2>&1 &
  fi
  for _ in $(seq 100); do
    if sinfo -h -o %t 2>/dev/null | grep -qE '^(idle|mix|alloc)'; then
      echo "export SLURM_CONF=$SLURM_CONF"
      return 0
    fi
    sleep 0.2
  done
  die "the node did not come up within 20 s: $(sinfo -h -o '%t %E' 2>&1 | head -1); see $dir/log/"
}

case "$action" in
  start) start ;;
  stop) stop ;;
  status) SLURM_CONF="$dir/slurm.conf" sinfo ;;
  *) die "usage: scripts/slurm-local.sh start|stop|status [DIR]" ;;
esac
