#!/usr/bin/env bash
# Snakemake's --cluster-status for Slurm: a job's state as running, success or failed,
# from scontrol (which needs no job accounting), else from sacct.
state=$(scontrol show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2)
[[ -n "$state" ]] || state=$(sacct -n -X -j "$1" -o State 2>/dev/null | head -1 | tr -d ' +')
case "$state" in
  COMPLETED) echo success ;;
  PENDING | CONFIGURING | RUNNING | COMPLETING | SUSPENDED | REQUEUED | RESIZING | "") echo running ;;
  *) echo failed ;;
esac
