# Slurm through sbatch and scontrol (Snakemake 7's generic cluster mode), for a
# cluster with or without job accounting: each job submitted with its rule's threads,
# mem_mb and runtime (minutes) as the request, its state read by status.sh. Add
# --partition/--account to the sbatch line where your cluster needs them.
cluster: "sbatch --parsable --job-name=topocover-{rule} --cpus-per-task={threads} --mem={resources.mem_mb} --time={resources.runtime} --output=slurm-%j.out"
cluster-status: "status.sh"
jobs: 100
latency-wait: 30
keep-going: true
rerun-incomplete: true
max-status-checks-per-second: 5
default-resources:
  - mem_mb=1000
  - runtime=30
