#!/usr/bin/env bash
# A real single-node Slurm cluster for tests: munged, slurmctld and slurmd on this machine, with
# a generated slurm.conf, all state under one folder. Needs root (as CI runs).
#   source slurm_cluster.sh; slurm_start DIR; ...; slurm_stop
# slurm_start exports SLURM_CONF so sbatch/squeue/scancel talk to this cluster.

slurm_start() {
  SLURM_TEST_DIR=$(mkdir -p "$1" && cd "$1" && pwd)
  local d=$SLURM_TEST_DIR host cpus mem
  mkdir -p "$d/state" "$d/spool" "$d/log"
  host=$(hostname)
  cpus=$(nproc)
  mem=$(awk '/MemTotal/ {print int($2 / 1024 / 2)}' /proc/meminfo)
  head -c 1024 /dev/urandom > "$d/munge.key"
  chmod 600 "$d/munge.key"
  munged --key-file="$d/munge.key" --socket="$d/munge.sock" --pid-file="$d/munged.pid" \
    --log-file="$d/log/munged.log" --seed-file="$d/munge.seed" -f || return 1
  # Ports away from the defaults, so a real cluster on this machine is never disturbed.
  cat > "$d/slurm.conf" <<CONF
ClusterName=yuztest
SlurmctldHost=$host
AuthType=auth/munge
AuthInfo=socket=$d/munge.sock
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
SlurmctldPort=16917
SlurmdPort=16918
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
SwitchType=switch/none
MinJobAge=600
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$d/slurm.conf
  slurmctld -c -f "$SLURM_CONF" || return 1
  slurmd -f "$SLURM_CONF" || return 1
  local i
  for i in $(seq 1 60); do
    sinfo -h -o %t 2>/dev/null | grep -qE '^(idle|mix|alloc)' && return 0
    sleep 0.5
  done
  echo "slurm did not come up; logs in $d/log" >&2
  return 1
}

slurm_stop() {
  local d=$SLURM_TEST_DIR f
  [ -n "$d" ] || return 0
  for f in slurmd slurmctld munged; do
    [ -f "$d/$f.pid" ] && kill "$(cat "$d/$f.pid")" 2>/dev/null
  done
  sleep 1
  for f in slurmd slurmctld munged; do
    [ -f "$d/$f.pid" ] && kill -9 "$(cat "$d/$f.pid")" 2>/dev/null
  done
  return 0
}

# slurm_wait JOBID...: waits until none of the jobs is pending or running (at most 10 minutes).
slurm_wait() {
  local i
  for i in $(seq 1 1200); do
    [ -z "$(squeue -h -j "$(IFS=,; echo "$*")" 2>/dev/null)" ] && return 0
    sleep 0.5
  done
  echo "jobs $* still queued after 10 minutes" >&2
  return 1
}

# slurm_state JOBID: the job's final state (COMPLETED, FAILED, CANCELLED, ...), from scontrol.
slurm_state() {
  scontrol show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | sort -u | tr '\n' ' '
}
