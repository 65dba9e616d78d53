# Per gesture: target-based vs instantaneous kinematics (correlations), errors,
# timings and the segmentation; the differentiation check; their study tables.


rule analyse_gesture:
    input:
        **RUNS.stage_inputs("analysis"),
    output:
        **RUNS.stage_outputs("analysis"),
    log:
        RUNS.stage_log("analysis"),
    benchmark:
        RUNS.stage_benchmark("analysis")
    params:
        **RUNS.stage_params("analysis"),
    script:
        "../scripts/analyse_gesture.py"


rule evaluate_differentiation:
    input:
        **RUNS.stage_inputs("differentiation"),
    output:
        **RUNS.stage_outputs("differentiation"),
    log:
        RUNS.stage_log("differentiation"),
    benchmark:
        RUNS.stage_benchmark("differentiation")
    params:
        **RUNS.stage_params("differentiation"),
    script:
        "../scripts/evaluate_differentiation.py"


rule aggregate_tables:
    input:
        correlations=RUNS.gesture_tables("analysis", "correlations"),
        paired=RUNS.gesture_tables("analysis", "paired"),
        drops=RUNS.gesture_tables("analysis", "drops"),
        errors=RUNS.gesture_tables("analysis", "errors"),
        timings=RUNS.gesture_tables("analysis", "timings"),
        gestures=RUNS.gesture_tables("analysis", "info"),
        segmentation=RUNS.gesture_tables("analysis", "segmentation"),
    output:
        correlations=report(
            "{study}/tables/correlations.csv",
            caption="../report/correlations.rst",
            category="Correlations",
        ),
        errors=report(
            "{study}/tables/errors.csv",
            caption="../report/errors.rst",
            category="Engine",
        ),
        paired="{study}/tables/paired.csv",
        drops="{study}/tables/drops.csv",
        timings="{study}/benchmarks/study_timings.csv",
        gestures="{study}/tables/gestures.csv",
        segmentation=report(
            "{study}/tables/segmentation.csv",
            caption="../report/segmentation.rst",
            category="Segmentation",
        ),
    log:
        "{study}/logs/aggregate_tables.log",
    benchmark:
        "{study}/benchmarks/rules/aggregate_tables/run.tsv"
    script:
        "../scripts/aggregate_tables.py"


rule aggregate_differentiation:
    input:
        tables=RUNS.gesture_tables("differentiation", "table", "checked"),
    output:
        table=report(
            "{study}/tables/differentiation.csv",
            caption="../report/differentiation.rst",
            category="Kinematics",
        ),
        figure=report(
            "{study}/figures/differentiation.png",
            caption="../report/differentiation.rst",
            category="Kinematics",
        ),
    log:
        "{study}/logs/aggregate_differentiation.log",
    benchmark:
        "{study}/benchmarks/rules/aggregate_differentiation/run.tsv"
    params:
        filter=RUNS.param("filter"),
    script:
        "../scripts/aggregate_differentiation.py"
