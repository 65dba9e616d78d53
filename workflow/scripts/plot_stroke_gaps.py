"""Each unit's velocity r against the gap between targets in strokes (adapter of
dppla_bench.figures.fig_stroke_gaps)."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

import pandas as pd  # noqa: E402

from dppla_bench.figures import fig_stroke_gaps, save  # noqa: E402

sm = snakemake  # noqa: F821
fig, _ = fig_stroke_gaps(pd.read_csv(sm.input.table))
save(fig, sm.output.stroke_gaps[: -len(".png")])
