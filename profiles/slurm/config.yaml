# Run the study on a SLURM cluster: snakemake --profile profiles/slurm
# (needs snakemake-executor-plugin-slurm, installed by `make`; set your account/partition).
executor: slurm
jobs: 100
latency-wait: 60
rerun-incomplete: true
show-failed-logs: true
default-resources:
  slurm_account: "your_account"
  slurm_partition: "your_partition"
  mem_mb: 2000
  runtime: 30
  cpus_per_task: 1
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
