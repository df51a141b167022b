#!/bin/sh
# A throwaway single-node Slurm cluster on localhost for the grls tests.
#   slurm_local.sh start DIR   writes DIR/slurm.conf, starts slurmctld and slurmd, waits until the
#                              node is idle; prints the SLURM_CONF to use (exit 77: Slurm absent)
#   slurm_local.sh stop DIR    stops both daemons
# Authentication is off (auth/none): the cluster listens on 127.0.0.1 only and lives as long as
# the test.
set -eu
cmd=$1
dir=$2
if [ "$cmd" = stop ]; then
  for d in slurmd slurmctld; do
    if [ -f "$dir/$d.pid" ]; then
      pid=$(cat "$dir/$d.pid")
      kill "$pid" 2>/dev/null || true
      for i in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -9 "$pid" 2>/dev/null || true
    fi
  done
  exit 0
fi
for p in slurmctld slurmd sbatch sinfo; do
  command -v $p >/dev/null 2>&1 || { echo "$p not found" >&2; exit 77; }
done
mkdir -p "$dir/state" "$dir/spool"
node=grlsnode
cpus=$(nproc)
user=$(id -un)
# Ports from the process id, so that concurrent test runs do not collide.
base=$((20000 + ($$ % 2000) * 2))
cat > "$dir/slurm.conf" <<CONF
ClusterName=grlstest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$base
SlurmdPort=$((base + 1))
AuthType=auth/none
CredType=cred/none
SlurmUser=$user
SlurmdUser=root
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=300
NodeName=$node NodeAddr=127.0.0.1 NodeHostname=localhost CPUs=$cpus State=UNKNOWN
PartitionName=grls Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$dir/slurm.conf"
slurmctld -f "$SLURM_CONF" -i
slurmd -f "$SLURM_CONF" -N $node
for i in $(seq 150); do
  state=$(sinfo -h -n $node -o %T 2>/dev/null || true)
  case "$state" in
    idle*) echo "$SLURM_CONF"; exit 0 ;;
  esac
  sleep 0.2
done
echo "the node did not become idle (state '$state'); see $dir/*.log" >&2
exit 1
