# A sweep's summary: every value's correlations in one table, and one figure.


rule summarise_sweep:
    input:
        correlations=RUNS.sweep_tables,
    output:
        table=report(
            "results/sweeps/{sweep}/summary.csv",
            caption="../report/sweep.rst",
            category="Sweeps",
        ),
        figure=report(
            "results/sweeps/{sweep}/summary.png",
            caption="../report/sweep.rst",
            category="Sweeps",
        ),
        svg="results/sweeps/{sweep}/summary.svg",
    log:
        "results/sweeps/{sweep}/logs/summarise_sweep.log",
    params:
        columns=RUNS.sweep_columns,
        families=RUNS.sweep_families,
        rates=RUNS.sweep_rates,
    script:
        "../scripts/summarise_sweep.py"
