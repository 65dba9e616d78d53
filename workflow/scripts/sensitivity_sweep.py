"""The primary verdicts of every value of one sweep (adapter of dppla_bench.study.analyses.sensitivity)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

from dppla_bench.study import write_csv  # noqa: E402
from dppla_bench.study.analyses.sensitivity import sensitivity_rows  # noqa: E402

sm = snakemake  # noqa: F821
p = sm.params
table = sensitivity_rows(p.values, sweep=sm.wildcards.sweep, n_resamples=p.n_resamples, seeds=p.seeds)
write_csv(table, sm.output.table)
print(table.to_string(), file=sys.stderr)
