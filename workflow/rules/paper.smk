# The reproduction paper (issue 21): {study}/paper.pdf from the study's tables, summary and
# figures and the Typst sources of paper/. No number is typed by hand: the text reads
# {study}/paper/values.json and the generated tables beside it (dppla_bench.study.reporting.paper).
# A full run's output (RUN_RULES); `make paper` builds it alone.
import glob

from dppla_bench.study.reporting import paper as study_paper

PAPER_SOURCES = sorted(
    f
    for f in glob.glob(
        os.path.join(workflow.basedir, "paper", "**", "*"), recursive=True
    )
    if os.path.isfile(f)
)


rule build_paper:
    input:
        unpack(study_paper.figure_inputs(RUNS.configs)),
        primary=rules.judge_claims.output.primary,
        verdicts=rules.judge_claims.output.verdicts,
        comparisons=rules.judge_claims.output.comparisons,
        breakpoints=rules.judge_claims.output.breakpoints,
        differences=rules.judge_claims.output.differences,
        summary=rules.write_summary.output.summary,
        gestures=rules.aggregate_tables.output.gestures,
        segmentation=rules.aggregate_tables.output.segmentation,
        timings=rules.aggregate_tables.output.timings,
        synthesis=rules.aggregate_synthesis.output.synthesis,
        sensitivity=RUNS.full_only("aggregate_sensitivity", "table"),
        timescale=RUNS.full_only("timescale", "table"),
        regime=rules.regime.output.table,
        rate_distortion=RUNS.full_only("rate_distortion", "table"),
        differentiation=study_paper.differentiation_input(
            RUNS.configs, str(rules.aggregate_differentiation.output.table)
        ),
        manuscript=PAPER_SOURCES,
    output:
        pdf="{study}/paper.pdf",
        values="{study}/paper/values.json",
        tables=directory("{study}/paper/tables"),
    log:
        "{study}/logs/build_paper.log",
    benchmark:
        "{study}/benchmarks/rules/build_paper/run.tsv"
    params:
        config=lambda wildcards: RUNS.configs[wildcards.study],
        configfiles=[os.path.relpath(f) for f in workflow.configfiles],
        run=lambda wildcards: study_paper.recorded_run(wildcards.study),
    script:
        "../scripts/build_paper.py"
