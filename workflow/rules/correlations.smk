# Correlations of target-based vs instantaneous kinematics, errors, paper claims.


rule analyse_gesture:
    input:
        gesture=gesture_file,
        targets=target_files,
    output:
        correlations="{study}/tables/gestures/{gesture}/correlations.csv",
        errors="{study}/tables/gestures/{gesture}/errors.csv",
        timings="{study}/tables/gestures/{gesture}/timings.csv",
        segmentation="{study}/tables/gestures/{gesture}/segmentation.csv",
        info="{study}/tables/gestures/{gesture}/gesture.csv",
    log:
        "{study}/logs/analyse_gesture/{gesture}.log",
    params:
        entry=gesture_entry,
        differentiation=param("differentiation"),
        target_curvature=param("target_curvature"),
        bootstrap=param("bootstrap"),
        seed=param("seed"),
        segmentation=param("segmentation"),
    script:
        "../scripts/analyse_gesture.py"


rule evaluate_differentiation:
    input:
        gesture=gesture_file,
    output:
        table="{study}/tables/gestures/{gesture}/differentiation.csv",
    log:
        "{study}/logs/evaluate_differentiation/{gesture}.log",
    params:
        candidates=param("differentiation_candidates"),
    script:
        "../scripts/evaluate_differentiation.py"


rule aggregate_tables:
    input:
        correlations=gesture_tables("correlations.csv"),
        errors=gesture_tables("errors.csv"),
        timings=gesture_tables("timings.csv"),
        gestures=gesture_tables("gesture.csv"),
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
        timings="{study}/benchmarks/study_timings.csv",
        gestures="{study}/tables/gestures.csv",
    log:
        "{study}/logs/aggregate_tables.log",
    script:
        "../scripts/aggregate_tables.py"


rule aggregate_differentiation:
    input:
        tables=gesture_tables("differentiation.csv", "synthetic", "differentiation"),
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
    script:
        "../scripts/aggregate_differentiation.py"


rule judge_claims:
    input:
        correlations="{study}/tables/correlations.csv",
        segmentation="{study}/tables/segmentation.csv",
        gestures="{study}/tables/gestures.csv",
    output:
        verdicts=report(
            "{study}/tables/verdicts.csv",
            caption="../report/verdicts.rst",
            category="Paper comparison",
        ),
        markdown=report(
            "{study}/verdicts.md",
            caption="../report/verdicts.rst",
            category="Paper comparison",
        ),
        versus="{study}/tables/versus_uniform.csv",
        breakpoints="{study}/tables/breakpoints.csv",
        summary=report(
            "{study}/summary.md",
            caption="../report/summary.rst",
            category="Paper comparison",
        ),
    log:
        "{study}/logs/judge_claims.log",
    script:
        "../scripts/judge_claims.py"
