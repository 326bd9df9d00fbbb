#!/usr/bin/env bash
# A throwaway single-node Slurm cluster for the Slurm sweep tests (run as root):
#   slurm_cluster.sh start DIR CTLD_PORT SLURMD_PORT [OWNER_PID]
#       config, munged, slurmctld, slurmd in DIR; prints SLURM_CONF=DIR/slurm.conf once the node
#       takes jobs. With OWNER_PID, a watchdog stops the cluster when that process ends, even
#       if it is killed before it can (a test over its ctest timeout).
#   slurm_cluster.sh stop DIR
#       stops the daemons (and the watchdog) by their pid files and waits until they are gone.
# Everything (munge key and socket, state, spool, logs, pid files) lives in DIR; the ports are
# not Slurm's default 6817/6818, so a Slurm of the machine itself is left alone.
set -u
cmd=${1:-}
dir=${2:-}
[ -n "$cmd" ] && [ -n "$dir" ] || { echo "usage: $0 start|stop DIR [CTLD_PORT SLURMD_PORT]" >&2; exit 2; }

stop_pidfile() {  # stop_pidfile FILE: TERM the process, wait up to 20 s, KILL, wait it out
  local f=$1 pid
  [ -f "$f" ] || return 0
  pid=$(cat "$f" 2>/dev/null)
  if [ -n "$pid" ] && [ "$pid" != "$$" ] && kill -0 "$pid" 2>/dev/null; then
    kill -TERM "$pid" 2>/dev/null
    for _ in $(seq 200); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null
    while kill -0 "$pid" 2>/dev/null; do sleep 0.05; done
  fi
  rm -f "$f"
}

if [ "$cmd" = stop ]; then
  # slurmd first: it ends the job steps it runs before the controller goes.
  stop_pidfile "$dir/slurmd.pid"
  stop_pidfile "$dir/slurmctld.pid"
  stop_pidfile "$dir/munge/munged.pid"
  stop_pidfile "$dir/watchdog.pid"
  exit 0
fi
[ "$cmd" = start ] || { echo "unknown command $cmd" >&2; exit 2; }
ctld_port=${3:?CTLD_PORT}
slurmd_port=${4:?SLURMD_PORT}
owner=${5:-}
for b in munged mungekey slurmctld slurmd sbatch squeue; do
  command -v "$b" > /dev/null || { echo "$b not installed" >&2; exit 3; }
done
mkdir -p "$dir"/{key,munge,state,spool,log}
fail() {  # fail MESSAGE: say why with the daemons' logs, stop what started, exit 1
  echo "$1" >&2
  tail -n 20 "$dir"/log/*.log >&2 2>/dev/null
  bash "$0" stop "$dir"
  exit 1
}
if [ -n "$owner" ]; then
  setsid bash -c 'while kill -0 "$1" 2>/dev/null; do sleep 0.5; done; exec bash "$2" stop "$3"' \
    watchdog "$owner" "$0" "$dir" > /dev/null 2>&1 < /dev/null &
  echo $! > "$dir/watchdog.pid"
fi
# A port still held (a cluster of an earlier test shutting down) would kill the daemon.
for _ in $(seq 200); do
  ss -Htln "( sport = :$ctld_port or sport = :$slurmd_port )" | grep -q . || break
  sleep 0.1
done
chmod 700 "$dir/key"
chmod 755 "$dir" "$dir/munge"  # munged wants its socket directory readable by all
mungekey --create --keyfile="$dir/key/munge.key" || fail "mungekey failed"
munged --socket="$dir/munge/munge.sock" --key-file="$dir/key/munge.key" \
  --pid-file="$dir/munge/munged.pid" --log-file="$dir/log/munged.log" \
  --seed-file="$dir/key/munged.seed" || fail "munged did not start"
host=$(hostname -s)
cat > "$dir/slurm.conf" <<CONF
ClusterName=arenatest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.sock
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=arena Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$dir/slurm.conf"
slurmctld || fail "slurmctld did not start"
slurmd || fail "slurmd did not start"
dead() { [ -f "$1" ] && ! kill -0 "$(cat "$1")" 2>/dev/null; }  # its pid file, no process
deadline=$((SECONDS + 60))  # for the node to register and go idle
while [ $SECONDS -lt $deadline ]; do
  sleep 0.2
  dead "$dir/slurmctld.pid" && fail "slurmctld ended"
  dead "$dir/slurmd.pid" && fail "slurmd ended"
  if timeout 5 sinfo --noheader --format=%t 2>/dev/null | grep -qx idle; then
    echo "SLURM_CONF=$SLURM_CONF"
    exit 0
  fi
done
fail "the node did not become idle in 60 s"
