# The paper's figures 1-6, the method comparison and geometry beyond speed. Figure jobs only read tables,
# targets and the synthesis output: changing `figures` reruns them and nothing else.


rule plot_gesture:
    input:
        gesture=RUNS.output_of("gesture"),
        kinematics=RUNS.output_of("kinematics"),
        targets=RUNS.output_of("targets"),
        correlations=RUNS.output_of("analysis", "correlations"),
    output:
        fig1=report(
            "{study}/figures/fig1_targets/{gesture}.png",
            caption="../report/fig1.rst",
            category="Correlations",
            subcategory="Figure 1: targets",
            labels={"gesture": "{gesture}", "figure": "fig1"},
        ),
        fig2=report(
            "{study}/figures/fig2_zscored/{gesture}.png",
            caption="../report/fig2.rst",
            category="Correlations",
            subcategory="Figure 2: z-scored logs",
            labels={"gesture": "{gesture}", "figure": "fig2"},
        ),
        fig3=report(
            "{study}/figures/fig3_correlation_vs_rate/{gesture}.png",
            caption="../report/fig3.rst",
            category="Correlations",
            subcategory="Figure 3: correlation vs rate",
            labels={"gesture": "{gesture}", "figure": "fig3"},
        ),
        svg1="{study}/figures/fig1_targets/{gesture}.svg",
        svg2="{study}/figures/fig2_zscored/{gesture}.svg",
        fig4=report(
            "{study}/figures/fig4_segmentation/{gesture}.png",
            caption="../report/fig4.rst",
            category="Segmentation",
            labels={"gesture": "{gesture}", "figure": "fig4"},
        ),
        svg3="{study}/figures/fig3_correlation_vs_rate/{gesture}.svg",
        svg4="{study}/figures/fig4_segmentation/{gesture}.svg",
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
        fig5=report(
            "{study}/figures/fig5_targets_error/{gesture}.png",
            caption="../report/fig5.rst",
            category="Synthesis",
            labels={"gesture": "{gesture}", "figure": "fig5"},
        ),
        fig6=report(
            "{study}/figures/fig6_wrist/{gesture}.png",
            caption="../report/fig6.rst",
            category="Synthesis",
            labels={"gesture": "{gesture}", "figure": "fig6"},
        ),
        svg5="{study}/figures/fig5_targets_error/{gesture}.svg",
        svg6="{study}/figures/fig6_wrist/{gesture}.svg",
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
        paired=rules.aggregate_tables.output.paired,
        errors=rules.aggregate_tables.output.errors,
        primary=rules.judge_claims.output.primary,
        comparisons=rules.judge_claims.output.comparisons,
    output:
        fig3=report(
            "{study}/figures/fig3_correlation_vs_rate.png",
            caption="../report/fig3_summary.rst",
            category="Correlations",
            subcategory="Summary",
        ),
        fig3_units=report(
            "{study}/figures/fig3_units.png",
            caption="../report/fig3_units.rst",
            category="Correlations",
            subcategory="Summary",
        ),
        verdicts=report(
            "{study}/figures/verdicts.png",
            caption="../report/primary.rst",
            category="Paper comparison",
        ),
        methods=report(
            "{study}/figures/methods_comparison.png",
            caption="../report/methods.rst",
            category="Engine",
        ),
        geometry=report(
            "{study}/figures/geometry.png",
            caption="../report/geometry.rst",
            category="Correlations",
            subcategory="Summary",
        ),
        svg3="{study}/figures/fig3_correlation_vs_rate.svg",
        svg3_units="{study}/figures/fig3_units.svg",
        svg_verdicts="{study}/figures/verdicts.svg",
        svg_methods="{study}/figures/methods_comparison.svg",
        svg_geometry="{study}/figures/geometry.svg",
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
        figure="{study}/figures/stroke_gaps.png",
        svg="{study}/figures/stroke_gaps.svg",
    log:
        "{study}/logs/plot_stroke_gaps.log",
    benchmark:
        "{study}/benchmarks/rules/plot_stroke_gaps/run.tsv"
    script:
        "../scripts/plot_stroke_gaps.py"
