"""The Markdown benchmark report (adapter of dppla_bench.study.reporting.report)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

from dppla_bench.study.reporting.report import write_benchmark_report  # noqa: E402

sm = snakemake  # noqa: F821
write_benchmark_report(sm.input.engine, sm.input.correlations, sm.input.verdicts, sm.output[0],
                       rate_distortion_csv=sm.input.rate_distortion)
