# Used automatically by snakemake when run from the repository root.
cores: all
printshellcmds: true
show-failed-logs: true
rerun-incomplete: true
default-resources:
  mem_mb: 2000
  runtime: 30
