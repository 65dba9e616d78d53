"""results/summary.md from the judged tables (adapter of dppla_bench.study.reporting.judge)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

import pandas as pd  # noqa: E402

from dppla_bench.study.reporting.judge import write_summary  # noqa: E402
from dppla_bench.utils import write_text  # noqa: E402

sm = snakemake  # noqa: F821
t = {k: pd.read_csv(sm.input[k]) for k in ("primary", "secondary", "verdicts", "comparisons", "breakpoints", "differences")}
extra = {k: pd.read_csv(sm.input[k][0]) if len(sm.input[k]) else None
         for k in ("sensitivity", "timescale", "differentiation")}
text = write_summary(t["primary"], t["verdicts"], t["comparisons"], t["breakpoints"], plan=sm.params.plan,
                     secondary=t["secondary"], sensitivity=extra["sensitivity"], timescale=extra["timescale"],
                     max_cv=sm.params.max_cv,
                     differentiation=extra["differentiation"], configured=sm.params.differentiation,
                     regime=pd.read_csv(sm.input.regime), differences=t["differences"])
write_text(sm.output.summary, text)
