# The paper's synthesis application: IK of the arm from the trajectory and from the
# targets only (the segmentation is made with the correlations; figures in figures.smk).


rule synthesise_gesture:
    input:
        **RUNS.stage_inputs("synthesis"),
    output:
        **RUNS.stage_outputs("synthesis"),
    log:
        RUNS.stage_log("synthesis"),
    benchmark:
        RUNS.stage_benchmark("synthesis")
    params:
        **RUNS.stage_params("synthesis"),
    script:
        "../scripts/synthesise_gesture.py"


rule aggregate_synthesis:
    input:
        synthesis=RUNS.gesture_tables("synthesis", "table", "synthesis"),
    output:
        synthesis=report(
            "{study}/tables/synthesis.csv",
            caption="../report/synthesis.rst",
            category="Synthesis",
        ),
    log:
        "{study}/logs/aggregate_synthesis.log",
    benchmark:
        "{study}/benchmarks/rules/aggregate_synthesis/run.tsv"
    script:
        "../scripts/aggregate_tables.py"
