"""Figure 4 of one gesture: the 7-level coding of the products at the figure rate."""

import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

from dppla_bench import figures  # noqa: E402
from dppla_bench.gestures import load_gesture  # noqa: E402
from dppla_bench.study import figure_targets, load_sweeps  # noqa: E402
from dppla_bench.study.applications import products  # noqa: E402

sm = snakemake  # noqa: F821
p = sm.params
g = load_gesture(sm.input.gesture)
tg, rate = figure_targets(load_sweeps(sm.input.targets), p.rate)
P, P_tg = products(g, tg, differentiation=p.differentiation, target_curvature=p.target_curvature)
fig, _ = figures.fig4_segmentation(g.X, P, tg, P_tg, f"{sm.wildcards.gesture}: 7-level coding, rate {rate:.2f}")
figures.save(fig, sm.output.fig4[: -len(".png")])
