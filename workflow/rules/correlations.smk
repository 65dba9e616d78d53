# Correlations of target-based vs instantaneous kinematics, errors, paper claims.


rule analyse_gesture:
    input:
        gesture=gesture_file,
        targets=target_files,
    output:
        correlations="{study}/tables/gestures/{gesture}/correlations.csv",
        errors="{study}/tables/gestures/{gesture}/errors.csv",
        timings="{study}/tables/gestures/{gesture}/timings.csv",
    log:
        "{study}/logs/analyse_gesture/{gesture}.log",
    params:
        differentiation=param("differentiation"),
        target_curvature=param("target_curvature"),
        bootstrap=param("bootstrap"),
        seed=param("seed"),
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


rule compare_paper:
    input:
        correlations="{study}/tables/correlations.csv",
    output:
        table=report(
            "{study}/tables/paper_comparison.csv",
            caption="../report/paper_comparison.rst",
            category="Paper comparison",
        ),
        summary=report(
            "{study}/paper_comparison.md",
            caption="../report/paper_comparison.rst",
            category="Paper comparison",
        ),
    log:
        "{study}/logs/compare_paper.log",
    script:
        "../scripts/compare_paper.py"
