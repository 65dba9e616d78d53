#!/usr/bin/env bash
# Submit a Snakemake job script "to the cluster": run it as a separate background
# process and print its id (what sbatch/qsub would print).
set -euo pipefail
jobscript="${@: -1}"
nohup bash "$jobscript" > "${jobscript}.out" 2>&1 &
echo "$!"
