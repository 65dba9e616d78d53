# The paper's applications: segmentation and IK synthesis (figures in figures.smk).


rule synthesise_gesture:
    input:
        gesture=gesture_file,
        targets=target_files,
    output:
        table="{study}/tables/gestures/{gesture}/synthesis.csv",
        shown="{study}/synthesis/{gesture}.npz",
    log:
        "{study}/logs/synthesise_gesture/{gesture}.log",
    params:
        synthesis=param("synthesis"),
    script:
        "../scripts/synthesise_gesture.py"


rule aggregate_applications:
    input:
        segmentation=gesture_tables("segmentation.csv"),
        synthesis=gesture_tables("synthesis.csv", "synthesis", "synthesis"),
    output:
        segmentation=report(
            "{study}/tables/segmentation.csv",
            caption="../report/segmentation.rst",
            category="Segmentation",
        ),
        synthesis=report(
            "{study}/tables/synthesis.csv",
            caption="../report/synthesis.rst",
            category="Synthesis",
        ),
    log:
        "{study}/logs/aggregate_applications.log",
    script:
        "../scripts/aggregate_tables.py"
