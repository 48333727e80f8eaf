#!/usr/bin/env bash
# A single-node Slurm cluster in a folder of its own, for tests and for trying scripts/slurm/
# on one machine (docs/scale-out.md). Needs root (the daemons run as root and munge), Debian's
# slurm-wlm and munge (scripts/install-deps.sh --slurm), and no systemd.
#   scripts/slurm/cluster.sh start DIR    writes DIR/slurm.conf, starts munged, slurmctld, slurmd;
#                                         exit 0 once the node is idle, 77 when the daemons cannot start
#   scripts/slurm/cluster.sh stop DIR     shuts the cluster down and waits until no daemon is left
# Then point every Slurm command at it: export SLURM_CONF=DIR/slurm.conf
# Only loopback addresses are used; munged gets its own key and socket in DIR, so a system
# munged (if any) is left alone.
set -euo pipefail
cmd=${1:-} dir=${2:-}
[[ -n $cmd && -n $dir ]] || { echo "usage: scripts/slurm/cluster.sh start|stop DIR" >&2; exit 2; }
skip() { echo "cluster: cannot start a Slurm cluster here: $*" >&2; exit 77; }

# Waits up to $1 tenths of a second for the command after it to succeed.
wait_for() {
  local tenths=$1; shift
  for ((i = 0; i < tenths; i++)); do "$@" >/dev/null 2>&1 && return 0; sleep 0.1; done
  return 1
}

stop() {
  export SLURM_CONF=$dir/slurm.conf
  [[ -f $SLURM_CONF ]] && scontrol shutdown >/dev/null 2>&1 || true
  local f pid
  for f in "$dir/d.pid" "$dir/ctld.pid" "$dir/munge/munged.pid"; do
    [[ -f $f ]] || continue
    pid=$(cat "$f")
    # scontrol shutdown ends both Slurm daemons; munged (and any straggler) gets a TERM, then a KILL.
    wait_for 50 bash -c "! kill -0 $pid" || kill "$pid" 2>/dev/null || true
    wait_for 50 bash -c "! kill -0 $pid" || kill -9 "$pid" 2>/dev/null || true
    rm -f "$f"
  done
}

start() {
  [[ $(id -u) -eq 0 ]] || skip "the daemons need root"
  local t
  for t in munged mungekey slurmctld slurmd sbatch sinfo scontrol; do
    command -v "$t" >/dev/null || skip "$t is not installed (scripts/install-deps.sh --slurm)"
  done
  id munge >/dev/null 2>&1 || skip "there is no munge user (install Debian's munge)"
  mkdir -p "$dir"
  dir=$(cd "$dir" && pwd)
  stop  # a cluster left in this folder by a killed run
  # The key's folder is munge's alone; the socket's must be searchable by every user.
  mkdir -p "$dir/ctld" "$dir/d" "$dir/munge" "$dir/munge-socket"
  chown munge:munge "$dir/munge" "$dir/munge-socket"
  chmod 0700 "$dir/munge"
  chmod 0755 "$dir" "$dir/munge-socket"
  [[ -f $dir/munge/munge.key ]] || runuser -u munge -- mungekey --create --keyfile="$dir/munge/munge.key"
  chmod 0400 "$dir/munge/munge.key"
  runuser -u munge -- munged --socket="$dir/munge-socket/munge.socket" --key-file="$dir/munge/munge.key" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed" \
    || skip "munged did not start ($dir/munge/munged.log)"
  cat > "$dir/slurm.conf" <<CONF
ClusterName=ccvfh-ci
SlurmctldHost=localhost
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge-socket/munge.socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SlurmdParameters=config_overrides
ReturnToService=2
# A dependent job starts as soon as the job it waits for ends: the scheduler runs on every
# event, and finished jobs leave slurmctld's memory after 30 s instead of 300 s.
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
MinJobAge=30
StateSaveLocation=$dir/ctld
SlurmdSpoolDir=$dir/d
SlurmctldPidFile=$dir/ctld.pid
SlurmdPidFile=$dir/d.pid
SlurmctldLogFile=$dir/ctld.log
SlurmdLogFile=$dir/d.log
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=2000 State=UNKNOWN
PartitionName=ci Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
  echo "CgroupPlugin=cgroup/v1" > "$dir/cgroup.conf"
  export SLURM_CONF=$dir/slurm.conf
  slurmctld -c || { stop; skip "slurmctld did not start ($dir/ctld.log)"; }
  slurmd -c -N localhost || { stop; skip "slurmd did not start ($dir/d.log)"; }
  wait_for 300 bash -c '[[ $(sinfo -h -n localhost -o %T) == idle ]]' \
    || { stop; skip "the node did not become idle in 30 s ($dir/d.log, $dir/ctld.log)"; }
  echo "cluster: up in $dir (export SLURM_CONF=$dir/slurm.conf)" >&2
}

case $cmd in
  start) start ;;
  stop) stop ;;
  *) echo "usage: scripts/slurm/cluster.sh start|stop DIR" >&2; exit 2 ;;
esac
