"""Figure 3 over the domain and per unit, the methods, geometry beyond speed and the
forest plot of the verdicts (adapter of dppla_bench.study.reporting.plots)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

import pandas as pd  # noqa: E402

from dppla_bench.figures import save  # noqa: E402
from dppla_bench.study.reporting.plots import summary_figures  # noqa: E402

sm = snakemake  # noqa: F821
tables = {k: pd.read_csv(sm.input[k])
          for k in ("correlations", "errors", "primary", "comparisons", "curves", "differences")}
figs = summary_figures(tables["correlations"], tables["errors"], tables["primary"], tables["comparisons"],
                       tables["curves"], tables["differences"], plan=sm.params.plan)
for name, fig in figs.items():
    save(fig, sm.output[name][: -len(".png")])
