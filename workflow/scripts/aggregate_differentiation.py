"""The differentiation table of every synthetic gesture, and its figure."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

import pandas as pd  # noqa: E402

from dppla_bench.figures import fig_differentiation, save  # noqa: E402
from dppla_bench.study import write_csv  # noqa: E402

sm = snakemake  # noqa: F821
df = pd.concat([pd.read_csv(p) for p in sm.input.tables], ignore_index=True)
write_csv(df, sm.output.table)
fig, _ = fig_differentiation(df)
save(fig, sm.output.figure[: -len(".png")])
