# A corpus of many short recordings on SLURM: the jobs of 25 recordings (read, differentiate,
# select targets, analyse) go to the cluster as one SLURM job, which runs them in turn on
# its CPUs, so that the cost of a submission (seconds: the queue, two Snakemake start-ups,
# the status polling) is paid once per 25 recordings instead of four times per recording.
# Used on top of profiles/slurm:
#   .venv/bin/snakemake --profile profiles/slurm --profile profiles/slurm-corpus
# Snakemake sizes a group job from its rules' resources (profiles/default): memory and
# CPUs of the jobs that run side by side, within --cores, and the sum of the runtimes of
# those that run in turn (on two cores, 21 recordings ask for 2 CPUs, 4 GB and 44 h,
# for minutes of work): lower group-components where a partition's time limit is shorter.
# Inside a group job the jobs run one at a time: snakemake-executor-plugin-slurm (2.8)
# starts the group's Snakemake with --jobs 1 (its issue #469), so a group holds the CPUs
# of its widest job (select_targets: 2) and mostly uses one, and each job inside pays a
# Snakemake start-up of its own (srun). On one 2-CPU node this profile runs the corpus at
# a third of a local run's recordings per minute (results/benchmarks/corpus.csv, the
# node's load below 1); where a corpus fits one node, Snakemake inside one allocation
# does better (README, "Study a folder of your own recordings").
groups:
  make_gesture: recording
  estimate_kinematics: recording
  select_targets: recording
  analyse_gesture: recording
group-components:
  recording: 25
