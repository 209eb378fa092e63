# A single-node Slurm cluster on this machine for a test, sourced by it:
# `slurm_start DIR` starts munged, slurmctld and slurmd (Debian's slurm-wlm
# and munge, as scripts/install-deps installs them) with a private
# configuration, key, sockets, state and ports under DIR, and waits until the
# node is idle; `slurm_stop` ends exactly the daemons it started, by PID.
# SLURM_CONF is exported, so sbatch, squeue and sinfo talk to this cluster.
# (Known-good settings for Slurm 22.05 without systemd: DESIGN notes.)

slurm_pids=()

slurm_stop() {
  local pid
  for pid in "${slurm_pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${slurm_pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  slurm_pids=()
}

slurm_start() {
  local dir=$1 port_base=${2:-16817}
  for tool in munged mungekey slurmctld slurmd sbatch squeue sinfo; do
    command -v "$tool" >/dev/null || PATH=$PATH:/usr/sbin
    command -v "$tool" >/dev/null || { echo "slurm_start: no $tool (scripts/install-deps installs slurm-wlm and munge)"; return 1; }
  done
  mkdir -p "$dir/munge" "$dir/state" "$dir/spool" "$dir/log"
  chmod 755 "$dir/munge"
  mungekey --create --keyfile="$dir/munge/munge.key" --force >/dev/null 2>&1 || { echo "slurm_start: mungekey failed"; return 1; }
  chmod 600 "$dir/munge/munge.key"
  munged -F --force --socket="$dir/munge/munge.socket" --key-file="$dir/munge/munge.key" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/log/munged.log" --seed-file="$dir/munge/seed" \
    > "$dir/log/munged.out" 2>&1 &
  slurm_pids+=($!)
  local memory
  memory=$(awk '/MemTotal/ {print int($2 / 1024 / 2)}' /proc/meminfo)  # MB, half: below the real amount
  cat > "$dir/slurm.conf" <<EOF
ClusterName=leggotest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$port_base
SlurmdPort=$((port_base + 1))
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SchedulerParameters=batch_sched_delay=0
SlurmdParameters=config_overrides
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=$memory State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF=$dir/slurm.conf
  local k
  for k in $(seq 300); do [ -S "$dir/munge/munge.socket" ] && break; sleep 0.1; done
  slurmctld -D -f "$SLURM_CONF" > "$dir/log/slurmctld.out" 2>&1 &
  slurm_pids+=($!)
  slurmd -D -N localhost -f "$SLURM_CONF" > "$dir/log/slurmd.out" 2>&1 &
  slurm_pids+=($!)
  for k in $(seq 300); do
    if sinfo -h -o %t 2>/dev/null | grep -q '^idle'; then return 0; fi
    sleep 0.2
  done
  echo "slurm_start: the node never became idle; logs in $dir/log:"
  tail -n 20 "$dir"/log/* 2>/dev/null
  return 1
}
