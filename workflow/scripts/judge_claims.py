"""The paper's claims judged on the study's tables (adapter of dppla_bench.study.reporting.judge)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

import pandas as pd  # noqa: E402

from dppla_bench.study import write_csv  # noqa: E402
from dppla_bench.study.reporting.judge import judge_study  # noqa: E402
from dppla_bench.utils import write_text  # noqa: E402

sm = snakemake  # noqa: F821
tables = {k: pd.read_csv(sm.input[k])
          for k in ("correlations", "paired", "drops", "segmentation", "synthesis", "gestures")}
j = judge_study(tables["correlations"], tables["paired"], tables["segmentation"], tables["synthesis"],
                tables["gestures"], plan=sm.params.plan, drops=tables["drops"])
for name in ("primary", "secondary", "verdicts", "comparisons", "breakpoints", "differences", "curves"):
    write_csv(getattr(j, name), sm.output[name])
write_text(sm.output.markdown, j.markdown)
print(j.primary[["claim", "verdict", "value", "low", "high", "p_adjusted"]].to_string(), file=sys.stderr)
