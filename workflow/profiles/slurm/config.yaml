# Snakemake 7.19 and later (Debian 12 ships 7.21): each job submitted to Slurm with
# sbatch, its rule's threads, mem_mb and runtime (minutes) as the request; set
# slurm_account and slurm_partition for your cluster (or drop them where none is needed).
slurm: true
jobs: 100
latency-wait: 30
keep-going: true
rerun-incomplete: true
default-resources:
  - slurm_partition=debug
  - mem_mb=1000
  - runtime=30
