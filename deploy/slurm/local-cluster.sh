#!/usr/bin/env bash
# A single-node Slurm cluster on this machine, for trying and testing the job array
# (deploy/slurm/experiment.sbatch) without a real cluster.
#
#   deploy/slurm/local-cluster.sh start     start munged, slurmctld and slurmd; prints the SLURM_CONF to export
#   deploy/slurm/local-cluster.sh stop      cancel its jobs and stop the three daemons
#   deploy/slurm/local-cluster.sh status    whether it runs, and its node and queue
#   deploy/slurm/local-cluster.sh run CMD…  start, run CMD with SLURM_CONF set, stop (also when CMD fails)
#
# Needs Debian's slurm-wlm and munge (apt-get install slurm-wlm munge) and root: the daemons run as
# root with ProctrackType=proctrack/linuxproc and TaskPlugin=task/none, so no cgroups and no systemd
# are needed. Everything it makes lives in WALKER_SLURM_DIR (default /tmp/walker-slurm): its own
# munge key and socket, slurm.conf, state, spool, pid and log files; it stops only the daemons whose
# pid files are there, and leaves any other Slurm or munge on the machine alone. Ports:
# WALKER_SLURM_PORT (slurmctld, default 16817) and the one after it (slurmd).
set -euo pipefail

state="${WALKER_SLURM_DIR:-/tmp/walker-slurm}"
ctld_port="${WALKER_SLURM_PORT:-16817}"
slurmd_port=$((ctld_port + 1))
node=walker-node
conf="$state/slurm.conf"
socket="$state/munge/munge.socket"
export SLURM_CONF="$conf"

say() { printf 'local-cluster: %s\n' "$*" >&2; }
fail() { say "$*"; exit 1; }

pid_alive() { [[ -f "$1" ]] && kill -0 "$(cat "$1")" 2>/dev/null; }

# Stops the daemon whose pid file is $1: SIGTERM, then SIGKILL after 10 s.
stop_daemon() {
  local pidfile="$1" name="$2" pid
  if ! pid_alive "$pidfile"; then rm -f "$pidfile"; return 0; fi
  pid="$(cat "$pidfile")"
  kill -TERM "$pid" 2>/dev/null || true
  for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  if kill -0 "$pid" 2>/dev/null; then say "$name ($pid) did not stop in 10 s; killing it"; kill -KILL "$pid" 2>/dev/null || true; fi
  rm -f "$pidfile"
}

write_config() {
  local host cpus memory
  host="$(hostname -s)"
  cpus="$(nproc)"
  memory=$(( $(awk '/^MemTotal:/ { print $2 }' /proc/meminfo) / 1024 - 512 ))
  cat >"$conf" <<EOF
# Written by deploy/slurm/local-cluster.sh: one node, this machine.
ClusterName=walker
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$state/slurmctld
SlurmdSpoolDir=$state/slurmd
SlurmctldPidFile=$state/slurmctld.pid
SlurmdPidFile=$state/slurmd.pid
SlurmctldLogFile=$state/slurmctld.log
SlurmdLogFile=$state/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
ReturnToService=2
SlurmdParameters=config_overrides
# Seconds between the SIGTERM and the SIGKILL of a cancelled job; finished jobs stay visible 5 min.
KillWait=10
MinJobAge=300
NodeName=$node NodeHostname=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=walker Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
}

start() {
  [[ "$(id -u)" == 0 ]] || fail "must run as root (the daemons run as root without cgroups)"
  for tool in munged slurmctld slurmd sinfo; do
    command -v "$tool" >/dev/null || fail "$tool not found: apt-get install slurm-wlm munge"
  done
  if pid_alive "$state/slurmctld.pid" || pid_alive "$state/slurmd.pid" || pid_alive "$state/munge/munged.pid"; then
    say "already running in $state; stopping it first"
    stop
  fi
  rm -rf "$state"
  mkdir -p "$state/munge" "$state/slurmctld" "$state/slurmd"
  chmod 0700 "$state" "$state/munge"
  write_config

  # munge: a key of its own, on a socket of its own.
  dd if=/dev/urandom of="$state/munge/munge.key" bs=1024 count=1 status=none
  chmod 0400 "$state/munge/munge.key"
  munged --force --key-file="$state/munge/munge.key" --socket="$socket" --pid-file="$state/munge/munged.pid" \
    --log-file="$state/munge/munged.log" --seed-file="$state/munge/munged.seed" \
    || fail "munged did not start; see $state/munge/munged.log"

  slurmctld -f "$conf" || fail "slurmctld did not start; see $state/slurmctld.log"
  slurmd -f "$conf" -N "$node" || fail "slurmd did not start; see $state/slurmd.log"

  # Ready when the node is idle (it registers within a few seconds).
  local node_state=""
  for _ in $(seq 120); do
    node_state="$(sinfo -h -N -n "$node" -o %T 2>/dev/null || true)"
    [[ "$node_state" == idle ]] && break
    sleep 0.5
  done
  if [[ "$node_state" != idle ]]; then
    say "the node did not become idle in 60 s (state '${node_state:-none}'); logs in $state"
    tail -n 20 "$state/slurmctld.log" "$state/slurmd.log" >&2 || true
    stop
    exit 1
  fi
  say "running: $(nproc) CPUs on node $node; export SLURM_CONF=$conf"
}

stop() {
  if pid_alive "$state/slurmctld.pid"; then
    # Cancel its jobs and give them KillWait to end, so that no task outlives the cluster.
    scancel --quiet --full --partition=walker 2>/dev/null || true
    for _ in $(seq 150); do
      [[ -z "$(squeue -h -t RUNNING,COMPLETING,PENDING -o %i 2>/dev/null)" ]] && break
      sleep 0.1
    done
  fi
  stop_daemon "$state/slurmd.pid" slurmd
  stop_daemon "$state/slurmctld.pid" slurmctld
  stop_daemon "$state/munge/munged.pid" munged
  say "stopped (logs kept in $state)"
}

status() {
  if ! pid_alive "$state/slurmctld.pid"; then say "not running"; return 1; fi
  sinfo -N -n "$node"
  squeue
}

case "${1:-}" in
  start) start ;;
  stop) stop ;;
  status) status ;;
  run)
    shift
    [[ $# -gt 0 ]] || fail "run needs a command"
    start
    trap stop EXIT
    trap 'exit 130' INT
    trap 'exit 143' TERM
    "$@"
    ;;
  *) fail "usage: $0 start|stop|status|run CMD…" ;;
esac
