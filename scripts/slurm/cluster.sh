# A one-node Slurm cluster on this machine, for the tests and for trying sweep.sbatch: munged,
# slurmctld and slurmd started directly as root (no systemd, no cgroups: proctrack/linuxproc,
# task/none, no accounting), on localhost, every file under one folder. Sourced:
#
#   source scripts/slurm/cluster.sh
#   slurm_cluster_start DIR     # exports SLURM_CONF; waits until the node is idle
#   sbatch --array=1-4 scripts/slurm/sweep.sbatch SPEC.json OUT
#   slurm_wait JOBID...         # until none is queued or running (squeue: no accounting)
#   slurm_cluster_stop DIR      # stops the daemons, leaving nothing running
#
# Needs Debian's slurm-wlm and munge (scripts/test installs them).

slurm_cluster_start() {
  local dir=$1 node
  node=$(uname -n | cut -d. -f1)
  mkdir -p "$dir/state" "$dir/spool" "$dir/munge"
  chmod 755 "$dir"
  # munged refuses a key or socket folder others may write to, and runs as its own user.
  chown munge:munge "$dir/munge"
  chmod 755 "$dir/munge"
  [ -f "$dir/munge/munge.key" ] || runuser -u munge -- mungekey -c -k "$dir/munge/munge.key"
  runuser -u munge -- munged --socket="$dir/munge/munge.socket" \
    --key-file="$dir/munge/munge.key" --pid-file="$dir/munge/munged.pid" \
    --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed"
  cat >"$dir/slurm.conf" <<CONF
ClusterName=armcap
SlurmctldHost=$node(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
SlurmctldPort=${ARMCAP_SLURMCTLD_PORT:-6817}
SlurmdPort=${ARMCAP_SLURMD_PORT:-6818}
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=armcap Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$dir/slurm.conf
  slurmctld -f "$dir/slurm.conf"
  slurmd -f "$dir/slurm.conf" -N "$node"
  local waited=0
  until sinfo -h -o %t 2>/dev/null | grep -qx idle; do
    sleep 1
    waited=$((waited + 1))
    if [ $waited -ge 60 ]; then
      echo "slurm: the node did not come up in 60 s" >&2
      tail -n 20 "$dir/slurmctld.log" "$dir/slurmd.log" >&2 || true
      return 1
    fi
  done
}

# Waits until none of the jobs is queued or running (at most $ARMCAP_SLURM_WAIT seconds).
slurm_wait() {
  local waited=0 limit=${ARMCAP_SLURM_WAIT:-600}
  while [ -n "$(squeue -h -j "$(IFS=,; echo "$*")" 2>/dev/null)" ]; do
    sleep 1
    waited=$((waited + 1))
    if [ $waited -ge "$limit" ]; then
      echo "slurm: jobs $* still queued after $limit s" >&2
      squeue >&2 || true
      return 1
    fi
  done
}

slurm_cluster_stop() {
  local dir=$1 pid
  for pid in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munge/munged.pid"; do
    [ -f "$pid" ] && kill "$(cat "$pid")" 2>/dev/null || true
  done
  # Until every daemon has gone (a stopped cluster leaves nothing running).
  local waited=0
  for pid in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munge/munged.pid"; do
    while [ -f "$pid" ] && kill -0 "$(cat "$pid")" 2>/dev/null && [ $waited -lt 30 ]; do
      sleep 1
      waited=$((waited + 1))
    done
    [ -f "$pid" ] && kill -9 "$(cat "$pid")" 2>/dev/null || true
  done
}
