# The sensitivity of the primary verdicts (every value of the sweeps listed under
# `sensitivity`, one job per sweep on the domain's gestures), and the acceleration
# breakpoint as a time-scale law (synthetic reaches at several stroke durations and
# sampling rates, over the law's own grid of rates). Both belong to the full study only.
# The stroke gaps: each unit's velocity r against the gap between targets in strokes,
# from the study's tables (any run).
from dppla_bench.methods import exact_method

EXACT = exact_method()


rule sensitivity_sweep:
    input:
        recordings=RUNS.sensitivity_recordings,
    output:
        table="{study}/sensitivity/{sweep}.csv",
    log:
        "{study}/logs/sensitivity_sweep/{sweep}.log",
    benchmark:
        "{study}/benchmarks/rules/sensitivity_sweep/{sweep}.tsv"
    params:
        values=RUNS.sensitivity_values,
        n_resamples=RUNS.param("sensitivity.n_resamples"),
        seeds=RUNS.param("sensitivity.seeds"),
    script:
        "../scripts/sensitivity_sweep.py"


rule aggregate_sensitivity:
    input:
        tables=RUNS.sensitivity_files,
        primary=rules.judge_claims.output.primary,
    output:
        table=report(
            "{study}/tables/sensitivity.csv",
            caption="../report/sensitivity.rst",
            category="Paper comparison",
        ),
    log:
        "{study}/logs/aggregate_sensitivity.log",
    benchmark:
        "{study}/benchmarks/rules/aggregate_sensitivity/run.tsv"
    script:
        "../scripts/aggregate_sensitivity.py"


rule timescale:
    output:
        table=report(
            "{study}/tables/timescale.csv",
            caption="../report/timescale.rst",
            category="Correlations",
        ),
    log:
        "{study}/logs/timescale.log",
    benchmark:
        "{study}/benchmarks/rules/timescale/run.tsv"
    params:
        timescale=RUNS.param("timescale"),
        rates=RUNS.param("timescale.rates"),
        filter=RUNS.param("filter"),
        max_gap_s=RUNS.param("max_gap_s"),
        differentiation=RUNS.param("differentiation"),
        target_curvature=RUNS.param("target_curvature"),
        seed=RUNS.param("seed"),
        exact_method=EXACT,
        exact_options=RUNS.param(f"methods.{EXACT}"),
    script:
        "../scripts/timescale.py"


rule stroke_gaps:
    input:
        correlations=rules.aggregate_tables.output.correlations,
        gestures=rules.aggregate_tables.output.gestures,
    output:
        table="{study}/tables/stroke_gaps.csv",
    log:
        "{study}/logs/stroke_gaps.log",
    benchmark:
        "{study}/benchmarks/rules/stroke_gaps/run.tsv"
    params:
        plan=RUNS.param("plan"),
        exact_method=EXACT,
    script:
        "../scripts/stroke_gaps.py"
