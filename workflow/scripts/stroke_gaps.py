"""Each unit's velocity r against the gap between targets in strokes (adapter of
dppla_bench.study.science.breakpoints.stroke_gaps)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

import pandas as pd  # noqa: E402

from dppla_bench.study import claims, write_csv  # noqa: E402
from dppla_bench.study.science.breakpoints import stroke_gaps  # noqa: E402

sm = snakemake  # noqa: F821
plan = claims.load_plan(sm.params.plan)
claim = next(c for c in plan.claims.values() if c.measure == "velocity" and c.statistic == "pearson")
table = stroke_gaps(pd.read_csv(sm.input.correlations), pd.read_csv(sm.input.gestures),
                    method=sm.params.exact_method, threshold=claim.threshold, reference=plan.reference,
                    measure=claim.measure, min_pairs=plan.min_pairs, scope=plan.scope)
write_csv(table, sm.output.table)
print(table.to_string(), file=sys.stderr)
