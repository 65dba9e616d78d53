"""Figure 3 across gestures, the comparison of methods and geometry beyond speed."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

import pandas as pd  # noqa: E402

from dppla_bench import figures  # noqa: E402

sm = snakemake  # noqa: F821
corr = pd.read_csv(sm.input.correlations)
fig, _ = figures.fig3_summary(corr)
figures.save(fig, sm.output.fig3[: -len(".png")])
fig, _ = figures.fig_methods(pd.read_csv(sm.input.errors), corr)
figures.save(fig, sm.output.methods[: -len(".png")])
fig, _ = figures.fig_geometry(corr)
figures.save(fig, sm.output.geometry[: -len(".png")])
