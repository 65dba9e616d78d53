"""A sweep's summary table and figure (adapter of dppla_bench.study.pipeline.sweeps)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

import pandas as pd  # noqa: E402

from dppla_bench.figures import fig_sweep, save  # noqa: E402
from dppla_bench.study import write_csv  # noqa: E402
from dppla_bench.study.pipeline.sweeps import summary  # noqa: E402

sm = snakemake  # noqa: F821
p = sm.params
table = summary({path: pd.read_csv(path) for path in sm.input.correlations}, p.columns, p.families)
write_csv(table, sm.output.table)
key = next(iter(p.columns[sm.input.correlations[0]]))
save(fig_sweep(table, key, rates=p.rates)[0], sm.output.figure[: -len(".png")])
print(f"{len(table)} rows from {len(p.columns)} runs", file=sys.stderr)
