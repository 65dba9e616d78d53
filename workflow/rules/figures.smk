# The paper's figures 1-6, the method comparison and geometry beyond speed. Figure jobs only read tables,
# targets and the synthesis output: changing `figures` reruns them and nothing else.


rule plot_gesture:
    input:
        gesture=RUNS.output_of("gesture"),
        kinematics=RUNS.output_of("kinematics"),
        targets=RUNS.output_of("targets"),
        correlations=RUNS.output_of("analysis", "correlations"),
    output:
        **figure_outputs("plot_gesture"),
    log:
        "{study}/logs/plot_gesture/{gesture}.log",
    benchmark:
        "{study}/benchmarks/rules/plot_gesture/{gesture}.tsv"
    params:
        rate=RUNS.param("figures.rate"),
        target_curvature=RUNS.param("target_curvature"),
        plan=RUNS.param("plan"),
        segmentation=RUNS.param("segmentation"),
    script:
        "../scripts/plot_gesture.py"


rule plot_synthesis:
    input:
        shown=RUNS.output_of("synthesis", "shown"),
    output:
        **figure_outputs("plot_synthesis"),
    log:
        "{study}/logs/plot_synthesis/{gesture}.log",
    benchmark:
        "{study}/benchmarks/rules/plot_synthesis/{gesture}.tsv"
    params:
        rate=RUNS.param("figures.rate"),
        method=RUNS.param("synthesis.methods"),
        fs=RUNS.param("fs"),
    script:
        "../scripts/plot_synthesis.py"


rule plot_summary:
    input:
        correlations=rules.aggregate_tables.output.correlations,
        errors=rules.aggregate_tables.output.errors,
        primary=rules.judge_claims.output.primary,
        comparisons=rules.judge_claims.output.comparisons,
        curves=rules.judge_claims.output.curves,
        differences=rules.judge_claims.output.differences,
    output:
        **figure_outputs("plot_summary"),
    log:
        "{study}/logs/plot_summary.log",
    benchmark:
        "{study}/benchmarks/rules/plot_summary/run.tsv"
    params:
        plan=RUNS.param("plan"),
    script:
        "../scripts/plot_summary.py"


rule plot_stroke_gaps:
    input:
        table=rules.stroke_gaps.output.table,
    output:
        **figure_outputs("plot_stroke_gaps"),
    log:
        "{study}/logs/plot_stroke_gaps.log",
    benchmark:
        "{study}/benchmarks/rules/plot_stroke_gaps/run.tsv"
    script:
        "../scripts/plot_stroke_gaps.py"
