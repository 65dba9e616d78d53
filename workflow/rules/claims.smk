# The paper's claims judged on the study's tables as the config's analysis plan reads
# them: the primary endpoints (per claim, over its domain, corrected), the secondary ones
# (recordings only, synthetic only, leave one unit out, the length checks), the per-unit
# verdicts, the comparisons with the baselines, the breakpoints and the summary.


rule judge_claims:
    input:
        correlations=rules.aggregate_tables.output.correlations,
        paired=rules.aggregate_tables.output.paired,
        drops=rules.aggregate_tables.output.drops,
        segmentation=rules.aggregate_tables.output.segmentation,
        synthesis=rules.aggregate_synthesis.output.synthesis,
        gestures=rules.aggregate_tables.output.gestures,
    output:
        primary=report(
            "{study}/tables/primary.csv",
            caption="../report/primary.rst",
            category="Paper comparison",
        ),
        secondary="{study}/tables/secondary.csv",
        verdicts=report(
            "{study}/tables/verdicts.csv",
            caption="../report/verdicts.rst",
            category="Paper comparison",
        ),
        comparisons=report(
            "{study}/tables/comparisons.csv",
            caption="../report/comparisons.rst",
            category="Paper comparison",
        ),
        markdown=report(
            "{study}/verdicts.md",
            caption="../report/verdicts.rst",
            category="Paper comparison",
        ),
        breakpoints="{study}/tables/breakpoints.csv",
        differences="{study}/tables/differences.csv",
        curves="{study}/tables/curves.csv",
    log:
        "{study}/logs/judge_claims.log",
    benchmark:
        "{study}/benchmarks/rules/judge_claims/run.tsv"
    params:
        plan=RUNS.param("plan"),
    script:
        "../scripts/judge_claims.py"


rule regime:
    input:
        verdicts=rules.judge_claims.output.verdicts,
        correlations=rules.aggregate_tables.output.correlations,
        segmentation=rules.aggregate_tables.output.segmentation,
        gestures=rules.aggregate_tables.output.gestures,
        recordings=RUNS.gesture_tables("gesture", "gesture", "recording"),
        kinematics=RUNS.gesture_tables("kinematics", "kinematics", "recording"),
        targets=RUNS.regime_targets,
    output:
        table=report(
            "{study}/tables/regime.csv",
            caption="../report/regime.rst",
            category="Paper comparison",
        ),
    log:
        "{study}/logs/regime.log",
    benchmark:
        "{study}/benchmarks/rules/regime/run.tsv"
    params:
        plan=RUNS.param("plan"),
        regime=RUNS.param("regime"),
        segmentation=RUNS.param("segmentation"),
        target_curvature=RUNS.param("target_curvature"),
    script:
        "../scripts/regime.py"


rule write_summary:
    input:
        regime=rules.regime.output.table,
        primary=rules.judge_claims.output.primary,
        secondary=rules.judge_claims.output.secondary,
        verdicts=rules.judge_claims.output.verdicts,
        comparisons=rules.judge_claims.output.comparisons,
        breakpoints=rules.judge_claims.output.breakpoints,
        differences=rules.judge_claims.output.differences,
        sensitivity=RUNS.full_only("aggregate_sensitivity", "table"),
        timescale=RUNS.full_only("timescale", "table"),
        differentiation=RUNS.full_only("aggregate_differentiation", "table"),
    output:
        summary=report(
            "{study}/summary.md",
            caption="../report/summary.rst",
            category="Paper comparison",
        ),
    log:
        "{study}/logs/write_summary.log",
    benchmark:
        "{study}/benchmarks/rules/write_summary/run.tsv"
    params:
        plan=RUNS.param("plan"),
        max_cv=RUNS.param("timescale.max_cv"),
        differentiation=RUNS.param("differentiation"),
    script:
        "../scripts/write_summary.py"
