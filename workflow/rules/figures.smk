# The paper's figures 1-3 and the method comparison.


rule plot_gesture:
    input:
        gesture="results/gestures/{gesture}.npz",
        targets=method_targets,
        correlations="results/tables/gestures/{gesture}/correlations.csv",
    output:
        fig1=report(
            "results/figures/fig1_targets/{gesture}.png",
            caption="../report/fig1.rst",
            category="Correlations",
            subcategory="Figure 1: targets",
            labels={"gesture": "{gesture}", "figure": "fig1"},
        ),
        fig2=report(
            "results/figures/fig2_zscored/{gesture}.png",
            caption="../report/fig2.rst",
            category="Correlations",
            subcategory="Figure 2: z-scored logs",
            labels={"gesture": "{gesture}", "figure": "fig2"},
        ),
        fig3=report(
            "results/figures/fig3_correlation_vs_rate/{gesture}.png",
            caption="../report/fig3.rst",
            category="Correlations",
            subcategory="Figure 3: correlation vs rate",
            labels={"gesture": "{gesture}", "figure": "fig3"},
        ),
        svg1="results/figures/fig1_targets/{gesture}.svg",
        svg2="results/figures/fig2_zscored/{gesture}.svg",
        svg3="results/figures/fig3_correlation_vs_rate/{gesture}.svg",
    log:
        "logs/plot_gesture/{gesture}.log",
    script:
        "../scripts/plot_gesture.py"


rule plot_summary:
    input:
        correlations="results/tables/correlations.csv",
        errors="results/tables/errors.csv",
    output:
        fig3=report(
            "results/figures/fig3_correlation_vs_rate.png",
            caption="../report/fig3_summary.rst",
            category="Correlations",
            subcategory="Summary",
        ),
        methods=report(
            "results/figures/methods_comparison.png",
            caption="../report/methods.rst",
            category="Engine",
        ),
        svg3="results/figures/fig3_correlation_vs_rate.svg",
        svg_methods="results/figures/methods_comparison.svg",
    log:
        "logs/plot_summary.log",
    script:
        "../scripts/plot_summary.py"
