#!/usr/bin/env bash
# A private single-node Slurm cluster (munge, slurmctld, slurmd; no systemd)
# under one directory, for testing cluster submission on this machine:
#
#   deploy/slurm/local-cluster.sh start DIR   # prints: export SLURM_CONF=DIR/etc/slurm.conf
#   deploy/slurm/local-cluster.sh stop DIR
#
# Nothing outside DIR is used: its own munge key and socket, state, spool,
# logs. Daemons are stopped by the PIDs recorded in DIR/pids, never by name.
# Needs root (slurmd launches tasks) and Debian's munge, slurmctld, slurmd,
# slurm-client (deploy/install-deps.sh). Recipe: ../shared/design/local-slurm.md.
set -euo pipefail

cmd=${1:?usage: local-cluster.sh start|stop DIR}
dir=$(mkdir -p "${2:?usage: local-cluster.sh start|stop DIR}" && cd "$2" && pwd)
node=${LOCAL_SLURM_NODE:-bdlcnode}
conf=$dir/etc/slurm.conf

alive() {  # a PID that is running (a zombie counts as gone)
  [[ -r /proc/$1/stat ]] || return 1
  local state
  state=$(sed 's/^.*) //' "/proc/$1/stat" | cut -d' ' -f1)
  [[ $state != Z ]]
}

wait_for() {  # wait_for SECONDS COMMAND...: polls every 50 ms
  local deadline=$((SECONDS + $1)); shift
  until "$@" >/dev/null 2>&1; do
    (( SECONDS < deadline )) || return 1
    sleep 0.05
  done
}

node_idle() { [[ $(sinfo -h -n "$node" -o %T 2>/dev/null) == idle ]]; }

start() {
  mkdir -p "$dir"/{etc,munge,state,spool,log,run}
  chmod 711 "$dir/munge"  # munged requires o+x on its socket's directory
  if [[ ! -s $dir/munge/munge.key ]]; then
    mungekey --create --keyfile="$dir/munge/munge.key" 2>/dev/null ||
      dd if=/dev/urandom of="$dir/munge/munge.key" bs=1 count=1024 status=none
    chmod 600 "$dir/munge/munge.key"
  fi
  : >"$dir/pids"
  munged --socket="$dir/munge/munge.socket" --key-file="$dir/munge/munge.key" --origin=127.0.0.1 \
    --log-file="$dir/log/munged.log" --pid-file="$dir/run/munged.pid" --seed-file="$dir/munge/munged.seed"
  cat "$dir/run/munged.pid" >>"$dir/pids"

  # The node as slurmd sees this machine (a larger RealMemory drains it).
  local hw cpus
  hw=$(slurmd -C | head -1 | sed 's/^NodeName=[^ ]* //; s/ UpTime=.*//')
  cpus=$(sed 's/.*CPUs=\([0-9]*\).*/\1/' <<<"$hw")
  cat >"$conf" <<CONF
ClusterName=bdlclocal
SlurmctldHost=localhost
SlurmctldPort=${LOCAL_SLURM_PORT:-6817}
SlurmdPort=$(( ${LOCAL_SLURM_PORT:-6817} + 1 ))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
MailProg=/bin/true
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0,sched_interval=1,bf_interval=1
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
EnforcePartLimits=ALL
ReturnToService=2
InactiveLimit=0
KillWait=5
MinJobAge=300
NodeName=$node NodeAddr=127.0.0.1 NodeHostname=$node $hw State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$conf
  slurmctld -f "$conf"
  wait_for 120 test -s "$dir/run/slurmctld.pid" || { echo "slurmctld did not start: $dir/log/slurmctld.log" >&2; exit 1; }
  cat "$dir/run/slurmctld.pid" >>"$dir/pids"
  wait_for 120 sh -c 'scontrol ping | grep -q UP' || { echo "slurmctld is not answering" >&2; exit 1; }
  slurmd -f "$conf" -N "$node"
  wait_for 120 test -s "$dir/run/slurmd.pid" || { echo "slurmd did not start: $dir/log/slurmd.log" >&2; exit 1; }
  cat "$dir/run/slurmd.pid" >>"$dir/pids"
  if ! wait_for 120 node_idle; then
    scontrol update nodename="$node" state=resume >/dev/null 2>&1 || true
    wait_for 120 node_idle || { echo "node $node is not idle: $(sinfo -h -o '%T %E')" >&2; exit 1; }
  fi
  echo "export SLURM_CONF=$conf  # $cpus CPUs on node $node"
}

stop() {
  export SLURM_CONF=$conf
  if [[ -f $conf ]] && scontrol ping 2>/dev/null | grep -q UP && [[ -n $(squeue -h -o %i 2>/dev/null) ]]; then
    # Jobs first, and the node idle again, so no task outlives slurmd.
    scancel --full --quiet 2>/dev/null || true
    wait_for 120 sh -c '[ -z "$(squeue -h)" ]' || true
    wait_for 120 node_idle || true
  fi
  [[ -f $dir/pids ]] || return 0
  local pids
  pids=$(cat "$dir/pids")
  for p in $pids; do alive "$p" && kill -TERM "$p" 2>/dev/null || true; done
  for p in $pids; do
    for _ in $(seq 100); do alive "$p" || break; sleep 0.05; done
    if alive "$p"; then kill -KILL "$p" 2>/dev/null || true; fi
  done
  rm -f "$dir/pids"
}

case $cmd in
  start) start ;;
  stop) stop ;;
  *) echo "usage: local-cluster.sh start|stop DIR" >&2; exit 2 ;;
esac
