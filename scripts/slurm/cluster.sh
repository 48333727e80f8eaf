#!/usr/bin/env bash
# A single-node Slurm cluster in a folder of its own, for tests and for trying scripts/slurm/
# on one machine (docs/scale-out.md). Needs root (the daemons run as root and munge), Debian's
# slurm-wlm and munge (scripts/install-deps.sh --slurm), and no systemd.
#   scripts/slurm/cluster.sh start DIR    writes DIR/slurm.conf, starts munged, slurmctld, slurmd;
#                                         exit 0 once the node is idle, 77 when the daemons cannot start
#   scripts/slurm/cluster.sh stop DIR     shuts the cluster down and waits until no daemon is left
# Then point every Slurm command at it: export SLURM_CONF=DIR/slurm.conf
# CCVFH_CLUSTER_OWNER=PID: stop the cluster by itself once that process has ended (a test killed
# by its timeout must not leave daemons behind).
# Only loopback addresses are used. munged gets its own key and socket, so a system munged (if
# any) is left alone. Sockets live in a short folder of their own under /tmp (named in
# DIR/runtime.path): a Unix socket path must stay under 108 bytes, and the munge user must be
# able to reach it even when DIR sits under a private folder.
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
  local m=
  [[ -f $dir/runtime.path ]] && m=$(cat "$dir/runtime.path")
  for f in "$dir/d.pid" "$dir/ctld.pid" ${m:+"$m/key/munged.pid"}; do
    [[ -f $f ]] || continue
    pid=$(cat "$f")
    # scontrol shutdown ends both Slurm daemons; munged (and any straggler) gets a TERM, then a KILL.
    wait_for 50 bash -c "! kill -0 $pid" || kill "$pid" 2>/dev/null || true
    wait_for 50 bash -c "! kill -0 $pid" || kill -9 "$pid" 2>/dev/null || true
    rm -f "$f"
  done
  if [[ -n $m ]]; then rm -rf "$m"; rm -f "$dir/runtime.path"; fi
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
  mkdir -p "$dir/ctld"
  local m
  m=$(mktemp -d /tmp/ccvfh-slurm.XXXXXX)
  echo "$m" > "$dir/runtime.path"
  mkdir -p "$m/d"
  # The key's folder is munge's alone; the socket's must be searchable by every user.
  mkdir -p "$m/key" "$m/socket"
  chown munge:munge "$m/key" "$m/socket"
  chmod 0755 "$m" "$m/socket"
  chmod 0700 "$m/key"
  runuser -u munge -- mungekey --create --keyfile="$m/key/munge.key"
  chmod 0400 "$m/key/munge.key"
  runuser -u munge -- munged --socket="$m/socket/munge.socket" --key-file="$m/key/munge.key" \
    --pid-file="$m/key/munged.pid" --log-file="$m/key/munged.log" --seed-file="$m/key/munged.seed" 2>"$dir/munged.err" \
    || { cat "$dir/munged.err" >&2; stop; skip "munged did not start"; }
  # Two free loopback ports: a system Slurm, or a second test cluster, may hold the default ones.
  local ports=() port
  for ((port = 20000 + RANDOM % 20000; ${#ports[@]} < 2 && port < 65000; port++)); do
    (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null || ports+=("$port")
  done
  (( ${#ports[@]} == 2 )) || { stop; skip "no free loopback port"; }
  cat > "$dir/slurm.conf" <<CONF
ClusterName=ccvfh-ci
SlurmctldHost=localhost
SlurmctldPort=${ports[0]}
SlurmdPort=${ports[1]}
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$m/socket/munge.socket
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
SlurmdSpoolDir=$m/d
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
  if [[ -n ${CCVFH_CLUSTER_OWNER:-} ]]; then
    owner=$CCVFH_CLUSTER_OWNER
    (while kill -0 "$owner" 2>/dev/null; do sleep 1; done; stop) </dev/null >/dev/null 2>&1 &
    disown
  fi
  echo "cluster: up in $dir (export SLURM_CONF=$dir/slurm.conf)" >&2
}

case $cmd in
  start) start ;;
  stop) stop ;;
  *) echo "usage: scripts/slurm/cluster.sh start|stop DIR" >&2; exit 2 ;;
esac
