# Run the study on a SLURM cluster through snakemake-executor-plugin-slurm (installed by
# `make`), from the login node:
#   .venv/bin/snakemake --profile profiles/slurm --workflow-profile none
# (without `--workflow-profile none` Snakemake also loads profiles/default, whose local
# default-resources then replace the ones below, account and partition included)
#
# Set your account and partition under default-resources. Snakemake reads every string
# there as a Python expression, so keep the inner quotes: "'my_account'" is the string
# my_account (passed as sbatch -A my_account). A bare my_account works too, but a name
# such as 2024-1 (a subtraction), 1e3 (a number) or input/threads (Snakemake objects)
# would not arrive as written.
executor: slurm
jobs: 100
latency-wait: 60
rerun-incomplete: true
show-failed-logs: true
# Job states come from sacct (the plugin's default; needs SLURM accounting). At a site
# without accounting storage (sacct: "Slurm accounting storage is disabled") Snakemake
# would wait forever: uncomment the next line to ask squeue instead (it needs the site's
# MinJobAge, `scontrol show config`, of at least 120 s, the default being 300 s).
# slurm-status-command: squeue
default-resources:
  slurm_account: "'your_account'"
  slurm_partition: "'your_partition'"
  mem_mb: 2000
  runtime: 30
# CPUs per job (sbatch --cpus-per-task): the rule's threads, unless cpus_per_task is set
set-threads:
  select_targets: 2
set-resources:
  select_targets:
    mem_mb: 1500
    runtime: 60
    cpus_per_task: 2
  analyse_gesture:
    mem_mb: 2000
    runtime: 30
  synthesise_gesture:
    mem_mb: 2000
    runtime: 60
