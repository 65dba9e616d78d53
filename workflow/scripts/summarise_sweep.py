"""A sweep's summary table and figure (adapter of dppla_bench.study.sweeps)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

import pandas as pd  # noqa: E402

from dppla_bench.figures import save  # noqa: E402
from dppla_bench.study import write_csv  # noqa: E402
from dppla_bench.study.sweeps import summary, sweep_figure  # noqa: E402

sm = snakemake  # noqa: F821
p = sm.params
tables = {path: pd.read_csv(path) for path in sm.input.correlations}
table = summary(tables, p.columns)
# the family without its noise level, the same in every value of a noise sweep
table = table.drop(columns=["family"], errors="ignore")
table.insert(len(p.columns[sm.input.correlations[0]]) + 1, "family", table["gesture"].map(p.families))
write_csv(table, sm.output.table)
keys = list(p.columns[sm.input.correlations[0]])
fig, _ = sweep_figure(table, keys[0], rates=p.rates)
save(fig, sm.output.figure[: -len(".png")])
print(f"{len(table)} rows from {len(tables)} runs", file=sys.stderr)
