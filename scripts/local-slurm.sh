#!/usr/bin/env bash
# A single-node Slurm cluster on localhost in a directory of its own, for the tests (issue 13).
#
#   scripts/local-slurm.sh start DIR   writes DIR/slurm.conf and a munge key, starts munged,
#                                      slurmctld and slurmd, waits until the node is idle
#   scripts/local-slurm.sh stop DIR    stops the three daemons (by the pids in DIR)
#   scripts/local-slurm.sh env DIR     prints the `export` lines a client needs
#
# Installs nothing (scripts/install-deps.sh brings slurm-wlm and munge). Runs as root (the
# daemons run as root: SlurmUser=root; CI runs as root). No cgroups: proctrack/linuxproc,
# task/none. Everything lives in DIR (state, spool, logs, munge socket and key), so several
# clusters may run at once on different ports. Clients find the cluster with
# SLURM_CONF=DIR/slurm.conf (printed by `env`). Exit status: 0 when the node is idle, 1 with a
# message that says why not (missing program, not root, a daemon that died: its log's tail).
#
# Environment: RS_SLURM_PORT first port tried for slurmctld (default 16817; slurmd takes the
# next one; the first free pair from there is used), RS_SLURM_TIMEOUT seconds to wait for the
# idle node (default 60).
set -euo pipefail

die() {
  echo "local-slurm: $*" >&2
  exit 1
}

usage() { die "usage: $0 start|stop|env DIR"; }

[ $# -eq 2 ] || usage
action=$1
DIR=$(mkdir -p "$2" && cd "$2" && pwd) || die "cannot create $2"

# Stops a daemon by the pid its file names; waits up to 10 s, then SIGKILL.
stop_pid_file() {
  local file=$1 pid
  [ -s "$file" ] || return 0
  pid=$(cat "$file")
  if kill -0 "$pid" 2>/dev/null; then
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 100); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
    kill -9 "$pid" 2>/dev/null || true
  fi
  rm -f "$file"
}

do_stop() {
  # Jobs still queued or running first (a test that failed half-way): their steps would
  # outlive slurmd. Then slurmd: it would otherwise keep retrying a controller that is gone.
  if [ -s "$DIR/run/slurmctld.pid" ] && kill -0 "$(cat "$DIR/run/slurmctld.pid")" 2>/dev/null; then
    SLURM_CONF="$DIR/slurm.conf" timeout 10 scancel --user="$(id -un)" >/dev/null 2>&1 || true
    for _ in $(seq 50); do
      [ -n "$(SLURM_CONF="$DIR/slurm.conf" timeout 5 squeue -h -o %i 2>/dev/null)" ] || break
      sleep 0.2
    done
  fi
  stop_pid_file "$DIR/run/slurmd.pid"
  stop_pid_file "$DIR/run/slurmctld.pid"
  stop_pid_file "$DIR/run/munged.pid"
}

