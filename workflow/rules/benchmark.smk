# The engine benchmark and the CI benchmark report (not part of `rule all`: run them
# by name, e.g. `snakemake --cores all results/benchmark_report.md`).


rule benchmark_engine:
    output:
        table=report(
            "results/benchmarks/engine.csv",
            caption="../report/engine.rst",
            category="Engine",
        ),
        figure="results/benchmarks/engine_time.png",
        svg="results/benchmarks/engine_time.svg",
    log:
        "logs/benchmark_engine.log",
    # one thread: on a shared machine a parallel kernel waits for busy cores, and
    # the figures are those of one core (the plain DP included)
    threads: 1
    script:
        "../scripts/benchmark_engine.py"


rule benchmark_report:
    input:
        engine="results/benchmarks/engine.csv",
        correlations="results/tables/correlations.csv",
        verdicts="results/tables/verdicts.csv",
        rate_distortion="results/tables/rate_distortion.csv",
    output:
        "results/benchmark_report.md",
    log:
        "logs/benchmark_report.log",
    script:
        "../scripts/benchmark_report.py"
