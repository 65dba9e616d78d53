# A sweep's summary: every value's correlations in one table, and one figure.


def sweep_tables(wildcards):
    return [f"{study}/tables/correlations.csv" for study in SWEEP_RUNS]


def sweep_columns(wildcards):
    """``{run path: {swept key: value}}``: numbers as numbers, presets by name."""
    return {
        f"{study}/tables/correlations.csv": {
            k: (v if isinstance(v, (int, float)) else r["labels"][k])
            for k, v in r["values"].items()
        }
        for study, r in SWEEP_RUNS.items()
    }


def sweep_families(wildcards):
    """``{gesture id: family}`` over every value (noise sweeps rename gestures)."""
    return {g: e["spec"]["name"] for gs in GESTURES.values() for g, e in gs.items()}


def sweep_rates(wildcards):
    """Rates shown in the sweep figure: the figure rate and the highest rate."""
    return sorted({config["figures"]["rate"], max(config["rates"])})


rule summarise_sweep:
    input:
        correlations=sweep_tables,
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
        columns=sweep_columns,
        families=sweep_families,
        rates=sweep_rates,
    script:
        "../scripts/summarise_sweep.py"