# True when something listens on 127.0.0.1:PORT.
port_busy() { (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

# Prints the last lines of a log, for a message saying why a daemon did not come up.
log_tail() {
  if [ -s "$1" ]; then
    echo "--- last lines of $1:"
    tail -n 15 "$1"
  else
    echo "--- $1 is empty or missing"
  fi
}

do_start() {
  local missing=() p
  for p in munged mungekey slurmctld slurmd sinfo sbatch squeue scancel scontrol; do
    command -v "$p" >/dev/null 2>&1 || PATH="$PATH:/usr/sbin:/sbin" command -v "$p" \
      >/dev/null 2>&1 || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] ||
    die "Slurm cannot start: missing ${missing[*]} (install slurm-wlm and munge: bash scripts/install-deps.sh)"
  [ "$(id -u)" -eq 0 ] || die "Slurm cannot start: the daemons need root (SlurmUser=root); run as root"
  export PATH="$PATH:/usr/sbin:/sbin"
  [ ! -s "$DIR/run/slurmctld.pid" ] || ! kill -0 "$(cat "$DIR/run/slurmctld.pid")" 2>/dev/null ||
    die "a cluster already runs in $DIR (stop it first)"

  mkdir -p "$DIR"/{state,spool,log,run,munge}
  chmod 700 "$DIR/munge"

  # Ports: the first free pair from RS_SLURM_PORT.
  local port=${RS_SLURM_PORT:-16817} tries=0
  while port_busy "$port" || port_busy "$((port + 1))"; do
    port=$((port + 2))
    tries=$((tries + 1))
    [ $tries -lt 50 ] || die "Slurm cannot start: no free port pair from ${RS_SLURM_PORT:-16817}"
  done

  # The node as slurmd sees it: its real CPUs, layout and memory.
  local hw host
  hw=$(slurmd -C 2>/dev/null | head -n 1) || true
  [[ "$hw" == NodeName=* ]] || die "Slurm cannot start: 'slurmd -C' printed no node line: $hw"
  host=$(hostname -s)
  hw=${hw#NodeName=* }  # CPUs=.. Boards=.. ... RealMemory=..

  cat >"$DIR/slurm.conf" <<EOF
# A one-node cluster written by scripts/local-slurm.sh (rotorsweep tests).
ClusterName=rslocal
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
CryptoType=crypto/munge
AuthInfo=socket=$DIR/munge/munge.socket
StateSaveLocation=$DIR/state
SlurmdSpoolDir=$DIR/spool
SlurmctldPidFile=$DIR/run/slurmctld.pid
SlurmdPidFile=$DIR/run/slurmd.pid
SlurmctldLogFile=$DIR/log/slurmctld.log
SlurmdLogFile=$DIR/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SwitchType=switch/none
MpiDefault=none
MailProg=/bin/true
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
SlurmdParameters=config_overrides
# Short turn-around for small test arrays: schedule on every event and every 2 s (dependencies
# are re-tested by the main scheduler), forget finished jobs after 5 min.
SchedulerType=sched/backfill
SchedulerParameters=sched_interval=2,sched_min_interval=100000,bf_interval=2,batch_sched_delay=0,default_queue_depth=1000
MinJobAge=300
MessageTimeout=10
SlurmctldTimeout=30
SlurmdTimeout=60
InactiveLimit=0
KillWait=5
MaxArraySize=100001
MaxJobCount=200000
NodeName=$host NodeAddr=127.0.0.1 NodeHostname=$host $hw State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
EOF

  # munge: a fresh key, a socket in DIR (not the system one).
  [ -s "$DIR/munge/munge.key" ] || mungekey --create --keyfile="$DIR/munge/munge.key" --force \
    >/dev/null 2>&1 || dd if=/dev/urandom of="$DIR/munge/munge.key" bs=1024 count=1 status=none
  chmod 400 "$DIR/munge/munge.key"
  munged --force --key-file="$DIR/munge/munge.key" --socket="$DIR/munge/munge.socket" \
    --pid-file="$DIR/run/munged.pid" --log-file="$DIR/log/munged.log" \
    --seed-file="$DIR/munge/munge.seed" ||
    die "Slurm cannot start: munged failed to start
$(log_tail "$DIR/log/munged.log")"

  export SLURM_CONF="$DIR/slurm.conf"
  # -c: a fresh state (no jobs of an earlier cluster in this DIR); -i: ignore a stale one.
  slurmctld -f "$DIR/slurm.conf" -c -i ||
    { do_stop; die "Slurm cannot start: slurmctld failed
$(log_tail "$DIR/log/slurmctld.log")"; }
  slurmd -f "$DIR/slurm.conf" -N "$host" ||
    { do_stop; die "Slurm cannot start: slurmd failed
$(log_tail "$DIR/log/slurmd.log")"; }

  local timeout=${RS_SLURM_TIMEOUT:-60} t0 state=""
  t0=$(date +%s)
  while :; do
    state=$(sinfo -h -n "$host" -o '%T' 2>/dev/null | head -n 1 || true)
    case "$state" in
      idle) break ;;
      drain* | down* | fail*)
        scontrol update nodename="$host" state=resume >/dev/null 2>&1 || true ;;
    esac
    if [ $(($(date +%s) - t0)) -ge "$timeout" ]; then
      local why
      why="$(scontrol show node "$host" 2>&1 | grep -i -E 'State|Reason' || true)
$(log_tail "$DIR/log/slurmctld.log")
$(log_tail "$DIR/log/slurmd.log")"
      do_stop
      die "Slurm cannot start: node $host not idle after ${timeout} s (state: '${state:-no answer}')
$why"
    fi
    sleep 0.2
  done
  echo "local-slurm: node $host idle in $(($(date +%s) - t0)) s (ports $port, $((port + 1)));" \
    "export SLURM_CONF=$DIR/slurm.conf"
}

case "$action" in
  start) do_start ;;
  stop) do_stop ;;
  env) echo "export SLURM_CONF=$DIR/slurm.conf" ;;
  *) usage ;;
esac
