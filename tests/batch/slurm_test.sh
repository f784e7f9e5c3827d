#!/usr/bin/env bash
# The Snakemake workflow on a real Slurm: a single-node cluster (Debian's slurm-wlm,
# with munge for its authentication) started here on 127.0.0.1 in a temporary folder
# and stopped at the end; a small manifest through workflow/profiles/slurm-sbatch, each
# run a Slurm job; its merged table equals a local batch's but for the runs' times.
# Exits 77 (CTest: skipped), saying why, where Slurm cannot start.
#   tests/batch/slurm_test.sh TOPOCOVER DATASETS_DIR WORKFLOW_DIR
set -euo pipefail
bin="$1" datasets="$2" workflow="$3"
skip() { echo "SKIPPED: $*"; exit 77; }
for tool in munged slurmctld slurmd sbatch scontrol snakemake; do
  command -v "$tool" >/dev/null || skip "$tool is not installed (scripts/setup.sh installs slurm-wlm, munge and snakemake)"
done
[[ $(id -u) -eq 0 ]] || skip "the single-node Slurm here runs its daemons as root"
work="$(mktemp -d)"
cluster="$work/cluster"
mkdir -p "$cluster"/{spool,state,log,munge}
stop() {
  for pid in "$cluster/slurmd.pid" "$cluster/slurmctld.pid"; do
    [[ -f "$pid" ]] && kill "$(cat "$pid")" 2>/dev/null || true
  done
  munged --stop --socket="$cluster/munge/sock" >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap stop EXIT
dd if=/dev/urandom of="$cluster/munge/munge.key" bs=1024 count=1 2>/dev/null
chmod 400 "$cluster/munge/munge.key"
munged -f --key-file="$cluster/munge/munge.key" --socket="$cluster/munge/sock" \
  --pid-file="$cluster/munge/pid" --log-file="$cluster/munge/log" \
  --seed-file="$cluster/munge/seed" || skip "munged does not start"
port=$((20000 + RANDOM % 20000))
cat > "$cluster/slurm.conf" <<CONF
ClusterName=topocover-test
SlurmctldHost=localhost(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$cluster/munge/sock
CredType=cred/munge
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$cluster/state
SlurmdSpoolDir=$cluster/spool
SlurmctldPidFile=$cluster/slurmctld.pid
SlurmdPidFile=$cluster/slurmd.pid
SlurmctldLogFile=$cluster/log/slurmctld.log
SlurmdLogFile=$cluster/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
MpiDefault=none
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=4000 State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$cluster/slurm.conf"
slurmctld || skip "slurmctld does not start: $(tail -3 "$cluster/log/slurmctld.log" 2>/dev/null)"
slurmd || skip "slurmd does not start: $(tail -3 "$cluster/log/slurmd.log" 2>/dev/null)"
for _ in $(seq 60); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  sleep 0.5
done
sinfo -h -o %T 2>/dev/null | grep -q idle ||
  skip "the node does not come up: $(tail -3 "$cluster/log/slurmd.log" 2>/dev/null)"
echo "a single-node Slurm on 127.0.0.1:$port: $(sinfo -h -o '%P %D %T %c')"

cat > "$work/manifest.yml" <<YAML
matrix:
  kind: sim
  env: [$datasets/environments/corridor_3.env, $datasets/environments/wide_room_mm.env]
  planner: [topological, boustrophedon-oracle]
YAML
"$bin" batch "$work/manifest.yml" --out "$work/local" 2>/dev/null >/dev/null
"$bin" batch merge "$work/local" --out "$work/local/table.csv" >/dev/null
timeout 600 snakemake -s "$workflow/Snakefile" --directory "$work" \
  --profile "$workflow/profiles/slurm-sbatch" \
  --config manifest="$work/manifest.yml" out="$work/cluster-run" topocover="$bin" \
  >"$work/log" 2>&1 || { tail -30 "$work/log"; exit 1; }
jobs=$(ls "$work"/slurm-*.out 2>/dev/null | wc -l)
[[ $jobs -eq 4 ]] || { echo "expected 4 Slurm jobs, found $jobs job logs"; exit 1; }
python3 "$(dirname "$0")/same_tables.py" "$work/local/table.json" \
  "$work/cluster-run/table.json" "made as Slurm jobs"
