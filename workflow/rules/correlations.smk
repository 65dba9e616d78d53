# Correlations of target-based vs instantaneous kinematics, errors, paper claims.


rule analyse_gesture:
    input:
        gesture="results/gestures/{gesture}.npz",
        targets=method_targets,
    output:
        correlations="results/tables/gestures/{gesture}/correlations.csv",
        errors="results/tables/gestures/{gesture}/errors.csv",
        timings="results/tables/gestures/{gesture}/timings.csv",
    log:
        "logs/analyse_gesture/{gesture}.log",
    script:
        "../scripts/analyse_gesture.py"


rule evaluate_differentiation:
    input:
        gesture="results/gestures/{gesture}.npz",
    output:
        table="results/tables/gestures/{gesture}/differentiation.csv",
    log:
        "logs/evaluate_differentiation/{gesture}.log",
    script:
        "../scripts/evaluate_differentiation.py"


rule aggregate_tables:
    input:
        correlations=gesture_tables("correlations.csv"),
        errors=gesture_tables("errors.csv"),
        timings=gesture_tables("timings.csv"),
    output:
        correlations=report(
            "results/tables/correlations.csv",
            caption="../report/correlations.rst",
            category="Correlations",
        ),
        errors=report(
            "results/tables/errors.csv",
            caption="../report/errors.rst",
            category="Engine",
        ),
        timings="results/benchmarks/study_timings.csv",
    log:
        "logs/aggregate_tables.log",
    script:
        "../scripts/aggregate_tables.py"


rule aggregate_differentiation:
    input:
        tables=synthetic_tables("differentiation.csv"),
    output:
        table=report(
            "results/tables/differentiation.csv",
            caption="../report/differentiation.rst",
            category="Kinematics",
        ),
        figure=report(
            "results/figures/differentiation.png",
            caption="../report/differentiation.rst",
            category="Kinematics",
        ),
    log:
        "logs/aggregate_differentiation.log",
    script:
        "../scripts/aggregate_differentiation.py"


rule compare_paper:
    input:
        correlations="results/tables/correlations.csv",
    output:
        table=report(
            "results/tables/paper_comparison.csv",
            caption="../report/paper_comparison.rst",
            category="Paper comparison",
        ),
        summary=report(
            "results/paper_comparison.md",
            caption="../report/paper_comparison.rst",
            category="Paper comparison",
        ),
    log:
        "logs/compare_paper.log",
    script:
        "../scripts/compare_paper.py"
