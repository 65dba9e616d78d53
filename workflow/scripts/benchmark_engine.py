"""The engine benchmark (adapter of dppla_bench.study.reporting.bench)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

import numba  # noqa: E402

from dppla_bench.study.reporting.bench import benchmark, with_extra_runs  # noqa: E402

sm = snakemake  # noqa: F821
numba.set_num_threads(max(1, min(int(sm.threads), numba.config.NUMBA_NUM_THREADS)))
# the error-bounded and random-walk runs: their defaults where the config has none
benchmark(with_extra_runs(sm.config["benchmark"]), sm.output.table, configs=sm.params.configs)
