# dppla-bench: the study, from gestures to the paper's figures (and its sweeps).
from snakemake.utils import min_version

min_version("9.0")


configfile: "config/config.yaml"


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/gestures.smk"
include: "workflow/rules/targets.smk"
include: "workflow/rules/correlations.smk"
include: "workflow/rules/applications.smk"
include: "workflow/rules/claims.smk"
include: "workflow/rules/sensitivity.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/compression.smk"
include: "workflow/rules/sweeps.smk"
include: "workflow/rules/benchmark.smk"
include: "workflow/rules/paper.smk"


rule all:
    default_target: True
    input:
        RUNS.outputs(),
