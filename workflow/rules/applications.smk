# The paper's applications: segmentation (figure 4) and IK synthesis (figures 5, 6).


rule segment_gesture:
    input:
        gesture="results/gestures/{gesture}.npz",
        targets=method_targets,
    output:
        table="results/tables/gestures/{gesture}/segmentation.csv",
        fig4=report(
            "results/figures/fig4_segmentation/{gesture}.png",
            caption="../report/fig4.rst",
            category="Segmentation",
            labels={"gesture": "{gesture}", "figure": "fig4"},
        ),
        svg4="results/figures/fig4_segmentation/{gesture}.svg",
    log:
        "logs/segment_gesture/{gesture}.log",
    script:
        "../scripts/segment_gesture.py"


rule synthesise_gesture:
    input:
        gesture="results/gestures/{gesture}.npz",
        targets=method_targets,
    output:
        table="results/tables/gestures/{gesture}/synthesis.csv",
        fig5=report(
            "results/figures/fig5_targets_error/{gesture}.png",
            caption="../report/fig5.rst",
            category="Synthesis",
            labels={"gesture": "{gesture}", "figure": "fig5"},
        ),
        fig6=report(
            "results/figures/fig6_wrist/{gesture}.png",
            caption="../report/fig6.rst",
            category="Synthesis",
            labels={"gesture": "{gesture}", "figure": "fig6"},
        ),
        svg5="results/figures/fig5_targets_error/{gesture}.svg",
        svg6="results/figures/fig6_wrist/{gesture}.svg",
    log:
        "logs/synthesise_gesture/{gesture}.log",
    script:
        "../scripts/synthesise_gesture.py"


rule aggregate_applications:
    input:
        segmentation=gesture_tables("segmentation.csv"),
        synthesis=synthesis_tables("synthesis.csv"),
    output:
        segmentation=report(
            "results/tables/segmentation.csv",
            caption="../report/segmentation.rst",
            category="Segmentation",
        ),
        synthesis=report(
            "results/tables/synthesis.csv",
            caption="../report/synthesis.rst",
            category="Synthesis",
        ),
    log:
        "logs/aggregate_applications.log",
    script:
        "../scripts/aggregate_applications.py"
